// Parameters declared once. A parameter struct lists each parameter in one X-macro entry,
//   X(type, name, default, rule, "one-line doc")
// and HAPF_DECLARE_PARAMS expands the list into the members (with their defaults) and
// into for_each_param, which visits a ParamInfo per parameter. Validation here, and the
// binding's keyword-only init, properties, repr, equality, pickling and stub check all
// come from that visit, so nothing else restates a name, a default, a range or a doc.
// (boost-histogram's one-template registration of its axes is the model.)
#pragma once

#include "hapf/enum_names.hpp"
#include "hapf/grid.hpp"

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace hapf {

/// The valid values of a numeric parameter: a test and the words that state it.
struct Rule {
  const char* text;               ///< As messages say it: "<name> must be <text>, got <value>".
  bool (*accepts)(double value);  ///< True for a valid value.
  std::vector<double> choices;    ///< The only valid values, when the rule is a list; else empty.
};

/// The rules the parameters use; NaN fails every one of them.
namespace rules {
/// Any value (bools and named enums, whose names are checked when parsed).
inline const Rule any{"any value", [](double) { return true; }, {}};
/// Finite and >= 0.
inline const Rule finite_non_negative{
    "finite and >= 0", [](double v) { return std::isfinite(v) && v >= 0.0; }, {}};
/// Finite and > 0.
inline const Rule finite_positive{
    "finite and > 0", [](double v) { return std::isfinite(v) && v > 0.0; }, {}};
/// > 0, +inf included.
inline const Rule positive_or_inf{"> 0 (or +inf)", [](double v) { return v > 0.0; }, {}};
/// Finite and >= 1.
inline const Rule finite_at_least_one{
    "finite and >= 1", [](double v) { return std::isfinite(v) && v >= 1.0; }, {}};
/// A count >= 0.
inline const Rule count{">= 0", [](double v) { return v >= 0.0; }, {}};
/// A count >= 1.
inline const Rule positive_count{">= 1", [](double v) { return v >= 1.0; }, {}};
/// A count limit, 0 meaning none.
inline const Rule count_limit{">= 0 (0: no limit)", [](double v) { return v >= 0.0; }, {}};
/// A time limit in seconds, 0 meaning none.
inline const Rule seconds_limit{
    "finite and >= 0 (0: no limit)", [](double v) { return std::isfinite(v) && v >= 0.0; }, {}};
/// A clearance in cells, or -1 for "the input's own".
inline const Rule clearance_or_own{
    "finite and >= 0, or -1 (the input's own)",
    [](double v) { return v == -1.0 || (std::isfinite(v) && v >= 0.0); }, {}};
/// A weight in [0, 1].
inline const Rule unit_interval{"in [0, 1]", [](double v) { return v >= 0.0 && v <= 1.0; }, {}};
/// 4 or 8 neighbours.
inline const Rule connectivity{"4 or 8", [](double v) { return v == 4.0 || v == 8.0; }, {4.0, 8.0}};
}  // namespace rules

/// One declared parameter of Owner: its name, member (whose initialiser is the default), rule and doc.
template <typename Owner, typename T>
struct ParamInfo {
  using owner_type = Owner;  ///< The parameter struct.
  using value_type = T;      ///< The member's type.
  const char* name;          ///< The name in C++, Python and messages.
  T Owner::*member;          ///< The member it is stored in.
  const Rule* rule;          ///< Its valid values.
  const char* doc;           ///< One line for docstrings, the stub and --help.
};

/// Throws std::invalid_argument "<name> must be <rule>, got <value>" for the first parameter out of its rule.
template <typename Params>
void validate_params(const Params& params) {
  Params::for_each_param([&](const auto& info) {
    using T = typename std::decay_t<decltype(info)>::value_type;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const double value = static_cast<double>(params.*(info.member));
      if (!info.rule->accepts(value)) throw_invalid(info.name, info.rule->text, value);
    }
  });
}

/// True when every declared parameter of a and b is equal.
template <typename Params>
bool params_equal(const Params& a, const Params& b) {
  bool equal = true;
  Params::for_each_param([&](const auto& info) { equal = equal && a.*(info.member) == b.*(info.member); });
  return equal;
}

}  // namespace hapf

/// Declares a parameter struct's members from its X-macro list, and for_each_param over them.
#define HAPF_DECLARE_PARAMS(Self, LIST)                                          \
  LIST(HAPF_PARAM_MEMBER_)                                                      \
  /** Calls visit(ParamInfo) for every parameter, in declaration order. */     \
  template <typename Visit>                                                     \
  static void for_each_param(Visit&& visit) {                                   \
    using Owner_ = Self;                                                        \
    LIST(HAPF_PARAM_VISIT_)                                                     \
  }

// The pieces of HAPF_DECLARE_PARAMS: a member with its default, and one visit.
#define HAPF_PARAM_MEMBER_(type, name, default_value, rule, doc) type name = default_value;
#define HAPF_PARAM_VISIT_(type, name, default_value, rule, doc) \
  visit(::hapf::ParamInfo<Owner_, type>{#name, &Owner_::name, &(rule), doc});
