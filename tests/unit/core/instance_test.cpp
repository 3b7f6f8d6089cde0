// Rule `instantiate` (core/instance.h): a proved claim cited as an instance. What it accepts
// (either direction, inside a context, products associated either way) and what it refuses
// (a wrong position, a wrong substitution, another shape, a side that matches only after
// expansion, a replacement that changes what matrix_of differentiates by).
#include <catch2/catch.hpp>

#include "core/instance.h"

using namespace dc::core;
using GiNaC::symbol;

namespace {

TermPtr sym(const symbol& s) { return Term::make(Op::symbol, Type::scalar(), {}, s); }
TermPtr num(int n) { return Term::make(Op::number, Type::scalar(), {}, n); }

struct Quaternion {
  symbol w, x, y, z;
  TermPtr t;
};

Quaternion quaternion(const std::string& n) {
  Quaternion q{symbol(n + "0"), symbol(n + "1"), symbol(n + "2"), symbol(n + "3"), nullptr};
  q.t = Term::make(
      Op::pair, Type::quaternion(),
      {sym(q.w), Term::make(Op::vector_lit, Type::vector(), {sym(q.x), sym(q.y), sym(q.z)})});
  return q;
}

const symbol p1("p1"), p2("p2"), p3("p3");
const TermPtr p = Term::make(Op::vector_lit, Type::vector(), {sym(p1), sym(p2), sym(p3)});

TermPtr ham(TermPtr a, TermPtr b) {
  return Term::make(Op::hamilton, Type::quaternion(), {std::move(a), std::move(b)});
}
TermPtr mm(TermPtr a, TermPtr b) {
  return Term::make(Op::matmul, Type::matrix(3, 3), {std::move(a), std::move(b)});
}

// R(q) = matrix_of(vec(q*pure(p)*inv(q)), p): the rotation, rational in q
TermPtr R(const TermPtr& q) {
  const TermPtr image = ham(ham(q, Term::make(Op::pure, Type::quaternion(), {p})),
                            Term::make(Op::inv, Type::quaternion(), {q}));
  return Term::make(Op::matrix_of, Type::matrix(3, 3),
                    {Term::make(Op::vec, Type::vector(), {image}), p});
}

const Quaternion g = quaternion("g"), h = quaternion("h"), q1 = quaternion("q1"),
                 q2 = quaternion("q2"), q3 = quaternion("q3");

// compose: R(g h) = R(g) R(h), proved once
const Theorem& compose() {
  static const Theorem t = *prove_equal(R(ham(g.t, h.t)), mm(R(g.t), R(h.t)));
  return t;
}

std::optional<Theorem> cite(const Theorem& lemma, std::vector<Replacement> s, const TermPtr& lhs,
                            const TermPtr& rhs, std::string& why) {
  return instantiate(lemma, "compose", s, lhs, rhs, {}, {}, why);
}

}  // namespace

TEST_CASE("an instance of compose proves the step, products associated either way",
          "[core][instance]") {
  std::string why;
  // R(q1 q2 q3) = R(q1) R(q2 q3), the product written (q1 q2) q3
  const TermPtr lhs = R(ham(ham(q1.t, q2.t), q3.t)), rhs = mm(R(q1.t), R(ham(q2.t, q3.t)));
  const auto t = cite(compose(), {{g.t, q1.t}, {h.t, ham(q2.t, q3.t)}}, lhs, rhs, why);
  REQUIRE(t);
  CHECK(t->lhs_term() == lhs);  // it states the step, so StepResult::set_proved accepts it
  CHECK(t->rhs_term() == rhs);
  CHECK(t->hypotheses() == std::vector<std::string>{"compose"});
  // the claim's conditions instantiated, nothing expanded: the core states each divisor's
  // numerator whole (|g h|^2, |g|^2, |h|^2; search::factor_conditions splits them afterwards)
  REQUIRE(t->nonzero().size() == 3);
  const GiNaC::ex n1 = q1.w * q1.w + q1.x * q1.x + q1.y * q1.y + q1.z * q1.z;
  CHECK(std::any_of(t->nonzero().begin(), t->nonzero().end(),
                    [&](const GiNaC::ex& c) { return (c - n1).expand().is_zero(); }));
  // the other direction, and the claim used right to left
  CHECK(cite(compose(), {{g.t, q1.t}, {h.t, ham(q2.t, q3.t)}}, rhs, lhs, why));
}

TEST_CASE("an instance inside a context: one factor of a product replaced by a product",
          "[core][instance]") {
  std::string why;
  // R(q1) R(q2 q3) = R(q1) R(q2) R(q3), the right side written (R(q1) R(q2)) R(q3)
  const TermPtr lhs = mm(R(q1.t), R(ham(q2.t, q3.t))), rhs = mm(mm(R(q1.t), R(q2.t)), R(q3.t));
  const auto t = cite(compose(), {{g.t, q2.t}, {h.t, q3.t}}, lhs, rhs, why);
  REQUIRE(t);
  // the untouched R(q1) is evaluated: its divisor |q1|^2 is a condition too, beside the claim's three
  CHECK(t->nonzero().size() == 4);
  // the reverse: a run of two factors replaced by one
  CHECK(cite(compose(), {{g.t, q2.t}, {h.t, q3.t}}, rhs, lhs, why));
}

