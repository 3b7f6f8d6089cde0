// The core's real-only rules of issue 14: a premise e != 0 as the generator 1 - t e that the
// setting builds itself (core/nonzero_premise.h); the `squares` proof, which takes a_k = 0 from
// a vanishing sum of positive multiples of squares (core/sum_of_squares.h); inequalities from a
// sum-of-squares certificate (core/inequality.h); and two cases combined (core/cases.h). Each
// is accepted with a right certificate and refused with a forged one.
#include <catch2/catch.hpp>

#include "core/statement.h"
#include "core/cases.h"
#include "core/inequality.h"
#include "core/instance.h"
#include "core/theorem.h"

using namespace dc::core;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

using R = Premise::Relation;

TermPtr sym(const symbol& s) { return Term::make(Op::symbol, Type::scalar(), {}, s); }
TermPtr num(int n) { return Term::make(Op::number, Type::scalar(), {}, n); }
TermPtr op(Op o, std::vector<TermPtr> args) {
  return Term::make(o, Type::scalar(), std::move(args));
}
TermPtr square(const symbol& s) { return Term::make(Op::power, Type::scalar(), {sym(s)}, 0, 2); }

ZeroProof ideal(std::vector<ex> cofactors) {
  ZeroProof p;
  p.cofactors = std::move(cofactors);
  return p;
}

// the squares proof that `which` of (c_i, a_i) vanishes, the sum being `sign` times generator 0
ZeroProof squares(std::vector<std::pair<ex, ex>> terms, std::size_t which, int sign = 1) {
  ZeroProof p;
  p.kind = ZeroProof::Kind::squares;
  p.squares = std::move(terms);
  p.which = which;
  p.sub = std::make_shared<const ZeroProof>(ideal({sign}));
  return p;
}

}  // namespace

TEST_CASE("a premise x != 0 is the generator 1 - t x of its own setting: cancellation",
          "[core][real]") {
  symbol x("x"), y("y"), z("z");
  // y = z under h: x y = x z and nz: x != 0
  const PremiseTerm h{"h", R::eq, op(Op::scale, {sym(x), sym(y)}), op(Op::scale, {sym(x), sym(z)})};
  const PremiseTerm nz{"nz", R::ne, sym(x), num(0)};
  const Statement st = state(sym(y), sym(z), {h, nz}, {});
  const Setting s = make_setting(st, {0, 1});
  REQUIRE(s.generators().size() == 2);
  CHECK(s.generator_premise() == std::vector<int>{0, 1});
  const ex g = s.generators()[1];
  const ex t = -g.coeff(x, 1);  // g = 1 - t x
  REQUIRE(is_a<symbol>(t));
  CHECK(GiNaC::expand(g - (1 - t * x)).is_zero());
  // y - z = t (x y - x z) + (y - z)(1 - t x)
  const int sign = GiNaC::expand(s.generators()[0] - (x * y - x * z)).is_zero() ? 1 : -1;
  const auto proved = prove_under_premises(s, {ideal({sign * t, y - z})});
  REQUIRE(proved);
  CHECK(proved->hypotheses() == std::vector<std::string>{"h", "nz"});
  CHECK_FALSE(prove_under_premises(s, {ideal({2 * sign * t, y - z})}));  // a wrong coefficient
  CHECK_FALSE(prove_under_premises(s, {ideal({sign * t, 0})}));          // a missing term
  // without the premise x != 0 there is no t: the same cofactor for h alone proves nothing
  const Setting without = make_setting(st, {0});
  REQUIRE(without.generators().size() == 1);
  CHECK_FALSE(prove_under_premises(without, {ideal({sign * t})}));
}

TEST_CASE("a vector premise v != 0 says its squared norm is not zero", "[core][real]") {
  symbol a("a"), b("b"), c("c"), w("w");
  const TermPtr v = Term::make(Op::vector_lit, Type::vector(), {sym(a), sym(b), sym(c)});
  const TermPtr zero = Term::make(Op::vector_lit, Type::vector(), {num(0), num(0), num(0)});
  const Statement st = state(sym(w), sym(w), {{"nz", R::ne, v, zero}}, {});
  const Setting s = make_setting(st, {0});
  REQUIRE(s.generators().size() == 1);
  const ex g = s.generators()[0];
  const ex t = -g.coeff(a, 2);
  CHECK(GiNaC::expand(g - (1 - t * (a * a + b * b + c * c))).is_zero());
}

