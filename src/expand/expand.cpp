#include "expand/expand.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "check/check_file.h"
#include "expand/blocks.h"
#include "diag/render.h"
#include "expand/print.h"
#include "report/latex/latex_document.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"

namespace dc::expand {

namespace {

using syntax::Expr;
using syntax::ExprPtr;
using K = Expr::Kind;
using GiNaC::numeric;

constexpr std::size_t kMaxTerms = 2000;  // beyond this the steps are too long to read (or check quickly)


// ---------------- building syntax trees ----------------
ExprPtr mk(K k, std::vector<ExprPtr> args = {}, std::string text = {}) { return Expr::make(k, {}, std::move(args), std::move(text)); }
ExprPtr name_e(const std::string& n) { return mk(K::name, {}, n); }
std::string num_text(const numeric& n) {
  std::ostringstream ss;
  ss << n;
  return ss.str();
}
ExprPtr num_e(const numeric& n) {
  // non-negative rationals only; signs are carried by the sum builder
  if (n.is_integer()) return mk(K::number, {}, num_text(n));
  return mk(K::div, {mk(K::number, {}, num_text(n.numer())), mk(K::number, {}, num_text(n.denom()))});
}
ExprPtr call_e(const std::string& f, std::vector<ExprPtr> args) { return mk(K::call, std::move(args), f); }
ExprPtr mul_e(ExprPtr a, ExprPtr b) { return mk(K::mul, {std::move(a), std::move(b)}); }
ExprPtr pow_e(ExprPtr a, int n) { return mk(K::power, {std::move(a), mk(K::number, {}, std::to_string(n))}); }
bool is_zero(const Expr& e) { return e.kind == K::number && sema::parse_number(e.text).is_zero(); }
ExprPtr strip(const ExprPtr& e) { return e->kind == K::group ? strip(e->args[0]) : e; }

/// A sum of signed terms; a negative first term negates its first factor (`-2*x`, not `-(2*x)`).
struct Signed {
  bool negative = false;
  std::vector<ExprPtr> factors;  // a product, left to right
};

// -(a*b) as (-a)*b, which prints as -a*b
ExprPtr negate_leftmost(const ExprPtr& x) {
  if (x->kind == K::mul || x->kind == K::div) return mk(x->kind, {negate_leftmost(x->args[0]), x->args[1]});
  return mk(K::neg, {x});
}

ExprPtr product_of(const std::vector<ExprPtr>& f, bool negate_first) {
  ExprPtr out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    ExprPtr x = f[i];
    if (i == 0 && negate_first) x = negate_leftmost(x);
    out = out ? mul_e(out, x) : x;
  }
  return out;
}

ExprPtr sum_of(std::vector<Signed> terms) {
  // a positive term first: p - 2*dot(p, n)*n rather than -2*dot(p, n)*n + p
  const auto first_positive = std::find_if(terms.begin(), terms.end(), [](const Signed& t) { return !t.negative; });
  if (first_positive != terms.end()) std::rotate(terms.begin(), first_positive, first_positive + 1);
  ExprPtr out;
  for (const auto& t : terms) {
    if (!out) {
      out = product_of(t.factors, t.negative);
      continue;
    }
    out = mk(t.negative ? K::sub : K::add, {out, product_of(t.factors, false)});
  }
  return out ? out : mk(K::number, {}, "0");
}

// ---------------- the normal form ----------------
// A vector monomial: a named vector, or a cross product of monomials.
struct Mono;
using MonoPtr = std::shared_ptr<const Mono>;
struct Mono {
  std::string atom;  // empty for a cross product
  MonoPtr l, r;
};
MonoPtr atom_m(const std::string& n) { return std::make_shared<const Mono>(Mono{n, nullptr, nullptr}); }
MonoPtr cross_m(MonoPtr a, MonoPtr b) { return std::make_shared<const Mono>(Mono{"", std::move(a), std::move(b)}); }
bool is_atom(const Mono& m) { return !m.atom.empty(); }
std::string key(const Mono& m) { return is_atom(m) ? m.atom : "x(" + key(*m.l) + "," + key(*m.r) + ")"; }
ExprPtr mono_e(const Mono& m) { return is_atom(m) ? name_e(m.atom) : call_e("cross", {mono_e(*m.l), mono_e(*m.r)}); }
// canonical orientation for combining like terms: a x b with a > b is -(b x a)
std::pair<std::string, int> canon(const Mono& m) {
  if (is_atom(m)) return {m.atom, 1};
  auto [kl, sl] = canon(*m.l);
  auto [kr, sr] = canon(*m.r);
  if (is_atom(*m.l) && is_atom(*m.r) && kl > kr) return {"x(" + kr + "," + kl + ")", -1};
  return {"x(" + kl + "," + kr + ")", sl * sr};
}

// A scalar term: a rational coefficient times powers of scalar factors (named by keys).
struct STerm {
  numeric c = 1;
  std::map<std::string, int> f;
};
using SSum = std::vector<STerm>;
struct VTerm {
  STerm s;
  MonoPtr m;
};
using VSum = std::vector<VTerm>;

STerm times(const STerm& a, const STerm& b) {
  STerm r{a.c * b.c, a.f};
  for (const auto& [k, n] : b.f)
    if ((r.f[k] += n) == 0) r.f.erase(k);
  return r;
}
std::string fkey(const STerm& t) {
  std::string s;
  for (const auto& [k, n] : t.f) s += k + "^" + std::to_string(n) + ";";
  return s;
}
SSum times(const SSum& a, const SSum& b) {
  if (a.size() * b.size() > kMaxTerms) throw ExpandError("the expansion grows beyond " + std::to_string(kMaxTerms) + " terms");
  SSum r;
  for (const auto& x : a)
    for (const auto& y : b) r.push_back(times(x, y));
  return r;
}
VSum times(const SSum& a, const VSum& b) {
  if (a.size() * b.size() > kMaxTerms) throw ExpandError("the expansion grows beyond " + std::to_string(kMaxTerms) + " terms");
  VSum r;
  for (const auto& x : a)
    for (const auto& y : b) r.push_back({times(x, y.s), y.m});
  return r;
}
template <class T>
std::vector<T> neg(std::vector<T> v) {
  for (auto& t : v) {
    if constexpr (std::is_same_v<T, STerm>) t.c = -t.c;
    else t.s.c = -t.s.c;
  }
  return v;
}
template <class T>
std::vector<T> cat(std::vector<T> a, const std::vector<T>& b) {
  a.insert(a.end(), b.begin(), b.end());
  if (a.size() > kMaxTerms) throw ExpandError("the expansion grows beyond " + std::to_string(kMaxTerms) + " terms");
  return a;
}

SSum combine(const SSum& in) {
  SSum out;
  std::map<std::string, std::size_t> at;
  for (const auto& t : in) {
    auto [it, fresh] = at.emplace(fkey(t), out.size());
    if (fresh) out.push_back(t);
    else out[it->second].c += t.c;
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const STerm& t) { return t.c.is_zero(); }), out.end());
  return out;
}

