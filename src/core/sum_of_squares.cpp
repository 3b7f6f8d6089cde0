#include "core/sum_of_squares.h"

namespace dc::core {

namespace {

bool positive_rational(const GiNaC::ex& c) {
  if (!is_a<GiNaC::numeric>(c)) return false;
  const auto& n = GiNaC::ex_to<GiNaC::numeric>(c);
  return n.is_rational() && n.is_positive();
}

// a polynomial with rational coefficients in symbols: real wherever its symbols are
bool real_polynomial(const GiNaC::ex& a) {
  return GiNaC::expand(a).info(GiNaC::info_flags::rational_polynomial);
}

}  // namespace

std::optional<GiNaC::ex> square_sum_for(const GiNaC::ex& p, const ZeroProof& proof) {
  if (proof.kind != ZeroProof::Kind::squares || proof.which >= proof.squares.size())
    return std::nullopt;
  GiNaC::ex sum = 0;
  for (const auto& [c, a] : proof.squares) {
    if (!positive_rational(c) || !real_polynomial(a)) return std::nullopt;
    sum += c * GiNaC::pow(a, 2);
  }
  const GiNaC::ex& a = proof.squares[proof.which].second;
  if (!GiNaC::expand(p - a).is_zero() && !GiNaC::expand(p + a).is_zero()) return std::nullopt;
  return GiNaC::expand(sum);
}

}  // namespace dc::core