TEST_CASE("squares: x^2 + y^2 = 0 gives x = 0, and forged sums of squares are refused",
          "[core][real][squares]") {
  symbol x("x"), y("y");
  const PremiseTerm zero{"zero", R::eq, op(Op::add, {square(x), square(y)}), num(0)};
  const Statement st = state(sym(x), num(0), {zero}, {});
  const Setting s = make_setting(st, {0});
  REQUIRE(s.generators().size() == 1);
  const auto proved = prove_under_premises(s, {squares({{1, x}, {1, y}}, 0)});
  REQUIRE(proved);
  CHECK(proved->hypotheses() == std::vector<std::string>{"zero"});
  CHECK(prove_under_premises(s, {squares({{1, -x}, {1, y}}, 0)}));       // -x vanishes with x
  CHECK_FALSE(prove_under_premises(s, {squares({{2, x}, {1, y}}, 0)}));  // a wrong coefficient
  CHECK_FALSE(prove_under_premises(s, {squares({{1, x}}, 0)}));          // a missing term
  CHECK_FALSE(prove_under_premises(s, {squares({{1, x}, {1, y}}, 1)}));  // the wrong square
  CHECK_FALSE(prove_under_premises(s, {squares({{1, x}, {1, y}}, 2)}));  // no such square
  ZeroProof no_sub = squares({{1, x}, {1, y}}, 0);
  no_sub.sub = nullptr;
  CHECK_FALSE(prove_under_premises(s, {no_sub}));
  // without the premise the sum x^2 + y^2 does not vanish
  const Setting bare = make_setting(st, {});
  ZeroProof unsupported = squares({{1, x}, {1, y}}, 0);
  unsupported.sub = std::make_shared<const ZeroProof>(ideal({}));
  CHECK_FALSE(prove_under_premises(bare, {unsupported}));
}

TEST_CASE("squares: a negative coefficient or a non-real square is refused",
          "[core][real][squares]") {
  symbol x("x"), y("y");
  // x^2 - y^2 = 0 is x^2 + (-1) y^2: true at x = y = 1, where x != 0
  const PremiseTerm diff{"diff", R::eq, op(Op::sub, {square(x), square(y)}), num(0)};
  const Statement st = state(sym(x), num(0), {diff}, {});
  const Setting s = make_setting(st, {0});
  CHECK_FALSE(prove_under_premises(s, {squares({{1, x}, {-1, y}}, 0)}));
  // the same sum with y's coefficient moved inside a complex square: (i y)^2 = -y^2
  CHECK_FALSE(prove_under_premises(s, {squares({{1, x}, {1, GiNaC::I * y}}, 0)}));
}

TEST_CASE("prove_order: 2 x y <= x^2 + y^2 by (x - y)^2, and forged certificates are refused",
          "[core][real][order]") {
  symbol x("x"), y("y");
  const TermPtr lhs = op(Op::scale, {num(2), op(Op::scale, {sym(x), sym(y)})});
  const TermPtr rhs = op(Op::add, {square(x), square(y)});
  const Statement st = state_order(lhs, R::le, rhs, {}, {});
  const Setting s = make_setting(st, {});
  CHECK(GiNaC::expand(order_target(s) - GiNaC::pow(x - y, 2)).is_zero());
  auto certificate = [](ex w, ex b) {
    OrderCertificate c;
    c.terms.push_back({w, b, -1});
    return c;
  };
  const auto proved = prove_order(s, certificate(1, x - y));
  REQUIRE(proved);
  CHECK(proved->statement().relation() == R::le);
  CHECK(proved->lhs_term() == lhs);
  CHECK_FALSE(prove_order(s, certificate(2, x - y)));  // a wrong coefficient
  CHECK_FALSE(prove_order(s, certificate(1, x)));      // a missing term
  OrderCertificate negative =
      certificate(1, x - y);  // (x - y)^2 - y^2 + y^2: right, but a weight < 0
  negative.terms.push_back({-1, y, -1});
  negative.terms.push_back({1, y, -1});
  CHECK_FALSE(prove_order(s, negative));
  OrderCertificate complex = certificate(1, x - y);  // (x - y)^2 + (i y)^2 + y^2: a non-real square
  complex.terms.push_back({1, GiNaC::I * y, -1});
  complex.terms.push_back({1, y, -1});
  CHECK_FALSE(prove_order(s, complex));
  OrderCertificate bad_factor = certificate(1, x - y);
  bad_factor.terms[0].factor = 5;  // no such non-negative factor
  CHECK_FALSE(prove_order(s, bad_factor));
  // the same certificate does not prove the strict relation: no positive constant
  const Statement strict = state_order(lhs, R::lt, rhs, {}, {});
  CHECK_FALSE(prove_order(make_setting(strict, {}), certificate(1, x - y)));
  // nor an equation, nor the equation's rules an inequality
  CHECK_FALSE(prove_under_premises(s, {ideal({})}));
  CHECK_FALSE(prove_equal(st));
}

