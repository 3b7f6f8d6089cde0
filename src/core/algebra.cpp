#include "core/algebra.h"

#include <stdexcept>

#include "core/fraction.h"

namespace dc::core::alg {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::logic_error(std::string("algebra: shape error in ") + what);
}

Value vector_part(const Value& q) { return Value::vector(q.c[1], q.c[2], q.c[3]); }

}  // namespace

Value identity(unsigned n) {
  Value m = zero(Type::matrix(n, n));
  for (unsigned i = 0; i < n; ++i) m.at(i, i) = 1;
  return m;
}

Value zero(const Type& t) { return {t, std::vector<ex>(t.size(), ex(0))}; }

Value pair(const Value& s, const Value& v) {
  require(s.type.is_scalar() && v.type.is_vector(), "pair");
  return Value::quaternion(s.c[0], v.c[0], v.c[1], v.c[2]);
}

Value pure(const Value& v) { return pair(Value::scalar(0), v); }

Value promote(const Value& s) {
  require(s.type.is_scalar(), "promote");
  return Value::quaternion(s.c[0], 0, 0, 0);
}

Value re(const Value& q) {
  require(q.type.is_quaternion(), "re");
  return Value::scalar(q.c[0]);
}

Value vec(const Value& q) {
  require(q.type.is_quaternion(), "vec");
  return vector_part(q);
}

Value add(const Value& a, const Value& b) {
  require(a.type == b.type, "add");
  Value r = a;
  for (size_t i = 0; i < r.c.size(); ++i) r.c[i] = a.c[i] + b.c[i];
  return r;
}

// a - b is a + (-1) b in GiNaC too
Value sub(const Value& a, const Value& b) { return add(a, neg(b)); }

Value neg(const Value& a) { return scale(-1, a); }

Value scale(const ex& s, const Value& a) {
  return map_components(a, [&](const ex& e) { return s * e; });
}

Value divide(const Value& a, const ex& s, Domain& d) {
  d.require_nonzero(s);
  return map_components(a, [&](const ex& e) { return e / s; });
}

ex dot(const Value& a, const Value& b) {
  require(a.type.is_vector() && b.type.is_vector(), "dot");
  return a.c[0] * b.c[0] + a.c[1] * b.c[1] + a.c[2] * b.c[2];
}

Value cross(const Value& a, const Value& b) {
  require(a.type.is_vector() && b.type.is_vector(), "cross");
  return Value::vector(a.c[1] * b.c[2] - a.c[2] * b.c[1],  //
                       a.c[2] * b.c[0] - a.c[0] * b.c[2],  //
                       a.c[0] * b.c[1] - a.c[1] * b.c[0]);
}

Value outer(const Value& a, const Value& b) { return matmul(a, transpose(b)); }

Value skew(const Value& a) {
  require(a.type.is_vector(), "skew");
  const ex &x = a.c[0], &y = a.c[1], &z = a.c[2];
  return Value::matrix(3, 3,
                       {0, -z, y,  //
                        z, 0, -x,  //
                        -y, x, 0});
}

Value transpose(const Value& a) {
  require(a.type.is_matrix(), "transpose");
  Value t = zero(Type::matrix(a.type.cols, a.type.rows));
  for (unsigned i = 0; i < a.type.rows; ++i)
    for (unsigned j = 0; j < a.type.cols; ++j) t.at(j, i) = a.at(i, j);
  return t;
}

Value matmul(const Value& a, const Value& b) {
  require(a.type.is_matrix() && b.type.is_matrix() && a.type.cols == b.type.rows, "matmul");
  Value r = zero(Type::matrix(a.type.rows, b.type.cols));
  for (unsigned i = 0; i < a.type.rows; ++i)
    for (unsigned j = 0; j < b.type.cols; ++j) {
      ex sum = 0;
      for (unsigned k = 0; k < a.type.cols; ++k) sum += a.at(i, k) * b.at(k, j);
      r.at(i, j) = sum;
    }
  if (r.type.rows == 1 && r.type.cols == 1) return Value::scalar(r.c[0]);
  return r;
}

ex det(const Value& m) {
  require(m.type.is_square(), "det");
  if (m.type.rows == 1) return m.c[0];
  if (m.type.rows == 2) return m.at(0, 0) * m.at(1, 1) - m.at(0, 1) * m.at(1, 0);
  require(m.type.rows == 3, "det");
  return m.at(0, 0) * (m.at(1, 1) * m.at(2, 2) - m.at(1, 2) * m.at(2, 1)) -
         m.at(0, 1) * (m.at(1, 0) * m.at(2, 2) - m.at(1, 2) * m.at(2, 0)) +
         m.at(0, 2) * (m.at(1, 0) * m.at(2, 1) - m.at(1, 1) * m.at(2, 0));
}

ex trace(const Value& m) {
  require(m.type.is_square(), "trace");
  ex t = 0;
  for (unsigned i = 0; i < m.type.rows; ++i) t += m.at(i, i);
  return t;
}

Value hamilton(const Value& p, const Value& q) {
  require(p.type.is_quaternion() && q.type.is_quaternion(), "hamilton");
  // (a, a)(b, b) = (ab - a.b, a b + b a + a x b)
  const ex a = p.c[0], b = q.c[0];
  const Value av = vector_part(p), bv = vector_part(q);
  const Value v = add(add(scale(a, bv), scale(b, av)), cross(av, bv));
  return pair(Value::scalar(a * b - dot(av, bv)), v);
}

Value conj(const Value& q) {
  require(q.type.is_quaternion(), "conj");
  return Value::quaternion(q.c[0], -q.c[1], -q.c[2], -q.c[3]);
}

