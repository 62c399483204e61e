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

namespace coopdyn::python {

namespace nb = nanobind;

/// A read-only float64 C-contiguous array of any shape (nanobind converts
/// other dtypes and strides by a copy).
using In = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;
/// A float64 array handed to numpy.
using Out = nb::ndarray<nb::numpy, double>;

/// An argument that takes any array-like of floats (a numpy array of any
/// dtype or strides, a list, a tuple): what nanobind's ndarray caster does not
/// take directly goes through numpy.ascontiguousarray(x, dtype=float64).
struct ArrayLike {
  In array;
  operator const In&() const { return array; }
};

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
inline void requireBatch(const In& a, const char* name, std::size_t width, const Batch& b, const char* leading) {
  const bool ok = b.single ? (a.ndim() == 1 && a.shape(0) == width)
                           : (a.ndim() == 2 && a.shape(0) == b.n && a.shape(1) == width);
  if (ok) return;
  const std::string expected = b.single ? "(" + std::to_string(width) + ",)"
                                        : "(" + std::to_string(b.n) + ", " + std::to_string(width) + ")";
  throw nb::value_error((std::string(name) + ": expected shape " + expected + " like " + leading + ", got " +
                         shapeString(a))
                            .c_str());
}

/// A fresh numpy array of shape (n,) + tail, or tail for a single state.
template <typename T>
struct Output {
  T* data;
  nb::ndarray<nb::numpy, T> array;

  Output(const Batch& b, std::initializer_list<std::size_t> tail) {
    std::array<std::size_t, 4> shape{};
    std::size_t ndim = 0, size = 1;
    if (!b.single) shape[ndim++] = b.n;
    for (std::size_t d : tail) shape[ndim++] = d;
    for (std::size_t k = 0; k < ndim; ++k) size *= shape[k];
    data = new T[size > 0 ? size : 1];
    nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
    array = nb::ndarray<nb::numpy, T>(data, ndim, shape.data(), owner);
  }
};

/// Row i of a (n, N) array as a fixed-size Eigen vector.
template <int N>
Eigen::Map<const Eigen::Matrix<double, N, 1>> row(const In& a, std::size_t i) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(a.data() + N * i);
}
template <int Rows, int Cols = 1>
Eigen::Map<Eigen::Matrix<double, Rows, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>> rowOut(double* data,
                                                                                                  std::size_t i) {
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

  bool from_python(handle src, uint8_t flags, cleanup_list* cleanup) noexcept {
    make_caster<coopdyn::python::In> direct;
    if (direct.from_python(src, flags, cleanup)) {
      value.array = direct.value;
      return true;
    }
    if (!(flags & static_cast<uint8_t>(cast_flags::convert))) return false;
    PyObject* converted = nullptr;
    try {
      object numpy = module_::import_("numpy");
      converted = numpy.attr("asarray")(src, arg("dtype") = numpy.attr("float64"), arg("order") = "C").release().ptr();
    } catch (...) {
      PyErr_Clear();
      return false;
    }
    cleanup->append(converted);  // keeps the converted array alive for the call
    make_caster<coopdyn::python::In> again;
    if (!again.from_python(converted, flags, cleanup)) return false;
    value.array = again.value;
    return true;
  }
};

}  // namespace nanobind::detail
