#pragma once
// numpy in and out for the bindings: shape checks that name the argument,
// output arrays owned by numpy, and the loop that maps a single-state
// function over a batch of states with the GIL released.
//
// Every batched function takes one state as 1-d arrays (q (9,), q_N_dot (4,))
// or n states as 2-d C-contiguous arrays (q (n, 9), q_N_dot (n, 4)) and
// returns one result per state, with the leading n dropped for one state.

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

namespace coopdyn::python {

namespace nb = nanobind;

/// The numpy functions the bindings call, looked up once (and never freed:
/// they must outlive every module-level object at interpreter exit).
inline PyObject* numpyFunction(const char* name) {
  return nb::object(nb::module_::import_("numpy").attr(name)).release().ptr();
}

/// A read-only float64 C-contiguous array of any shape, taken from a Python
/// argument through the buffer protocol: a numpy array directly, anything
/// else (a list, another dtype, other strides) after
/// numpy.asarray(x, dtype=float64, order="C"), which keeps a float 0-d.
/// It holds the buffer, so numpy refuses to resize the array while a batch
/// runs without the GIL. Movable, not copyable; destroyed with the GIL held.
class ArrayLike {
 public:
  ArrayLike() = default;
  ArrayLike(ArrayLike&& other) noexcept : view_(other.view_), held_(other.held_) { other.held_ = false; }
  ArrayLike& operator=(ArrayLike&& other) noexcept {
    if (this != &other) {
      release();
      view_ = other.view_;
      held_ = other.held_;
      other.held_ = false;
    }
    return *this;
  }
  ArrayLike(const ArrayLike&) = delete;
  ArrayLike& operator=(const ArrayLike&) = delete;
  ~ArrayLike() { release(); }

  /// Takes obj's buffer if it is float64 and C-contiguous; false otherwise,
  /// with no Python error set.
  bool acquire(PyObject* obj) noexcept {
    release();
    if (PyObject_GetBuffer(obj, &view_, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) != 0) {
      PyErr_Clear();
      return false;
    }
    const char* f = view_.format ? view_.format : "B";
    const bool isDouble = (f[0] == 'd' && f[1] == 0) ||
                          ((f[0] == '<' || f[0] == '=' || f[0] == '@') && f[1] == 'd' && f[2] == 0);
    if (view_.itemsize != static_cast<Py_ssize_t>(sizeof(double)) || !isDouble) {
      PyBuffer_Release(&view_);
      return false;
    }
    held_ = true;
    return true;
  }

  /// acquire(), or acquire() of numpy.asarray(obj, dtype=float64, order="C").
  bool acquireOrConvert(PyObject* obj) noexcept {
    if (acquire(obj)) return true;
    PyObject* converted = nullptr;
    try {
      static PyObject* const asarray = numpyFunction("asarray");
      static PyObject* const float64 = numpyFunction("float64");
      converted = PyObject_CallFunction(asarray, "OOs", obj, float64, "C");
    } catch (...) {  // numpy could not be imported
      converted = nullptr;
    }
    if (!converted) {
      PyErr_Clear();
      return false;
    }
    const bool ok = acquire(converted);  // the buffer keeps `converted` alive
    Py_DECREF(converted);
    return ok;
  }

  std::size_t ndim() const { return static_cast<std::size_t>(view_.ndim); }
  std::size_t shape(std::size_t i) const { return static_cast<std::size_t>(view_.shape[i]); }
  const double* data() const { return static_cast<const double*>(view_.buf); }

