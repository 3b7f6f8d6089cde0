#include "check/constrained_sampler.h"

#include <algorithm>
#include <map>

#include "check/certified_sign.h"
#include "check/exact_zero.h"
#include "check/premise_shape.h"
#include "search/sum_of_squares.h"

namespace dc::check {

namespace {

using core::ByName;
using GiNaC::ex;
using GiNaC::numeric;

void symbols_in(const ex& e, SymbolSet& out) {
  if (is_a<GiNaC::symbol>(e)) out.insert(e);
  for (size_t i = 0; i < e.nops(); ++i) symbols_in(e.op(i), out);
}

std::optional<numeric> as_rational(const ex& e) {
  const ex v = GiNaC::normal(GiNaC::expand(e));
  if (!is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_rational()) return std::nullopt;
  return GiNaC::ex_to<numeric>(v);
}

std::optional<numeric> rational_sqrt(const numeric& r) {
  if (r.is_negative()) return std::nullopt;
  const ex s = GiNaC::sqrt(ex(r));
  if (is_a<numeric>(s) && GiNaC::ex_to<numeric>(s).is_rational()) return GiNaC::ex_to<numeric>(s);
  return std::nullopt;
}

// numerator of g as an expanded polynomial-like expression
ex numerator(const ex& g) { return GiNaC::expand(GiNaC::numer(GiNaC::normal(g))); }

// sum a*v_i^2 - r over distinct symbols v_i: returns the symbols and r/a (n: a numerator)
bool sphere(const ex& n, std::vector<ex>& vars, numeric& radius2) {
  if (!is_a<GiNaC::add>(n)) return false;
  std::optional<numeric> a;
  numeric constant = 0;
  for (size_t i = 0; i < n.nops(); ++i) {
    const ex t = n.op(i);
    if (is_a<numeric>(t)) {
      constant += GiNaC::ex_to<numeric>(t);
      continue;
    }
    numeric c = 1;
    ex rest = t;
    if (is_a<GiNaC::mul>(t) && t.nops() == 2 && is_a<numeric>(t.op(1)))
      c = GiNaC::ex_to<numeric>(t.op(1)), rest = t.op(0);
    if (!is_a<GiNaC::power>(rest) || !is_a<GiNaC::symbol>(rest.op(0)) ||
        !rest.op(1).is_equal(ex(2)))
      return false;
    if (a && !(*a == c)) return false;
    a = c;
    vars.push_back(rest.op(0));
  }
  if (!a || vars.empty()) return false;
  std::sort(vars.begin(), vars.end(), ByName());  // the order of GiNaC's sum is not reproducible
  radius2 = -constant / *a;
  return radius2.is_positive();
}

// sum a_i b_i with a and b disjoint symbol triples: returns the pair (n: a numerator)
bool bilinear_dot(const ex& n, std::vector<ex>& a, std::vector<ex>& b) {
  if (!is_a<GiNaC::add>(n) || n.nops() != 3) return false;
  for (size_t i = 0; i < 3; ++i) {
    const ex t = n.op(i);
    if (!is_a<GiNaC::mul>(t) || t.nops() != 2 || !is_a<GiNaC::symbol>(t.op(0)) ||
        !is_a<GiNaC::symbol>(t.op(1)))
      return false;
    // x1*z1 or z1*x1: GiNaC's order of the factors is not reproducible, names are
    const bool swap = ByName()(t.op(1), t.op(0));
    a.push_back(swap ? t.op(1) : t.op(0));
    b.push_back(swap ? t.op(0) : t.op(1));
  }
  // and the terms by the first triple's names, so that a[i] and b[i] stay paired
  std::vector<std::size_t> idx{0, 1, 2};
  std::sort(idx.begin(), idx.end(),
            [&](std::size_t i, std::size_t j) { return ByName()(a[i], a[j]); });
  std::vector<ex> a2, b2;
  for (const auto i : idx) a2.push_back(a[i]), b2.push_back(b[i]);
  a = std::move(a2);
  b = std::move(b2);
  return true;
}

}  // namespace

bool is_zero_at(const ex& e, const ExactPoint& at, bool& exact) {
  // zero, or not known to be nonzero: either way the point is not evidence of a difference
  const SignAnswer s = sign_at(e, at);
  exact = exact && s.exact;
  return s.sign == Sign::zero || s.sign == Sign::undecided;
}

std::vector<Condition> conditions_of(const std::vector<std::pair<std::vector<ex>, int>>& sides) {
  std::vector<Condition> out;
  for (const auto& [diffs, kind] : sides)
    for (const auto& d : diffs) out.push_back({Condition::Kind(kind), d});
  return out;
}

ConstrainedSampler::ConstrainedSampler(const sema::Program& program, std::uint64_t seed,
                                       std::vector<Condition> conditions)
    : program_(program), base_(program, seed), rng_(seed ^ 0x5bd1e995u) {
  // shapes are matched on the solving form, so that |x| = 1 ranks and is solved as norm2(x) = 1
  for (auto& c : conditions) {
    if (c.kind != Condition::Kind::zero) {
      conditions_.push_back(read_shapes(c, c.e));
      continue;
    }
    // a sum of squares that vanishes, norm2(a - b) = 0: each base does, and each is solved
    const ex form = solving_form(c.e);
    const auto squares = search::sum_of_squares(numerator(form), 40);
    if (!squares) conditions_.push_back(read_shapes(c, form));
    for (std::size_t i = 0; squares && i < squares->size(); ++i)
      conditions_.push_back(read_shapes(c, (*squares)[i].base));
  }
  // spheres first, then orthogonality, then the rest: a condition solved for one symbol locks
  // the others it mentions, so the most constraining shapes must be placed before
  auto rank = [](const Placed& p) {
    if (p.c.kind != Condition::Kind::zero) return 3;
    if (p.sphere) return 0;
    if (p.dot) return 1;
    return 2;
  };
  std::stable_sort(conditions_.begin(), conditions_.end(),
                   [&](const Placed& x, const Placed& y) { return rank(x) < rank(y); });
}

ConstrainedSampler::Placed ConstrainedSampler::read_shapes(const Condition& c, const ex& solve) {
  Placed p{c, solve, {}, {}, {}, {}, {}};
  SymbolSet s;
  symbols_in(c.e, s);
  p.condition_symbols.assign(s.begin(), s.end());
  if (c.kind != Condition::Kind::zero) return p;
  s.clear();
  symbols_in(solve, s);
  p.symbols.assign(s.begin(), s.end());
  p.numer = numerator(solve);
  Sphere sp;
  if (sphere(p.numer, sp.vars, sp.r2)) p.sphere = std::move(sp);
  Dot d;
  if (bilinear_dot(p.numer, d.a, d.b)) p.dot = std::move(d);
  return p;
}

numeric ConstrainedSampler::small_rational() {
  static constexpr int dens[] = {1, 2, 3, 4, 5};
  return numeric(int(rng_() % 9) - 4, dens[rng_() % 5]);
}

// Vectors under unit-length and orthogonality conditions: columns of R(q) for a random
// rational q, which are rational and orthonormal; scaled where a sphere has another radius.
void ConstrainedSampler::frame(ExactPoint& p, SymbolSet& locked) {
  std::vector<std::vector<ex>> groups;
  std::map<std::string, numeric> radius;  // by the first symbol's name
  auto group_index = [&](const std::vector<ex>& g) -> int {
    for (size_t i = 0; i < groups.size(); ++i) {
      SymbolSet a(groups[i].begin(), groups[i].end()), b(g.begin(), g.end());
      if (a == b) return int(i);
    }
    return -1;
  };
  bool any_orthogonal = false;
  for (const auto& placed : conditions_) {
    if (placed.c.kind != Condition::Kind::zero) continue;
    if (placed.sphere && placed.sphere->vars.size() == 3) {
      const auto& vars = placed.sphere->vars;
      if (group_index(vars) < 0) groups.push_back(vars);
      radius[GiNaC::ex_to<GiNaC::symbol>(groups[size_t(group_index(vars))][0]).get_name()] =
          placed.sphere->r2;
    } else if (placed.dot) {
      any_orthogonal = true;
      if (group_index(placed.dot->a) < 0) groups.push_back(placed.dot->a);
      if (group_index(placed.dot->b) < 0) groups.push_back(placed.dot->b);
    }
  }
  if (!any_orthogonal || groups.size() > 3) return;
  // a rational rotation: q with small integer components, R = M / |q|^2
  numeric q[4];
  for (auto& x : q) x = numeric(int(rng_() % 7) - 3);
  if ((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).is_zero()) q[0] = 1;
  const numeric w = q[0], x = q[1], y = q[2], z = q[3], n2 = w * w + x * x + y * y + z * z;
  const numeric R[3][3] = {
      {w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
      {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
      {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    // the group's components are matched to x1, x2, x3 by name order
    std::vector<ex> g = groups[gi];
    std::sort(g.begin(), g.end(), [](const ex& l, const ex& r) {
      return GiNaC::ex_to<GiNaC::symbol>(l).get_name() < GiNaC::ex_to<GiNaC::symbol>(r).get_name();
    });
    numeric scale = 1;
    if (auto it = radius.find(GiNaC::ex_to<GiNaC::symbol>(groups[gi][0]).get_name());
        it != radius.end()) {
      const auto s = rational_sqrt(it->second);
      if (!s) return;
      scale = *s;
    } else {
      scale = numeric(1 + int(rng_() % 3));
    }
    for (size_t k = 0; k < 3; ++k) {
      p[g[k]] = scale * R[k][gi] / n2;
      locked.insert(g[k]);
    }
  }
}

bool ConstrainedSampler::solve(const Placed& g, ExactPoint& p, SymbolSet& locked) {
  // GiNaC's degree() and coeff() throw on non-polynomial shapes (a root of the symbol, say):
  // such a condition is simply not solved here, and the attempt moves on
  try {
    return solve_shapes(g, p, locked);
  } catch (const std::exception&) {
    return false;
  }
}

bool ConstrainedSampler::solve_shapes(const Placed& g, ExactPoint& p, SymbolSet& locked) {
  bool exact = true;
  auto lock = [&] { locked.insert(g.symbols.begin(), g.symbols.end()); };
  if (is_zero_at(g.solve, p, exact) && exact) return lock(), true;
  std::vector<ex> free;
  for (const auto& s : g.symbols)
    if (!locked.count(s)) free.push_back(s);
  if (free.empty()) return false;
  if (solve_sphere(g, p, locked)) return true;
  if (solve_trigonometric(g.solve, free, p)) return lock(), true;
  if (solve_polynomial(g, free, p)) return lock(), true;
  return false;
}

// A sphere in free symbols: a stereographic rational point,
// (2a_1, ..., 2a_{m-1}, 1 - sum a^2) / (1 + sum a^2), scaled to the radius.
bool ConstrainedSampler::solve_sphere(const Placed& g, ExactPoint& p, SymbolSet& locked) {
  if (!g.sphere) return false;
  const std::vector<ex>& vars = g.sphere->vars;
  const numeric& r2 = g.sphere->r2;
  for (const auto& v : vars)
    if (locked.count(v)) return false;
  const auto r = rational_sqrt(r2);
  if (!r) return false;
  std::vector<numeric> a(vars.size() - 1);
  numeric s2 = 0;
  for (auto& ai : a) ai = small_rational(), s2 += ai * ai;
  std::vector<numeric> pt;
  for (const auto& ai : a) pt.push_back(2 * ai / (1 + s2));
  pt.push_back((1 - s2) / (1 + s2));
  if (vars.size() == 1 && rng_() % 2) pt[0] = -pt[0];  // t^2 = r^2 (from |t| = r): both signs
  for (size_t i = pt.size(); i > 1; --i) std::swap(pt[i - 1], pt[rng_() % i]);
  for (size_t i = 0; i < vars.size(); ++i) {
    p[vars[i]] = *r * pt[i];
    locked.insert(vars[i]);
  }
  return true;
}

// cos(k a) - r or sin(k a) - r with a free angle a.
bool ConstrainedSampler::solve_trigonometric(const ex& g, const std::vector<ex>& free,
                                             ExactPoint& p) {
  const ex n = GiNaC::expand(g);
  for (const auto& v : free) {
    GiNaC::exset found;
    if (!n.find(GiNaC::cos(GiNaC::wild()), found) && !n.find(GiNaC::sin(GiNaC::wild()), found))
      break;
    for (const auto& f : found)
      if (solve_angle(n, f, v, p)) return true;
  }
  return false;
}

// n linear in the function f = cos(k v) or sin(k v): v at an exact angle where f takes the
// value n = 0 asks for, with the exact cosine and sine of k v as substitutions of their own
// (GiNaC would evaluate sin(acos(r)) in floating point).
bool ConstrainedSampler::solve_angle(const ex& n, const ex& f, const ex& v, ExactPoint& p) {
  if (!f.op(0).has(v)) return false;
  const ex k = GiNaC::expand(f.op(0) / v);
  if (!is_a<numeric>(k)) return false;
  const GiNaC::symbol tmp("%trig");
  const ex h = GiNaC::expand(n.subs(f == tmp));
  if (h.has(v) || !h.is_polynomial(tmp) || h.degree(tmp) != 1) return false;
  ExactPoint others = p;
  others.erase(v);
  const auto r = as_rational(-substitute(h.coeff(tmp, 0) / h.coeff(tmp, 1), others));
  if (!r || GiNaC::abs(*r) > 1) return false;
  const bool is_cos = GiNaC::ex_to<GiNaC::function>(f).get_name() == "cos";
  // either branch: an angle in [0, pi] or in [-pi, 0] (resp. [-pi/2, pi/2] or beyond), so that
  // a claim that needs a sign condition such as sin(a) >= 0 meets both signs
  const bool other_branch = rng_() % 2;
  const ex base = is_cos ? GiNaC::acos(ex(*r)) : GiNaC::asin(ex(*r));
  p[v] = (other_branch ? (is_cos ? -base : GiNaC::Pi - base) : base) / k;
  const ex other = GiNaC::sqrt(ex(1 - *r * *r));
  const ex sign = other_branch ? -1 : 1;
  const ex kv = GiNaC::expand(k * v);
  p[GiNaC::cos(kv)] = is_cos ? ex(*r) : sign * other;
  p[GiNaC::sin(kv)] = is_cos ? sign * other : ex(*r);
  return true;
}

// Linear or quadratic in one free symbol (with a square discriminant).
bool ConstrainedSampler::solve_polynomial(const Placed& g, const std::vector<ex>& free,
                                          ExactPoint& p) {
  const ex& num = g.numer;
  for (const auto& v : free) {
    if (!num.is_polynomial(v))
      continue;  // a root of v (|x| = 1 not rewritten): degree() would throw
    const int deg = num.degree(v);
    if (deg < 1 || deg > 2) continue;
    ExactPoint others = p;
    others.erase(v);
    const ex poly = GiNaC::expand(substitute(num, others));
    if (deg == 1) {
      // the solution may be irrational (cos(pi/4) in the coefficients): any exact real number
      const ex a1 = GiNaC::normal(poly.coeff(v, 1)), b1 = GiNaC::normal(poly.coeff(v, 0));
      const ex f = GiNaC::evalf(a1);
      if (!is_a<numeric>(f) || !GiNaC::ex_to<numeric>(f).is_real() ||
          GiNaC::ex_to<numeric>(f).is_zero())
        continue;
      if (!is_a<numeric>(GiNaC::evalf(b1))) continue;
      p[v] = GiNaC::normal(-b1 / a1);
      return true;
    }
    const auto a = as_rational(poly.coeff(v, deg)), b = as_rational(poly.coeff(v, deg - 1));
    const auto c = as_rational(poly.coeff(v, 0));
    if (!a || !b || !c || a->is_zero()) continue;
    const auto root = rational_sqrt(*b * *b - 4 * *a * *c);
    if (!root) continue;
    p[v] = (-*b + (rng_() % 2 ? *root : -*root)) / (2 * *a);
    return true;
  }
  return false;
}

std::optional<ExactPoint> ConstrainedSampler::point(unsigned n,
                                                    const std::vector<GiNaC::symbol>& symbols,
                                                    const std::set<ex, GiNaC::ex_is_less>& angles) {
  std::vector<GiNaC::symbol> all = symbols;
  SymbolSet have(symbols.begin(), symbols.end());
  for (const auto& placed : conditions_)
    for (const auto& x : placed.condition_symbols)
      if (have.insert(x).second) all.push_back(GiNaC::ex_to<GiNaC::symbol>(x));
  const ExactPoint base = base_.point(n, all, angles);
  if (auto p = place(base, {})) return p;
  // none: again with one declared vector or quaternion at 0, where f g = f h holds (solving
  // for one symbol at a time never lands there); afterwards the random draws go on as they
  // would have without these tries, so that later attempts stay what they were
  const auto after = rng_;
  std::optional<ExactPoint> found;
  for (const auto& group : groups_among(all)) {
    if ((found = place(base, group))) break;
  }
  if (!found) found = place_identified(base);
  rng_ = after;
  return found;
}

std::optional<ExactPoint> ConstrainedSampler::place(ExactPoint p,
                                                    const std::vector<GiNaC::symbol>& zero) {
  SymbolSet locked;
  for (const auto& z : zero) {
    p[z] = 0;
    locked.insert(z);
  }
  return place_locked(std::move(p), std::move(locked));
}

// f g = f h (or g f = h f, x y = x z) with f != 0: solving one symbol at a time solves the
// first component for one symbol and locks the rest, so the other components never hold (the
// cross-check of the cancellation laws made all its 960 attempts in vain). At h = g every
// component holds at once, whatever f is.
std::optional<ExactPoint> ConstrainedSampler::place_identified(const ExactPoint& base) {
  for (const auto& [from, to] : identifications()) {
    ExactPoint p = base;
    SymbolSet locked;
    for (std::size_t k = 0; k < to.size(); ++k) {
      const auto it = p.find(from[k]);
      if (it == p.end()) break;
      p[to[k]] = it->second;
      locked.insert(from[k]), locked.insert(to[k]);
    }
    if (locked.size() != 2 * to.size()) continue;
    if (auto placed = place_locked(std::move(p), std::move(locked))) return placed;
  }
  return std::nullopt;
}

std::optional<ExactPoint> ConstrainedSampler::place_locked(ExactPoint p, SymbolSet locked) {
  frame(p, locked);
  for (const auto& placed : conditions_)
    if (placed.c.kind == Condition::Kind::zero && !solve(placed, p, locked)) return std::nullopt;
  if (!satisfies(p)) return std::nullopt;
  return p;
}

// The declared reals, vectors and quaternions all of whose components the equations mention, by
// kind and name (a reproducible order), as lists of components in the order of declaration.
std::vector<std::pair<int, std::vector<GiNaC::symbol>>> ConstrainedSampler::units_of_equations()
    const {
  SymbolSet mentioned;
  for (const auto& placed : conditions_)
    if (placed.c.kind == Condition::Kind::zero)
      mentioned.insert(placed.condition_symbols.begin(), placed.condition_symbols.end());
  std::map<std::pair<int, std::string>, std::vector<GiNaC::symbol>> units;
  std::map<std::pair<int, std::string>, bool> whole;
  for (const auto& info : program_.symbols) {
    const std::pair<int, std::string> key{int(info.group_kind),
                                          info.group.empty() ? info.name : info.group};
    units[key].push_back(info.symbol);
    whole.try_emplace(key, true);
    if (!mentioned.count(info.symbol)) whole[key] = false;
  }
  std::vector<std::pair<int, std::vector<GiNaC::symbol>>> out;
  for (auto& [key, members] : units)
    if (whole[key]) out.emplace_back(key.first, std::move(members));
  return out;
}

// Pairs of units of one kind and size (`to` the later by name) such that an equation mentioning
// both is an identity once `to` takes `from`'s values: read off the equations, not the point,
// so once per sampler, and only when an attempt needs it.
const std::vector<ConstrainedSampler::Identification>& ConstrainedSampler::identifications() {
  if (identifications_) return *identifications_;
  identifications_.emplace();
  const auto units = units_of_equations();
  auto mentions = [](const Placed& c, const std::vector<GiNaC::symbol>& u) {
    for (const auto& s : c.condition_symbols)
      for (const auto& x : u)
        if (s.is_equal(x)) return true;
    return false;
  };
  for (std::size_t i = 0; i < units.size(); ++i)
    for (std::size_t j = i + 1; j < units.size(); ++j) {
      const auto &from = units[i].second, &to = units[j].second;
      if (units[i].first != units[j].first || from.size() != to.size()) continue;
      GiNaC::exmap same;
      for (std::size_t k = 0; k < to.size(); ++k) same[to[k]] = from[k];
      for (const auto& c : conditions_) {
        if (c.c.kind != Condition::Kind::zero || !mentions(c, from) || !mentions(c, to)) continue;
        if (GiNaC::expand(c.numer.subs(same)).is_zero()) {
          identifications_->push_back({from, to});
          break;
        }
      }
    }
  return *identifications_;
}

// the components of each declared vector and quaternion among the symbols, by the group's name
std::vector<std::vector<GiNaC::symbol>> ConstrainedSampler::groups_among(
    const std::vector<GiNaC::symbol>& symbols) const {
  std::map<std::string, std::vector<GiNaC::symbol>> groups;
  for (const auto& info : program_.symbols) {
    if (info.group_kind == sema::SymbolInfo::Group::none) continue;
    for (const auto& s : symbols)
      if (s.is_equal(info.symbol)) groups[info.group].push_back(s);
  }
  std::vector<std::vector<GiNaC::symbol>> out;
  for (auto& [name, members] : groups) out.push_back(std::move(members));
  return out;
}

bool ConstrainedSampler::satisfies(const ExactPoint& p) const {
  // exactly, or certified by balls that exclude 0 (certified_sign.h): a point that satisfies
  // a premise only up to rounding (5e-16 below its bound) is not a point of the premise
  for (const auto& placed : conditions_) {
    const Condition& c = placed.c;
    const SignAnswer s = sign_at(c.e, p);
    bool ok = false;
    switch (c.kind) {
      case Condition::Kind::zero: ok = s.sign == Sign::zero && s.exact; break;
      case Condition::Kind::nonzero:
        ok = s.sign == Sign::negative || s.sign == Sign::positive || s.sign == Sign::nonzero;
        break;
      case Condition::Kind::positive: ok = s.sign == Sign::positive; break;
      case Condition::Kind::nonnegative:
        ok = s.sign == Sign::zero || s.sign == Sign::positive;
        break;
    }
    if (!ok) return false;
  }
  return true;
}

}  // namespace dc::check
