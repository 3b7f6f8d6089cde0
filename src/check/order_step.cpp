#include "check/order_step.h"

#include <numeric>

#include "check/certified_sign.h"
#include "check/order_search.h"

namespace dc::check {

namespace {

// what a term's factor is: a premise by name, or a root or absolute value (its variable)
std::string factor_label(const core::Setting& s, int k, const TextPrinter& printer) {
  const std::size_t i = std::size_t(k), n = s.nonnegative().size();
  if (i < n) return s.premises()[std::size_t(s.nonnegative_premise()[i])].name;
  if (i - n < s.nonnegative_variables().size())
    return printer.print(s.nonnegative_variables()[i - n]);
  return printer.print(s.abstraction().positive().at(i - n - s.nonnegative_variables().size()));
}

std::vector<std::string> certificate_text(const core::Setting& s, const core::OrderCertificate& c,
                                          const TextPrinter& printer) {
  std::vector<std::string> row;
  for (const auto& t : c.terms) {
    std::string text = printer.print(t.weight);
    text += "*(";
    text += printer.print(t.base);
    text += ")^2";
    if (t.factor >= 0) {
      text += " * ";
      text += factor_label(s, t.factor, printer);
    }
    row.push_back(text);
  }
  for (std::size_t i = 0; i < c.cofactors.size(); ++i) {
    if (c.cofactors[i].is_zero()) continue;
    const int k = s.generator_premise()[i];
    std::string text = "(";
    text += printer.print(c.cofactors[i]);
    text += ") * ";
    if (k >= 0) {
      text += s.premises()[std::size_t(k)].name;
    } else {
      text += "(";
      text += printer.print(s.generators()[i]);
      text += ")";
    }
    row.push_back(text);
  }
  return row;
}

}  // namespace

std::optional<core::Theorem> prove_order_step(const core::Statement& statement,
                                              const TextPrinter& printer,
                                              std::vector<std::string>& certificate) {
  std::vector<std::size_t> all(statement.premises().size());
  std::iota(all.begin(), all.end(), std::size_t(0));
  const core::Setting setting = core::make_setting(statement, all);
  for (const auto& c : order_certificates(setting))
    if (auto t = core::prove_order(setting, c)) {
      certificate = certificate_text(setting, c, printer);
      return t;
    }
  // roots and absolute values on both sides (|dot(a, b)| <= |a| |b|): square them
  for (const auto& c : squared_certificates(setting))
    if (auto t = core::prove_squared_order(setting, c)) {
      certificate = {"both sides >= 0, squared: larger^2 - smaller^2 ="};
      const auto rows = certificate_text(setting, c.squares, printer);
      certificate.insert(certificate.end(), rows.begin(), rows.end());
      return t;
    }
  return std::nullopt;
}

bool order_fails_at(core::Premise::Relation relation, const GiNaC::ex& difference,
                    const ExactPoint& point, bool& exact) {
  using R = core::Premise::Relation;
  const SignAnswer s = sign_at(difference, point);
  if (s.sign != Sign::negative && s.sign != Sign::zero && s.sign != Sign::positive) return false;
  exact = exact && s.exact;
  switch (relation) {
    case R::le: return s.sign == Sign::positive;  // lhs - rhs > 0
    case R::lt: return s.sign != Sign::negative;  // lhs - rhs >= 0
    case R::ge: return s.sign == Sign::negative;
    case R::gt: return s.sign != Sign::positive;
    case R::eq:
    case R::ne: break;
  }
  return false;
}

}  // namespace dc::check