ex norm2(const Value& x) {
  if (x.type.is_scalar()) return x.c[0] * x.c[0];
  require(x.type.is_vector() || x.type.is_quaternion(), "norm2");
  ex s = 0;
  for (const auto& e : x.c) s += e * e;
  return s;
}

ex norm(const Value& x, Domain& d) {
  if (x.type.is_scalar()) return GiNaC::abs(x.c[0]);
  (void)d;  // a sum of real squares is non-negative: no condition needed
  return GiNaC::sqrt(norm2(x));
}

Value inv(const Value& q, Domain& d) {
  require(q.type.is_quaternion(), "inv");
  return divide(conj(q), norm2(q), d);
}

Value normalize(const Value& x, Domain& d) {
  require(x.type.is_vector() || x.type.is_quaternion(), "N");
  return divide(x, norm(x, d), d);
}

Value power(const Value& base, long n, Domain& d) {
  if (base.type.is_scalar()) {
    if (n < 0) d.require_nonzero(base.c[0]);
    return Value::scalar(GiNaC::pow(base.c[0], n));
  }
  Value unit = base.type.is_quaternion() ? promote(Value::scalar(1)) : identity(base.type.rows);
  Value b = base;
  if (n < 0) {
    require(base.type.is_quaternion(), "negative power");
    b = inv(base, d);
    n = -n;
  }
  require(base.type.is_quaternion() || base.type.is_square(), "power");
  auto mul = [&](const Value& x, const Value& y) {
    return base.type.is_quaternion() ? hamilton(x, y) : matmul(x, y);
  };
  Value r = unit;
  for (long i = 0; i < n; ++i) r = mul(r, b);
  return r;
}

Value matrix_of(const Value& e, const Value& p) {
  require(e.type.is_vector() && p.type.is_vector(), "matrix_of");
  for (const auto& pi : p.c)
    if (!is_a<GiNaC::symbol>(pi)) throw NotLinear("the variable vector must consist of symbols");
  // M_ij = d e_i / d p_j, and e = M p must hold with M free of p: then e is linear and
  // homogeneous in p. Derivatives keep the expressions as they are (no normal form needed).
  Value m = zero(Type::matrix(3, 3));
  GiNaC::exmap at_zero;
  for (const auto& pk : p.c) at_zero[pk] = 0;
  for (unsigned i = 0; i < 3; ++i) {
    ex rest = e.c[i];
    for (unsigned j = 0; j < 3; ++j) {
      const GiNaC::symbol& pj = GiNaC::ex_to<GiNaC::symbol>(p.c[j]);
      const ex cij = e.c[i].diff(pj);
      for (unsigned k = 0; k < 3; ++k)
        if (!identically_zero(cij.diff(GiNaC::ex_to<GiNaC::symbol>(p.c[k]))))
          throw NotLinear("the expression is not linear in the variable");
      m.at(i, j) = cij.subs(at_zero);  // independent of p, so p = 0 changes nothing but the form
      rest -= m.at(i, j) * pj;
    }
    if (!identically_zero(rest))
      throw NotLinear("the expression has a part that does not depend on the variable");
  }
  return m;
}

Value rotation_matrix(const Value& q, Domain& d) {
  require(q.type.is_quaternion(), "rotation_matrix");
  const GiNaC::symbol p1("rotation_p1"), p2("rotation_p2"), p3("rotation_p3");
  const Value p = Value::vector(p1, p2, p3);
  const Value image = vec(hamilton(hamilton(q, pure(p)), inv(q, d)));
  return matrix_of(image, p);
}

}  // namespace dc::core::alg

namespace dc::core::alg {

Value adjugate(const Value& m) {
  require(m.type.is_square() && m.type.rows <= 3, "adjugate");
  if (m.type.rows == 1) return Value::matrix(1, 1, {1});
  if (m.type.rows == 2)
    return Value::matrix(2, 2, {m.at(1, 1), -m.at(0, 1), -m.at(1, 0), m.at(0, 0)});
  Value adj = zero(m.type);
  // adj(M)_ji = the cofactor of M_ij; with cyclic indices the 2x2 minor carries its sign
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j) {
      const unsigned i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      adj.at(j, i) = m.at(i1, j1) * m.at(i2, j2) - m.at(i1, j2) * m.at(i2, j1);
    }
  return adj;
}

Value matrix_inverse(const Value& m, Domain& d) { return divide(adjugate(m), det(m), d); }

Value quaternion_exp(const Value& q, Domain& d) {
  require(q.type.is_quaternion(), "exp");
  const ex ew = GiNaC::exp(q.c[0]);
  const Value v = vector_part(q);
  const ex n2 = norm2(v);
  if (identically_zero(n2)) return Value::quaternion(ew, 0, 0, 0);
  const ex r = GiNaC::sqrt(n2);
  return pair(Value::scalar(ew * GiNaC::cos(r)), scale(ew, divide(scale(GiNaC::sin(r), v), r, d)));
}

Value quaternion_log(const Value& q, Domain& d) {
  require(q.type.is_quaternion(), "log");
  const ex nq = GiNaC::sqrt(norm2(q));
  const Value v = vector_part(q);
  d.require_nonzero(norm2(q));
  // acos(w/|q|) needs no condition: w^2 <= |q|^2
  const ex angle = GiNaC::acos(q.c[0] / nq);
  return pair(Value::scalar(GiNaC::log(nq)), scale(angle, divide(v, GiNaC::sqrt(norm2(v)), d)));
}

ex arccos(const ex& x, Domain& d) {
  d.require_nonnegative(1 - x * x);
  return GiNaC::acos(x);
}

ex arctan2(const ex& y, const ex& x, Domain& d) {
  const ex r = GiNaC::sqrt(x * x + y * y);
  d.require_nonzero(r + x);
  return 2 * GiNaC::atan(y / (r + x));
}

}  // namespace dc::core::alg
