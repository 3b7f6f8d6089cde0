// The Eigen twin against the exact algebra: the rotation matrix at 1000 seeded random unit
// quaternions, every term operation at seeded random points, and the basis facts through
// Eigen's own AngleAxisd.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <random>

#include "support/uniform.h"
#include "core/algebra.h"
#include "core/evaluate.h"
#include "numeric/compare.h"
#include "numeric/eigen_convention.h"
#include "numeric/evaluate.h"

using namespace dc;
using core::Op, core::Term, core::TermPtr, core::Type, dc::test::uniform;

namespace {

constexpr std::uint64_t kSeed = 20261212;

struct Sym {
  GiNaC::symbol s;
  TermPtr t;
  explicit Sym(const std::string& name)
      : s(name), t(Term::make(Op::symbol, Type::scalar(), {}, s)) {}
};

TermPtr vec_of(const Sym& a, const Sym& b, const Sym& c) {
  return Term::make(Op::vector_lit, Type::vector(), {a.t, b.t, c.t});
}

}  // namespace

TEST_CASE("Eigen convention: constructor (w, x, y, z), coeffs() (x, y, z, w)",
          "[numeric][convention]") {
  const Eigen::Quaterniond q = numeric::to_eigen({1, 2, 3, 4});
  CHECK(q.w() == 1);
  CHECK(q.x() == 2);
  CHECK(q.coeffs()[0] == 2);  // storage is x first
  CHECK(q.coeffs()[3] == 1);
  const auto back = numeric::from_eigen(q);
  CHECK(back == std::array<double, 4>{1, 2, 3, 4});
}

