#include "numeric/spot_sampler.h"

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

namespace dc::numeric {

namespace {

using core::Op;

// An equation holds at a point when its sides agree to this, relative to max(1, |sides|).
constexpr double kEquation = 1e-10;
// Gauss-Newton stops when the residual is this small (relative), or after kNewtonSteps.
constexpr double kConverged = 1e-13;
constexpr int kNewtonSteps = 40;
// `e != 0` must hold by a margin: |e| >= 1e-3, the cross-check's margin for nonzero conditions.
constexpr double kNonzero = 1e-3;

int index_of(const std::vector<GiNaC::symbol>& v, const GiNaC::ex& s) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (GiNaC::ex(v[i]).is_equal(s)) return int(i);
  return -1;
}

// The components of x when x is a vector (or quaternion) of distinct plain symbols.
std::optional<std::vector<int>> symbol_components(const core::Term& x,
                                                  const std::vector<GiNaC::symbol>& symbols) {
  std::vector<const core::Term*> parts;
  if (x.op == Op::vector_lit) {
    for (const auto& a : x.args) parts.push_back(a.get());
  } else if (x.op == Op::pair && x.args[1]->op == Op::vector_lit) {
    parts.push_back(x.args[0].get());
    for (const auto& a : x.args[1]->args) parts.push_back(a.get());
  } else {
    return std::nullopt;
  }
  std::vector<int> out;
  for (const core::Term* p : parts) {
    if (p->op != Op::symbol) return std::nullopt;
    const int i = index_of(symbols, p->atom);
    for (const int j : out)
      if (j == i) return std::nullopt;
    out.push_back(i);
  }
  return out;
}

// The value of a term without symbols, or nullopt.
std::optional<double> constant_value(const core::Term& t) {
  if (!core::symbols_of(t).empty()) return std::nullopt;
  const auto tape = Tape::compile({&t});
  if (!tape || tape->outputs()[0].shape != Shape::scalar) return std::nullopt;
  TapeRunner r(*tape, 1);
  r.run(1);
  return r.component(0, 0, 0);
}

bool disjoint(const std::vector<int>& a, const std::vector<int>& b) {
  for (const int i : a)
    for (const int j : b)
      if (i == j) return false;
  return true;
}

}  // namespace

SpotSampler::SpotSampler(std::vector<GiNaC::symbol> symbols,
                         const std::vector<SpotCondition>& conditions, std::uint64_t seed)
    : symbols_(std::move(symbols)), rng_(seed) {
  std::vector<const core::Term*> sides;
  for (const auto& c : conditions) {
    for (const core::Term* t : {c.lhs.get(), c.rhs.get()}) {
      if (!Tape::compile({t}))
        throw std::invalid_argument("assumption '" + c.name + "' cannot be evaluated numerically");
      for (const auto& s : core::symbols_of(*t))
        if (index_of(symbols_, s) < 0) symbols_.push_back(s);
      sides.push_back(t);
    }
    rels_.push_back(c.rel);
  }
  if (conditions.empty()) return;
  tape_ = Tape::compile(sides);
  for (const auto& s : tape_->inputs()) tape_input_.push_back(index_of(symbols_, s));
  std::vector<int> locked;
  for (std::size_t i = 0; i < conditions.size(); ++i)
    if (conditions[i].rel == SpotCondition::Rel::eq && !construct(conditions[i], locked))
      solved_.push_back(int(i));
  for (const int i : solved_)
    for (const core::Term* t :
         {conditions[std::size_t(i)].lhs.get(), conditions[std::size_t(i)].rhs.get()})
      for (const auto& s : core::symbols_of(*t)) {
        const int k = index_of(symbols_, s);
        bool skip = false;
        for (const int j : locked) skip = skip || j == k;
        for (const int j : newton_vars_) skip = skip || j == k;
        if (!skip) newton_vars_.push_back(k);
      }
  check_.emplace(*tape_, 1);
  if (!newton_vars_.empty()) jacobian_.emplace(*tape_, unsigned(2 * newton_vars_.size() + 1));
  spheres_only_ = only_squared_spheres(conditions);
}