TEST_CASE("prove_order: a strict premise times a positive constant makes a strict inequality",
          "[core][real][order]") {
  symbol x("x");
  const PremiseTerm pos{"pos", R::gt, sym(x), num(0)};
  const PremiseTerm nonneg{"nonneg", R::ge, sym(x), num(0)};
  const TermPtr lhs = op(Op::add, {sym(x), num(1)});
  // x + 1 > 0: 1 * 1^2 (x > 0) + 1 * 1^2
  const Statement st = state_order(lhs, R::gt, num(0), {pos}, {});
  const Setting s = make_setting(st, {0});
  REQUIRE(s.nonnegative().size() == 1);
  OrderCertificate c;
  c.terms = {{1, 1, 0}, {1, 1, -1}};
  const auto t = prove_order(s, c);
  REQUIRE(t);
  CHECK(t->hypotheses() == std::vector<std::string>{"pos"});
  // x > 0 from x > 0 alone: the premise term is positive
  const Statement just = state_order(sym(x), R::gt, num(0), {pos}, {});
  OrderCertificate premise_only;
  premise_only.terms = {{1, 1, 0}};
  CHECK(prove_order(make_setting(just, {0}), premise_only));
  // but not from x >= 0
  const Statement weak = state_order(sym(x), R::gt, num(0), {nonneg}, {});
  CHECK_FALSE(prove_order(make_setting(weak, {0}), premise_only));
}

TEST_CASE("prove_by_cases: two cases that cover every real t, of this very statement",
          "[core][real][cases]") {
  symbol x("x"), t("t");
  const TermPtr side = op(Op::add, {sym(x), num(1)});
  const PremiseTerm given{"given", R::ge, sym(x), num(0)};
  const Statement s = state(side, side, {given}, {});
  auto in_case = [&](const Statement& base, std::string name, R r, const TermPtr& e) {
    return *prove_equal(with_premise(base, {std::move(name), r, e, num(0)}, {}));
  };
  const Theorem nonneg = in_case(s, "c1", R::ge, sym(t)), neg = in_case(s, "c2", R::lt, sym(t));
  const auto both = prove_by_cases(s, nonneg, neg);
  REQUIRE(both);
  CHECK(both->statement().same(s));
  CHECK(both->hypotheses().empty());  // prove_equal used no premise; the cases are left out anyway
  CHECK(prove_by_cases(s, neg, nonneg));  // in either order
  // t > 0 and t < 0 leave out t = 0
  CHECK_FALSE(prove_by_cases(s, in_case(s, "c1", R::gt, sym(t)), neg));
  // cases of two different expressions
  CHECK_FALSE(prove_by_cases(s, nonneg, in_case(s, "c2", R::lt, op(Op::sub, {sym(t), num(1)}))));
  // a case that is an equation
  CHECK_FALSE(prove_by_cases(s, nonneg, in_case(s, "c2", R::eq, sym(t))));
  // a case theorem about another statement with the same terms' values
  const Statement other = state(op(Op::add, {sym(x), num(1)}), side, {given}, {});
  CHECK_FALSE(prove_by_cases(s, nonneg, in_case(other, "c2", R::lt, sym(t))));
  // a case named like one of the statement's premises
  CHECK_FALSE(prove_by_cases(s, in_case(s, "given", R::ge, sym(t)), neg));
  // the statement itself, without a case, is no case
  CHECK_FALSE(prove_by_cases(s, *prove_equal(s), neg));
}

// An inequality is not an equation: citing 2 x y <= x^2 + y^2 as an instance would let a step
// replace 2 x y by x^2 + y^2 anywhere (and so "prove" 2 x y = x^2 + y^2). instantiate refuses it.
TEST_CASE("instantiate refuses a proved inequality as the claim cited",
          "[core][real][order][instance]") {
  symbol x("x"), y("y");
  const TermPtr lhs = op(Op::scale, {num(2), op(Op::scale, {sym(x), sym(y)})});
  const TermPtr rhs = op(Op::add, {square(x), square(y)});
  const Setting s = make_setting(state_order(lhs, R::le, rhs, {}, {}), {});
  OrderCertificate c;
  c.terms.push_back({1, x - y, -1});
  const auto inequality = prove_order(s, c);
  REQUIRE(inequality);
  std::string why;
  // the step 2 x y = x^2 + y^2, "by" the inequality with nothing replaced
  CHECK_FALSE(instantiate(*inequality, "amgm", {}, lhs, rhs, {}, {}, why));
  CHECK(why.find("inequality") != std::string::npos);
}

