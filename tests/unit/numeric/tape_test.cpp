// The compiled twin (numeric/tape.h) against the tree walk (numeric/evaluate.h), its reference:
// every step of the corpus, both sides, at many seeded random points, must give the same
// doubles bit for bit (the cross-check's reports depend on them); terms the tape does not know
// must be refused, not crash; and the domain test must flag what the exact path excludes.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

#include "diag/diagnostic.h"
#include "numeric/evaluate.h"
#include "numeric/tape.h"
#include "sema/elaborate.h"
#include "support/uniform.h"
#include "support/corpus_files.h"
#include "syntax/parser.h"

using namespace dc;
using core::Op, core::Term, core::TermPtr, core::Type, dc::test::uniform;

namespace {

constexpr std::uint64_t kSeed = 20261219;

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Both sides of every step at `points` points, in batches of an odd size (a last, partial
// batch too); returns how many values were compared.
std::size_t compare_with_tree_walk(const std::vector<const Term*>& outputs, unsigned points,
                                   std::mt19937_64& rng) {
  const auto tape = numeric::Tape::compile(outputs);
  REQUIRE(tape);
  numeric::TapeRunner runner(*tape, 7);
  std::size_t compared = 0;
  for (unsigned done = 0; done < points; done += runner.batch()) {
    const unsigned lanes = std::min(runner.batch(), points - done);
    std::vector<numeric::Point> at(lanes);
    for (std::size_t k = 0; k < tape->inputs().size(); ++k)
      for (unsigned i = 0; i < lanes; ++i)
        runner.input(k)[i] = at[i][tape->inputs()[k]] = uniform(rng);
    runner.run(lanes);
    for (unsigned i = 0; i < lanes; ++i)
      for (std::size_t k = 0; k < outputs.size(); ++k) {
        const std::vector<double> walk = numeric::evaluate(*outputs[k], at[i]).components();
        const std::vector<double> taped = runner.components(k, i);
        REQUIRE(walk.size() == taped.size());
        for (std::size_t c = 0; c < walk.size(); ++c) {
          INFO("output " << k << ", component " << c << ": tree walk " << walk[c] << ", tape "
                         << taped[c]);
          CHECK(same_bits(walk[c], taped[c]));
          ++compared;
        }
      }
  }
  return compared;
}

sema::Program elaborated(const std::string& path, syntax::File& ast,
                         std::unique_ptr<diag::SourceFile>& source) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  source = std::make_unique<diag::SourceFile>(path, ss.str());
  diag::Sink sink;
  ast = syntax::parse(*source, sink);
  sema::Program p = sema::elaborate(ast, *source, sink);
  REQUIRE_FALSE(sink.has_errors());
  return p;
}

// The kinds issue 14 added after the tape (components, inverses, exp/log, acos, atan2): the tape
// refuses them and the tree walk evaluates them (cross_check's fallback).
bool has_kind_the_tape_lacks(const Term& t) {
  for (Op op : {Op::entry, Op::matinv, Op::exp, Op::log, Op::acos, Op::atan2, Op::qexp, Op::qlog})
    if (t.op == op) return true;
  for (const auto& a : t.args)
    if (has_kind_the_tape_lacks(*a)) return true;
  return false;
}

TermPtr sym(const GiNaC::symbol& s) { return Term::make(Op::symbol, Type::scalar(), {}, s); }
TermPtr mk(Op op, Type t, std::vector<TermPtr> args, long n = 0) {
  return Term::make(op, t, std::move(args), 0, n);
}

}  // namespace

TEST_CASE("the tape gives the tree walk's doubles on every step of the corpus", "[numeric][tape]") {
  std::mt19937_64 rng(kSeed);
  std::size_t steps = 0, compared = 0, left_to_the_tree_walk = 0;
  for (const auto& path : dc::test::corpus_files()) {
    INFO(path);
    syntax::File ast;
    std::unique_ptr<diag::SourceFile> source;
    const sema::Program prog = elaborated(path, ast, source);
    for (const auto& block : prog.blocks)
      for (const auto& st : block.steps) {
        INFO("block " << block.ast->name.text << ", step " << st.index);
        if (has_kind_the_tape_lacks(*st.lhs) || has_kind_the_tape_lacks(*st.rhs)) {
          CHECK_FALSE(
              numeric::Tape::compile({st.lhs.get(), st.rhs.get()}));  // refused, never guessed
          ++left_to_the_tree_walk;
          continue;
        }
        compared += compare_with_tree_walk({st.lhs.get(), st.rhs.get()}, 200, rng);
        ++steps;
      }
  }
  CHECK(steps > 40);
  CHECK(compared > steps * 200);
  CHECK(left_to_the_tree_walk < steps);
}