VSum combine(const VSum& in) {
  VSum out;
  std::map<std::string, std::pair<std::size_t, int>> at;  // like term -> index, orientation sign
  for (const auto& t : in) {
    auto [k, sign] = canon(*t.m);
    auto [it, fresh] = at.emplace(fkey(t.s) + "|" + k, std::pair{out.size(), sign});
    if (fresh) out.push_back(t);
    else out[it->second.first].s.c += t.s.c * sign * it->second.second;
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const VTerm& t) { return t.s.c.is_zero(); }), out.end());
  return out;
}

// Matrix monomials of a vector linear in p: I3, S(a), S(a) S(b), a b^T (b a monomial).
struct MMono {
  enum class Kind { identity, skew, skew2, outer } kind;
  std::string a, b;
  MonoPtr col, row;  // outer: col row^T
  std::string key() const {
    switch (kind) {
      case Kind::identity: return "I";
      case Kind::skew: return "S" + a;
      case Kind::skew2: return "SS" + a + "," + b;
      case Kind::outer: return "O" + expand::key(*col) + "," + expand::key(*row);
    }
    return {};
  }
};
struct MTerm {
  SSum c;  // one term until like terms are collected
  MMono m;
};
using MSum = std::vector<MTerm>;

// ---------------- the expander ----------------
class Expander {
 public:
  Expander(const syntax::File& file, const sema::Program& prog, const ExpandOptions& opt) : file_(file), prog_(prog), target_(opt.target) {
    for (const auto& nv : prog.names) {
      const auto& t = nv.term->type;
      types_[nv.name] = t.is_scalar() ? 's' : t.is_vector() ? 'v' : t.is_quaternion() ? 'q' : t.is_square() ? 'm' : '?';
    }
    for (const auto& item : file.items)
      if (const auto* d = std::get_if<syntax::Declaration>(&item))
        if (d->kind == syntax::Declaration::Kind::quaternion && d->init && strip(d->init)->kind == K::pair)
          quaternions_[d->names[0].text] = strip(d->init);
    if (!target_.empty() && types_[target_] != 'v') throw ExpandError("the target '" + target_ + "' is not a declared vector");
  }

  std::string normal(const Expr& e) {
    const char t = type_of(e);
    if (t == 's') return print_expr(*sum_s(combine(scal(e))));
    if (t == 'v') return print_expr(*sum_v(combine(vec(e))));
    throw ExpandError("'" + print_expr(e) + "' is neither a scalar nor a vector");
  }

  std::vector<Step> run(const Expr& e) {
    std::vector<Step> steps;
    auto e0 = std::make_shared<Expr>(e);
    steps.push_back({e0, "", {}});
    // the factors of the product, left to right
    std::vector<ExprPtr> factors;
    flatten(e0, factors);
    if (factors.size() < 2) throw ExpandError("expand takes a product of two or more quaternions, such as q*pure(p)*conj(q)");
    std::vector<std::pair<ExprPtr, ExprPtr>> pairs;
    std::vector<std::string> unfolded;
    for (const auto& f : factors) pairs.push_back(unfold(f, unfolded));
    steps.push_back({chain(pairs), "unfold: " + join(unfolded, ", "), {}});
    // one product per step, the right-most pair first, as on the slide
    while (pairs.size() > 1) {
      auto b = pairs.back();
      pairs.pop_back();
      auto a = pairs.back();
      pairs.pop_back();
      pairs.push_back(product(a, b));
      steps.push_back({chain(pairs), "product rule (a, A)(b, B) = (ab - A.B, aB + bA + A x B)" +
                                         std::string(pairs.size() > 1 ? " on the right pair" : ""), {}});
      if (pairs.size() > 1) {  // keep the parts small for the next product
        auto& [s, v] = pairs.back();
        ExprPtr s2 = sum_s(combine(scal(*s))), v2 = sum_v(combine(vec(*v)));
        if (print_expr(*s2) != print_expr(*s) || print_expr(*v2) != print_expr(*v)) {
          s = s2, v = v2;
          steps.push_back({chain(pairs), "vector algebra: linearity, a x a = 0, a.(a x b) = 0, a x (b x c) = b(a.c) - c(a.b)", {}});
        }
      }
    }
    const auto [s, v] = pairs[0];
    SSum ss = scal(*s);
    if (target_.empty()) finish_vector(steps, ss, vec(*v));
    else finish_matrix(steps, ss, vec(*v));
    return steps;
  }

