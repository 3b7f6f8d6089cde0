#include "gen.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace prop {
namespace {

// ---------------------------------------------------------------- construction helpers

P mk(Op op, Ty ty, std::vector<P> kids = {}, long k = 0, std::string name = {}) {
  auto n = std::make_shared<Node>();
  n->op = op;
  n->ty = ty;
  n->kids = std::move(kids);
  n->k = k;
  n->name = std::move(name);
  return n;
}
P var(Ty ty, const std::string& n) { return mk(Op::Var, ty, {}, 0, n); }
P cst(long k) { return mk(Op::Const, Ty::S, {}, k); }
P add(P a, P b) {
  Ty t = a->ty;
  return mk(Op::Add, t, {std::move(a), std::move(b)});
}
P sub(P a, P b) {
  Ty t = a->ty;
  return mk(Op::Sub, t, {std::move(a), std::move(b)});
}
P neg(P a) {
  Ty t = a->ty;
  return mk(Op::Neg, t, {std::move(a)});
}
P smul(P s, P x) {
  Ty t = x->ty;
  return mk(Op::SMul, t, {std::move(s), std::move(x)});
}
P dvd(P x, P s) {
  Ty t = x->ty;
  return mk(Op::Div, t, {std::move(x), std::move(s)});
}
P matvec(P m, P v) { return mk(Op::MatVec, Ty::V, {std::move(m), std::move(v)}); }
P matmat(P a, P b) { return mk(Op::MatMat, Ty::M, {std::move(a), std::move(b)}); }
P qmul(P a, P b) { return mk(Op::QMul, Ty::Q, {std::move(a), std::move(b)}); }
P outer(P a, P b) { return mk(Op::Outer, Ty::M, {std::move(a), std::move(b)}); }
P inner(P a, P b) { return mk(Op::Inner, Ty::S, {std::move(a), std::move(b)}); }
P pw(P a, long n) {
  Ty t = a->ty;
  return mk(Op::Pow, t, {std::move(a)}, n);
}
P tr(P a) { return mk(Op::Transpose, Ty::M, {std::move(a)}); }
P veclit(P a, P b, P c) {
  return mk(Op::VecLit, Ty::V, {std::move(a), std::move(b), std::move(c)});
}
P quat(P s, P v) { return mk(Op::QuatLit, Ty::Q, {std::move(s), std::move(v)}); }
P fn(Op op, Ty ty, P a) { return mk(op, ty, {std::move(a)}); }
P fn2(Op op, Ty ty, P a, P b) { return mk(op, ty, {std::move(a), std::move(b)}); }
P dot(P a, P b) { return fn2(Op::Dot, Ty::S, std::move(a), std::move(b)); }
P cross(P a, P b) { return fn2(Op::Cross, Ty::V, std::move(a), std::move(b)); }
P skew(P a) { return fn(Op::Skew, Ty::M, std::move(a)); }
P pure(P a) { return fn(Op::Pure, Ty::Q, std::move(a)); }
P conj(P a) { return fn(Op::Conj, Ty::Q, std::move(a)); }
P inv(P a) { return fn(Op::Inv, Ty::Q, std::move(a)); }
P re(P a) { return fn(Op::Re, Ty::S, std::move(a)); }
P vecp(P a) { return fn(Op::VecPart, Ty::V, std::move(a)); }
P norm(P a) { return fn(Op::Norm, Ty::S, std::move(a)); }
P norm2(P a) { return fn(Op::Norm2, Ty::S, std::move(a)); }
P bars(P a) { return fn(Op::Bars, Ty::S, std::move(a)); }
P det(P a) { return fn(Op::Det, Ty::S, std::move(a)); }
P trace(P a) { return fn(Op::Trace, Ty::S, std::move(a)); }
P i3() { return mk(Op::I3, Ty::M); }
P sin_(P a) { return fn(Op::Sin, Ty::S, std::move(a)); }
P cos_(P a) { return fn(Op::Cos, Ty::S, std::move(a)); }
P tan_(P a) { return fn(Op::Tan, Ty::S, std::move(a)); }
P sqrt_(P a) { return fn(Op::Sqrt, Ty::S, std::move(a)); }
P abs_(P a) { return fn(Op::Abs, Ty::S, std::move(a)); }
P rmat(P a) { return fn(Op::RMat, Ty::M, std::move(a)); }
P pi() { return mk(Op::Pi, Ty::S); }
P half() { return mk(Op::Half, Ty::S); }
P nrm(P a) {
  Ty t = a->ty;
  return fn(Op::Normalize, t, std::move(a));
}
// matrix_of(e, v): e must be linear in the declared vector v
P matof(P e, const std::string& v) { return mk(Op::MatrixOf, Ty::M, {std::move(e)}, 0, v); }
P zero(Ty t) {
  switch (t) {
    case Ty::S: return cst(0);
    case Ty::V: return veclit(cst(0), cst(0), cst(0));
    case Ty::Q: return quat(cst(0), veclit(cst(0), cst(0), cst(0)));
    case Ty::M: return smul(cst(0), i3());
  }
  return cst(0);
}

// ---------------------------------------------------------------- printing

std::string pr(const P& e);
std::string call(const char* f, const P& e) { return std::string(f) + "(" + pr(e) + ")"; }
std::string call2(const char* f, const P& a, const P& b) {
  return std::string(f) + "(" + pr(a) + ", " + pr(b) + ")";
}
std::string wrap(const P& e) {
  // a postfix operand: atomic, a call, a bracket, or parenthesised (everything else prints its parens)
  return pr(e);
}

std::string pr(const P& e) {
  const auto& k = e->kids;
  switch (e->op) {
    case Op::Var: return e->name;
    case Op::Const: return e->k >= 0 ? std::to_string(e->k) : "(" + std::to_string(e->k) + ")";
    case Op::Half: return "(1/2)";
    case Op::Add: return "(" + pr(k[0]) + " + " + pr(k[1]) + ")";
    case Op::Sub: return "(" + pr(k[0]) + " - " + pr(k[1]) + ")";
    case Op::Neg: return "(-" + pr(k[0]) + ")";
    case Op::SMul:
    case Op::MatVec:
    case Op::MatMat:
    case Op::QMul: return "(" + pr(k[0]) + "*" + pr(k[1]) + ")";
    case Op::Div: return "(" + pr(k[0]) + "/" + pr(k[1]) + ")";
    case Op::Outer: return "(" + wrap(k[0]) + "*" + wrap(k[1]) + "^T)";
    case Op::Inner: return "(" + wrap(k[0]) + "^T*" + wrap(k[1]) + ")";
    case Op::Pow: return "(" + wrap(k[0]) + "^" + std::to_string(e->k) + ")";
    case Op::Transpose: return "(" + wrap(k[0]) + "^T)";
    case Op::VecLit: return "[" + pr(k[0]) + ", " + pr(k[1]) + ", " + pr(k[2]) + "]";
    case Op::QuatLit: return "(" + pr(k[0]) + ", " + pr(k[1]) + ")";
    case Op::Dot: return call2("dot", k[0], k[1]);
    case Op::Cross: return call2("cross", k[0], k[1]);
    case Op::Skew: return call("S", k[0]);
    case Op::Pure: return call("pure", k[0]);
    case Op::Conj: return call("conj", k[0]);
    case Op::Inv: return call("inv", k[0]);
    case Op::Re: return call("re", k[0]);
    case Op::VecPart: return call("vec", k[0]);
    case Op::Norm: return call("norm", k[0]);
    case Op::Norm2: return call("norm2", k[0]);
    case Op::Bars: {
      const auto inside = pr(k[0]);
      return inside.front() == '|' ? "|(" + inside + ")|" : "|" + inside + "|";
    }
    case Op::Det: return call("det", k[0]);
    case Op::Trace: return call("trace", k[0]);
    case Op::I3: return "I3";
    case Op::Sin: return call("sin", k[0]);
    case Op::Cos: return call("cos", k[0]);
    case Op::Tan: return call("tan", k[0]);
    case Op::Sqrt: return call("sqrt", k[0]);
    case Op::Abs: return call("abs", k[0]);
    case Op::RMat: return call("R", k[0]);
    case Op::Pi: return "pi";
    case Op::Normalize: return call("N", k[0]);
    case Op::MatrixOf: return "matrix_of(" + pr(k[0]) + ", " + e->name + ")";
  }
  return "?";
}

std::string strip_outer(std::string s) {
  // "(a + b)" -> "a + b" when the outer parens match each other
  if (s.size() < 2 || s.front() != '(' || s.back() != ')') return s;
  int depth = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '(') ++depth;
    if (s[i] == ')') --depth;
    if (depth == 0 && i + 1 < s.size()) return s;
    if (depth == 1 && s[i] == ',') return s;  // a quaternion pair keeps its parens
  }
  return s.substr(1, s.size() - 2);
}

