// A Theorem's conditions: the numerators of the divisors, whole, and split into factors only
// where a proposal multiplies back exactly. The proposals come from untrusted code, so every
// wrong one (a factor dropped, a wrong multiplicity, a non-factor, an exponent that is not
// positive) must leave the condition whole: otherwise a Theorem could lose a condition.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/domain.h"
#include "core/theorem.h"

using namespace dc::core;
using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;

namespace {

TermPtr sym(const symbol& s) { return Term::make(Op::symbol, Type::scalar(), {}, s); }
TermPtr op(Op o, std::vector<TermPtr> args) {
  return Term::make(o, Type::scalar(), std::move(args));
}
TermPtr square(TermPtr b) { return Term::make(Op::power, Type::scalar(), {std::move(b)}, 0, 2); }

bool has(const std::vector<ex>& cs, const ex& c) {
  return std::any_of(cs.begin(), cs.end(),
                     [&](const ex& d) { return GiNaC::expand(d - c).is_zero(); });
}

bool same_list(const std::vector<ex>& a, const std::vector<ex>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](const ex& x, const ex& y) { return x.is_equal(y); });
}

}  // namespace

TEST_CASE("the conditions are the divisors' numerators, each once up to sign",
          "[core][conditions]") {
  symbol x("x"), y("y");
  Domain d;
  d.require_nonzero((x * x - 1) /
                    (y + 1));             // the numerator as written; y + 1 is a divisor of its own
  d.require_nonzero(1 - x * x);           // the same condition, negated
  d.require_nonzero(1 / x);               // numerator 1: no condition
  d.require_nonzero(GiNaC::sqrt(x) * y);  // GiNaC's numerator
  const auto c = nonzero_conditions(d);
  REQUIRE(c.size() == 2);
  CHECK(has(c, x * x - 1));
  CHECK(has(c, GiNaC::sqrt(x) * y));
}

TEST_CASE("a proposal that multiplies back splits the condition", "[core][conditions]") {
  symbol x("x"), y("y");
  const ex c = GiNaC::expand(2 * GiNaC::pow(x - 1, 2) * (x + y));
  const auto split = split_conditions({c}, {Factoring{{2, 1}, {x - 1, 2}, {x + y, 1}}});
  REQUIRE(split.size() == 2);
  CHECK(has(split, x - 1));
  CHECK(has(split, x + y));
  // sqrt(e) != 0 iff e != 0: a root is the factor e with exponent 1/2
  const ex r = GiNaC::sqrt(x) * y;
  const auto roots = split_conditions({r}, {Factoring{{x, numeric(1, 2)}, {y, 1}}});
  CHECK(roots.size() == 2);
  CHECK(has(roots, x));
  // GiNaC's factor() splits sqrt(1 - x^2) as I sqrt(x - 1) sqrt(x + 1), which is no identity
  // on every branch; its square is, and that is enough for the conditions
  const ex s = GiNaC::sqrt(1 - x * x);
  const auto branches = split_conditions(
      {s}, {Factoring{{GiNaC::I, 1}, {x - 1, numeric(1, 2)}, {x + 1, numeric(1, 2)}}});
  CHECK(branches.size() == 2);
  CHECK(has(branches, x - 1));
  CHECK(has(branches, x + 1));
  CHECK(
      same_list(split_conditions({s}, {Factoring{{x - 1, numeric(1, 2)}, {x + 1, numeric(1, 2)}}}),
                {s}));  // -1 lost
  // no proposal, or one for another condition: kept whole
  CHECK(same_list(split_conditions({c, r}, {std::nullopt}), {c, r}));
}

TEST_CASE("a wrong proposal leaves the condition whole", "[core][conditions]") {
  symbol x("x"), y("y");
  const ex c = GiNaC::expand(2 * GiNaC::pow(x - 1, 2) * (x + y));
  const std::vector<Factoring> wrong{
      {{2, 1}, {x - 1, 2}},                           // a factor dropped: x + y != 0 would be lost
      {{2, 1}, {x - 1, 1}, {x + y, 1}},               // a wrong multiplicity
      {{2, 1}, {x - 1, 3}, {x + y, 1}},               // another
      {{2, 1}, {x - 1, 2}, {x - y, 1}},               // a non-factor in place of a factor
      {{1, 1}, {x - 1, 2}, {x + y, 1}},               // the wrong constant
      {{2, 1}, {x - 1, 2}, {x + y, 1}, {y, 0}},       // an extra factor, with exponent 0
      {{2, 1}, {x - 1, 4}, {x + y, 1}, {x - 1, -2}},  // a negative exponent
      {{2, 1}, {x - 1, 2}, {x + y, numeric(1, 2)}},   // a root of a factor
      {{4, numeric(1, 2)}, {x - 1, 2}, {x + y, 1}, {y, numeric(1, 8)}},  // past square roots
  };
  for (const auto& f : wrong) {
    const auto kept = split_conditions({c}, {f});
    REQUIRE(kept.size() == 1);
    CHECK(kept[0].is_equal(c));
  }
}

TEST_CASE("a condition that is the number 0 is kept: it never holds", "[core][conditions]") {
  symbol x("x");
  const auto kept = split_conditions({0}, {Factoring{{0, 1}}});
  REQUIRE(kept.size() == 1);
  CHECK(kept[0].is_zero());
  CHECK(same_list(split_conditions({x}, {Factoring{{0, 1}}}), {x}));  // 0 is no factor of x
}

TEST_CASE("factor_conditions makes a new Theorem with the split conditions", "[core][conditions]") {
  symbol x("x"), y("y");
  // x / (x^2 - y^2) = x / (x^2 - y^2) where x^2 - y^2 != 0
  const TermPtr q = op(Op::div, {sym(x), op(Op::sub, {square(sym(x)), square(sym(y))})});
  const auto t = prove_equal(q, q);
  REQUIRE(t);
  REQUIRE(t->nonzero().size() == 1);
  const ex c = t->nonzero()[0];
  const Theorem good = factor_conditions(*t, {Factoring{{x - y, 1}, {x + y, 1}}});
  CHECK(good.nonzero().size() == 2);
  CHECK(good.lhs_term() == q);
  const Theorem bad = factor_conditions(*t, {Factoring{{x - y, 1}}});
  REQUIRE(bad.nonzero().size() == 1);
  CHECK(bad.nonzero()[0].is_equal(c));
}