 private:
  // ---- types ----
  char type_of(const Expr& e) {
    switch (e.kind) {
      case K::number: return 's';
      case K::name:
        if (e.text == "I3") return 'm';
        if (e.text == "pi") return 's';
        return types_.count(e.text) ? types_[e.text] : '?';
      case K::call: {
        const std::string& f = e.text;
        if (f == "cross" || f == "vec" || f == "N") return f == "N" ? type_of(*e.args[0]) : 'v';
        if (f == "S") return 'm';
        if (f == "pure" || f == "conj" || f == "inv") return 'q';
        return 's';
      }
      case K::neg:
      case K::group:
      case K::div: return type_of(*e.args[0]);
      case K::add:
      case K::sub: return type_of(*e.args[0]) == 's' ? type_of(*e.args[1]) : type_of(*e.args[0]);
      case K::mul: {
        const char a = type_of(*e.args[0]), b = type_of(*e.args[1]);
        if (a == 's') return b;
        if (b == 's') return a;
        if (a == 'q' || b == 'q') return 'q';
        if (a == 'm') return b;
        if (a == 'v' && b == 'r') return 'm';
        if (a == 'r' && b == 'v') return 's';
        return '?';
      }
      case K::power: return type_of(*e.args[0]);
      case K::transpose: return type_of(*e.args[0]) == 'v' ? 'r' : 'm';
      case K::vector: return 'v';
      case K::matrix: return 'm';
      case K::pair: return 'q';
      case K::bars: return 's';
      case K::index: return 's';
    }
    return '?';
  }

  // ---- quaternion level ----
  void flatten(const ExprPtr& e, std::vector<ExprPtr>& out) {
    const ExprPtr x = strip(e);
    if (x->kind == K::mul && type_of(*x->args[0]) == 'q' && type_of(*x->args[1]) == 'q') {
      flatten(x->args[0], out);
      flatten(x->args[1], out);
      return;
    }
    if (type_of(*x) != 'q') throw ExpandError("'" + print_expr(*x) + "' is not a quaternion");
    out.push_back(x);
  }

  std::pair<ExprPtr, ExprPtr> unfold(const ExprPtr& f, std::vector<std::string>& said) {
    auto note = [&](const std::string& s) {
      if (std::find(said.begin(), said.end(), s) == said.end()) said.push_back(s);
    };
    if (f->kind == K::pair) return {f->args[0], f->args[1]};
    if (f->kind == K::name) {
      auto it = quaternions_.find(f->text);
      if (it == quaternions_.end())
        throw ExpandError("cannot unfold the quaternion '" + f->text + "': declare it as a pair, e.g. quaternion " + f->text +
                          " = (" + f->text + "0, w)");
      note(f->text + " = " + print_expr(*it->second));
      return {it->second->args[0], it->second->args[1]};
    }
    if (f->kind == K::call && f->text == "pure" && f->args.size() == 1) {
      note("pure(x) = (0, x)");
      return {mk(K::number, {}, "0"), f->args[0]};
    }
    if (f->kind == K::call && f->text == "conj" && f->args.size() == 1) {
      auto [s, v] = unfold(strip(f->args[0]), said);
      note("conj((s, w)) = (s, -w)");
      return {s, negate(v)};
    }
    throw ExpandError("cannot unfold '" + print_expr(*f) + "': expand knows named quaternions, pure(x), conj(...) and pairs");
  }

  static ExprPtr negate(const ExprPtr& v) {
    if (is_zero(*v)) return v;
    if (v->kind == K::neg) return v->args[0];
    const int p = v->kind == K::add || v->kind == K::sub ? 1 : v->kind == K::mul || v->kind == K::div ? 2 : 5;
    return mk(K::neg, {p < 3 ? mk(K::group, {v}) : v});
  }

  static ExprPtr chain(const std::vector<std::pair<ExprPtr, ExprPtr>>& pairs) {
    ExprPtr out;
    for (const auto& [s, v] : pairs) {
      ExprPtr p = mk(K::pair, {s, v});
      out = out ? mul_e(out, p) : p;
    }
    return out;
  }

  // sign and magnitude of a factor: -x is (true, x); the literal 0 is null
  static std::pair<bool, ExprPtr> split(const ExprPtr& e) {
    const ExprPtr x = strip(e);
    if (is_zero(*x)) return {false, nullptr};
    if (x->kind == K::neg) {
      auto [n, m] = split(x->args[0]);
      return {!n, m};
    }
    return {false, e};
  }

