// Names of hapf's enums: the one conversion between an enum and its string, both ways.
//
// An enum opts in by specialising EnumNames<E> with `what` (the parameter it is, for
// messages) and `names` (every value with its name). to_string and from_string<E> then
// serve every enum alike; no other code spells an enum's names.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace hapf {

/// Specialised for each named enum: `what` (its parameter name) and `names` (value, name) pairs.
template <typename E>
struct EnumNames;

/// True for enums with an EnumNames specialisation.
template <typename E, typename = void>
struct has_enum_names : std::false_type {};
/// True for enums with an EnumNames specialisation.
template <typename E>
struct has_enum_names<E, std::void_t<decltype(EnumNames<E>::names)>> : std::true_type {};

/// The name of `value`, as Python shows and takes it.
template <typename E, typename = std::enable_if_t<has_enum_names<E>::value>>
const char* to_string(E value) {
  for (const auto& [v, name] : EnumNames<E>::names) {
    if (v == value) return name;
  }
  return "UNKNOWN";
}

/// The value named `name`; throws std::invalid_argument listing the names otherwise.
template <typename E>
E from_string(std::string_view name) {
  static_assert(has_enum_names<E>::value, "from_string needs an EnumNames specialisation");
  for (const auto& [v, n] : EnumNames<E>::names) {
    if (name == n) return v;
  }
  std::string choices;
  const auto& names = EnumNames<E>::names;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) choices += i + 1 == names.size() ? " or " : ", ";
    choices += "'" + std::string(names[i].second) + "'";
  }
  throw std::invalid_argument(std::string(EnumNames<E>::what) + " must be " + choices + ", got '" +
                              std::string(name) + "'");
}

}  // namespace hapf
