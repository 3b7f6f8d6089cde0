// The algebra: basis facts, the seed slides' rules for pure quaternions, rotation-matrix facts,
// and false twins that must not hold.
#include <catch2/catch.hpp>

#include "core/algebra.h"
#include "support/generic.h"

using namespace dc::core;
using dc::test::generic_quaternion;
using dc::test::generic_vector;
using dc::test::same;
using dc::test::unit_vector;
using GiNaC::ex;

namespace {
const Value one = alg::promote(Value::scalar(1));
const Value minus_one = alg::promote(Value::scalar(-1));
const Value qi = Value::quaternion(0, 1, 0, 0), qj = Value::quaternion(0, 0, 1, 0),
            qk = Value::quaternion(0, 0, 0, 1);
Value mul(const Value& a, const Value& b) { return alg::hamilton(a, b); }
}  // namespace

TEST_CASE("Hamilton basis: i^2 = j^2 = k^2 = ijk = -1, ij = k, ji = -k", "[algebra][basis]") {
  CHECK(same(mul(qi, qi), minus_one));
  CHECK(same(mul(qj, qj), minus_one));
  CHECK(same(mul(qk, qk), minus_one));
  CHECK(same(mul(mul(qi, qj), qk), minus_one));
  CHECK(same(mul(qi, qj), qk));
  CHECK(same(mul(qj, qk), qi));
  CHECK(same(mul(qk, qi), qj));
  CHECK(same(mul(qj, qi), alg::neg(qk)));
  CHECK_FALSE(same(mul(qj, qi), qk));
}

TEST_CASE("active rotation: +90 degrees about z maps the x axis to the y axis",
          "[algebra][basis]") {
  const ex h = GiNaC::sqrt(ex(2)) / 2;  // cos 45 = sin 45
  const Value q = Value::quaternion(h, 0, 0, h);
  Domain d;
  const Value ex_ = Value::vector(1, 0, 0), ey = Value::vector(0, 1, 0);
  const Value image = alg::vec(mul(mul(q, alg::pure(ex_)), alg::conj(q)));
  CHECK(same(image, ey));
  CHECK(same(alg::matmul(alg::rotation_matrix(q, d), ex_), ey));
  CHECK_FALSE(same(image, alg::neg(ey)));  // the passive convention would give -y
}

TEST_CASE("cross product, skew matrix and dot product", "[algebra]") {
  const Value x = generic_vector("x"), y = generic_vector("y");
  CHECK(same(alg::cross(Value::vector(1, 0, 0), Value::vector(0, 1, 0)), Value::vector(0, 0, 1)));
  CHECK(same(alg::matmul(alg::skew(x), y), alg::cross(x, y)));
  CHECK(same(alg::cross(x, y), alg::neg(alg::cross(y, x))));
  CHECK(same(Value::scalar(alg::dot(x, alg::cross(x, y))), Value::scalar(0)));
  CHECK(same(alg::transpose(alg::skew(x)), alg::neg(alg::skew(x))));
  CHECK(
      same(alg::matmul(alg::transpose(x), y), Value::scalar(alg::dot(x, y))));  // x^T y is a scalar
  SECTION("false twin: a flipped cross product sign") {
    CHECK_FALSE(same(alg::cross(x, y), alg::cross(y, x)));
  }
}

TEST_CASE("rules for pure quaternions (seed slides, slide 9)", "[algebra][slides]") {
  const Value x = generic_vector("x"), y = generic_vector("y");
  const Value px = alg::pure(x), py = alg::pure(y);
  Domain d;
  SECTION("product: x y = (-x.y, x cross y)") {
    CHECK(same(mul(px, py), alg::pair(Value::scalar(-alg::dot(x, y)), alg::cross(x, y))));
    CHECK_FALSE(same(mul(px, py), alg::pair(Value::scalar(alg::dot(x, y)), alg::cross(x, y))));
  }
  SECTION("square: x^2 = -|x|^2") {
    const ex n = alg::norm(x, d);
    CHECK(same(alg::power(px, 2, d), alg::promote(Value::scalar(-n * n))));
    CHECK_FALSE(same(alg::power(px, 2, d), alg::promote(Value::scalar(n * n))));
  }
  SECTION("cube: x^3 = -|x|^2 x") {
    CHECK(same(alg::power(px, 3, d), alg::scale(-alg::norm2(x), px)));
  }
  SECTION("product of conjugates: conj(x) conj(y) = x y") {
    CHECK(same(mul(alg::conj(px), alg::conj(py)), mul(px, py)));
  }
  SECTION("reverse product: y x = conj(x y)") {
    CHECK(same(mul(py, px), alg::conj(mul(px, py))));
    CHECK_FALSE(same(mul(py, px), mul(px, py)));
  }
  SECTION("orthogonal: 0 = x z + z x for x orthogonal to z (z = x cross w)") {
    const Value z = alg::cross(x, generic_vector("w"));
    const Value pz = alg::pure(z);
    CHECK(same(alg::add(mul(px, pz), mul(pz, px)), alg::zero(Type::quaternion())));
    const Value not_orthogonal = generic_vector("z");
    CHECK_FALSE(
        same(alg::add(mul(px, alg::pure(not_orthogonal)), mul(alg::pure(not_orthogonal), px)),
             alg::zero(Type::quaternion())));
  }
  SECTION("unit: x^2 = -1, x^3 = -x for |x| = 1") {
    const Value u = alg::pure(unit_vector("u"));
    CHECK(same(alg::power(u, 2, d), minus_one));
    CHECK(same(alg::power(u, 3, d), alg::neg(u)));
    CHECK_FALSE(same(alg::power(px, 2, d), minus_one));  // not without |x| = 1
  }
  SECTION("two unit quaternions at angle alpha: x y = (-cos a, sin a N(x cross y)), |x y| = 1") {
    const Value u = unit_vector("u"), v = unit_vector("v");
    const ex cos_a = alg::dot(u, v);
    const Value c = alg::cross(u, v);
    const ex sin_a = alg::norm(c, d);  // the angle in [0, pi] between u and v
    const Value rhs = alg::pair(Value::scalar(-cos_a), alg::scale(sin_a, alg::normalize(c, d)));
    CHECK(same(mul(alg::pure(u), alg::pure(v)), rhs));
    CHECK(same(Value::scalar(alg::norm2(mul(alg::pure(u), alg::pure(v)))), Value::scalar(1)));
  }
}