TEST_CASE("the tape gives the tree walk's doubles for every operation", "[numeric][tape]") {
  GiNaC::symbol a("a"), b("b"), x1("x1"), x2("x2"), x3("x3"), y1("y1"), y2("y2"), y3("y3");
  const Type S = Type::scalar(), V = Type::vector(), R = Type::row(), M = Type::matrix(3, 3),
             Q = Type::quaternion();
  const TermPtr s = sym(a), t = sym(b);
  const TermPtr x = mk(Op::vector_lit, V, {sym(x1), sym(x2), sym(x3)}),
                y = mk(Op::vector_lit, V, {sym(y1), sym(y2), sym(y3)});
  const TermPtr m =
      mk(Op::matrix_lit, M, {s, t, sym(x1), sym(x2), s, sym(y3), sym(y1), t, sym(x3)});
  const TermPtr q = mk(Op::pair, Q, {s, x}), p = mk(Op::pair, Q, {t, y});
  const TermPtr xt = mk(Op::transpose, R, {x});
  const TermPtr rl = mk(Op::matrix_lit, R, {s, t, sym(y2)});
  const std::vector<TermPtr> cases = {
      mk(Op::add, S, {s, t}),
      mk(Op::sub, V, {x, y}),
      mk(Op::neg, Q, {q}),
      mk(Op::neg, M, {m}),
      mk(Op::scale, M, {s, m}),
      mk(Op::scale, S, {s, t}),
      mk(Op::div, Q, {q, t}),
      mk(Op::div, V, {x, s}),
      mk(Op::matmul, M, {m, m}),
      mk(Op::matmul, V, {m, x}),
      mk(Op::matmul, R, {xt, m}),
      mk(Op::matmul, S, {xt, y}),
      mk(Op::matmul, M, {x, mk(Op::transpose, R, {y})}),
      mk(Op::matmul, R, {rl, m}),
      mk(Op::hamilton, Q, {q, p}),
      mk(Op::power, Q, {q}, 3),
      mk(Op::power, Q, {q}, -2),
      mk(Op::power, M, {m}, 2),
      mk(Op::power, S, {s}, -3),
      mk(Op::transpose, M, {m}),
      mk(Op::dot, S, {x, y}),
      mk(Op::cross, V, {x, y}),
      mk(Op::skew, M, {x}),
      mk(Op::normalize, V, {x}),
      mk(Op::normalize, Q, {q}),
      mk(Op::normalize, M, {m}),
      mk(Op::pure, Q, {x}),
      mk(Op::promote, Q, {s}),
      mk(Op::conj, Q, {q}),
      mk(Op::inv, Q, {q}),
      mk(Op::re, S, {q}),
      mk(Op::vec, V, {q}),
      mk(Op::norm, S, {q}),
      mk(Op::norm, S, {x}),
      mk(Op::norm, S, {s}),
      mk(Op::norm, S, {m}),
      mk(Op::norm2, S, {q}),
      mk(Op::norm2, S, {m}),
      mk(Op::norm2, S, {x}),
      mk(Op::norm2, S, {s}),
      mk(Op::det, S, {m}),
      mk(Op::trace, S, {m}),
      mk(Op::identity, M, {}),
      mk(Op::sin, S, {s}),
      mk(Op::cos, S, {s}),
      mk(Op::tan, S, {s}),
      mk(Op::sqrt, S, {mk(Op::norm2, S, {x})}),
      mk(Op::abs, S, {t}),
      mk(Op::pi, S, {}),
      mk(Op::matrix_of, M,
         {mk(Op::vec, V,
             {mk(Op::hamilton, Q,
                 {mk(Op::hamilton, Q, {q, mk(Op::pure, Q, {y})}), mk(Op::inv, Q, {q})})}),
          y})};
  std::mt19937_64 rng(kSeed);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    INFO("case " << i);
    compare_with_tree_walk({cases[i].get()}, 50, rng);
  }
}

TEST_CASE("terms the tape does not know are refused, not evaluated", "[numeric][tape]") {
  GiNaC::symbol a("a");
  // a kind added to core/term.h after the tape was written
  const TermPtr unknown = mk(static_cast<Op>(200), Type::scalar(), {sym(a)});
  CHECK_FALSE(numeric::Tape::compile({unknown.get()}));
  const TermPtr inside =
      mk(Op::add, Type::scalar(), {sym(a), mk(Op::sin, Type::scalar(), {unknown})});
  CHECK_FALSE(numeric::Tape::compile({inside.get()}));
  // a shape the tape holds no register for: a 2x2 matrix
  const TermPtr small = mk(Op::matrix_lit, Type::matrix(2, 2), {sym(a), sym(a), sym(a), sym(a)});
  CHECK_FALSE(numeric::Tape::compile({mk(Op::det, Type::scalar(), {small}).get()}));
  CHECK(numeric::Tape::compile({mk(Op::sin, Type::scalar(), {sym(a)}).get()}));
}

TEST_CASE("the tape flags points outside the domain", "[numeric][tape]") {
  GiNaC::symbol a("a"), b("b");
  const TermPtr quotient = mk(Op::div, Type::scalar(), {sym(a), sym(b)});
  const TermPtr root = mk(Op::sqrt, Type::scalar(), {sym(b)});
  const auto tape = numeric::Tape::compile({quotient.get(), root.get()});
  REQUIRE(tape);
  REQUIRE(tape->inputs().size() == 2);
  numeric::TapeRunner runner(*tape, 4);
  const double bs[4] = {1.0, 1e-4, -0.5, 0.25};
  for (unsigned i = 0; i < 4; ++i) runner.input(0)[i] = 1, runner.input(1)[i] = bs[i];
  runner.run(4);
  CHECK_FALSE(runner.outside(0));
  CHECK(runner.outside(1));  // a divisor below 1e-3
  CHECK(runner.outside(2));  // the root of a negative
  CHECK_FALSE(runner.outside(3));
  CHECK(runner.component(0, 0, 3) == 4.0);
  CHECK(runner.component(1, 0, 3) == 0.5);
}
