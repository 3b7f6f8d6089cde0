#include "check/sampler.h"

#include <array>
#include <map>
#include <optional>

namespace dc::check {

namespace {

// Triples and quadruples with square sums: |x| and |q| stay rational at these points.
constexpr std::array<std::array<int, 3>, 6> kTriples = {
    {{1, 2, 2}, {2, 3, 6}, {1, 4, 8}, {4, 4, 7}, {2, 6, 9}, {6, 6, 7}}};
constexpr std::array<std::array<int, 4>, 5> kQuadruples = {
    {{1, 1, 1, 1}, {1, 2, 2, 4}, {2, 4, 5, 6}, {1, 1, 3, 5}, {2, 2, 4, 5}}};

void collect_angles(const GiNaC::ex& e, bool inside, std::set<GiNaC::ex, GiNaC::ex_is_less>& out) {
  if (is_a<GiNaC::symbol>(e)) {
    if (inside) out.insert(e);
    return;
  }
  bool trig = false;
  if (is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    trig = name == "sin" || name == "cos" || name == "tan";
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_angles(e.op(i), inside || trig, out);
}

}  // namespace

GiNaC::ex substitute(const GiNaC::ex& e, const ExactPoint& p) {
  GiNaC::exmap functions, symbols;
  for (const auto& [k, v] : p) (is_a<GiNaC::symbol>(k) ? symbols : functions)[k] = v;
  const GiNaC::ex first = functions.empty() ? e : e.subs(functions);
  return first.subs(symbols);
}

std::set<GiNaC::ex, GiNaC::ex_is_less> angle_symbols(const std::vector<GiNaC::ex>& exprs) {
  std::set<GiNaC::ex, GiNaC::ex_is_less> out;
  for (const auto& e : exprs) collect_angles(e, false, out);
  return out;
}

GiNaC::numeric Sampler::small_rational() {
  static constexpr std::array<int, 7> dens = {1, 1, 1, 2, 3, 4, 5};
  const int den = dens[below(dens.size())];
  const int num = int(below(9)) - 4;
  return GiNaC::numeric(num, den);
}

// The components of a vector inside an angle (cos|v|, from exp(pure(v))): a Pythagorean triple
// scaled to |v| = pi/k, so that the sines and cosines of |v| are exact too. Nothing for a plain
// real or the scalar part of a quaternion.
std::optional<GiNaC::ex> Sampler::angle_vector_component(const GiNaC::symbol& s,
                                                         AngleVectors& drawn) {
  const sema::SymbolInfo* info = program_.symbol_info(s);
  if (!info || info->group_kind == sema::SymbolInfo::Group::none) return std::nullopt;
  const bool quat = info->group_kind == sema::SymbolInfo::Group::quaternion;
  const unsigned idx = unsigned(std::stoul(info->name.substr(info->group.size())));
  if (quat && idx == 0) return std::nullopt;
  auto [it, fresh] = drawn.try_emplace(info->group);
  if (fresh) {
    auto t = kTriples[below(kTriples.size())];
    for (unsigned i = 3; i > 1; --i) std::swap(t[i - 1], t[below(i)]);
    static constexpr std::array<int, 4> kFractions = {1, 2, 3, 6};
    const int norm =
        int(GiNaC::sqrt(GiNaC::numeric(t[0] * t[0] + t[1] * t[1] + t[2] * t[2])).to_int());
    const GiNaC::numeric scale(1, norm * kFractions[below(kFractions.size())]);
    for (unsigned i = 0; i < 3; ++i)
      it->second[i] = GiNaC::numeric(below(2) ? t[i] : -t[i]) * scale;
  }
  return it->second[idx - 1] * GiNaC::Pi;
}

// An angle of the n-th point: a multiple of pi/6 or pi/4 (also their halves), whose sine and
// cosine GiNaC knows exactly.
GiNaC::ex Sampler::exact_angle(unsigned n) {
  static constexpr std::array<std::pair<int, int>, 10> kAngles = {
      {{1, 3}, {1, 2}, {2, 3}, {1, 4}, {1, 6}, {3, 4}, {5, 6}, {-1, 3}, {4, 3}, {-3, 4}}};
  const auto [num, den] = kAngles[(n + below(kAngles.size())) % kAngles.size()];
  return GiNaC::numeric(num, den) * GiNaC::Pi;
}

// Which tuple a symbol takes its value from, and where: vector and quaternion components by
// index; plain reals four at a time in declaration order (q0..q3 of a quaternion written
// (q0, [q1, q2, q3]) then get a rational norm too).
Sampler::TuplePlace Sampler::tuple_place(const GiNaC::symbol& s,
                                         const sema::SymbolInfo& info) const {
  if (info.group_kind != sema::SymbolInfo::Group::none) {
    const bool quat = info.group_kind == sema::SymbolInfo::Group::quaternion;
    const unsigned pos = unsigned(std::stoul(info.name.substr(info.group.size())));
    return {info.group, quat ? pos : pos - 1, quat};
  }
  unsigned idx = 0;
  for (const auto& other : program_.symbols) {
    if (other.symbol.is_equal(s)) break;
    if (other.group_kind == sema::SymbolInfo::Group::none) ++idx;
  }
  return {"#" + std::to_string(idx / 4), idx % 4, true};
}

// The value of a symbol at a point with rational norms: its place in a permuted, signed, scaled
// tuple whose squares sum to a square, drawn once per group.
GiNaC::numeric Sampler::pythagorean_value(const GiNaC::symbol& s, const sema::SymbolInfo& info,
                                          GroupValues& drawn) {
  const TuplePlace place = tuple_place(s, info);
  auto [it, fresh] = drawn.try_emplace(place.key);
  auto& vals = it->second;
  if (fresh) {
    std::array<int, 4> t{};
    if (place.quaternion) {
      t = kQuadruples[below(kQuadruples.size())];
    } else {
      const auto& tr = kTriples[below(kTriples.size())];
      t = {tr[0], tr[1], tr[2], 0};
    }
    const unsigned len = place.quaternion ? 4 : 3;
    for (unsigned i = len; i > 1; --i) std::swap(t[i - 1], t[below(i)]);
    const GiNaC::numeric scale(1, 1 + int(below(3)));
    for (unsigned i = 0; i < 4; ++i) vals[i] = GiNaC::numeric(below(2) ? t[i] : -t[i]) * scale;
  }
  return vals[place.position % 4];
}

ExactPoint Sampler::point(unsigned n, const std::vector<GiNaC::symbol>& symbols,
                          const std::set<GiNaC::ex, GiNaC::ex_is_less>& angles) {
  ExactPoint p;
  const bool pythagorean = n % 2 == 1;  // alternate: generic rationals, then rational norms
  GroupValues group_values;
  AngleVectors angle_vectors;
  for (const auto& s : symbols) {
    const bool angle = angles.count(s) > 0;
    if (angle && pythagorean)
      if (auto v = angle_vector_component(s, angle_vectors)) {
        p[s] = *v;
        continue;
      }
    const sema::SymbolInfo* info = program_.symbol_info(s);
    if (angle)
      p[s] = exact_angle(n);
    else if (pythagorean && info)
      p[s] = pythagorean_value(s, *info, group_values);
    else
      p[s] = n == 0 ? GiNaC::numeric(int(below(5)) - 2) : small_rational();
  }
  return p;
}

}  // namespace dc::check