  // (a, A)(b, B) = (ab - A.B, aB + bA + A x B), dropping zero terms
  static std::pair<ExprPtr, ExprPtr> product(const std::pair<ExprPtr, ExprPtr>& x, const std::pair<ExprPtr, ExprPtr>& y) {
    const auto [na, a] = split(x.first);
    const auto [nA, A] = split(x.second);
    const auto [nb, b] = split(y.first);
    const auto [nB, B] = split(y.second);
    std::vector<Signed> s, v;
    if (a && b) s.push_back({na != nb, {a, b}});
    if (A && B) s.push_back({nA == nB, {call_e("dot", {A, B})}});
    if (a && B) v.push_back({na != nB, {a, B}});
    if (b && A) v.push_back({nb != nA, {b, A}});
    if (A && B) v.push_back({nA != nB, {call_e("cross", {A, B})}});
    return {sum_of(s), sum_of(v)};
  }

  // ---- scalar and vector normal forms ----
  STerm factor(const std::string& k, const ExprPtr& ast) {
    factors_.emplace(k, ast);  // the first orientation seen is the one printed
    STerm t;
    t.f[k] = 1;
    return t;
  }
  STerm opaque(const Expr& e) { return factor("0:" + print_expr(e), std::make_shared<Expr>(e)); }

