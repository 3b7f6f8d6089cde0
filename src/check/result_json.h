#pragma once
// The JSON form of the result's value types, for both writers of a StepResult: the isolation
// pipe (check/isolation.cpp, read back in the parent) and the JSON report (report/json_report.cpp,
// docs/report-format.md). One definition per type, found by nlohmann through ADL, for
// nlohmann::json and nlohmann::ordered_json alike.
//
// A difference that is not finite (an infinite or NaN relative difference of the twin) is
// written as null, as nlohmann would write it anyway, and read back as NaN: reading null as a
// double would throw.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "check/result.h"

namespace dc::check {

template <class Json>
void to_json(Json& j, const Assignment& a) {
  j = Json{{"name", a.name}, {"value", a.value}};
}

template <class Json>
void from_json(const Json& j, Assignment& a) {
  a = {j.at("name").template get<std::string>(), j.at("value").template get<std::string>()};
}

template <class Json>
void to_json(Json& j, const Counterexample& c) {
  j = Json{
      {"point", c.point},         {"lhs", c.lhs},    {"rhs", c.rhs}, {"lhs_value", c.lhs_value},
      {"rhs_value", c.rhs_value}, {"exact", c.exact}};
}

template <class Json>
void from_json(const Json& j, Counterexample& c) {
  c.point = j.at("point").template get<std::vector<Assignment>>();
  c.lhs = j.at("lhs").template get<std::vector<std::string>>();
  c.rhs = j.at("rhs").template get<std::vector<std::string>>();
  c.lhs_value = j.at("lhs_value").template get<std::string>();
  c.rhs_value = j.at("rhs_value").template get<std::string>();
  c.exact = j.at("exact").template get<bool>();
}

/// A double, or null when it is not finite.
template <class Json>
Json finite_or_null(double d) {
  return std::isfinite(d) ? Json(d) : Json(nullptr);
}

template <class Json>
void to_json(Json& j, const CrossCheck& x) {
  j = Json{{"points", x.points},       {"max_difference", finite_or_null<Json>(x.max_difference)},
           {"agrees", x.agrees},       {"raised", x.raised},
           {"undecided", x.undecided}, {"note", x.note}};
}

template <class Json>
void from_json(const Json& j, CrossCheck& x) {
  const Json& d = j.at("max_difference");
  x.points = j.at("points").template get<unsigned>();
  x.max_difference =
      d.is_null() ? std::numeric_limits<double>::quiet_NaN() : d.template get<double>();
  x.agrees = j.at("agrees").template get<bool>();
  x.raised = j.at("raised").template get<unsigned>();
  x.undecided = j.at("undecided").template get<unsigned>();
  x.note = j.at("note").template get<std::string>();
}

}  // namespace dc::check