TEST_CASE("x x^T = S_x^2 + |x|^2 I3", "[algebra][slides]") {
  const Value x = generic_vector("x");
  Domain d;
  const ex n = alg::norm(x, d);
  const Value rhs = alg::add(alg::power(alg::skew(x), 2, d), alg::scale(n * n, alg::identity(3)));
  CHECK(same(alg::outer(x, x), rhs));
  CHECK_FALSE(same(alg::outer(x, x),
                   alg::sub(alg::power(alg::skew(x), 2, d), alg::scale(n * n, alg::identity(3)))));
}

TEST_CASE("rotation matrix facts for general quaternions", "[algebra][rotation]") {
  const Value q = generic_quaternion("q"), g = generic_quaternion("g"), h = generic_quaternion("h");
  const GiNaC::symbol lam("lam");
  Domain d;
  const Value R = alg::rotation_matrix(q, d);
  CHECK(same(R, alg::rotation_matrix(alg::scale(lam, q), d)));
  CHECK(same(R, alg::rotation_matrix(alg::neg(q), d)));
  CHECK(same(alg::matmul(alg::transpose(R), R), alg::identity(3)));
  CHECK(same(Value::scalar(alg::det(R)), Value::scalar(1)));
  CHECK(same(alg::rotation_matrix(mul(g, h), d),
             alg::matmul(alg::rotation_matrix(g, d), alg::rotation_matrix(h, d))));
  // the rotation matrix records its divisor |q|^2
  REQUIRE(nonzero_conditions(d).size() >= 1);
  SECTION("the slides' general form (q^2 - q.q) I3 + 2 q q^T + 2 q S_q, over |q|^2") {
    const Value v = alg::vec(q);
    const ex s = q.c[0];
    const Value form =
        alg::divide(alg::add(alg::add(alg::scale(s * s - alg::dot(v, v), alg::identity(3)),
                                      alg::scale(2, alg::outer(v, v))),
                             alg::scale(2 * s, alg::skew(v))),
                    alg::norm2(q), d);
    CHECK(same(R, form));
    SECTION("false twin: the transposed rotation matrix") {
      CHECK_FALSE(same(alg::transpose(R), form));
    }
  }
  SECTION("false twins: p q = q p for general quaternions; R(g h) = R(h) R(g)") {
    CHECK_FALSE(same(mul(g, h), mul(h, g)));
    CHECK_FALSE(same(alg::rotation_matrix(mul(g, h), d),
                     alg::matmul(alg::rotation_matrix(h, d), alg::rotation_matrix(g, d))));
  }
}

TEST_CASE("matrix_of refuses what is not linear in its variable", "[algebra]") {
  const Value p = generic_vector("p"), x = generic_vector("x");
  CHECK(same(alg::matrix_of(alg::cross(x, p), p), alg::skew(x)));
  CHECK_THROWS_AS(alg::matrix_of(alg::add(p, x), p), alg::NotLinear);
  CHECK_THROWS_AS(alg::matrix_of(alg::scale(alg::dot(p, p), x), p), alg::NotLinear);
}

TEST_CASE("powers, inverse, trace and determinant", "[algebra]") {
  const Value q = generic_quaternion("q");
  Domain d;
  CHECK(same(mul(q, alg::inv(q, d)), one));
  CHECK(same(alg::power(q, -1, d), alg::inv(q, d)));
  CHECK(same(alg::power(q, 0, d), one));
  CHECK(same(Value::scalar(alg::trace(alg::identity(3))), Value::scalar(3)));
  CHECK(same(Value::scalar(alg::det(alg::skew(generic_vector("x")))), Value::scalar(0)));
  CHECK(same(Value::scalar(alg::norm2(alg::normalize(q, d))), Value::scalar(1)));
}
