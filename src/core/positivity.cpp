#include "core/positivity.h"

#include <algorithm>

namespace dc::core {

namespace {

bool listed(const GiNaC::ex& v, const std::vector<GiNaC::symbol>& vars) {
  return std::any_of(vars.begin(), vars.end(),
                     [&](const GiNaC::symbol& s) { return v.is_equal(s); });
}

struct TermSign {
  bool nonnegative = false;
  bool positive = false;
};

// One term c * x1^e1 * ... of an expanded polynomial.
TermSign term_sign(const GiNaC::ex& t, const SignFacts& f) {
  GiNaC::numeric coefficient = 1;
  bool strictly = true;  // so far a product of positive things
  auto factor = [&](const GiNaC::ex& x) {
    if (is_a<GiNaC::numeric>(x)) {
      const auto& n = GiNaC::ex_to<GiNaC::numeric>(x);
      if (!n.is_rational()) return false;
      coefficient *= n;
      return true;
    }
    GiNaC::ex base = x;
    GiNaC::numeric k = 1;
    if (is_a<GiNaC::power>(x)) {
      if (!is_a<GiNaC::numeric>(x.op(1)) || !GiNaC::ex_to<GiNaC::numeric>(x.op(1)).is_pos_integer())
        return false;
      base = x.op(0), k = GiNaC::ex_to<GiNaC::numeric>(x.op(1));
    }
    if (!is_a<GiNaC::symbol>(base)) return false;
    if (listed(base, f.positive)) return true;
    strictly = false;  // an even power or a non-negative variable may be zero
    return k.is_even() || listed(base, f.nonnegative);
  };
  bool ok = true;
  if (is_a<GiNaC::mul>(t)) {
    for (size_t i = 0; i < t.nops() && ok; ++i) ok = factor(t.op(i));
  } else {
    ok = factor(t);
  }
  TermSign s;
  if (!ok || coefficient.is_negative()) return s;
  s.nonnegative = true;
  s.positive = strictly && coefficient.is_positive();
  return s;
}

// every term >= 0, and whether some term is > 0 (then the sum is)
TermSign sum_sign(const GiNaC::ex& e, const SignFacts& facts) {
  const GiNaC::ex x = GiNaC::expand(e);
  if (!is_a<GiNaC::add>(x)) return term_sign(x, facts);
  TermSign sum{true, false};
  for (size_t i = 0; i < x.nops() && sum.nonnegative; ++i) {
    const TermSign s = term_sign(x.op(i), facts);
    sum = {s.nonnegative, sum.positive || s.positive};
  }
  return {sum.nonnegative, sum.nonnegative && sum.positive};
}

}  // namespace

bool termwise_nonnegative(const GiNaC::ex& e, const SignFacts& facts) {
  return sum_sign(e, facts).nonnegative;
}

bool termwise_positive(const GiNaC::ex& e, const SignFacts& facts) {
  return sum_sign(e, facts).positive;
}

}  // namespace dc::core