// ---------------------------------------------------------------- numeric evaluation

Val sv(double x) {
  Val v;
  v.ty = Ty::S;
  v.d[0] = x;
  return v;
}
Val bad(Ty t) {
  Val v;
  v.ty = t;
  v.ok = false;
  return v;
}
int dim(Ty t) { return t == Ty::S ? 1 : t == Ty::V ? 3 : t == Ty::Q ? 4 : 9; }

Val qm(const Val& a, const Val& b) {
  Val r;
  r.ty = Ty::Q;
  const double aw = a.d[0], ax = a.d[1], ay = a.d[2], az = a.d[3];
  const double bw = b.d[0], bx = b.d[1], by = b.d[2], bz = b.d[3];
  r.d[0] = aw * bw - ax * bx - ay * by - az * bz;
  r.d[1] = aw * bx + ax * bw + ay * bz - az * by;
  r.d[2] = aw * by - ax * bz + ay * bw + az * bx;
  r.d[3] = aw * bz + ax * by - ay * bx + az * bw;
  return r;
}
Val mm(const Val& a, const Val& b) {
  Val r;
  r.ty = Ty::M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int l = 0; l < 3; ++l) s += a.d[3 * i + l] * b.d[3 * l + j];
      r.d[3 * i + j] = s;
    }
  return r;
}
Val skewv(const Val& x) {
  Val r;
  r.ty = Ty::M;
  r.d = {0, -x.d[2], x.d[1], x.d[2], 0, -x.d[0], -x.d[1], x.d[0], 0};
  return r;
}
Val eye() {
  Val r;
  r.ty = Ty::M;
  r.d = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return r;
}
double sq_sum(const Val& v) {
  double s = 0;
  for (int i = 0; i < dim(v.ty); ++i) s += v.d[i] * v.d[i];
  return s;
}

