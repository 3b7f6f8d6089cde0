// The trusted core's door: what prove_equal, prove_under_premises and discharge accept and
// refuse, and that a Theorem states what it proves (its statement is the core's own evaluation).
#include <catch2/catch.hpp>

#include "core/real_system.h"
#include "core/statement.h"
#include "core/theorem.h"

using namespace dc::core;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

TermPtr sym(const symbol& s) { return Term::make(Op::symbol, Type::scalar(), {}, s); }
TermPtr num(int n) { return Term::make(Op::number, Type::scalar(), {}, n); }
TermPtr op(Op o, std::vector<TermPtr> args) {
  return Term::make(o, Type::scalar(), std::move(args));
}
TermPtr pow(TermPtr b, long n) {
  return Term::make(Op::power, Type::scalar(), {std::move(b)}, 0, n);
}

}  // namespace

TEST_CASE("prove_equal evaluates the terms itself and records the divisors as conditions",
          "[core][theorem]") {
  symbol x("x"), y("y");
  // (x^2 - y^2) / (x - y) = x + y where x - y != 0
  const TermPtr lhs =
      op(Op::div, {op(Op::sub, {pow(sym(x), 2), pow(sym(y), 2)}), op(Op::sub, {sym(x), sym(y)})});
  const TermPtr rhs = op(Op::add, {sym(x), sym(y)});
  const auto t = prove_equal(lhs, rhs);
  REQUIRE(t);
  CHECK(t->lhs_term() == lhs);
  CHECK(t->rhs_term() == rhs);
  CHECK((t->lhs().s() - (x * x - y * y) / (x - y)).is_zero());  // the core's own evaluation
  REQUIRE(t->nonzero().size() == 1);
  const bool same_up_to_sign = (t->nonzero()[0] - (x - y)).expand().is_zero() ||
                               (t->nonzero()[0] + (x - y)).expand().is_zero();
  CHECK(same_up_to_sign);
  CHECK_FALSE(prove_equal(lhs, op(Op::sub, {sym(x), sym(y)})));
}

TEST_CASE("prove_equal refuses sides of different shapes", "[core][theorem]") {
  const TermPtr v = Term::make(Op::vector_lit, Type::vector(), {num(0), num(0), num(0)});
  CHECK_FALSE(prove_equal(num(0), v));
}

TEST_CASE("a statement's evaluation errors are the evaluator's, with their kind",
          "[core][theorem]") {
  const TermPtr root = op(Op::sqrt, {num(-1)});
  try {
    (void)state(root, root, {}, {});
    FAIL("sqrt(-1) evaluated");
  } catch (const EvalError& e) {
    CHECK(e.kind == EvalError::Kind::negative_root);
  }
  try {
    (void)state(op(Op::div, {num(1), num(0)}), num(0), {}, {});
    FAIL("1/0 evaluated");
  } catch (const EvalError& e) {
    CHECK(e.kind == EvalError::Kind::division_by_zero);
  }
}

TEST_CASE("prove_under_premises checks every kind of certificate and refuses forged ones",
          "[core][theorem][premises]") {
  symbol a("a"), b("b"), c("c"), lam("lam");
  using R = Premise::Relation;
  const PremiseTerm unit{"unit", R::eq, op(Op::add, {pow(sym(a), 2), pow(sym(b), 2)}), num(1)};
  // a^2 c + b^2 c = c under a^2 + b^2 = 1
  const TermPtr lhs = op(
      Op::add, {op(Op::scale, {pow(sym(a), 2), sym(c)}), op(Op::scale, {pow(sym(b), 2), sym(c)})});
  const Statement st = state(lhs, sym(c), {unit}, {});
  const Setting s = make_setting(st, {0});
  REQUIRE(s.generators().size() == 1);
  ZeroProof good;
  good.cofactors = {c};
  const auto t = prove_under_premises(s, {good});
  REQUIRE(t);
  CHECK(t->hypotheses() == std::vector<std::string>{"unit"});
  CHECK(t->lhs_term() == lhs);
  ZeroProof forged = good;
  forged.cofactors = {2 * c};
  CHECK_FALSE(prove_under_premises(s, {forged}));
  forged.cofactors = {};
  CHECK_FALSE(prove_under_premises(s, {forged}));  // wrong arity
  CHECK_FALSE(prove_under_premises(s, {}));        // no proof for the component
  // without the premise, the same cofactor proves nothing
  const Setting bare = make_setting(st, {});
  CHECK_FALSE(prove_under_premises(bare, {good}));
  CHECK_FALSE(prove_equal(st));

  SECTION("the sign case: sqrt(lam^2) = lam under lam >= 0, and not with u = -lam") {
    const PremiseTerm pos{"pos", R::ge, sym(lam), num(0)};
    const TermPtr root = op(Op::sqrt, {pow(sym(lam), 2)});
    const Statement st2 = state(root, sym(lam), {pos}, {});
    const Setting s2 = make_setting(st2, {0});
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
    const auto t2 = prove_under_premises(s2, {sign});
    REQUIRE(t2);
    CHECK(t2->hypotheses() == std::vector<std::string>{"pos"});
    ZeroProof bad = sign;
    bad.u = -lam;  // not provably non-negative, and p is not +-(t - u) either
    CHECK_FALSE(prove_under_premises(s2, {bad}));
    const Setting s3 = make_setting(st2, {});
    ZeroProof unsupported = sign;
    unsupported.t = s3.nonnegative_variables()[0];
    CHECK_FALSE(
        prove_under_premises(s3, {unsupported}));  // without lam >= 0, u = lam is not known >= 0
  }
}