 private:
  void release() noexcept {
    if (held_) PyBuffer_Release(&view_);
    held_ = false;
  }
  Py_buffer view_{};
  bool held_ = false;
};
using In = ArrayLike;

/// A numpy array returned to Python (NDArray[float64] in the stubs).
struct NumpyArray {
  nb::object array;
  NumpyArray(nb::object a) : array(std::move(a)) {}  // implicit: `return out.array;`
};
using Out = NumpyArray;

/// The batch that the leading argument fixes: one state (single) or n.
struct Batch {
  std::size_t n = 1;
  bool single = true;
};

inline std::string shapeString(const In& a) {
  std::string s = "(";
  for (std::size_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// The batch of the leading argument `name`: shape (width,) or (n, width).
inline Batch leadingBatch(const In& a, const char* name, std::size_t width) {
  if (a.ndim() == 1 && a.shape(0) == width) return Batch{1, true};
  if (a.ndim() == 2 && a.shape(1) == width) return Batch{a.shape(0), false};
  throw nb::value_error((std::string(name) + ": expected shape (" + std::to_string(width) + ",) or (n, " +
                         std::to_string(width) + "), got " + shapeString(a))
                            .c_str());
}

/// Checks that `name` has the shape of batch b: (width,) or (b.n, width).
inline void requireBatch(const In& a, const char* name, std::size_t width, const Batch& b,
                         const char* leading) {
  const bool ok = b.single ? (a.ndim() == 1 && a.shape(0) == width)
                           : (a.ndim() == 2 && a.shape(0) == b.n && a.shape(1) == width);
  if (ok) return;
  const std::string expected = b.single ? "(" + std::to_string(width) + ",)"
                                        : "(" + std::to_string(b.n) + ", " + std::to_string(width) + ")";
  throw nb::value_error(
      (std::string(name) + ": expected shape " + expected + " like " + leading + ", got " + shapeString(a))
          .c_str());
}

/// A fresh numpy array of shape (n,) + tail, or tail for a single state,
/// from numpy.empty (cheaper than exporting C++ memory to numpy): `data`
/// points into it, `array` owns it.
template <typename T>
struct Output {
  T* data;
  nb::object array;

  Output(const Batch& b, std::initializer_list<std::size_t> tail) {
    static_assert(std::is_same_v<T, double> || std::is_same_v<T, bool>, "float64 or bool");
    static PyObject* const empty = numpyFunction("empty");
    nb::object shape = nb::steal(PyTuple_New(static_cast<Py_ssize_t>((b.single ? 0 : 1) + tail.size())));
    Py_ssize_t k = 0;
    if (!b.single) PyTuple_SET_ITEM(shape.ptr(), k++, PyLong_FromSize_t(b.n));
    for (std::size_t d : tail) PyTuple_SET_ITEM(shape.ptr(), k++, PyLong_FromSize_t(d));
    array = nb::steal(std::is_same_v<T, bool> ? PyObject_CallFunction(empty, "Os", shape.ptr(), "?")
                                              : PyObject_CallOneArg(empty, shape.ptr()));
    if (!array.is_valid()) throw nb::python_error();
    Py_buffer view;
    if (PyObject_GetBuffer(array.ptr(), &view, PyBUF_WRITABLE | PyBUF_C_CONTIGUOUS) != 0)
      throw nb::python_error();
    data = static_cast<T*>(view.buf);
    PyBuffer_Release(&view);  // the array is not handed out before the loop ends
  }
};

/// Row i of a (n, N) array as a fixed-size Eigen vector.
template <int N>
Eigen::Map<const Eigen::Matrix<double, N, 1>> row(const In& a, std::size_t i) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(a.data() + N * i);
}
template <int Rows, int Cols = 1>
Eigen::Map<Eigen::Matrix<double, Rows, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>> rowOut(
    double* data, std::size_t i) {
  return Eigen::Map<Eigen::Matrix<double, Rows, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>>(
      data + Rows * Cols * i);
}

/// Runs body(i) for every state, without the GIL for a batch (a single
/// state is too short to pay for releasing it).
template <typename Body>
void forEach(const Batch& b, const Body& body) {
  if (b.single) {
    body(std::size_t{0});
    return;
  }
  nb::gil_scoped_release release;
  for (std::size_t i = 0; i < b.n; ++i) body(i);
}

}  // namespace coopdyn::python

namespace nanobind::detail {

template <>
struct type_caster<coopdyn::python::ArrayLike> {
  NB_TYPE_CASTER(coopdyn::python::ArrayLike, const_name("numpy.typing.ArrayLike"))

  bool from_python(handle src, uint8_t flags, cleanup_list*) noexcept {
    if (flags & static_cast<uint8_t>(cast_flags::convert)) return value.acquireOrConvert(src.ptr());
    return value.acquire(src.ptr());
  }
};

template <>
struct type_caster<coopdyn::python::NumpyArray> {
  NB_TYPE_CASTER(coopdyn::python::NumpyArray, const_name("numpy.typing.NDArray[numpy.float64]"))

  bool from_python(handle, uint8_t, cleanup_list*) noexcept { return false; }
  static handle from_cpp(const coopdyn::python::NumpyArray& a, rv_policy, cleanup_list*) noexcept {
    return a.array.inc_ref();
  }
};

}  // namespace nanobind::detail