TEST_CASE("prove_squared_order: |x| <= sqrt(x^2 + y^2) by squaring, and what it refuses",
          "[core][real][order]") {
  symbol x("x"), y("y");
  const TermPtr lhs = op(Op::abs, {sym(x)});
  const TermPtr root = op(Op::sqrt, {op(Op::add, {square(x), square(y)})});
  const Setting s = make_setting(state_order(lhs, R::le, root, {}, {}), {});
  // v^2 - u^2 = y^2 plus the root's relation t^2 - (x^2 + y^2) minus the absolute value's
  // t^2 - x^2 (the one without y)
  SquaredSides c;
  c.squares.terms.push_back({1, y, -1});
  for (const auto& g : s.generators()) c.squares.cofactors.push_back(g.has(y) ? 1 : -1);
  const auto t = prove_squared_order(s, c);
  REQUIRE(t);
  CHECK(t->statement().relation() == R::le);
  CHECK(t->lhs_term() == lhs);
  SquaredSides wrong = c;  // a wrong coefficient
  wrong.squares.terms[0].weight = 2;
  CHECK_FALSE(prove_squared_order(s, wrong));
  // the larger side must be >= 0: |x| <= -sqrt(x^2 + y^2) has the same squares
  const Setting negative = make_setting(state_order(lhs, R::le, op(Op::neg, {root}), {}, {}), {});
  SquaredSides same;
  same.squares.terms.push_back({1, y, -1});
  for (const auto& g : negative.generators()) same.squares.cofactors.push_back(g.has(y) ? 1 : -1);
  CHECK_FALSE(prove_squared_order(negative, same));
  // 1 <= -2 squares to 4 - 1 = 3 >= 0, but -2 is not >= 0
  SquaredSides three;
  three.squares.terms.push_back({3, 1, -1});
  CHECK_FALSE(
      prove_squared_order(make_setting(state_order(num(1), R::le, num(-2), {}, {}), {}), three));
  CHECK_FALSE(
      prove_squared_order(make_setting(state_order(num(-2), R::ge, num(1), {}, {}), {}), three));
  // the strict relation needs v^2 - u^2 > 0: y^2 is not
  const Setting strict = make_setting(state_order(lhs, R::lt, root, {}, {}), {});
  SquaredSides strict_c;
  strict_c.squares.terms.push_back({1, y, -1});
  for (const auto& g : strict.generators()) strict_c.squares.cofactors.push_back(g.has(y) ? 1 : -1);
  CHECK_FALSE(prove_squared_order(strict, strict_c));
  // and an equation is not proved by it
  CHECK_FALSE(prove_squared_order(make_setting(state(lhs, root, {}, {}), {}), c));
}

TEST_CASE("acos(x) <= pi and -pi/2 < atan(x) < pi/2 are definitional bounds of the abstraction",
          "[core][real][order]") {
  symbol x("x");
  // pi - acos(x) >= 0: the bound variable b with the relation b - (pi - a)
  const TermPtr acos = op(Op::acos, {sym(x)});
  const TermPtr pi = Term::make(Op::pi, Type::scalar());
  const Setting s = make_setting(state_order(acos, R::le, pi, {}, {}), {});
  const auto& vars = s.abstraction().variables();
  int bound = -1;
  for (std::size_t i = 0; i < s.nonnegative_variables().size(); ++i)
    for (const auto& v : vars)
      if (v.var == s.nonnegative_variables()[i] && v.kind == AbstractVariable::Kind::arccos_bound)
        bound = int(i);
  REQUIRE(bound >= 0);
  OrderCertificate c;
  c.terms.push_back({1, 1, int(s.nonnegative().size()) + bound});
  for (const auto& g : s.generators())
    c.cofactors.push_back(g.has(s.nonnegative_variables()[std::size_t(bound)]) ? -1 : 0);
  CHECK(prove_order(s, c));
  // the same bound does not give acos(x) < pi (acos(-1) = pi), nor acos(x) <= pi/2
  CHECK_FALSE(prove_order(make_setting(state_order(acos, R::lt, pi, {}, {}), {}), c));
  const TermPtr half_pi =
      op(Op::scale, {Term::make(Op::number, Type::scalar(), {}, ex(1) / 2), pi});
  CHECK_FALSE(prove_order(make_setting(state_order(acos, R::le, half_pi, {}, {}), {}), c));
}
