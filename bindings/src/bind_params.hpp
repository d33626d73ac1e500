// One registration for every parameter struct (boost-histogram's one-template model): the
// keyword-only init, properties, validate, repr, equality, pickling and the _parameters
// table that the stub check, the runs and the command line read, all from the struct's
// declaration (hapf/params.hpp). Nothing here names a parameter.
#pragma once

#include "arrays.hpp"
#include "hapf/enum_names.hpp"
#include "hapf/params.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

namespace hapf::py_bind {

/// The Python type a parameter of C++ type T takes: float, int, bool or (a named enum) str.
template <typename T>
const char* python_type_name() {
  if constexpr (std::is_same_v<T, bool>) {
    return "bool";
  } else if constexpr (std::is_enum_v<T>) {
    return "str";
  } else if constexpr (std::is_integral_v<T>) {
    return "int";
  } else {
    return "float";
  }
}

/// A parameter's value as a Python object (an enum by its name).
template <typename T>
py::object to_python(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return py::str(to_string(value));
  } else {
    return py::cast(value);
  }
}

/// A Python object as the value of parameter `info`; TypeError names it when the type is wrong, ValueError for an unknown enum name.
template <typename Info>
typename Info::value_type from_python(const Info& info, const py::handle& obj) {
  using T = typename Info::value_type;
  const auto wrong_type = [&]() {
    return py::type_error(std::string(info.name) + " must be " + python_type_name<T>() + ", got " +
                          std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
  };
  if constexpr (std::is_enum_v<T>) {
    if (!py::isinstance<py::str>(obj)) throw wrong_type();
    return from_string<T>(obj.cast<std::string>());
  } else {
    // A str would convert to nothing useful, and a float must not be truncated to an int.
    if (py::isinstance<py::str>(obj) || (std::is_integral_v<T> && !std::is_same_v<T, bool> &&
                                         PyFloat_Check(obj.ptr()))) {
      throw wrong_type();
    }
    try {
      return obj.cast<T>();
    } catch (const py::cast_error&) {
      // A Python int beyond the C++ type's range is a value out of range, not a wrong type.
      if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
        if (PyLong_Check(obj.ptr()) && !PyBool_Check(obj.ptr())) {
          throw py::value_error(std::string(info.name) + " must be " + info.rule->text + ", got " +
                                std::string(py::repr(obj)));
        }
      }
      throw wrong_type();
    }
  }
}

/// Python's repr of a parameter value, so that eval(repr(params)) rebuilds it (inf included).
inline std::string value_repr(const py::object& value) {
  if (PyFloat_Check(value.ptr()) && std::isinf(value.cast<double>())) {
    return value.cast<double>() > 0 ? "float('inf')" : "-float('inf')";
  }
  return py::repr(value);
}

/// Params from keyword values (defaults for the rest), validated; TypeError for an unknown keyword.
template <typename P>
P params_from_dict(const py::dict& values, const char* class_name) {
  P p;
  std::size_t used = 0;
  P::for_each_param([&](const auto& info) {
    if (values.contains(info.name)) {
      p.*(info.member) = from_python(info, values[info.name]);
      ++used;
    }
  });
  if (used != values.size()) {
    for (const auto& item : values) {
      bool known = false;
      const std::string key = py::str(item.first);
      P::for_each_param([&](const auto& info) { known = known || key == info.name; });
      if (!known) {
        throw py::type_error(std::string(class_name) + "() got an unexpected keyword argument '" +
                             key + "'");
      }
    }
  }
  p.validate();
  return p;
}

/// The parameters as a dict of Python values, in declaration order.
template <typename P>
py::dict params_to_dict(const P& p) {
  py::dict out;
  P::for_each_param([&](const auto& info) { out[info.name] = to_python(p.*(info.member)); });
  return out;
}

/// Registers parameter struct P as class `name`: everything comes from P::for_each_param.
template <typename P>
py::class_<P> bind_params(py::module_& m, const char* name, const std::string& doc) {
  // The signature, for the docstring (pybind11 would show **kwargs).
  std::string signature = std::string(name) + "(*";
  py::list table;
  const P defaults{};
  P::for_each_param([&](const auto& info) {
    using T = typename std::decay_t<decltype(info)>::value_type;
    const py::object value = to_python(defaults.*(info.member));
    signature += std::string(", ") + info.name + ": " + python_type_name<T>() + " = " + value_repr(value);
    py::list choices;
    if constexpr (std::is_enum_v<T>) {
      for (const auto& entry : EnumNames<T>::names) choices.append(entry.second);
    } else {
      for (const double c : info.rule->choices) choices.append(py::cast(static_cast<T>(c)));
    }
    table.append(py::make_tuple(info.name, python_type_name<T>(), value, info.doc, info.rule->text,
                                py::tuple(choices)));
  });
  signature += ")";

  py::class_<P> cls(m, name, (doc + "\n\n" + signature).c_str());
  cls.def(py::init([name](const py::kwargs& kwargs) { return params_from_dict<P>(kwargs, name); }),
          (signature + ": keyword arguments only; TypeError for an unknown name or a wrong type, "
                       "ValueError naming any parameter out of range.")
              .c_str());
  P::for_each_param([&](const auto& info) {
    using T = typename std::decay_t<decltype(info)>::value_type;
    const auto member = info.member;
    cls.def_property(
        info.name, [member](const P& p) { return to_python<T>(p.*member); },
        [info](P& p, const py::object& value) {
          P next = p;  // checked before it is stored: a bad value leaves the old one
          next.*(info.member) = from_python(info, value);
          next.validate();
          p = next;
        },
        info.doc);
  });
  cls.def("validate", &P::validate, "Raises ValueError naming a parameter out of range.")
      .def(
          "__repr__",
          [name](const P& p) {
            std::string out = std::string(name) + "(";
            bool first = true;
            for (const auto& item : params_to_dict(p)) {
              out += (first ? "" : ", ") + std::string(py::str(item.first)) + "=" +
                     value_repr(py::reinterpret_borrow<py::object>(item.second));
              first = false;
            }
            return out + ")";
          },
          "The constructor call that rebuilds these parameters (eval gives an equal object).")
      .def(
          "__eq__",
          [](const P& a, const py::object& b) -> py::object {
            if (!py::isinstance<P>(b)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
            return py::bool_(params_equal(a, b.cast<const P&>()));
          },
          py::arg("other"), "Equal when every parameter is.")
      .def(py::pickle([](const P& p) { return params_to_dict(p); },
                      [name](const py::dict& state) { return params_from_dict<P>(state, name); }));
  cls.attr("_parameters") = py::tuple(table);
  cls.attr("__hash__") = py::none();
  return cls;
}

}  // namespace hapf::py_bind