  SSum dot_mono(const MonoPtr& a, const MonoPtr& b) {
    if (is_atom(*a) && is_atom(*b)) {
      if (a->atom == b->atom) return {factor("1:" + a->atom + "," + a->atom, pow_e(mk(K::bars, {name_e(a->atom)}), 2))};
      const auto [lo, hi] = std::minmax(a->atom, b->atom);
      return {factor("1:" + lo + "," + hi, call_e("dot", {name_e(a->atom), name_e(b->atom)}))};
    }
    if (!is_atom(*a) && is_atom(*b)) return dot_mono(b, a);
    if (is_atom(*a) && is_atom(*b->l) && is_atom(*b->r)) {
      std::vector<std::string> v{a->atom, b->l->atom, b->r->atom};
      if (v[0] == v[1] || v[0] == v[2] || v[1] == v[2]) return {};  // a.(a x b) = 0
      int sign = 1;  // sort, tracking the permutation's parity
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j + 1 < 3 - i; ++j)
          if (v[j] > v[j + 1]) std::swap(v[j], v[j + 1]), sign = -sign;
      STerm t = factor("2:" + v[0] + "," + v[1] + "," + v[2],
                       call_e("dot", {name_e(v[0]), call_e("cross", {name_e(v[1]), name_e(v[2])})}));
      t.c = sign;
      return {t};
    }
    if (!is_atom(*a) && !is_atom(*b) && is_atom(*a->l) && is_atom(*a->r) && is_atom(*b->l) && is_atom(*b->r)) {
      // (a x b).(c x d) = (a.c)(b.d) - (a.d)(b.c)
      return cat(times(dot_mono(a->l, b->l), dot_mono(a->r, b->r)), neg(times(dot_mono(a->l, b->r), dot_mono(a->r, b->l))));
    }
    // nested cross products: expand them first
    SSum out;
    for (const auto& x : full(a))
      for (const auto& y : full(b)) out = cat(out, times(SSum{times(x.s, y.s)}, dot_mono(x.m, y.m)));
    return out;
  }

  // a monomial without nested cross products
  VSum full(const MonoPtr& m) {
    if (is_atom(*m) || (is_atom(*m->l) && is_atom(*m->r))) return {{STerm{}, m}};
    VSum out;
    for (const auto& x : full(m->l))
      for (const auto& y : full(m->r)) out = cat(out, times(SSum{times(x.s, y.s)}, cross_mono(x.m, y.m, false)));
    return out;
  }

  VSum cross_mono(const MonoPtr& a, const MonoPtr& b, bool keep_p = true) {
    if (key(*a) == key(*b)) return {};  // a x a = 0
    if (is_atom(*a) && is_atom(*b)) return {{STerm{}, cross_m(a, b)}};
    const bool towards = keep_p && !target_.empty();
    if (is_atom(*a)) {
      // a x (b x p) is kept for the matrix form S_a S_b p
      if (towards && is_atom(*b->l) && is_atom(*b->r) && b->r->atom == target_ && b->l->atom != target_)
        return {{STerm{}, cross_m(a, b)}};
      if (towards && is_atom(*b->l) && is_atom(*b->r) && b->l->atom == target_)
        return {{STerm{-1, {}}, cross_m(a, cross_m(b->r, b->l))}};
      // a x (b x c) = b(a.c) - c(a.b)
      return cat(times(dot_mono(a, b->r), VSum{{STerm{}, b->l}}), neg(times(dot_mono(a, b->l), VSum{{STerm{}, b->r}})));
    }
    // (x x y) x z = y(x.z) - x(y.z)
    return cat(times(dot_mono(a->l, b), VSum{{STerm{}, a->r}}), neg(times(dot_mono(a->r, b), VSum{{STerm{}, a->l}})));
  }

  SSum scal(const Expr& e) {
    switch (e.kind) {
      case K::number: return {STerm{sema::parse_number(e.text), {}}};
      case K::name:
        if (type_of(e) != 's') throw ExpandError("'" + e.text + "' is not a scalar");
        return {factor("0:" + e.text, name_e(e.text))};
      case K::group: return scal(*e.args[0]);
      case K::neg: return neg(scal(*e.args[0]));
      case K::add: return cat(scal(*e.args[0]), scal(*e.args[1]));
      case K::sub: return cat(scal(*e.args[0]), neg(scal(*e.args[1])));
      case K::mul:
        if (type_of(*e.args[0]) != 's' || type_of(*e.args[1]) != 's') break;
        return times(scal(*e.args[0]), scal(*e.args[1]));
      case K::div: {
        const ExprPtr d = strip(e.args[1]);
        if (d->kind != K::number) return {opaque(e)};
        SSum r = scal(*e.args[0]);
        for (auto& t : r) t.c /= sema::parse_number(d->text);
        return r;
      }
      case K::power: {
        const ExprPtr x = strip(e.args[1]), base = strip(e.args[0]);
        if (x->kind != K::number || !sema::parse_number(x->text).is_integer()) return {opaque(e)};
        const long n = sema::parse_number(x->text).to_long();
        if (n < 0 || n > 8) return {opaque(e)};
        SSum b;
        if (base->kind == K::bars && type_of(*base->args[0]) == 'v' && n % 2 == 0) {
          b = scal(*call_e("dot", {base->args[0], base->args[0]}));
          SSum r{STerm{}};
          for (long i = 0; i < n / 2; ++i) r = times(r, b);
          return r;
        }
        b = scal(*base);
        SSum r{STerm{}};
        for (long i = 0; i < n; ++i) r = times(r, b);
        return r;
      }
      case K::call:
        if (e.text == "dot" && e.args.size() == 2) {
          SSum out;
          for (const auto& x : vec(*e.args[0]))
            for (const auto& y : vec(*e.args[1])) out = cat(out, times(SSum{times(x.s, y.s)}, dot_mono(x.m, y.m)));
          return out;
        }
        if (e.text == "norm2" && e.args.size() == 1 && type_of(*e.args[0]) == 'v')
          return scal(*call_e("dot", {e.args[0], e.args[0]}));
        if (type_of(e) == 's') return {opaque(e)};
        break;
      case K::bars:
        return {opaque(e)};
      default: break;
    }
    throw ExpandError("cannot expand the scalar '" + print_expr(e) + "'");
  }

  VSum vec(const Expr& e) {
    switch (e.kind) {
      case K::number:
        if (is_zero(e)) return {};
        break;
      case K::name:
        if (type_of(e) == 'v') return {{STerm{}, atom_m(e.text)}};
        break;
      case K::group: return vec(*e.args[0]);
      case K::neg: return neg(vec(*e.args[0]));
      case K::add: return cat(vec(*e.args[0]), vec(*e.args[1]));
      case K::sub: return cat(vec(*e.args[0]), neg(vec(*e.args[1])));
      case K::mul:
        if (type_of(*e.args[0]) == 's') return times(scal(*e.args[0]), vec(*e.args[1]));
        if (type_of(*e.args[1]) == 's') return times(scal(*e.args[1]), vec(*e.args[0]));
        break;
      case K::div: {
        const ExprPtr d = strip(e.args[1]);
        if (d->kind != K::number) break;
        VSum r = vec(*e.args[0]);
        for (auto& t : r) t.s.c /= sema::parse_number(d->text);
        return r;
      }
      case K::call:
        if (e.text == "cross" && e.args.size() == 2) {
          VSum out;
          for (const auto& x : vec(*e.args[0]))
            for (const auto& y : vec(*e.args[1])) out = cat(out, times(SSum{times(x.s, y.s)}, cross_mono(x.m, y.m)));
          return out;
        }
        break;
      default: break;
    }
    throw ExpandError("cannot expand the vector '" + print_expr(e) + "' on abstract vectors");
  }

  // ---- printing the normal form ----
  Signed signed_term(const STerm& t, std::vector<ExprPtr> tail) {
    Signed s;
    s.negative = t.c < 0;
    const numeric c = abs(t.c);
    // numbers first, then real symbols and other scalars, then dot products: the map's key order
    if (c != 1 || (t.f.empty() && tail.empty())) s.factors.push_back(num_e(c));
    for (const auto& [k, n] : t.f) {
      const ExprPtr& f = factors_.at(k);
      if (n == 1) s.factors.push_back(f);
      else if (f->kind == K::power) s.factors.push_back(pow_e(mk(K::bars, {f->args[0]->args[0]}), 2 * n));  // |x|^2^n
      else s.factors.push_back(n < 0 ? mk(K::power, {f, mk(K::neg, {mk(K::number, {}, std::to_string(-n))})}) : pow_e(f, n));
    }
    for (const auto& x : tail) flatten_product(x, s.factors);
    return s;
  }
  static void flatten_product(const ExprPtr& x, std::vector<ExprPtr>& out) {
    if (x->kind == K::mul) {
      flatten_product(x->args[0], out);
      flatten_product(x->args[1], out);
      return;
    }
    out.push_back(x);
  }
  ExprPtr sum_s(const SSum& s) {
    std::vector<Signed> terms;
    for (const auto& t : s) terms.push_back(signed_term(t, {}));
    return sum_of(terms);
  }
  ExprPtr sum_v(const VSum& v) {
    std::vector<Signed> terms;
    for (const auto& t : v) terms.push_back(signed_term(t.s, {mono_e(*t.m)}));
    return sum_of(terms);
  }
  ExprPtr mmono_e(const MMono& m) {
    switch (m.kind) {
      case MMono::Kind::identity: return name_e("I3");
      case MMono::Kind::skew: return call_e("S", {name_e(m.a)});
      case MMono::Kind::skew2:
        if (m.a == m.b) return pow_e(call_e("S", {name_e(m.a)}), 2);
        return mul_e(call_e("S", {name_e(m.a)}), call_e("S", {name_e(m.b)}));
      case MMono::Kind::outer: return mul_e(mono_e(*m.col), mk(K::transpose, {mono_e(*m.row)}));
    }
    return nullptr;
  }
  ExprPtr sum_m(const MSum& ms) {
    std::vector<Signed> terms;
    for (const auto& t : ms) {
      if (t.c.size() == 1) {
        terms.push_back(signed_term(t.c[0], {mmono_e(t.m)}));
        continue;
      }
      terms.push_back({false, {mk(K::group, {sum_s(t.c)}), mmono_e(t.m)}});
    }
    if (terms.empty()) return mk(K::number, {}, "0");
    return mul_e(sum_of(terms), name_e(target_));
  }

  // ---- the last steps ----
  void finish_vector(std::vector<Step>& steps, const SSum& s, const VSum& v) {
    const std::string rule = "vector algebra: linearity, a x a = 0, a.(a x b) = 0, a x (b x c) = b(a.c) - c(a.b)";
    SSum cs = combine(s);
    VSum vv = v;
    push(steps, pair_e(sum_s(cs), sum_v(vv)), rule, {});
    VSum cv = combine(vv);
    push(steps, pair_e(sum_s(cs), sum_v(cv)), "combine like terms", {});
    std::vector<std::string> by;
    const SSum s2 = unit_rewrite_sum(cs, by);  // |x|^2 -> 1, s^2 + |w|^2 -> 1
    VSum v2 = cv;
    for (auto& t : v2) t.s = unit_rewrite(t.s, by);
    v2 = combine(v2);
    if (!by.empty()) push(steps, pair_e(sum_s(s2), sum_v(v2)), assumption_rules(by), by);
  }

  void finish_matrix(std::vector<Step>& steps, const SSum& s, const VSum& v) {
    MSum ms;
    for (const auto& t : v) ms.push_back(to_matrix(t));
    const SSum cs = combine(s);
    push(steps, pair_e(sum_s(cs), sum_m(ms)),
         "vector algebra; matrix form: a x p = S_a p, (a.p)b = b a^T p, c p = c I3 p, a x (b x p) = S_a S_b p; collect (...)p",
         {});
    ms = collect(ms);
    push(steps, pair_e(sum_s(cs), sum_m(ms)), "combine like terms", {});
    // claims and assumptions as rewrites: x x^T = S_x^2 + |x|^2 I3, then |q| = 1
    std::vector<std::string> by, rules;
    MSum out;
    for (const auto& t : ms) {
      if (t.m.kind == MMono::Kind::outer && is_atom(*t.m.row) && is_atom(*t.m.col) && t.m.row->atom == t.m.col->atom) {
        const std::string c = outer_claim();
        if (!c.empty() && std::find(by.begin(), by.end(), c) == by.end()) by.push_back(c);
        if (rules.empty()) rules.push_back("x x^T = S_x^2 + |x|^2 I3" + (c.empty() ? std::string() : " (" + c + ")"));
        out.push_back({t.c, {MMono::Kind::skew2, t.m.col->atom, t.m.col->atom, nullptr, nullptr}});
        SSum c2 = t.c;
        for (auto& x : c2) x = times(x, dot_mono(t.m.row, t.m.row)[0]);
        out.push_back({c2, {MMono::Kind::identity, "", "", nullptr, nullptr}});
        continue;
      }
      out.push_back(t);
    }
    out = collect(out);
    std::vector<std::string> assumed;
    for (auto& t : out) t.c = unit_rewrite_sum(t.c, assumed);
    if (!assumed.empty()) rules.push_back(assumption_rules(assumed));
    out = collect(out);
    std::vector<std::string> cites = assumed;
    for (const auto& b : by) cites.push_back(b);
    if (!rules.empty()) push(steps, pair_e(sum_s(cs), sum_m(out)), join(rules, "; "), cites);
  }

  MTerm to_matrix(const VTerm& t) {
    const std::string p = target_;
    const Mono& m = *t.m;
    auto fail = [&]() -> MTerm {
      throw ExpandError("the term '" + print_expr(*sum_v({t})) + "' is not of a form expand can write as a matrix times " + p);
    };
    // the factor of s that mentions p (a dot or triple product), if any
    auto mentions_p = [&](const STerm& s) {
      for (const auto& [k, n] : s.f) {
        if (k[0] == '0') continue;
        const auto names = key_names(k);
        if (std::find(names.begin(), names.end(), p) != names.end()) return k;
      }
      return std::string();
    };
    const std::string pk = mentions_p(t.s);
    if (is_atom(m) && m.atom == p) {
      if (!pk.empty()) fail();
      return {{t.s}, {MMono::Kind::identity, "", "", nullptr, nullptr}};
    }
    if (!pk.empty()) {
      if (t.s.f.at(pk) != 1 || mentions(m, p)) fail();
      STerm rest = t.s;
      rest.f.erase(pk);
      if (!mentions_p(rest).empty()) fail();
      // (a.p) b = b a^T p; a.(b x p) = (a x b).p, so the row is (a x b)^T
      std::vector<std::string> names = key_names(pk);
      if (pk[0] == '1') {
        const std::string other = names[0] == p ? names[1] : names[0];
        if (other == p) fail();
        return {{rest}, {MMono::Kind::outer, "", "", t.m, atom_m(other)}};
      }
      // a triple product in sorted order x.(y x z), p among them: rotate p to the front
      while (names[0] != p) std::rotate(names.begin(), names.begin() + 1, names.end());
      return {{rest}, {MMono::Kind::outer, "", "", t.m, cross_m(atom_m(names[1]), atom_m(names[2]))}};
    }
    if (is_atom(m)) fail();
    if (is_atom(*m.l) && is_atom(*m.r)) {
      if (m.r->atom == p) return {{t.s}, {MMono::Kind::skew, m.l->atom, "", nullptr, nullptr}};
      if (m.l->atom == p) return {{neg(SSum{t.s})}, {MMono::Kind::skew, m.r->atom, "", nullptr, nullptr}};
      fail();
    }
    if (is_atom(*m.l) && !is_atom(*m.r) && is_atom(*m.r->l) && is_atom(*m.r->r) && m.r->r->atom == p)
      return {{t.s}, {MMono::Kind::skew2, m.l->atom, m.r->l->atom, nullptr, nullptr}};
    return fail();
  }

  static bool mentions(const Mono& m, const std::string& p) {
    return is_atom(m) ? m.atom == p : mentions(*m.l, p) || mentions(*m.r, p);
  }

  // the vectors of a dot or triple product factor's key "1:a,b" / "2:a,b,c"
  static std::vector<std::string> key_names(const std::string& k) {
    std::vector<std::string> names;
    const std::string body = k.substr(2);
    for (std::size_t i = 0, j = 0; i <= body.size(); i = j + 1) {
      j = body.find(',', i);
      if (j == std::string::npos) j = body.size();
      names.push_back(body.substr(i, j - i));
    }
    return names;
  }

  static MSum collect(const MSum& in) {
    MSum out;
    std::map<std::string, std::size_t> at;
    for (const auto& t : in) {
      auto [it, fresh] = at.emplace(t.m.key(), out.size());
      if (fresh) out.push_back(t);
      else out[it->second].c = cat(out[it->second].c, t.c);
    }
    for (auto& t : out) t.c = combine(t.c);
    out.erase(std::remove_if(out.begin(), out.end(), [](const MTerm& t) { return t.c.empty(); }), out.end());
    return out;
  }

  // A claim `x*x^T = S(x)^2 + |x|^2*I3` in the file (any vector name): its name, to cite.
  std::string outer_claim() const {
    for (const auto& item : file_.items) {
      const auto* b = std::get_if<syntax::Block>(&item);
      if (!b || b->kind != syntax::Block::Kind::claim || b->steps.size() != 2 || b->expect == syntax::Expectation::refuted) continue;
      const ExprPtr l = strip(b->steps[0].expr);
      if (l->kind != K::mul || strip(l->args[0])->kind != K::name) continue;
      const std::string x = strip(l->args[0])->text;
      if (print_expr(*l) == x + "*" + x + "^T" && print_expr(*b->steps[1].expr) == "S(" + x + ")^2 + |" + x + "|^2*I3")
        return b->name.text;
    }
    return {};
  }

  // Assumptions |x| = 1 (written norm2(x) = 1, |x| = 1 or |x|^2 = 1) of a vector x or of a
  // quaternion q = (s, w): the name of the vector or quaternion, and the assumption.
  std::vector<std::pair<std::string, std::string>> units() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& a : prog_.assumptions) {
      if (!a.ast || a.ast->relation.kind != syntax::Relation::Kind::eq) continue;
      const ExprPtr l = strip(a.ast->relation.lhs), r = strip(a.ast->relation.rhs);
      if (r->kind != K::number || sema::parse_number(r->text) != 1) continue;
      ExprPtr x;
      if (l->kind == K::call && (l->text == "norm2" || l->text == "norm") && l->args.size() == 1) x = strip(l->args[0]);
      if (l->kind == K::bars) x = strip(l->args[0]);
      if (l->kind == K::power && strip(l->args[0])->kind == K::bars && print_expr(*l->args[1]) == "2")
        x = strip(strip(l->args[0])->args[0]);
      if (x && x->kind == K::name) out.push_back({x->text, a.name});
    }
    return out;
  }

  // "|q| = 1 (unit)" for the assumptions cited
  std::string assumption_rules(const std::vector<std::string>& names) const {
    std::vector<std::string> out;
    for (const auto& n : names)
      for (const auto& [x, name] : units())
        if (name == n) out.push_back("|" + x + "| = 1 (" + n + ")");
    return join(out, "; ");
  }

  // |x|^2 = 1 for a unit vector x
  STerm unit_rewrite(STerm t, std::vector<std::string>& by) {
    for (const auto& [x, name] : units()) {
      const std::string k = "1:" + x + "," + x;
      if (t.f.count(k)) {
        t.f.erase(k);
        if (std::find(by.begin(), by.end(), name) == by.end()) by.push_back(name);
      }
    }
    return t;
  }

  // s^2 + |w|^2 = 1 for a unit quaternion q = (s, w); |x|^2 = 1 for a unit vector
  SSum unit_rewrite_sum(SSum c, std::vector<std::string>& by) {
    for (const auto& [x, name] : units()) {
      auto it = quaternions_.find(x);
      if (it == quaternions_.end()) {
        for (auto& t : c) t = unit_rewrite(t, by);
        continue;
      }
      const ExprPtr s = strip(it->second->args[0]), w = strip(it->second->args[1]);
      if (s->kind != K::name || w->kind != K::name) continue;
      const std::string ks = "0:" + s->text, kw = "1:" + w->text + "," + w->text;
      for (std::size_t i = 0; i < c.size(); ++i) {
        if (!c[i].f.count(ks) || c[i].f.at(ks) < 2) continue;
        STerm rest = c[i];
        if ((rest.f[ks] -= 2) == 0) rest.f.erase(ks);
        for (std::size_t j = 0; j < c.size(); ++j) {
          STerm other = rest;
          other.f[kw] += 1;
          if (j == i || fkey(c[j]) != fkey(other) || c[j].c != c[i].c) continue;
          // c s^2 F + c |w|^2 F = c F
          c[i] = rest;
          c.erase(c.begin() + long(j));
          if (std::find(by.begin(), by.end(), name) == by.end()) by.push_back(name);
          break;
        }
      }
    }
    return combine(c);
  }

  static ExprPtr pair_e(ExprPtr s, ExprPtr v) { return mk(K::pair, {std::move(s), std::move(v)}); }

  static void push(std::vector<Step>& steps, ExprPtr e, std::string rule, std::vector<std::string> by) {
    if (print_expr(*e) == print_expr(*steps.back().expr)) return;  // the rule changed nothing
    steps.push_back({std::move(e), std::move(rule), std::move(by)});
  }

  static std::string join(const std::vector<std::string>& v, const std::string& sep) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
    return s;
  }

  const syntax::File& file_;
  const sema::Program& prog_;
  std::string target_;
  std::map<std::string, char> types_;
  std::map<std::string, ExprPtr> quaternions_;
  std::map<std::string, ExprPtr> factors_;
};

}  // namespace