Val ev(const P& e, const std::vector<std::pair<std::string, Val>>& env) {
  if (e->op == Op::MatrixOf) {  // column j: e at v = e_j (e is linear in v)
    Val r;
    r.ty = Ty::M;
    for (int j = 0; j < 3; ++j) {
      auto env2 = env;
      for (auto& [name, v] : env2)
        if (name == e->name) {
          v.d = {};
          v.d[j] = 1;
        }
      const Val c = ev(e->kids[0], env2);
      if (!c.ok) return bad(Ty::M);
      for (int i = 0; i < 3; ++i) r.d[3 * i + j] = c.d[i];
    }
    return r;
  }
  std::vector<Val> a;
  for (const auto& k : e->kids) {
    a.push_back(ev(k, env));
    if (!a.back().ok) return bad(e->ty);
  }
  Val r;
  r.ty = e->ty;
  const int n = dim(e->ty);
  switch (e->op) {
    case Op::Var:
      for (const auto& [name, v] : env)
        if (name == e->name) return v;
      throw std::logic_error("unbound " + e->name);
    case Op::Const: return sv(double(e->k));
    case Op::Half: return sv(0.5);
    case Op::Add:
      for (int i = 0; i < n; ++i) r.d[i] = a[0].d[i] + a[1].d[i];
      return r;
    case Op::Sub:
      for (int i = 0; i < n; ++i) r.d[i] = a[0].d[i] - a[1].d[i];
      return r;
    case Op::Neg:
      for (int i = 0; i < n; ++i) r.d[i] = -a[0].d[i];
      return r;
    case Op::SMul:
      for (int i = 0; i < n; ++i) r.d[i] = a[0].d[0] * a[1].d[i];
      return r;
    case Op::Div:
      if (std::fabs(a[1].d[0]) < 1e-6) return bad(e->ty);
      for (int i = 0; i < n; ++i) r.d[i] = a[0].d[i] / a[1].d[0];
      return r;
    case Op::MatVec:
      for (int i = 0; i < 3; ++i)
        r.d[i] = a[0].d[3 * i] * a[1].d[0] + a[0].d[3 * i + 1] * a[1].d[1] +
                 a[0].d[3 * i + 2] * a[1].d[2];
      return r;
    case Op::MatMat: return mm(a[0], a[1]);
    case Op::QMul: return qm(a[0], a[1]);
    case Op::Outer:
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.d[3 * i + j] = a[0].d[i] * a[1].d[j];
      return r;
    case Op::Inner:
    case Op::Dot: return sv(a[0].d[0] * a[1].d[0] + a[0].d[1] * a[1].d[1] + a[0].d[2] * a[1].d[2]);
    case Op::Pow: {
      long p = e->k;
      if (e->ty == Ty::S) {
        if (p < 0 && std::fabs(a[0].d[0]) < 1e-4) return bad(Ty::S);
        return sv(std::pow(a[0].d[0], double(p)));
      }
      Val acc = e->ty == Ty::M ? eye() : Val{};
      if (e->ty == Ty::Q) {
        acc.ty = Ty::Q;
        acc.d[0] = 1;
      }
      Val base = a[0];
      if (p < 0) {  // quaternion inverse
        const double n2 = sq_sum(base);
        if (n2 < 1e-8 || e->ty != Ty::Q) return bad(e->ty);
        for (int i = 1; i < 4; ++i) base.d[i] = -base.d[i];
        for (int i = 0; i < 4; ++i) base.d[i] /= n2;
        p = -p;
      }
      for (long i = 0; i < p; ++i) acc = e->ty == Ty::M ? mm(acc, base) : qm(acc, base);
      return acc;
    }
    case Op::Transpose:
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r.d[3 * i + j] = a[0].d[3 * j + i];
      return r;
    case Op::VecLit:
      r.d[0] = a[0].d[0];
      r.d[1] = a[1].d[0];
      r.d[2] = a[2].d[0];
      return r;
    case Op::QuatLit:
      r.d[0] = a[0].d[0];
      r.d[1] = a[1].d[0];
      r.d[2] = a[1].d[1];
      r.d[3] = a[1].d[2];
      return r;
    case Op::Cross:
      r.d[0] = a[0].d[1] * a[1].d[2] - a[0].d[2] * a[1].d[1];
      r.d[1] = a[0].d[2] * a[1].d[0] - a[0].d[0] * a[1].d[2];
      r.d[2] = a[0].d[0] * a[1].d[1] - a[0].d[1] * a[1].d[0];
      return r;
    case Op::Skew: return skewv(a[0]);
    case Op::Pure: r.d = {0, a[0].d[0], a[0].d[1], a[0].d[2]}; return r;
    case Op::Conj: r.d = {a[0].d[0], -a[0].d[1], -a[0].d[2], -a[0].d[3]}; return r;
    case Op::Inv: {
      const double n2 = sq_sum(a[0]);
      if (n2 < 1e-8) return bad(Ty::Q);
      r.d = {a[0].d[0] / n2, -a[0].d[1] / n2, -a[0].d[2] / n2, -a[0].d[3] / n2};
      return r;
    }
    case Op::Re: return sv(a[0].d[0]);
    case Op::VecPart: r.d = {a[0].d[1], a[0].d[2], a[0].d[3]}; return r;
    case Op::Norm:
    case Op::Bars: return a[0].ty == Ty::S ? sv(std::fabs(a[0].d[0])) : sv(std::sqrt(sq_sum(a[0])));
    case Op::Norm2: return sv(sq_sum(a[0]));
    case Op::Det: {
      const auto& m = a[0].d;
      return sv(m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
                m[2] * (m[3] * m[7] - m[4] * m[6]));
    }
    case Op::Trace: return sv(a[0].d[0] + a[0].d[4] + a[0].d[8]);
    case Op::I3: return eye();
    case Op::Sin: return sv(std::sin(a[0].d[0]));
    case Op::Cos: return sv(std::cos(a[0].d[0]));
    case Op::Tan:
      if (std::fabs(std::cos(a[0].d[0])) < 1e-3) return bad(Ty::S);
      return sv(std::tan(a[0].d[0]));
    case Op::Sqrt:
      if (a[0].d[0] < 0) return bad(Ty::S);
      return sv(std::sqrt(a[0].d[0]));
    case Op::Abs: return sv(std::fabs(a[0].d[0]));
    case Op::Pi: return sv(M_PI);
    case Op::Normalize: {
      const double n2 = sq_sum(a[0]);
      if (n2 < 1e-8) return bad(e->ty);
      for (int i = 0; i < n; ++i) r.d[i] = a[0].d[i] / std::sqrt(n2);
      return r;
    }
    case Op::MatrixOf: return bad(Ty::M);  // handled above
    case Op::RMat: {
      // the unnormalised rotation matrix of p -> q p conj(q): (w^2 - |v|^2) I + 2 v v^T + 2 w S(v)
      const double w = a[0].d[0];
      Val v;
      v.ty = Ty::V;
      v.d = {a[0].d[1], a[0].d[2], a[0].d[3]};
      const double vv = sq_sum(v);
      const Val s = skewv(v);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          r.d[3 * i + j] = (i == j ? w * w - vv : 0) + 2 * v.d[i] * v.d[j] + 2 * w * s.d[3 * i + j];
      return r;
    }
  }
  return r;
}