// Every condition is |x|^2 = r (or dot(x, x) = r) that place_sphere constructs: each point it
// places is on the spheres to a few units in the last place, far inside the test's 1e-10, and a
// side |x|^2 has nothing the domain test could flag (no division, no root), so admissible()
// would accept every point: it is not run (it was a seventh of a spot step of the axis-angle
// claim). The constant sides are tested once here, at any point: their value and the domain
// test of their divisions do not depend on it.
bool SpotSampler::only_squared_spheres(const std::vector<SpotCondition>& conditions) {
  if (!solved_.empty() || !orthogonal_.empty() || spheres_.size() != conditions.size())
    return false;
  for (const auto& c : conditions) {
    const core::Term* f = constant_value(*c.rhs) ? c.lhs.get() : c.rhs.get();
    const bool square =
        f->op == Op::norm2 || (f->op == Op::dot && f->args[0].get() == f->args[1].get());
    if (!square) return false;
  }
  for (const auto& s : spheres_)
    if (!(s.radius < 1e100)) return false;  // |x|^2 would overflow: let the test refuse it
  std::vector<double> x(symbols_.size(), 0.0);
  load(*check_, x, 0);
  check_->run(1);
  return !check_->outside(0);
}

// An equation of a shape with a direct construction: a sphere, or orthogonality. The symbols
// it places are locked: a later construction may not move them.
bool SpotSampler::construct(const SpotCondition& c, std::vector<int>& locked) {
  for (const auto& [f, k] :
       {std::pair{c.lhs.get(), c.rhs.get()}, std::pair{c.rhs.get(), c.lhs.get()}}) {
    const auto value = constant_value(*k);
    if (!value) continue;
    // |x|^2 = r, dot(x, x) = r, |x| = r: a sphere
    const bool square =
        f->op == Op::norm2 || (f->op == Op::dot && f->args[0].get() == f->args[1].get());
    if ((square || f->op == Op::norm) && *value > 0 && std::isfinite(*value)) {
      const auto vars = symbol_components(*f->args[0], symbols_);
      if (vars && disjoint(*vars, locked)) {
        spheres_.push_back({*vars, square ? std::sqrt(*value) : *value});
        locked.insert(locked.end(), vars->begin(), vars->end());
        return true;
      }
    }
    // dot(x, y) = 0 for vectors of distinct symbols: y orthogonal to x
    if (f->op == Op::dot && *value == 0) {
      const auto a = symbol_components(*f->args[0], symbols_),
                 b = symbol_components(*f->args[1], symbols_);
      if (a && b && disjoint(*a, *b)) {
        orthogonal_.push_back({*a, *b});
        locked.insert(locked.end(), a->begin(), a->end());
        locked.insert(locked.end(), b->begin(), b->end());
        return true;
      }
    }
  }
  return false;
}

bool SpotSampler::next(std::vector<double>& x) {
  x.resize(symbols_.size());
  for (auto& v : x) v = uniform() * 4 - 2;  // [-2, 2), as the cross-check's free draw
  for (const auto& s : spheres_) place_sphere(s, x);
  for (const auto& o : orthogonal_)
    if (!orthogonalise(o, x)) return false;
  if (!solved_.empty() && !newton(x)) return false;
  return !tape_ || spheres_only_ || admissible(x);
}

// A uniform direction, scaled to the radius: Marsaglia's constructions from points of the unit
// disk for 3 and 4 components (two uniforms per disk point, 79 % of them kept), a point of the
// unit ball by rejection otherwise.
void SpotSampler::place_sphere(const Sphere& s, std::vector<double>& x) {
  auto disk = [&](double& u, double& v) {
    double d;
    do {
      u = uniform() * 2 - 1, v = uniform() * 2 - 1, d = u * u + v * v;
    } while (d >= 1 || d == 0);
    return d;
  };
  auto set = [&](std::size_t i, double value) { x[std::size_t(s.vars[i])] = value * s.radius; };
  if (s.vars.size() == 3) {
    double u, v;
    const double d = disk(u, v), k = 2 * std::sqrt(1 - d);
    set(0, u * k), set(1, v * k), set(2, 1 - 2 * d);
    return;
  }
  if (s.vars.size() == 4) {
    double u1, v1, u2, v2;
    const double d1 = disk(u1, v1), d2 = disk(u2, v2), k = std::sqrt((1 - d1) / d2);
    set(0, u1), set(1, v1), set(2, u2 * k), set(3, v2 * k);
    return;
  }
  std::vector<double> u(s.vars.size());
  double n2 = 0;
  do {
    n2 = 0;
    for (auto& c : u) c = uniform() * 2 - 1, n2 += c * c;
  } while (n2 > 1 || n2 < 1e-4);
  for (std::size_t i = 0; i < u.size(); ++i) set(i, u[i] / std::sqrt(n2));
}

