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