// ---------------------------------------------------------------- random generation

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t s) : rng(s) {}

  int pick(int n) { return int(std::uniform_int_distribution<int>(0, n - 1)(rng)); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }
  long between(long lo, long hi) { return std::uniform_int_distribution<long>(lo, hi)(rng); }

  P svar() {
    static const char* n[] = {"a", "b", "c", "t"};
    return var(Ty::S, n[pick(4)]);
  }
  P vvar() {
    static const char* n[] = {"x", "y", "z"};
    return var(Ty::V, n[pick(3)]);
  }
  P qvar() {
    static const char* n[] = {"q", "r", "g"};
    return var(Ty::Q, n[pick(3)]);
  }

  P any(Ty t, int d) {
    switch (t) {
      case Ty::S: return scalar(d);
      case Ty::V: return vec(d);
      case Ty::M: return mat(d);
      case Ty::Q: return qua(d);
    }
    return scalar(d);
  }

  // e >= 0 wherever it is defined, by construction
  P nonneg(int d) {
    switch (pick(7)) {
      case 6: return cst(between(2, 3));  // sqrt(2): an irrational constant
      case 0: return pw(scalar(d), 2);
      case 1: return add(pw(scalar(d), 2), cst(between(1, 3)));
      case 2: return norm2(qua(d));
      case 3: {
        auto v = vec(d);
        return dot(v, v);
      }
      case 4: return abs_(scalar(d));
      default: return bars(vec(d));
    }
  }
  // e != 0 for generic values of its symbols
  P denom(int d) {
    switch (pick(5)) {
      case 4: return add(pw(abs_(svar()), 2), cst(1));  // issue 10: GiNaC's factor on abs(c)^2 + 1
      case 0: return svar();
      case 1: return add(pw(scalar(d), 2), cst(between(1, 2)));
      case 2: return norm2(qvar());
      default: return add(norm2(vec(d)), cst(1));
    }
  }
  // an angle: a symbol mostly, sometimes a root, a norm or an absolute value (theta = |v|)
  P angle(int d) {
    switch (pick(11)) {
      case 8: return sin_(svar());                // trig of trig
      case 9: return add(svar(), sqrt_(cst(2)));  // an irrational shift
      case 10: return dvd(svar(), cst(2));        // a half angle
      case 0: return sqrt_(nonneg(d));
      case 1: return bars(vvar());
      case 2: return abs_(svar());
      case 3: return scalar(d);
      case 4: return smul(cst(between(2, 3)), svar());
      default: return svar();
    }
  }

  P scalar(int d) {
    if (d <= 0) return chance(0.8) ? svar() : cst(between(1, 3));
    switch (pick(20)) {
      case 0:
      case 1: return add(scalar(d - 1), scalar(d - 1));
      case 2: return sub(scalar(d - 1), scalar(d - 1));
      case 3:
      case 4: return smul(scalar(d - 1), scalar(d - 1));
      case 5: return neg(scalar(d - 1));
      case 6: return pw(svar(), between(2, 3));
      case 7: return dvd(scalar(d - 1), denom(d - 1));
      case 8: return sin_(angle(d - 1));
      case 9: return cos_(angle(d - 1));
      case 10: return sqrt_(nonneg(d - 1));
      case 11: return abs_(scalar(d - 1));
      case 12: return bars(chance(0.5) ? scalar(d - 1) : vec(d - 1));
      case 13: return dot(vec(d - 1), vec(d - 1));
      case 14: return norm2(qua(d - 1));
      case 15: return re(qua(d - 1));
      case 16: return trace(mat(d - 1));
      case 17: return inner(vec(d - 1), vec(d - 1));
      case 18: return det(mat(0));
      default: return norm(chance(0.5) ? vec(d - 1) : qua(d - 1));
    }
  }
  P vec(int d) {
    if (d <= 0) return vvar();
    switch (pick(10)) {
      case 0: return add(vec(d - 1), vec(d - 1));
      case 1: return sub(vec(d - 1), vec(d - 1));
      case 2:
      case 3: return smul(scalar(d - 1), vec(d - 1));
      case 4:
      case 5: return cross(vec(d - 1), vec(d - 1));
      case 6: return matvec(mat(d - 1), vec(d - 1));
      case 7: return vecp(qua(d - 1));
      case 8: return neg(vec(d - 1));
      default: return veclit(scalar(d - 1), scalar(d - 1), scalar(d - 1));
    }
  }
  P mat(int d) {
    if (d <= 0) {
      switch (pick(3)) {
        case 0: return skew(vvar());
        case 1: return i3();
        default: return outer(vvar(), vvar());
      }
    }
    switch (pick(9)) {
      case 0: return add(mat(d - 1), mat(d - 1));
      case 1: return sub(mat(d - 1), mat(d - 1));
      case 2: return smul(scalar(d - 1), mat(d - 1));
      case 3: return matmat(mat(d - 1), mat(d - 1));
      case 4: return tr(mat(d - 1));
      case 5: return skew(vec(d - 1));
      case 6: return outer(vec(d - 1), vec(d - 1));
      case 7: return pw(mat(0), 2);
      default: return rmat(qvar());
    }
  }
  P qua(int d) {
    if (d <= 0) return qvar();
    switch (pick(10)) {
      case 0:
      case 1: return qmul(qua(d - 1), qua(d - 1));
      case 2: return add(qua(d - 1), qua(d - 1));
      case 3: return conj(qua(d - 1));
      case 4: return smul(scalar(d - 1), qua(d - 1));
      case 5: return quat(scalar(d - 1), vec(d - 1));
      case 6: return pure(vec(d - 1));
      case 7: return neg(qua(d - 1));
      case 8: return inv(qvar());
      default: return pw(qua(d - 1), 2);
    }
  }

  // ------------------------------------------------------------ identities L = R
  struct Ident {
    Ident() = default;
    Ident(std::string n, P l, P r) : name(std::move(n)), L(std::move(l)), R(std::move(r)) {}
    std::string name;
    P L, R;
    std::vector<Assumption> assumptions;
  };

  int sub_depth() { return chance(0.6) ? 0 : 1; }
  P S_() { return scalar(sub_depth()); }
  P V_() { return vec(sub_depth()); }
  P M_() { return mat(0); }
  P Q_() { return qua(sub_depth()); }

  Assumption unit(const std::string& q) {
    static const char* forms[] = {"norm2(%) = 1", "|%| = 1", "norm(%) = 1", "sqrt(norm2(%)) = 1"};
    std::string f = forms[pick(4)];
    f.replace(f.find('%'), 1, q);
    return {Assumption::Unit, q, f};
  }

  Ident identity() {
    const int n = 75;
    const int which = pick(n);
    switch (which) {
      case 0: {
        auto a = S_(), b = S_(), c = S_();
        return {"distributive", smul(a, add(b, c)), add(smul(a, b), smul(a, c))};
      }
      case 1: {
        auto a = S_(), b = S_();
        return {"binomial", pw(add(a, b), 2),
                add(add(pw(a, 2), smul(cst(2), smul(a, b))), pw(b, 2))};
      }
      case 2: {
        auto a = S_(), b = S_();
        return {"difference_of_squares", smul(sub(a, b), add(a, b)), sub(pw(a, 2), pw(b, 2))};
      }
      case 3: {
        auto t = angle(1);
        return {"sin_double", sin_(smul(cst(2), t)), smul(cst(2), smul(sin_(t), cos_(t)))};
      }
      case 4: {
        auto t = angle(1);
        return {"cos_double", cos_(smul(cst(2), t)), sub(pw(cos_(t), 2), pw(sin_(t), 2))};
      }
      case 5: {
        auto t = angle(1);
        return {"pythagoras", add(pw(sin_(t), 2), pw(cos_(t), 2)), cst(1)};
      }
      case 6: {
        auto t = chance(0.7) ? svar() : angle(0);
        return {"tan_quotient", tan_(t), dvd(sin_(t), cos_(t))};
      }
      case 7: {
        auto u = angle(0), v = angle(0);
        return {"sin_sum", sin_(add(u, v)), add(smul(sin_(u), cos_(v)), smul(cos_(u), sin_(v)))};
      }
      case 8: {
        auto u = angle(0), v = angle(0);
        return {"cos_sum", cos_(add(u, v)), sub(smul(cos_(u), cos_(v)), smul(sin_(u), sin_(v)))};
      }
      case 9: {
        auto t = angle(1);
        return {"sin_odd", sin_(neg(t)), neg(sin_(t))};
      }
      case 10: {
        auto t = angle(1);
        return {"cos_even", cos_(neg(t)), cos_(t)};
      }
      case 11: {
        auto a = S_();
        return {"sqrt_square_abs", sqrt_(pw(a, 2)), chance(0.5) ? abs_(a) : bars(a)};
      }
      case 12: {
        auto v = svar();
        Ident id{"sqrt_square_nonneg", sqrt_(pw(v, 2)), v};
        id.assumptions.push_back({Assumption::NonNeg, v->name, v->name + " >= 0"});
        return id;
      }
      case 13: {
        auto a = S_(), b = S_();
        return {"abs_product", abs_(smul(a, b)), smul(abs_(a), abs_(b))};
      }
      case 14: {
        auto a = S_();
        return {"abs_squared", pw(chance(0.5) ? abs_(a) : bars(a), 2), pw(a, 2)};
      }
      case 15: {
        auto a = svar();
        long m = between(1, 3), k = between(1, 3);
        return {"power_sum", smul(pw(a, m), pw(a, k)), pw(a, m + k)};
      }
      case 16: {
        auto a = S_();
        long m = between(2, 3), k = between(2, 3);
        return {"power_power", pw(pw(a, m), k), pw(a, m * k)};
      }
      case 17: {
        auto a = S_(), d = denom(0);
        return {"divide_multiply", smul(dvd(a, d), d), a};
      }
      case 18: {
        auto x = V_(), y = V_();
        return {"dot_symmetric", dot(x, y), dot(y, x)};
      }
      case 19: {
        auto x = V_(), y = V_(), z = V_();
        return {"dot_linear", dot(x, add(y, z)), add(dot(x, y), dot(x, z))};
      }
      case 20: {
        auto x = V_(), y = V_();
        return {"dot_cross_zero", dot(cross(x, y), x), cst(0)};
      }
      case 21: {
        auto x = V_(), y = V_(), z = V_();
        return {"triple_product", dot(cross(x, y), z), dot(x, cross(y, z))};
      }
      case 22: {
        auto x = V_();
        return {"norm_squared_dot", chance(0.5) ? pw(bars(x), 2) : norm2(x), dot(x, x)};
      }
      case 23: {
        auto x = V_();
        return {"norm_sqrt_dot", chance(0.5) ? bars(x) : norm(x), sqrt_(dot(x, x))};
      }
      case 24: {
        auto x = V_();
        return {"det_skew", chance(0.5) ? det(skew(x)) : trace(skew(x)), cst(0)};
      }
      case 25: {
        auto x = V_(), y = V_();
        return {"trace_outer", trace(outer(x, y)), dot(x, y)};
      }
      case 26: {
        auto x = V_(), y = V_();
        return {"inner_dot", inner(x, y), dot(x, y)};
      }
      case 27: {
        auto q = Q_(), r = Q_();
        return {"norm2_multiplicative", norm2(qmul(q, r)), smul(norm2(q), norm2(r))};
      }
      case 28: {
        auto q = Q_(), r = Q_();
        return {"norm_multiplicative", bars(qmul(q, r)), smul(bars(q), bars(r))};
      }
      case 29: {
        auto q = Q_();
        return {"re_q_conj_q", re(qmul(q, conj(q))), norm2(q)};
      }
      case 30: {
        auto q = Q_();
        return {"abs_q_squared", pw(bars(q), 2), norm2(q)};
      }
      case 31: {
        auto a = S_();
        return {"det_scaled_identity", det(smul(a, i3())), pw(a, 3)};
      }
      case 32: {
        auto q = qvar();
        return {"det_R", det(rmat(q)), pw(norm2(q), 3)};
      }
      case 33: {
        auto x = V_(), y = V_();
        return {"cross_antisymmetric", cross(x, y), neg(cross(y, x))};
      }
      case 34: {
        auto x = V_(), y = V_(), z = V_();
        return {"cross_linear", cross(x, add(y, z)), add(cross(x, y), cross(x, z))};
      }
      case 35: {
        auto x = V_(), y = V_(), z = V_();
        return {"bac_cab", cross(x, cross(y, z)), sub(smul(dot(x, z), y), smul(dot(x, y), z))};
      }
      case 36: {
        auto x = V_(), y = V_();
        return {"skew_is_cross", matvec(skew(x), y), cross(x, y)};
      }
      case 37: {
        auto x = V_(), y = V_(), z = V_();
        return {"outer_apply", matvec(outer(x, y), z), smul(dot(y, z), x)};
      }
      case 38: {
        auto a = S_(), x = V_(), y = V_();
        return {"scalar_distributive", smul(a, add(x, y)), add(smul(a, x), smul(a, y))};
      }
      case 39: {
        auto q = Q_(), r = Q_();
        return {"vec_of_product", vecp(qmul(q, r)),
                add(add(smul(re(q), vecp(r)), smul(re(r), vecp(q))), cross(vecp(q), vecp(r)))};
      }
      case 40: {
        auto x = V_();
        return {"identity_apply", chance(0.5) ? vecp(pure(x)) : matvec(i3(), x), x};
      }
      case 41: {
        auto q = qvar(), x = V_();
        return {"R_apply", matvec(rmat(q), x), vecp(qmul(qmul(q, pure(x)), conj(q)))};
      }
      case 42: {
        auto x = V_();
        return {"skew_squared", chance(0.5) ? pw(skew(x), 2) : matmat(skew(x), skew(x)),
                sub(outer(x, x), smul(dot(x, x), i3()))};
      }
      case 43: {
        auto m = M_(), k = M_();
        return {"transpose_product", tr(matmat(m, k)), matmat(tr(k), tr(m))};
      }
      case 44: {
        auto m = M_(), k = M_();
        return {"transpose_sum", tr(add(m, k)), add(tr(m), tr(k))};
      }
      case 45: {
        auto x = V_();
        return {"skew_transpose", tr(skew(x)), neg(skew(x))};
      }
      case 46: {
        auto x = V_(), y = V_();
        return {"outer_transpose", tr(outer(x, y)), outer(y, x)};
      }
      case 47: {
        auto q = qvar(), r = qvar();
        return {"R_homomorphism", matmat(rmat(q), rmat(r)), rmat(qmul(q, r))};
      }
      case 48: {
        auto q = qvar();
        return {"R_orthogonal", matmat(tr(rmat(q)), rmat(q)), smul(pw(norm2(q), 2), i3())};
      }
      case 49: {
        auto x = V_(), y = V_();
        return {"skew_commutator", sub(matmat(skew(x), skew(y)), matmat(skew(y), skew(x))),
                skew(cross(x, y))};
      }
      case 50: {
        auto q = Q_(), r = Q_(), g = Q_();
        return {"associative", qmul(qmul(q, r), g), qmul(q, qmul(r, g))};
      }
      case 51: {
        auto q = Q_(), r = Q_();
        return {"conj_of_product", conj(qmul(q, r)), qmul(conj(r), conj(q))};
      }
      case 52: {
        auto q = Q_();
        return {"q_conj_q", qmul(q, conj(q)), quat(norm2(q), zero(Ty::V))};
      }
      case 53: {
        auto x = V_(), y = V_();
        return {"pure_product", qmul(pure(x), pure(y)), quat(neg(dot(x, y)), cross(x, y))};
      }
      case 54: {
        auto q = qvar();
        return {"inverse", inv(q), dvd(conj(q), norm2(q))};
      }
      case 55: {
        auto a = S_(), x = V_(), b = S_(), y = V_();
        return {"pair_product", qmul(quat(a, x), quat(b, y)),
                quat(sub(smul(a, b), dot(x, y)), add(add(smul(a, y), smul(b, x)), cross(x, y)))};
      }
      case 56: {
        auto q = qvar();
        Ident id;
        switch (pick(4)) {
          case 0: id = {"unit_inverse", inv(q), conj(q)}; break;
          case 1: id = {"unit_R_orthogonal", matmat(tr(rmat(q)), rmat(q)), i3()}; break;
          case 2: id = {"unit_det_R", det(rmat(q)), cst(1)}; break;
          default: {
            auto x = V_();
            id = {"unit_R_norm", bars(matvec(rmat(q), x)), bars(x)};
            break;
          }
        }
        id.assumptions.push_back(unit(q->name));
        return id;
      }
      case 58: {
        auto t = angle(0);
        return {"sin_pi_minus", sin_(sub(pi(), t)), sin_(t)};
      }
      case 59: {
        auto t = angle(0);
        return {"cos_pi_minus", cos_(sub(pi(), t)), neg(cos_(t))};
      }
      case 60: {
        auto t = angle(0);
        return {"sin_quarter_turn", sin_(add(t, dvd(pi(), cst(2)))), cos_(t)};
      }
      case 61: {
        auto t = angle(0);
        return {"cos_full_turn", cos_(add(t, smul(cst(2), pi()))), cos_(t)};
      }
      case 62: {
        auto t = angle(0);
        return {"cos_square_half", pw(cos_(t), 2),
                smul(half(), add(cst(1), cos_(smul(cst(2), t))))};
      }
      case 63: {
        auto t = svar();
        return {"sin_half_square", pw(sin_(dvd(t, cst(2))), 2), dvd(sub(cst(1), cos_(t)), cst(2))};
      }
      case 64: {
        auto q = qvar();
        long m = between(1, 6), k = between(1, 6);
        return {"quaternion_power_sum", qmul(pw(q, m), pw(q, k)), pw(q, m + k)};
      }
      case 65: {
        auto x = V_();
        return {"skew_cubed", pw(skew(x), 3), neg(smul(dot(x, x), skew(x)))};
      }
      case 66: {
        auto x = vvar();
        return {"normalize", nrm(x), dvd(x, bars(x))};
      }
      case 67: {
        auto x = vvar();
        return {"normalize_unit", bars(nrm(x)), cst(1)};
      }
      case 68: {
        auto y = chance(0.5) ? var(Ty::V, "y") : smul(svar(), var(Ty::V, "z"));
        return {"matrix_of_cross", matof(cross(y, var(Ty::V, "x")), "x"), skew(y)};
      }
      case 69: {
        auto q = qvar();
        return {"matrix_of_rotation",
                matof(vecp(qmul(qmul(q, pure(var(Ty::V, "x"))), conj(q))), "x"), rmat(q)};
      }
      case 70: {
        auto a = chance(0.5) ? svar() : sin_(svar());
        auto y = var(Ty::V, chance(0.5) ? "y" : "z");
        return {"matrix_of_sum",
                matof(add(smul(a, var(Ty::V, "x")), cross(y, var(Ty::V, "x"))), "x"),
                add(smul(a, i3()), skew(y))};
      }
      case 71: {
        auto q = qvar();
        return {"quaternion_inverse_power", pw(q, -1), inv(q)};
      }
      case 72: {
        auto a = svar();
        long m = between(1, 3);
        return {"negative_power", pw(a, -m), dvd(cst(1), pw(a, m))};
      }
      case 73: {
        auto x = vvar(), y = V_();
        Ident id = chance(0.5)
                       ? Ident{"unit_vector_double_cross", cross(x, cross(x, y)),
                               sub(smul(dot(x, y), x), y)}
                       : Ident{"unit_vector_skew_squared", pw(skew(x), 2), sub(outer(x, x), i3())};
        static const char* forms[] = {"|%| = 1", "norm2(%) = 1", "dot(%, %) = 1", "norm(%) = 1"};
        std::string f = forms[pick(4)];
        for (auto pos = f.find('%'); pos != std::string::npos; pos = f.find('%'))
          f.replace(pos, 1, x->name);
        id.assumptions.push_back({Assumption::Unit, x->name, f});
        return id;
      }
      case 74: {
        auto a = svar();
        return {"sqrt_product", sqrt_(smul(pw(a, 2), cst(4))), smul(cst(2), abs_(a))};
      }
      default: {
        auto q = Q_();
        return chance(0.5) ? Ident{"quaternion_square", pw(q, 2), qmul(q, q)}
                           : Ident{"conj_conj", conj(conj(q)), q};
      }
    }
  }

  // ------------------------------------------------------------ contexts
  // wraps e in one random operation; the result contains e exactly once
  P context(P e) {
    switch (e->ty) {
      case Ty::S:
        switch (pick(9)) {
          case 0: return add(e, scalar(1));
          case 1: return smul(scalar(0), e);
          case 2: return pw(e, 2);
          case 3: return smul(e, vec(0));
          case 4: return quat(e, vec(0));
          case 5: return sub(scalar(1), e);
          case 6: return dvd(e, denom(0));
          case 7: return smul(e, mat(0));
          default: return sin_(e);
        }
      case Ty::V:
        switch (pick(8)) {
          case 0: return add(e, vec(0));
          case 1: return cross(vec(0), e);
          case 2: return dot(vec(0), e);
          case 3: return matvec(mat(0), e);
          case 4: return smul(scalar(0), e);
          case 5: return pure(e);
          case 6: return skew(e);
          default: return bars(e);
        }
      case Ty::M:
        switch (pick(6)) {
          case 0: return matvec(e, vec(0));
          case 1: return trace(e);
          case 2: return add(e, mat(0));
          case 3: return matmat(mat(0), e);
          case 4: return tr(e);
          default: return smul(scalar(0), e);
        }
      case Ty::Q:
        switch (pick(6)) {
          case 0: return qmul(qvar(), e);
          case 1: return conj(e);
          case 2: return re(e);
          case 3: return vecp(e);
          case 4: return add(e, qua(0));
          default: return norm2(e);
        }
    }
    return e;
  }
};