// y -= (x.y / x.x) x, keeping |y| where y is on a sphere.
bool SpotSampler::orthogonalise(const Orthogonal& o, std::vector<double>& x) {
  auto at = [&](const std::vector<int>& v, std::size_t i) -> double& {
    return x[std::size_t(v[i])];
  };
  double ab = 0, aa = 0, bb = 0;
  for (std::size_t i = 0; i < o.a.size(); ++i)
    ab += at(o.a, i) * at(o.b, i), aa += at(o.a, i) * at(o.a, i), bb += at(o.b, i) * at(o.b, i);
  if (aa < 1e-6) return false;
  const double radius = std::sqrt(bb);
  double nb = 0;
  for (std::size_t i = 0; i < o.a.size(); ++i)
    at(o.b, i) -= ab / aa * at(o.a, i), nb += at(o.b, i) * at(o.b, i);
  if (nb < 1e-6) return false;
  for (const auto& s : spheres_)
    if (s.vars == o.b)
      for (std::size_t i = 0; i < o.b.size(); ++i) at(o.b, i) *= radius / std::sqrt(nb);
  return true;
}

void SpotSampler::load(TapeRunner& r, const std::vector<double>& x, unsigned lane) {
  for (std::size_t k = 0; k < tape_input_.size(); ++k)
    r.input(k)[lane] = x[std::size_t(tape_input_[k])];
}

// Gauss-Newton on the remaining equations over their free symbols, with central differences:
// lane 0 is the point, lanes 2j+1 and 2j+2 the point moved along symbol j.
bool SpotSampler::newton(std::vector<double>& x) {
  const std::size_t n = newton_vars_.size();
  if (n == 0) return true;  // nothing to move: admissible() decides
  TapeRunner& r = *jacobian_;
  for (int step = 0; step < kNewtonSteps; ++step) {
    std::vector<double> h(n);
    for (unsigned lane = 0; lane < 2 * n + 1; ++lane) load(r, x, lane);
    for (std::size_t j = 0; j < n; ++j) {
      const auto k = std::size_t(newton_vars_[j]);
      h[j] = 1e-7 * std::max(1.0, std::fabs(x[k]));
      for (std::size_t t = 0; t < tape_input_.size(); ++t)
        if (std::size_t(tape_input_[t]) == k)
          r.input(t)[2 * j + 1] += h[j], r.input(t)[2 * j + 2] -= h[j];
    }
    r.run(unsigned(2 * n + 1));
    std::vector<double> g, rows;
    double worst = 0;
    for (const int i : solved_) {
      const unsigned comps = Tape::components(tape_->outputs()[std::size_t(2 * i)].shape);
      for (unsigned c = 0; c < comps; ++c) {
        const double l = r.component(std::size_t(2 * i), c, 0),
                     rr = r.component(std::size_t(2 * i + 1), c, 0);
        g.push_back(l - rr);
        worst = std::max(worst, std::fabs(l - rr) / std::max({1.0, std::fabs(l), std::fabs(rr)}));
        for (std::size_t j = 0; j < n; ++j) {
          const auto d = [&](unsigned lane) {
            return r.component(std::size_t(2 * i), c, lane) -
                   r.component(std::size_t(2 * i + 1), c, lane);
          };
          rows.push_back((d(unsigned(2 * j + 1)) - d(unsigned(2 * j + 2))) / (2 * h[j]));
        }
      }
    }
    if (!std::isfinite(worst)) return false;
    if (worst <= kConverged) return true;
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        J(rows.data(), Eigen::Index(g.size()), Eigen::Index(n));
    const Eigen::VectorXd dx = J.completeOrthogonalDecomposition().solve(
        -Eigen::Map<const Eigen::VectorXd>(g.data(), Eigen::Index(g.size())));
    if (!dx.allFinite()) return false;
    for (std::size_t j = 0; j < n; ++j) x[std::size_t(newton_vars_[j])] += dx[Eigen::Index(j)];
  }
  return false;
}

// Every condition holds at the point, inside the domain of its terms.
bool SpotSampler::admissible(const std::vector<double>& x) {
  TapeRunner& r = *check_;
  load(r, x, 0);
  r.run(1);
  if (r.outside(0)) return false;
  for (std::size_t i = 0; i < rels_.size(); ++i) {
    const unsigned comps = Tape::components(tape_->outputs()[2 * i].shape);
    for (unsigned c = 0; c < comps; ++c) {
      const double l = r.component(2 * i, c, 0), rr = r.component(2 * i + 1, c, 0), d = l - rr;
      if (!std::isfinite(d)) return false;
      switch (rels_[i]) {
        case SpotCondition::Rel::eq:
          if (std::fabs(d) > kEquation * std::max({1.0, std::fabs(l), std::fabs(rr)})) return false;
          break;
        case SpotCondition::Rel::ne:
          if (std::fabs(d) < kNonzero) return false;
          break;
        case SpotCondition::Rel::gt:
          if (!(d > 0)) return false;
          break;
        case SpotCondition::Rel::ge:
          if (!(d >= 0)) return false;
          break;
      }
    }
  }
  return true;
}

}  // namespace dc::numeric