std::vector<Step> expand_steps(const syntax::File& file, const sema::Program& program, const syntax::Expr& e,
                               const ExpandOptions& options) {
  return Expander(file, program, options).run(e);
}

std::string normal_form(const syntax::File& file, const sema::Program& program, const syntax::Expr& e,
                        const ExpandOptions& options) {
  return Expander(file, program, options).normal(e);
}

std::string format_block(const std::vector<Step>& steps, const std::string& name, const std::string& title) {
  std::string out = "derivation " + name;
  if (!title.empty()) out += " \"" + title + "\"";
  out += ":\n";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    std::string line = (i == 0 ? "    " : "  = ") + print_expr(*steps[i].expr);
    for (std::size_t j = 0; j < steps[i].by.size(); ++j) line += (j ? ", " : " by ") + steps[i].by[j];
    if (!steps[i].rule.empty()) line += "  # " + steps[i].rule;
    out += line + "\n";
  }
  return out + "end\n";
}

syntax::ExprPtr parse_expression(const std::string& text) {
  if (text.find('\n') != std::string::npos || text.find('#') != std::string::npos)
    throw ExpandError("the expression must be one line without comments");
  const diag::SourceFile src("<expr>", "derivation expand_input:\n" + text + "\n= 0\nend\n");
  diag::Sink sink;
  syntax::File f = syntax::parse(src, sink);
  if (sink.has_errors() || f.items.size() != 1) {
    std::string msg = "cannot parse the expression '" + text + "'";
    for (const auto& d : sink.all()) msg += "\n" + diag::render(d, src);
    throw ExpandError(msg);
  }
  return std::get<syntax::Block>(f.items[0]).steps[0].expr;
}