TEST_CASE("basis facts through Eigen", "[numeric][basis]") {
  const auto i = numeric::to_eigen({0, 1, 0, 0}), j = numeric::to_eigen({0, 0, 1, 0}),
             k = numeric::to_eigen({0, 0, 0, 1});
  CHECK(numeric::from_eigen(i * j) == std::array<double, 4>{0, 0, 0, 1});
  CHECK(numeric::from_eigen(j * i) == std::array<double, 4>{0, 0, 0, -1});
  CHECK(numeric::from_eigen(i * i) == std::array<double, 4>{-1, 0, 0, 0});
  CHECK(numeric::from_eigen(i * j * k) == std::array<double, 4>{-1, 0, 0, 0});
  const Eigen::Quaterniond rz(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  CHECK((rz * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  // the same through the twin's evaluation of q p conj(q)
  const Eigen::Quaterniond image = rz * numeric::to_eigen({0, 1, 0, 0}) * rz.conjugate();
  CHECK((image.vec() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
}

TEST_CASE(
    "symbolic rotation matrix equals Eigen's toRotationMatrix at 1000 random unit quaternions",
    "[numeric][rotation]") {
  GiNaC::symbol w("w"), x("x"), y("y"), z("z");
  core::Domain d;
  const core::Value R = core::alg::rotation_matrix(core::Value::quaternion(w, x, y, z), d);
  std::mt19937_64 rng(kSeed);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    Eigen::Vector4d c(uniform(rng), uniform(rng), uniform(rng), uniform(rng));
    c.normalize();
    const Eigen::Quaterniond q = numeric::to_eigen({c[0], c[1], c[2], c[3]});
    const Eigen::Matrix3d E = q.toRotationMatrix();
    GiNaC::exmap at{{w, c[0]}, {x, c[1]}, {y, c[2]}, {z, c[3]}};
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j) {
        const double s =
            GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(R.at(i, j).subs(at))).to_double();
        worst = std::max(worst, std::fabs(s - E(i, j)));
      }
  }
  std::cout << "rotation matrix vs Eigen (seed " << kSeed << "): max abs error " << worst << "\n";
  CHECK(worst < 1e-12);
}

TEST_CASE("every term operation agrees with its numeric twin at random points", "[numeric][twin]") {
  const Sym a("a"), b("b"), x1("x1"), x2("x2"), x3("x3"), y1("y1"), y2("y2"), y3("y3");
  const TermPtr s = a.t, s2 = b.t;
  const TermPtr x = vec_of(x1, x2, x3), y = vec_of(y1, y2, y3);
  const auto Mt = [](Op op, Type t, std::vector<TermPtr> args, long n = 0) {
    return Term::make(op, t, std::move(args), 0, n);
  };
  const TermPtr px = Mt(Op::pure, Type::quaternion(), {x});
  const TermPtr q = Mt(Op::pair, Type::quaternion(), {s, y});
  const TermPtr S = Mt(Op::skew, Type::matrix(3, 3), {x});
  const TermPtr M =
      Mt(Op::matrix_lit, Type::matrix(3, 3), {a.t, b.t, x1.t, x2.t, x3.t, y1.t, y2.t, y3.t, a.t});

  const TermPtr qx =
      Mt(Op::pair, Type::quaternion(), {s2, x});  // independent of y, the matrix_of variable
  const std::vector<std::pair<std::string, TermPtr>> cases = {
      {"add", Mt(Op::add, Type::vector(), {x, y})},
      {"sub", Mt(Op::sub, Type::quaternion(), {px, q})},
      {"neg", Mt(Op::neg, Type::matrix(3, 3), {S})},
      {"scale", Mt(Op::scale, Type::quaternion(), {s2, q})},
      {"div", Mt(Op::div, Type::vector(), {x, s})},
      {"matvec", Mt(Op::matmul, Type::vector(), {M, y})},
      {"matmat", Mt(Op::matmul, Type::matrix(3, 3), {M, S})},
      {"outer", Mt(Op::matmul, Type::matrix(3, 3), {x, Mt(Op::transpose, Type::row(), {y})})},
      {"inner", Mt(Op::matmul, Type::scalar(), {Mt(Op::transpose, Type::row(), {x}), y})},
      {"hamilton", Mt(Op::hamilton, Type::quaternion(), {px, q})},
      {"hamilton2", Mt(Op::hamilton, Type::quaternion(), {q, px})},
      {"qpower", Mt(Op::power, Type::quaternion(), {q}, 3)},
      {"qpower-neg", Mt(Op::power, Type::quaternion(), {q}, -2)},
      {"mpower", Mt(Op::power, Type::matrix(3, 3), {M}, 3)},
      {"spower", Mt(Op::power, Type::scalar(), {s}, -3)},
      {"dot", Mt(Op::dot, Type::scalar(), {x, y})},
      {"cross", Mt(Op::cross, Type::vector(), {x, y})},
      {"normalize", Mt(Op::normalize, Type::vector(), {x})},
      {"normalize-q", Mt(Op::normalize, Type::quaternion(), {q})},
      {"promote", Mt(Op::promote, Type::quaternion(), {s})},
      {"conj", Mt(Op::conj, Type::quaternion(), {q})},
      {"inv", Mt(Op::inv, Type::quaternion(), {q})},
      {"re", Mt(Op::re, Type::scalar(), {q})},
      {"vec", Mt(Op::vec, Type::vector(), {q})},
      {"norm", Mt(Op::norm, Type::scalar(), {q})},
      {"norm-v", Mt(Op::norm, Type::scalar(), {x})},
      {"abs", Mt(Op::norm, Type::scalar(), {s})},
      {"norm2", Mt(Op::norm2, Type::scalar(), {q})},
      {"det", Mt(Op::det, Type::scalar(), {M})},
      {"trace", Mt(Op::trace, Type::scalar(), {M})},
      {"identity", Mt(Op::identity, Type::matrix(3, 3), {})},
      {"sin", Mt(Op::sin, Type::scalar(), {s})},
      {"cos", Mt(Op::cos, Type::scalar(), {s})},
      {"tan", Mt(Op::tan, Type::scalar(), {s})},
      {"sqrt", Mt(Op::sqrt, Type::scalar(), {Mt(Op::norm2, Type::scalar(), {x})})},
      {"pi", Mt(Op::pi, Type::scalar(), {})},
      {"matrix_of", Mt(Op::matrix_of, Type::matrix(3, 3),
                       {Mt(Op::vec, Type::vector(),
                           {Mt(Op::hamilton, Type::quaternion(),
                               {Mt(Op::hamilton, Type::quaternion(),
                                   {qx, Mt(Op::pure, Type::quaternion(), {y})}),
                                Mt(Op::conj, Type::quaternion(), {qx})})}),
                        y})},
  };
  std::mt19937_64 rng(kSeed);
  for (const auto& [name, term] : cases) {
    for (int n = 0; n < 20; ++n) {
      numeric::Point p;
      for (const Sym* v : {&a, &b, &x1, &x2, &x3, &y1, &y2, &y3}) p[v->s] = uniform(rng);
      core::Domain d;
      const core::Value exact = core::evaluate(*term, d);
      const numeric::NumValue twin = numeric::evaluate(*term, p);
      INFO(name << " at sample " << n << " (seed " << kSeed << ")");
      CHECK(numeric::agrees(exact, twin, p, 1e-9));
    }
  }
}
