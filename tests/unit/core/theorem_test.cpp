// The trusted core's door: what prove_equal and prove_by_certificate accept and refuse.
#include <catch2/catch.hpp>

#include "core/algebra.h"
#include "core/theorem.h"

using namespace dc::core;
using GiNaC::ex;
using GiNaC::symbol;

TEST_CASE("prove_equal records the divisors as non-zero conditions", "[core][theorem]") {
  symbol x("x"), y("y");
  Domain d;
  const Value lhs = alg::divide(Value::scalar(x * x - y * y), x - y, d);
  const auto t = prove_equal(lhs, Value::scalar(x + y), d);
  REQUIRE(t);
  REQUIRE(t->nonzero().size() == 1);
  const bool same_up_to_sign = (t->nonzero()[0] - (x - y)).expand().is_zero() || (t->nonzero()[0] + (x - y)).expand().is_zero();
  CHECK(same_up_to_sign);
  CHECK_FALSE(prove_equal(lhs, Value::scalar(x - y), d));
}

TEST_CASE("prove_equal refuses values of different shapes", "[core][theorem]") {
  CHECK_FALSE(prove_equal(Value::scalar(0), Value::vector(0, 0, 0), Domain{}));
}

TEST_CASE("a certificate is re-checked by expansion; a forged one is refused", "[core][theorem]") {
  symbol a("a"), b("b");
  // a^2 b - b = b (a^2 - 1) lies in <a^2 - 1>
  const std::vector<Hypothesis> hyps{{"unit", a * a - 1}};
  const Value lhs = Value::scalar(a * a * b), rhs = Value::scalar(b);
  const auto good = prove_by_certificate(lhs, rhs, Domain{}, hyps, {{b}});
  REQUIRE(good);
  CHECK(good->hypotheses() == std::vector<std::string>{"unit"});
  CHECK_FALSE(prove_by_certificate(lhs, rhs, Domain{}, hyps, {{2 * b}}));   // forged cofactor
  CHECK_FALSE(prove_by_certificate(lhs, rhs, Domain{}, hyps, {{b, b}}));    // wrong arity
  CHECK_FALSE(prove_by_certificate(lhs, Value::scalar(a), Domain{}, hyps, {{b}}));
}

TEST_CASE("prove_under_premises checks every kind of certificate and refuses forged ones", "[core][theorem][premises]") {
  symbol a("a"), b("b"), c("c"), lam("lam");
  const Premise unit{"unit", Premise::Relation::eq, Value::scalar(a * a + b * b), Value::scalar(1)};
  const Value lhs = Value::scalar(a * a * c + b * b * c), rhs = Value::scalar(c);
  const Setting s = make_setting(lhs, rhs, {unit});
  REQUIRE(s.generators().size() == 1);
  ZeroProof good;
  good.cofactors = {c};
  const auto t = prove_under_premises(s, Domain{}, {good});
  REQUIRE(t);
  CHECK(t->hypotheses() == std::vector<std::string>{"unit"});
  ZeroProof forged = good;
  forged.cofactors = {2 * c};
  CHECK_FALSE(prove_under_premises(s, Domain{}, {forged}));
  forged.cofactors = {};
  CHECK_FALSE(prove_under_premises(s, Domain{}, {forged}));  // wrong arity
  CHECK_FALSE(prove_under_premises(s, Domain{}, {}));        // no proof for the component

  SECTION("the sign case: sqrt(lam^2) = lam under lam >= 0, and not with u = -lam") {
    const Premise pos{"pos", Premise::Relation::ge, Value::scalar(lam), Value::scalar(0)};
    Domain d;
    d.require_nonnegative(lam * lam);
    const Setting s2 = make_setting(Value::scalar(GiNaC::sqrt(lam * lam)), Value::scalar(lam), {pos});
    REQUIRE(s2.nonnegative_variables().size() == 1);
    const GiNaC::ex tvar = s2.nonnegative_variables()[0];
    ZeroProof sub;
    sub.cofactors.assign(s2.generators().size(), 0);
    // t^2 - lam^2 is the definitional relation itself: cofactor 1 on it
    for (size_t i = 0; i < s2.generators().size(); ++i)
      if (s2.generator_premise()[i] == -1) sub.cofactors[i] = 1;
    ZeroProof sign;
    sign.kind = ZeroProof::Kind::sign;
    sign.t = tvar;
    sign.u = lam;
    sign.sub = std::make_shared<const ZeroProof>(sub);
    const auto t2 = prove_under_premises(s2, d, {sign});
    REQUIRE(t2);
    CHECK(t2->hypotheses() == std::vector<std::string>{"pos"});
    ZeroProof bad = sign;
    bad.u = -lam;  // not provably non-negative, and p is not +-(t - u) either
    CHECK_FALSE(prove_under_premises(s2, d, {bad}));
    const Setting s3 = make_setting(Value::scalar(GiNaC::sqrt(lam * lam)), Value::scalar(lam), {});
    ZeroProof unsupported = sign;
    unsupported.t = s3.nonnegative_variables()[0];
    CHECK_FALSE(prove_under_premises(s3, d, {unsupported}));  // without lam >= 0, u = lam is not known >= 0
  }
}