// ---------------------------------------------------------------- mutation (one edit)

void collect(const P& e, std::vector<const Node*>& out) {
  out.push_back(e.get());
  for (const auto& k : e->kids) collect(k, out);
}

P rebuild(const P& e, const Node* target, const std::function<P(const P&)>& f) {
  if (e.get() == target) return f(e);
  bool changed = false;
  std::vector<P> kids;
  for (const auto& k : e->kids) {
    kids.push_back(rebuild(k, target, f));
    changed = changed || kids.back() != k;
  }
  if (!changed) return e;
  auto n = std::make_shared<Node>(*e);
  n->kids = std::move(kids);
  return n;
}

bool uses(const P& e, Op op);

struct Mutation {
  std::string name;
  P result;
};

std::optional<Mutation> mutate(Gen& g, const P& root) {
  std::vector<const Node*> nodes;
  collect(root, nodes);
  const Node* t = nodes[g.pick(int(nodes.size()))];
  auto with = [&](std::string name, std::function<P(const P&)> f) {
    return Mutation{std::move(name), rebuild(root, t, f)};
  };
  switch (g.pick(7)) {
    case 0:  // flip a sign
      if (t->op == Op::Neg) return with("drop a minus sign", [](const P& e) { return e->kids[0]; });
      return with("flip a sign", [](const P& e) { return neg(e); });
    case 1:  // swap the arguments of an operation that does not commute
      if (t->op == Op::Cross || t->op == Op::Sub || t->op == Op::QMul || t->op == Op::MatMat ||
          t->op == Op::Outer)
        return with("swap arguments", [](const P& e) {
          auto n = std::make_shared<Node>(*e);
          std::swap(n->kids[0], n->kids[1]);
          return P(n);
        });
      return std::nullopt;
    case 2:  // drop a term
      if (t->op == Op::Add || t->op == Op::Sub) {
        const int keep = g.pick(2);
        return with("drop a term", [keep](const P& e) { return e->kids[keep]; });
      }
      return std::nullopt;
    case 3:  // change a constant or an exponent
      if (t->op == Op::Const) {
        const long k = t->k + (t->k == -1 ? 2 : 1);
        return with("change a constant", [k](const P&) { return cst(k); });
      }
      if (t->op == Op::Pow) {
        const long k = t->k + (t->k == -1 ? 2 : 1);
        return with("change an exponent", [k](const P& e) { return pw(e->kids[0], k); });
      }
      return std::nullopt;
    case 4:  // conjugate, or drop a conj
      if (t->op == Op::Conj) return with("drop a conj", [](const P& e) { return e->kids[0]; });
      if (t->ty == Ty::Q) return with("add a conj", [](const P& e) { return conj(e); });
      return std::nullopt;
    case 5:  // another variable of the same type
      if (t->op == Op::Var &&
          !(t->name == "x" && uses(root, Op::MatrixOf))) {  // keep matrix_of linear in x
        P v = t->ty == Ty::S ? g.svar() : t->ty == Ty::V ? g.vvar() : g.qvar();
        if (v->name == t->name) return std::nullopt;
        return with("replace a variable", [v](const P&) { return v; });
      }
      return std::nullopt;
    default:  // transpose a matrix, or drop a transpose
      if (t->op == Op::Transpose)
        return with("drop a transpose", [](const P& e) { return e->kids[0]; });
      if (t->ty == Ty::M) return with("add a transpose", [](const P& e) { return tr(e); });
      return std::nullopt;
  }
}

