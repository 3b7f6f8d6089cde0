#include "check/recognise.h"

#include <algorithm>
#include <map>

#include "core/evaluate.h"

namespace dc::check {

namespace {

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::numeric;
using K = Form::Kind;

// Beyond this many terms a polynomial is not read back: the greedy search below is quadratic
// in it, and a condition that long is elided by the reports anyway.
constexpr std::size_t kMaxTerms = 2000;

using TermMap = std::map<ex, numeric, GiNaC::ex_is_less>;  // monomial -> coefficient

TermMap term_map(const ex& expanded) {
  TermMap out;
  auto add = [&](const ex& t) {
    numeric c = 1;
    ex mono = 1;
    if (is_a<numeric>(t)) {
      c = GiNaC::ex_to<numeric>(t);
    } else if (is_a<GiNaC::mul>(t)) {
      for (std::size_t i = 0; i < t.nops(); ++i) {
        if (is_a<numeric>(t.op(i)))
          c *= GiNaC::ex_to<numeric>(t.op(i));
        else
          mono *= t.op(i);
      }
    } else {
      mono = t;
    }
    if (c.is_zero()) return;
    out[mono] += c;
    if (out[mono].is_zero()) out.erase(mono);
  };
  if (is_a<GiNaC::add>(expanded)) {
    for (std::size_t i = 0; i < expanded.nops(); ++i) add(expanded.op(i));
  } else {
    add(expanded);
  }
  return out;
}

ex rebuild(const TermMap& m) {
  ex s = 0;
  for (const auto& [mono, c] : m) s += c * mono;
  return s;
}

bool is_number(const Form& f) { return f.kind == K::poly && is_a<numeric>(f.leaf); }

// s * B with the factors of s flattened: product(-2, dot(x, y), I3), not product(product(..), ..)
FormPtr times(const FormPtr& s, const FormPtr& b) {
  if (is_number(*s) && GiNaC::ex_to<numeric>(s->leaf) == 1) return b;
  std::vector<FormPtr> args;
  if (s->kind == K::product)
    args = s->args;
  else
    args.push_back(s);
  if (b->kind == K::product)
    args.insert(args.end(), b->args.begin(), b->args.end());
  else
    args.push_back(b);
  return Form::make(K::product, args);
}

bool all_zero(const core::Value& v) {
  return std::all_of(v.c.begin(), v.c.end(),
                     [](const ex& c) { return GiNaC::normal(c).is_zero(); });
}

bool constant_value(const core::Value& v) {
  return std::all_of(v.c.begin(), v.c.end(),
                     [](const ex& c) { return is_a<numeric>(GiNaC::expand(c)); });
}

}  // namespace

Recogniser::Recogniser(const sema::Program& program) : program_(program) {
  for (const auto& nv : program.names) {
    if (!nv.declared || !nv.term) continue;
    const core::Type& t = nv.term->type;
    if (!t.is_vector() && !t.is_quaternion()) continue;
    try {
      core::Domain d;
      if (constant_value(core::evaluate(*nv.term, d))) continue;
    } catch (const std::exception&) {
      continue;
    }
    (t.is_vector() ? vectors_ : quaternions_).push_back(nv.name);
  }
  std::vector<FormPtr> norms, candidates;
  for (const auto* list : {&quaternions_, &vectors_})
    for (const auto& n : *list) norms.push_back(Form::make(K::norm2, {Form::make_name(n)}));
  candidates = norms;
  for (std::size_t i = 0; i < vectors_.size(); ++i)
    for (std::size_t j = i + 1; j < vectors_.size(); ++j) {
      const FormPtr a = Form::make_name(vectors_[i]), b = Form::make_name(vectors_[j]);
      candidates.push_back(Form::make(K::dot, {a, b}));
      candidates.push_back(Form::make(K::norm2, {Form::make(K::cross, {a, b})}));
    }
  for (std::size_t i = 0; i < norms.size(); ++i)
    for (std::size_t j = i; j < norms.size(); ++j)
      candidates.push_back(Form::make(K::product, {norms[i], norms[j]}));
  for (const auto& c : candidates) {
    ex e;
    try {
      e = GiNaC::expand(evaluate_form(*c, program).s());
    } catch (const std::exception&) {
      continue;
    }
    if (is_a<numeric>(e)) continue;
    // two names with the same value (q and its vector part's norm when q0 is absent): the first
    if (std::any_of(invariants_.begin(), invariants_.end(),
                    [&](const Invariant& k) { return (k.expanded - e).is_zero(); }))
      continue;
    const TermMap m = term_map(e);
    invariants_.push_back({c, e, m.size(), {m.begin(), m.end()}});
  }
  std::stable_sort(invariants_.begin(), invariants_.end(),
                   [](const Invariant& a, const Invariant& b) { return a.terms > b.terms; });
}

bool Recogniser::uses_vocabulary(const Form& f) {
  if (f.kind != K::poly && f.kind != K::sum && f.kind != K::product && f.kind != K::quotient)
    return true;
  return std::any_of(f.args.begin(), f.args.end(),
                     [](const FormPtr& a) { return uses_vocabulary(*a); });
}

// Greedy: the invariant with the most terms whose every term occurs in the rest with one common
// ratio is taken out, until none is left. Exact cancellation of a whole invariant is required,
// so |x|^2|y|^2 - 1 is never read as |cross(x, y)|^2 + ... .
FormPtr Recogniser::polynomial(const ex& expanded) const {
  if (is_a<numeric>(expanded) || invariants_.empty()) return Form::make_poly(expanded);
  if (is_a<GiNaC::add>(expanded) && expanded.nops() > kMaxTerms) return Form::make_poly(expanded);
  TermMap rest = term_map(expanded);
  std::vector<std::pair<numeric, FormPtr>> taken;
  for (bool progress = true; progress && !rest.empty();) {
    progress = false;
    for (const auto& inv : invariants_) {
      const auto& m = inv.monomials;
      const auto first = rest.find(m.begin()->first);
      if (first == rest.end()) continue;
      const numeric ratio = first->second / m.begin()->second;
      const bool whole = std::all_of(m.begin(), m.end(), [&](const auto& t) {
        const auto it = rest.find(t.first);
        return it != rest.end() && it->second == ratio * t.second;
      });
      if (!whole) continue;
      for (const auto& t : m) rest.erase(t.first);
      taken.push_back({ratio, inv.form});
      progress = true;
      break;
    }
  }
  if (taken.empty()) return Form::make_poly(expanded);
  numeric constant = 0;
  if (auto it = rest.find(ex(1)); it != rest.end()) constant = it->second, rest.erase(it);
  // positive terms first, then the negative ones, the constant last in each: 1 - |n|^2, |q|^2 - 1
  std::vector<FormPtr> positive, negative;
  for (const auto& [c, f] : taken)
    (c.is_negative() ? negative : positive).push_back(times(Form::make_poly(c), f));
  if (!rest.empty()) {
    const ex r = rebuild(rest);
    const bool all_negative =
        std::all_of(rest.begin(), rest.end(), [](const auto& t) { return t.second.is_negative(); });
    (all_negative ? negative : positive).push_back(Form::make_poly(r));
  }
  if (!constant.is_zero())
    (constant.is_negative() ? negative : positive).push_back(Form::make_poly(constant));
  std::vector<FormPtr> terms = positive;
  terms.insert(terms.end(), negative.begin(), negative.end());
  return terms.size() == 1 ? terms[0] : Form::make(K::sum, terms);
}

FormPtr Recogniser::scalar(const ex& e) const {
  if (is_a<numeric>(e)) return Form::make_poly(e);
  FormPtr f;
  try {
    const ex nd = GiNaC::normal(e).numer_denom();
    const ex num = GiNaC::expand(nd.op(0)), den = GiNaC::expand(nd.op(1));
    if (den.is_equal(1)) {
      f = polynomial(num);
    } else {
      const FormPtr top = polynomial(num), bottom = polynomial(den);
      if (!uses_vocabulary(*top) && !uses_vocabulary(*bottom)) return Form::make_poly(e);
      f = Form::make(K::quotient, {top, bottom});
    }
  } catch (const std::exception&) {
    return Form::make_poly(e);
  }
  if (!uses_vocabulary(*f) || !form_equals(*f, core::Value::scalar(e), program_))
    return Form::make_poly(e);
  return f;
}

FormPtr Recogniser::scaled(const core::Value& v, const std::vector<FormPtr>& bases) const {
  for (const auto& b : bases) {
    core::Value bv;
    try {
      bv = evaluate_form(*b, program_);
    } catch (const std::exception&) {
      continue;
    }
    if (!(bv.type == v.type)) continue;
    std::size_t k = 0;
    while (k < bv.c.size() && GiNaC::normal(bv.c[k]).is_zero()) ++k;
    if (k == bv.c.size()) continue;
    const ex s = GiNaC::normal(v.c[k] / bv.c[k]);
    const FormPtr candidate = times(scalar(s), b);
    if (form_equals(*candidate, v, program_)) return candidate;
  }
  return nullptr;
}

FormPtr Recogniser::unverified_value(const core::Value& v) const {
  if (v.type.is_scalar()) {
    const FormPtr s = scalar(v.s());
    return uses_vocabulary(*s) ? s : nullptr;
  }
  if (all_zero(v)) return nullptr;
  std::vector<FormPtr> bases;
  auto names = [](const std::vector<std::string>& ns) {
    std::vector<FormPtr> out;
    for (const auto& n : ns) out.push_back(Form::make_name(n));
    return out;
  };
  const std::vector<FormPtr> vs = names(vectors_);
  std::vector<FormPtr> crosses;
  for (std::size_t i = 0; i < vs.size(); ++i)
    for (std::size_t j = i + 1; j < vs.size(); ++j)
      crosses.push_back(Form::make(K::cross, {vs[i], vs[j]}));
  if (v.type.is_square() && v.type.rows == 3) {
    bases.push_back(Form::make(K::identity, {}));
    for (const auto& x : vs) bases.push_back(Form::make(K::skew, {x}));
    for (const auto& x : vs) bases.push_back(Form::make(K::outer, {x}));
  } else if (v.type.is_vector()) {
    bases = vs;
    bases.insert(bases.end(), crosses.begin(), crosses.end());
  } else if (v.type.is_quaternion()) {
    bases = names(quaternions_);
    for (const auto& x : vs) bases.push_back(Form::make(K::pure, {x}));
    for (const auto& c : crosses) bases.push_back(Form::make(K::pure, {c}));
  }
  if (FormPtr f = scaled(v, bases)) return f;
  if (v.type.is_quaternion()) {  // (s, v) part by part
    const core::Value vec = core::Value::vector(v.c[1], v.c[2], v.c[3]);
    FormPtr s = scalar(v.c[0]), x = all_zero(vec) ? nullptr : unverified_value(vec);
    if (!uses_vocabulary(*s) && !x) return nullptr;
    if (!x) x = Form::make(K::vector, {scalar(v.c[1]), scalar(v.c[2]), scalar(v.c[3])});
    return Form::make(K::pair, {s, x});
  }
  return nullptr;
}

FormPtr Recogniser::value(const core::Value& v) const {
  FormPtr f;
  try {
    f = unverified_value(v);
  } catch (const std::exception&) {
    return nullptr;
  }
  if (f && form_equals(*f, v, program_)) return f;
  return nullptr;
}

const Recogniser& recogniser_for(const sema::Program& program) {
  if (!program.derived || program.derived_for != &program) {
    program.derived = std::make_shared<const Recogniser>(program);
    program.derived_for = &program;
  }
  return *static_cast<const Recogniser*>(program.derived.get());
}

}  // namespace dc::check