TEST_CASE("instantiate refuses a wrong position, a wrong substitution and another shape",
          "[core][instance]") {
  std::string why;
  // true, but not one use of compose: R(q1 q2) R(q3) = R(q1) R(q2 q3)
  CHECK_FALSE(cite(compose(), {{g.t, q1.t}, {h.t, q2.t}}, mm(R(ham(q1.t, q2.t)), R(q3.t)),
                   mm(R(q1.t), R(ham(q2.t, q3.t))), why));
  CHECK(why == "the step is not the instance");
  // the substitution of another step: R(q1 q2 q3) = R(q1) R(q2 q3) by g := q2, h := q1 q3
  CHECK_FALSE(cite(compose(), {{g.t, q2.t}, {h.t, ham(q1.t, q3.t)}}, R(ham(ham(q1.t, q2.t), q3.t)),
                   mm(R(q1.t), R(ham(q2.t, q3.t))), why));
  // the factors in another order: R(q1 q2) = R(q2) R(q1)
  CHECK_FALSE(
      cite(compose(), {{g.t, q1.t}, {h.t, q2.t}}, R(ham(q1.t, q2.t)), mm(R(q2.t), R(q1.t)), why));
  // a vector for a quaternion
  CHECK_FALSE(
      cite(compose(), {{g.t, p}, {h.t, q2.t}}, R(ham(q1.t, q2.t)), mm(R(q1.t), R(q2.t)), why));
  CHECK(why == "the replacement has another shape than the symbol");
}

TEST_CASE("instantiate never expands: a side that matches only after expansion is refused",
          "[core][instance]") {
  const symbol a("a"), b("b"), x("x"), y("y");
  auto add = [](TermPtr l, TermPtr r) {
    return Term::make(Op::add, Type::scalar(), {std::move(l), std::move(r)});
  };
  auto mul = [](TermPtr l, TermPtr r) {
    return Term::make(Op::scale, Type::scalar(), {std::move(l), std::move(r)});
  };
  auto square = [](TermPtr e) {
    return Term::make(Op::power, Type::scalar(), {std::move(e)}, 0, 2);
  };
  // (a + b)^2 = a^2 + 2 a b + b^2
  const auto lemma =
      prove_equal(square(add(sym(a), sym(b))),
                  add(add(square(sym(a)), mul(num(2), mul(sym(a), sym(b)))), square(sym(b))));
  REQUIRE(lemma);
  const std::vector<Replacement> s{{sym(a), sym(x)}, {sym(b), sym(y)}};
  const TermPtr expanded =
      add(add(square(sym(x)), mul(num(2), mul(sym(x), sym(y)))), square(sym(y)));
  std::string why;
  // inside a product: (x + y)^2 * 3 = (x^2 + 2 x y + y^2) * 3
  CHECK(instantiate(*lemma, "square", s, mul(square(add(sym(x), sym(y))), num(3)),
                    mul(expanded, num(3)), {}, {}, why));
  // (x + y)(x + y) is (x + y)^2 only after expansion
  CHECK_FALSE(instantiate(*lemma, "square", s, mul(add(sym(x), sym(y)), add(sym(x), sym(y))),
                          expanded, {}, {}, why));
}

TEST_CASE(
    "instantiate refuses what would change the variable of a matrix_of, and a position under a "
    "division",
    "[core][instance]") {
  std::string why;
  // h := pure(p) would make R(g h) differentiate a product in p: not a substitution of values
  const TermPtr pp = Term::make(Op::pure, Type::quaternion(), {p});
  CHECK_FALSE(cite(compose(), {{g.t, q1.t}, {h.t, pp}}, R(ham(q1.t, pp)), mm(R(q1.t), R(pp)), why));
  // under a division the divisor would depend on the replaced subterm: refused
  const TermPtr d = Term::make(Op::div, Type::matrix(3, 3), {R(ham(q1.t, q2.t)), sym(q3.w)});
  const TermPtr e = Term::make(Op::div, Type::matrix(3, 3), {mm(R(q1.t), R(q2.t)), sym(q3.w)});
  CHECK_FALSE(cite(compose(), {{g.t, q1.t}, {h.t, q2.t}}, d, e, why));
}

TEST_CASE("substitute replaces a generic's node and its component symbols", "[core][instance]") {
  const TermPtr t =
      Term::make(Op::add, Type::scalar(), {sym(g.w), Term::make(Op::norm2, Type::scalar(), {g.t})});
  const TermPtr out = substitute(t, {{g.t, h.t}});
  REQUIRE(out->op == Op::add);
  CHECK(out->args[0]->op == Op::entry);  // g0 is the first component of h
  CHECK(out->args[0]->args[0] == h.t);
  CHECK(out->args[1]->args[0] == h.t);
}