// ---------------------------------------------------------------- numeric screen

bool uses(const P& e, Op op) {
  if (e->op == op) return true;
  for (const auto& k : e->kids)
    if (uses(k, op)) return true;
  return false;
}

std::vector<std::pair<std::string, Val>> point(std::mt19937_64& rng,
                                               const std::vector<Assumption>& as) {
  std::uniform_real_distribution<double> u(-2, 2);
  std::vector<std::pair<std::string, Val>> env;
  for (const char* s : {"a", "b", "c", "t"}) env.push_back({s, sv(u(rng))});
  for (const char* s : {"x", "y", "z"}) {
    Val v;
    v.ty = Ty::V;
    v.d = {u(rng), u(rng), u(rng)};
    env.push_back({s, v});
  }
  for (const char* s : {"q", "r", "g"}) {
    Val v;
    v.ty = Ty::Q;
    v.d = {u(rng), u(rng), u(rng), u(rng)};
    env.push_back({s, v});
  }
  for (const auto& a : as)
    for (auto& [name, v] : env)
      if (name == a.var) {
        if (a.kind == Assumption::NonNeg)
          v.d[0] = std::fabs(v.d[0]);
        else {
          const double n = std::sqrt(sq_sum(v));
          for (int i = 0; i < 4; ++i) v.d[i] /= n;
        }
      }
  return env;
}