TEST_CASE("discharge returns a new theorem that records the discharge, only for its own statement",
          "[core][theorem][discharge]") {
  symbol x("x");
  using R = Premise::Relation;
  // x / x = 1 where x != 0; the premise x > 0 implies it
  const TermPtr lhs = op(Op::div, {sym(x), sym(x)});
  const PremiseTerm pos{"pos", R::gt, sym(x), num(0)};
  const Statement st = state(lhs, num(1), {pos}, {});
  const auto t = prove_equal(st);
  REQUIRE(t);
  REQUIRE(t->nonzero().size() == 1);
  const ex c = t->nonzero()[0];
  // x = 0 and x > 0 (x w = 1, w >= 0): x w - 1 = (w) * x - (x w - 1)... the certificate p = 1:
  // 1 = w * (x) - (x w - 1)
  const Setting ps = make_premise_setting(st, {c});
  const RealSystem sys = make_real_system(ps, {{Constraint::Kind::zero, c}});
  InfeasibilityProof proof;
  proof.p = 1;
  proof.cofactors.assign(sys.generators().size(), 0);
  // generators: the premise's x w - 1 first, then the extra constraint's x (or -x)
  REQUIRE(sys.generators().size() == 2);
  const ex w = sys.fresh()[0].first;
  proof.cofactors[0] = -1;
  proof.cofactors[1] = w * (sys.generators()[1].is_equal(x) ? 1 : -1);
  const auto why = prove_infeasible(sys, proof);
  REQUIRE(why);
  const auto d = discharge(*t, *why);
  REQUIRE(d);
  CHECK(d->nonzero().empty());
  CHECK(t->nonzero().size() == 1);  // the old theorem is unchanged
  REQUIRE(d->discharges().size() == 1);
  CHECK(d->discharges()[0].nonzero);
  CHECK(d->discharges()[0].premises == std::vector<std::string>{"pos"});
  CHECK(d->hypotheses() == std::vector<std::string>{"pos"});
  // the same infeasibility does not discharge a theorem of another (equal-looking) statement
  const auto other = prove_equal(state(lhs, num(1), {pos}, {}));
  REQUIRE(other);
  CHECK_FALSE(discharge(*other, *why));
}

TEST_CASE("a side state evaluated for the last statement gives the same value and domain again",
          "[core][theorem]") {
  symbol x("x"), y("y"), z("z");
  // step n: x = (x*y)/y, step n + 1: (x*y)/y = (x*z)/z: the shared side is taken from the cache
  const TermPtr shared = op(Op::div, {op(Op::scale, {sym(x), sym(y)}), sym(y)});
  const TermPtr next = op(Op::div, {op(Op::scale, {sym(x), sym(z)}), sym(z)});
  const Statement first = state(sym(x), shared, {}, {});
  const Statement second = state(shared, next, {}, {});
  Domain fresh;
  const Value again = evaluate(*shared, fresh, {});
  CHECK((second.lhs().s() - again.s()).is_zero());
  // the divisors in the order evaluating into the statement's domain would give them: y, then z
  REQUIRE(second.domain().nonzero.size() == 2);
  CHECK(second.domain().nonzero[0].is_equal(y));
  CHECK(second.domain().nonzero[1].is_equal(z));
  REQUIRE(first.domain().nonzero.size() == 1);
  CHECK(first.domain().nonzero[0].is_equal(y));
  // the same side with a divisor already in the domain is not recorded twice
  const Statement third = state(next, op(Op::div, {sym(z), sym(z)}), {}, {});
  CHECK(third.domain().nonzero.size() == 1);
  // other limits are another evaluation: a power past them is refused, not taken from the cache
  const TermPtr big = pow(op(Op::add, {sym(x), sym(y)}), 50);
  (void)state(big, big, {}, {});
  Limits tight;
  tight.max_symbolic_exponent = 10;
  CHECK_THROWS_AS(state(big, big, {}, tight), LimitError);
}
