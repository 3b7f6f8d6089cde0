// Numeric spot checks (numeric/spot.h) and their admissible points (numeric/spot_sampler.h):
// the points satisfy the assumptions, a step true only under them passes only with them, the
// tape and the tree walk see the same differences at the same points, and a seed fixes it all.
#include <catch2/catch.hpp>

#include <sys/resource.h>

#include <chrono>
#include <cmath>

#include "diag/diagnostic.h"
#include "numeric/spot.h"
#include "sema/elaborate.h"
#include "syntax/parser.h"

using namespace dc;

namespace {

// A source's first block: its step and its assumptions as spot conditions.
struct Block {
  std::unique_ptr<diag::SourceFile> src;
  syntax::File ast;
  sema::Program prog;
  std::vector<numeric::SpotCondition> conditions;

  explicit Block(const std::string& text)
      : src(std::make_unique<diag::SourceFile>("t.deriv", text)) {
    diag::Sink sink;
    ast = syntax::parse(*src, sink);
    prog = sema::elaborate(ast, *src, sink);
    REQUIRE_FALSE(sink.has_errors());
    using R = numeric::SpotCondition::Rel;
    using K = syntax::Relation::Kind;
    for (const auto& a : prog.blocks.at(0).assumptions)
      conditions.push_back({a.relation == K::eq   ? R::eq
                            : a.relation == K::ge ? R::ge
                                                  : R::ne,
                            a.lhs, a.rhs, a.name});
  }
  const sema::CheckedStep& step() const { return prog.blocks.at(0).steps.at(0); }
  numeric::SpotResult spot(unsigned points, std::uint64_t seed = 1, bool tree_walk = false,
                           bool assumptions = true, double seconds = 0) const {
    numeric::SpotOptions o;
    o.points = points;
    o.seconds = seconds;
    o.seed = seed;
    o.force_tree_walk = tree_walk;
    return numeric::spot_step(*step().lhs, *step().rhs,
                              assumptions ? conditions : std::vector<numeric::SpotCondition>{}, o);
  }
};

const char* kAxisAngle = R"(real theta
vector p, r
def RQ(a) = matrix_of(vec(a*pure(p)*inv(a)), p)
claim axis_angle:
  assume unit_axis: norm2(r) = 1
  RQ((cos(theta/2), sin(theta/2)*r)) = I3 + sin(theta)*S(r) + (1 - cos(theta))*S(r)^2
end
)";

const char* kAngle = R"(real alpha
vector x, y
claim angle:
  assume unit_x: norm2(x) = 1
  assume unit_y: norm2(y) = 1
  assume between: cos(alpha) = dot(x, y)
  assume range: sin(alpha) >= 0
  pure(x)*pure(y) = (-cos(alpha), sin(alpha)*N(cross(x, y)))
end
)";

}  // namespace

TEST_CASE("spot: a step true under its assumption passes with it and fails without",
          "[numeric][spot]") {
  const Block b(kAxisAngle);
  const auto with = b.spot(20000);
  CHECK(with.error.empty());
  CHECK(with.tape);
  CHECK(with.points == 20000);
  CHECK(with.within(1e-9));
  const auto without = b.spot(200, 1, false, false);
  CHECK(without.points == 200);
  CHECK_FALSE(without.within(1e-9));
  CHECK(without.max_rel > 1e-3);
}

TEST_CASE("spot: the points satisfy spheres, solved angles and inequalities", "[numeric][spot]") {
  const Block b(kAngle);
  numeric::SpotSampler sampler({}, b.conditions, 5);
  const auto& syms = sampler.symbols();
  auto at = [&](const std::vector<double>& v, const char* name) {
    for (std::size_t i = 0; i < syms.size(); ++i)
      if (syms[i].get_name() == name) return v[i];
    FAIL("no symbol " << name);
    return 0.0;
  };
  std::vector<double> v;
  unsigned admissible = 0;
  for (int n = 0; n < 2000; ++n) {
    if (!sampler.next(v)) continue;
    ++admissible;
    const double x1 = at(v, "x1"), x2 = at(v, "x2"), x3 = at(v, "x3"), y1 = at(v, "y1"),
                 y2 = at(v, "y2"), y3 = at(v, "y3");
    CHECK(std::fabs(x1 * x1 + x2 * x2 + x3 * x3 - 1) < 1e-12);
    CHECK(std::fabs(y1 * y1 + y2 * y2 + y3 * y3 - 1) < 1e-12);
    CHECK(std::fabs(std::cos(at(v, "alpha")) - (x1 * y1 + x2 * y2 + x3 * y3)) < 1e-10);
    CHECK(std::sin(at(v, "alpha")) >= 0);
  }
  CHECK(admissible > 500);  // about half: sin(alpha) >= 0 is met by one of the two solutions
  const auto r = b.spot(3000);
  CHECK(r.within(1e-9));
  CHECK(r.not_admissible > 0);
}

TEST_CASE("spot: the tape and the tree walk give the same result at the same points",
          "[numeric][spot]") {
  const Block b(kAxisAngle);
  for (const bool assumptions : {true, false}) {
    const auto tape = b.spot(3000, 3, false, assumptions),
               walk = b.spot(3000, 3, true, assumptions);
    CHECK(tape.tape);
    CHECK_FALSE(walk.tape);
    CHECK(tape.points == walk.points);
    CHECK(tape.max_abs == walk.max_abs);
    CHECK(tape.max_rel == walk.max_rel);
    CHECK(tape.worst == walk.worst);
  }
}

TEST_CASE("spot: a seed fixes the points, assumptions that never hold give no point",
          "[numeric][spot]") {
  const Block b(kAxisAngle);
  const auto a = b.spot(500, 11, false, false), again = b.spot(500, 11, false, false),
             other = b.spot(500, 12, false, false);
  CHECK(a.worst == again.worst);
  CHECK(a.max_rel == again.max_rel);
  CHECK(a.worst != other.worst);
  const Block never(R"(vector r
claim c:
  assume impossible: norm2(r) = -1
  r = r
end
)");
  const auto r = never.spot(100);
  CHECK(r.points == 0);
  CHECK_FALSE(r.within(1e-9));
  CHECK(r.drawn > 0);
}

// The budgets of a step: time (SpotOptions::seconds) ends the sampling with fewer points, and the
// memory is the batch's, whatever the number of points asked for.
TEST_CASE("spot: a huge number of points stops at the time budget, in bounded memory",
          "[numeric][spot]") {
  const Block b(kAxisAngle);
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = b.spot(4000000000u, 1, false, true, 0.2);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  getrusage(RUSAGE_SELF, &after);
  CHECK(r.out_of_time);
  CHECK(r.points > 0);
  CHECK(r.points < 4000000000u);
  CHECK(r.within(1e-9));
  CHECK(took < 5);  // the budget plus one batch, on a loaded machine
  CHECK(after.ru_maxrss - before.ru_maxrss < 65536);  // kB: no allocation per point
}