// 1: equal at every valid point; -1: clearly different at some valid point; 0: neither (or too few valid points)
int compare(const P& l, const P& r, const std::vector<Assumption>& as, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int valid = 0;
  bool differs = false, equal = true;
  for (int i = 0; i < 40 && valid < 12; ++i) {
    const auto env = point(rng, as);
    const Val a = ev(l, env), b = ev(r, env);
    if (!a.ok || !b.ok) continue;
    double diff = 0, scale = 1;
    bool finite = true;
    for (int j = 0; j < dim(a.ty); ++j) {
      finite = finite && std::isfinite(a.d[j]) && std::isfinite(b.d[j]);
      diff = std::max(diff, std::fabs(a.d[j] - b.d[j]));
      scale = std::max({scale, std::fabs(a.d[j]), std::fabs(b.d[j])});
    }
    if (!finite || scale > 1e12) continue;
    ++valid;
    if (diff > 1e-7 * scale) equal = false;
    if (diff > 1e-3 * scale) differs = true;
  }
  if (valid < 6) return 0;
  if (equal) return 1;
  return differs ? -1 : 0;
}

std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::string file_text(const Claim& c, std::uint64_t seed, std::uint64_t index) {
  std::ostringstream o;
  o << "# derivcheck property test: seed " << seed << ", index " << index << "\n";
  o << "# " << (c.truth ? "TRUE" : "FALSE") << " claim from the identity '" << c.identity << "'";
  if (!c.truth) o << ", then one edit: " << c.mutation;
  o << "\n# reproduce: scripts/property --seed " << seed << " --index " << index << "\n";
  o << "real a, b, c, t\nvector x, y, z\nquaternion q, r, g\n";
  if (c.uses_R)
    o << "def R(u) = (re(u)^2 - dot(vec(u), vec(u)))*I3 + 2*vec(u)*vec(u)^T + 2*re(u)*S(vec(u))\n";
  o << "\nclaim prop" << index << ":\n";
  if (!c.truth) o << "  expect refuted\n";
  int n = 0;
  for (const auto& a : c.assumptions) o << "  assume h" << ++n << ": " << a.text << "\n";
  o << "  " << strip_outer(pr(c.lhs)) << " = " << strip_outer(pr(c.rhs)) << "\n";
  o << "end\n";
  return o.str();
}

}  // namespace