Outcome expand_in_file(const std::string& path, const std::string& text, const Request& request,
                       const check::CheckOptions& options) {
  check::FileResult base = check_source_with_expansions(path, text, options);
  if (base.bad_input || !base.parsed) {
    std::string msg = path + " has errors; fix them before expanding in it";
    for (const auto& d : base.rendered_diagnostics) msg += "\n" + d;
    throw ExpandError(msg);
  }
  const ExprPtr e = parse_expression(request.expr);
  ExpandOptions eo;
  eo.target = request.target;
  const auto steps = expand_steps(base.parsed->ast, base.parsed->program, *e, eo);

  Outcome out;
  out.name = request.name;
  if (out.name.empty()) {
    auto taken = [&](const std::string& n) {
      return std::any_of(base.blocks.begin(), base.blocks.end(), [&](const check::BlockResult& b) { return b.name == n; }) ||
             base.parsed->program.named_value(n) || base.parsed->program.assumption(n, nullptr);
    };
    out.name = "expansion";
    for (int i = 2; taken(out.name); ++i) out.name = "expansion" + std::to_string(i);
  }
  out.block = format_block(steps, out.name, request.title);
  std::string combined = text;
  if (!combined.empty() && combined.back() != '\n') combined += '\n';
  combined += "\n" + out.block;
  out.checked = check_source_with_expansions(path, combined, options);
  bool found = false;
  for (std::size_t i = 0; i < out.checked.blocks.size(); ++i)
    if (out.checked.blocks[i].name == out.name) out.block_index = i, found = true;
  if (!found) {
    std::string msg = "internal error: the generated block does not parse back";
    for (const auto& d : out.checked.rendered_diagnostics) msg += "\n" + d;
    throw std::logic_error(msg);
  }
  const check::BlockResult& r = out.checked.blocks[out.block_index];
  out.proved = !out.checked.bad_input && r.well_typed && r.steps.size() + 1 == steps.size() &&
               std::all_of(r.steps.begin(), r.steps.end(),
                           [](const check::StepResult& s) { return s.verdict() == check::Verdict::proved && s.uncited.empty(); });
  // LaTeX: the block rendered as `derivcheck latex` renders it, in the file's notation
  check::RunResult run;
  run.files.push_back(out.checked);
  report::latex::LatexOptions lo;
  lo.version = request.version;
  const std::string want = std::filesystem::path(path).stem().string() + "-" + out.name + ".tex";
  for (const auto& f : report::latex::render_fragments(run, lo))
    if (f.name == want) out.latex = f.text;
  return out;
}

}  // namespace dc::expand
