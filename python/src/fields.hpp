#pragma once
// Option structs bound from one table of (Python name, member, doc): the
// attributes, a keyword constructor and repr() all come from the table, so a
// renamed C++ field is a one-line change there and the Python names stay.

#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <string>
#include <type_traits>

namespace coopdyn::python {

namespace nb = nanobind;

/// fields(f) calls f(name, &T::member, doc) for each field of T.
template <typename T, typename Fields>
void bindFields(nb::class_<T>& cls, const char* className, Fields fields) {
  cls.def(
      "__init__",
      [fields, className](T* self, const nb::kwargs& kwargs) {
        T* o = new (self) T();
        std::size_t used = 0;
        fields([&](const char* name, auto member, const char*) {
          using Field = std::remove_reference_t<decltype(o->*member)>;
          if (kwargs.contains(name)) {
            o->*member = nb::cast<Field>(kwargs[name]);
            ++used;
          }
        });
        if (used == kwargs.size()) return;
        for (const auto& item : kwargs) {
          // Not a structured binding: C++17 lambdas cannot capture one.
          const nb::handle key = item.first;
          bool known = false;
          fields([&](const char* name, auto, const char*) { known = known || nb::str(name).equal(key); });
          if (!known) {
            throw nb::type_error(
                (std::string(className) + ": unknown option '" + nb::cast<std::string>(nb::str(key)) + "'")
                    .c_str());
          }
        }
      },
      "Every option by keyword; those not given keep their defaults.");
  fields([&](const char* name, auto member, const char* doc) { cls.def_rw(name, member, doc); });
  cls.def("__repr__", [fields, className](nb::handle self) {
    std::string s = std::string("coopdyn.") + className + "(";
    bool first = true;
    fields([&](const char* name, auto, const char*) {
      s += (first ? "" : ", ") + std::string(name) + "=" + nb::cast<std::string>(nb::repr(self.attr(name)));
      first = false;
    });
    return s + ")";
  });
}

}  // namespace coopdyn::python