std::string print(const P& e) { return pr(e); }
Val eval(const P& e, const std::vector<std::pair<std::string, Val>>& env) { return ev(e, env); }
std::size_t size(const P& e) {
  std::size_t n = 1;
  for (const auto& k : e->kids) n += size(k);
  return n;
}

Claim generate(std::uint64_t seed, std::uint64_t index) {
  const bool truth = index % 2 == 0;
  Gen g(mix(mix(seed) ^ index));
  for (int attempt = 0; attempt < 200; ++attempt) {
    auto id = g.identity();
    P L = id.L, R = id.R;
    std::vector<Assumption> as = id.assumptions;
    std::string name = id.name;
    // sometimes a second identity of the same type, added (or multiplied, for scalars)
    if (g.chance(0.25)) {
      auto id2 = g.identity();
      if (id2.L->ty == L->ty && id2.assumptions.empty()) {
        const bool mul = L->ty == Ty::S && g.chance(0.5);
        L = mul ? smul(L, id2.L) : add(L, id2.L);
        R = mul ? smul(R, id2.R) : add(R, id2.R);
        name += "+" + id2.name;
      }
    }
    // a random context around both sides
    const int wraps = g.pick(3);
    for (int w = 0; w < wraps; ++w) {
      // one context, applied to both sides: build it on a placeholder and substitute
      auto hole = var(L->ty, "__hole__");
      auto ctx = g.context(hole);
      auto fill = [&](const P& e) { return rebuild(ctx, hole.get(), [&](const P&) { return e; }); };
      L = fill(L);
      R = fill(R);
    }
    if (size(L) + size(R) > 70) continue;
    const bool R_used = uses(L, Op::RMat) || uses(R, Op::RMat);
    const std::uint64_t pseed = mix(seed ^ (index << 20) ^ std::uint64_t(attempt));
    if (compare(L, R, as, pseed) != 1) continue;  // the generator's identity must hold numerically
    Claim c;
    c.truth = truth;
    c.identity = name;
    c.assumptions = as;
    c.uses_R = R_used;
    if (g.chance(0.5)) std::swap(L, R);  // the rewritten side on either side of '='
    if (truth) {
      c.lhs = L;
      c.rhs = R;
    } else {
      bool found = false;
      for (int m = 0; m < 60 && !found; ++m) {
        const bool left = g.chance(0.3);
        auto mut = mutate(g, left ? L : R);
        if (!mut) continue;
        const P l2 = left ? mut->result : L, r2 = left ? R : mut->result;
        if (compare(l2, r2, as, pseed + 1 + std::uint64_t(m)) != -1) continue;
        c.lhs = l2;
        c.rhs = r2;
        c.mutation = mut->name;
        c.uses_R = uses(l2, Op::RMat) || uses(r2, Op::RMat);
        found = true;
      }
      if (!found) continue;
    }
    c.file_text = file_text(c, seed, index);
    return c;
  }
  throw std::runtime_error("no claim generated in 200 attempts");
}

}  // namespace prop
