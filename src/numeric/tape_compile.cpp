// Compiling typed terms into a tape (tape.h). Each instruction mirrors one case of the tree
// walk (evaluate.cpp) with the same Eigen operation; structurally equal instructions are emitted
// once (the same operation on the same registers gives the same doubles, so sharing them
// changes no value). matrix_of is unrolled: its vector is compiled once per column with p set to
// that unit vector, as the tree walk evaluates it.
#include <cmath>
#include <cstring>
#include <map>

#include "numeric/tape.h"
#include "numeric/tape_code.h"

namespace dc::numeric {

namespace {

using core::Op;

struct Unsupported {};  // a term the tape does not compile: compile() returns nullopt

Shape shape_of(const core::Type& t) {
  if (t.is_scalar()) return Shape::scalar;
  if (t.is_quaternion()) return Shape::quaternion;
  if (t.rows == 3 && t.cols == 1) return Shape::vector;
  if (t.rows == 1 && t.cols == 3) return Shape::row;
  if (t.rows == 3 && t.cols == 3) return Shape::matrix;
  throw Unsupported{};
}

std::uint32_t file_of(Shape s) {
  switch (s) {
    case Shape::scalar: return 0;
    case Shape::vector:
    case Shape::row: return 1;
    case Shape::matrix: return 2;
    case Shape::quaternion: return 3;
  }
  return 0;
}

bool vectorish(Shape s) { return s == Shape::vector || s == Shape::row; }

}  // namespace

using Env = std::map<GiNaC::ex, Reg, GiNaC::ex_is_less>;  // symbols set by matrix_of
using Memo = std::map<const core::Term*, Reg>;

class TapeCompiler {
 public:
  explicit TapeCompiler(Tape& tape) : tape_(tape) {}

  Reg term(const core::Term& t, const Env& env, Memo& memo) {
    if (auto it = memo.find(&t); it != memo.end()) return it->second;
    const Reg r = compute(t, env, memo);
    if (shape_of(t.type) != r.shape && !(t.type.is_scalar() && r.shape == Shape::scalar))
      throw Unsupported{};
    memo.emplace(&t, r);
    return r;
  }

 private:
  Reg fresh(Shape s) { return {s, tape_.count_[file_of(s)]++}; }

  Reg emit(Code code, Shape out, std::uint32_t a = 0, std::uint32_t b = 0, std::uint32_t c = 0,
           long n = 0, const std::vector<std::uint32_t>& lit = {}) {
    std::vector<std::int64_t> key{std::int64_t(code), std::int64_t(out), a, b, c, n};
    key.insert(key.end(), lit.begin(), lit.end());
    if (auto it = cse_.find(key); it != cse_.end()) return it->second;
    Instr in{code, fresh(out), a, b, c, std::uint32_t(tape_.literal_args_.size()), n};
    tape_.literal_args_.insert(tape_.literal_args_.end(), lit.begin(), lit.end());
    tape_.program_.push_back(in);
    cse_.emplace(std::move(key), in.out);
    return in.out;
  }

  Reg constant(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    if (auto it = constants_.find(bits); it != constants_.end()) return it->second;
    const Reg r = fresh(Shape::scalar);
    tape_.constants_.emplace_back(r.index, v);
    constants_.emplace(bits, r);
    return r;
  }

  Reg identity() {
    if (!identity_) {
      identity_ = fresh(Shape::matrix);
      tape_.identities_.push_back(identity_->index);
    }
    return *identity_;
  }

  Reg symbol(const GiNaC::ex& s, const Env& env) {
    if (auto it = env.find(s); it != env.end()) return it->second;
    const GiNaC::symbol& sym = GiNaC::ex_to<GiNaC::symbol>(s);
    if (const int i = tape_.input_index(sym); i >= 0)
      return {Shape::scalar, tape_.input_regs_[std::size_t(i)]};
    const Reg r = fresh(Shape::scalar);
    tape_.inputs_.push_back(sym);
    tape_.input_regs_.push_back(r.index);
    return r;
  }

  // One code per shape of the operand: scalar, vector or row, matrix, quaternion.
  struct PerShape {
    Code s, v, m, q;
  };
  static Code pick(const PerShape& p, Shape s) {
    switch (s) {
      case Shape::scalar: return p.s;
      case Shape::vector:
      case Shape::row: return p.v;
      case Shape::matrix: return p.m;
      case Shape::quaternion: return p.q;
    }
    return p.s;
  }

  Reg compute(const core::Term& t, const Env& env, Memo& memo) {
    const auto& a = t.args;
    auto arg = [&](std::size_t i) { return term(*a[i], env, memo); };
    const Shape out = shape_of(t.type);
    switch (t.op) {
      case Op::number: return constant(GiNaC::ex_to<GiNaC::numeric>(t.atom).to_double());
      case Op::pi: return constant(M_PI);
      case Op::symbol: return symbol(t.atom, env);
      case Op::vector_lit:
      case Op::matrix_lit: {
        std::vector<std::uint32_t> lit;
        for (std::size_t i = 0; i < a.size(); ++i) {
          const Reg r = arg(i);
          if (r.shape != Shape::scalar) throw Unsupported{};
          lit.push_back(r.index);
        }
        if (out == Shape::matrix && lit.size() == 9) return emit(Code::m_lit, out, 0, 0, 0, 0, lit);
        if (vectorish(out) && lit.size() == 3) return emit(Code::v_lit, out, 0, 0, 0, 0, lit);
        throw Unsupported{};
      }
      case Op::pair: return emit(Code::q_pair, out, arg(0).index, vector_arg(arg(1)).index);
      case Op::add:
        return binary({Code::s_add, Code::v_add, Code::m_add, Code::q_add}, arg(0), arg(1), out);
      case Op::sub:
        return binary({Code::s_sub, Code::v_sub, Code::m_sub, Code::q_sub}, arg(0), arg(1), out);
      case Op::neg:
        return emit(pick({Code::s_neg, Code::v_neg, Code::m_neg, Code::q_neg}, arg(0).shape), out,
                    arg(0).index);
      case Op::scale: {
        const Reg s = scalar_arg(arg(0)), x = arg(1);
        if (x.shape == Shape::scalar) return emit(Code::s_mul, out, x.index, s.index);
        return emit(pick({Code::s_mul, Code::v_scale, Code::m_scale, Code::q_scale}, x.shape), out,
                    s.index, x.index);
      }
      case Op::div: {
        const Reg x = arg(0), s = scalar_arg(arg(1));
        return emit(pick({Code::s_div, Code::v_div, Code::m_div, Code::q_div}, x.shape), out,
                    x.index, s.index);
      }
      case Op::matmul: return matmul(arg(0), arg(1), out);
      case Op::hamilton:
        return emit(Code::q_mul, out, quaternion_arg(arg(0)).index, quaternion_arg(arg(1)).index);
      case Op::power: {
        const Reg b = arg(0);
        if (b.shape == Shape::row || b.shape == Shape::vector) throw Unsupported{};
        return emit(pick({Code::s_pow, Code::s_pow, Code::m_pow, Code::q_pow}, b.shape), out,
                    b.index, 0, 0, t.n);
      }
      case Op::transpose: {
        const Reg x = arg(0);
        if (x.shape == Shape::scalar) return x;
        if (vectorish(x.shape)) return emit(Code::v_copy, out, x.index);
        if (x.shape == Shape::matrix) return emit(Code::m_transpose, out, x.index);
        throw Unsupported{};
      }
      case Op::dot: return emit(Code::dot, out, vector_arg(arg(0)).index, vector_arg(arg(1)).index);
      case Op::cross:
        return emit(Code::v_cross, out, vector_arg(arg(0)).index, vector_arg(arg(1)).index);
      case Op::skew: return emit(Code::m_skew, out, vector_arg(arg(0)).index);
      case Op::normalize:
        return emit(
            pick({Code::s_normalize, Code::v_normalize, Code::m_normalize, Code::q_normalize},
                 arg(0).shape),
            out, arg(0).index);
      case Op::pure: return emit(Code::q_pure, out, vector_arg(arg(0)).index);
      case Op::promote: return emit(Code::q_promote, out, scalar_arg(arg(0)).index);
      case Op::conj: return emit(Code::q_conj, out, quaternion_arg(arg(0)).index);
      case Op::inv: return emit(Code::q_inv, out, quaternion_arg(arg(0)).index);
      case Op::re: return emit(Code::q_re, out, quaternion_arg(arg(0)).index);
      case Op::vec: return emit(Code::q_vec, out, quaternion_arg(arg(0)).index);
      case Op::norm:
        return emit(pick({Code::s_abs, Code::v_norm, Code::m_norm, Code::q_norm}, arg(0).shape),
                    out, arg(0).index);
      case Op::norm2:
        return emit(
            pick({Code::s_norm2, Code::v_norm2, Code::m_norm2, Code::q_norm2}, arg(0).shape), out,
            arg(0).index);
      case Op::det: return emit(Code::det, out, matrix_arg(arg(0)).index);
      case Op::trace: return emit(Code::trace, out, matrix_arg(arg(0)).index);
      case Op::identity:
        if (out != Shape::matrix) throw Unsupported{};
        return identity();
      case Op::sin: return sincos(scalar_arg(arg(0))).first;
      case Op::cos: return sincos(scalar_arg(arg(0))).second;
      case Op::tan: return emit(Code::s_tan, out, scalar_arg(arg(0)).index);
      case Op::sqrt: return emit(Code::s_sqrt, out, scalar_arg(arg(0)).index);
      case Op::abs: return emit(Code::s_abs, out, scalar_arg(arg(0)).index);
      case Op::matrix_of: return matrix_of(t, env);
      default: break;  // a kind added after the tape: the tree walk evaluates it
    }
    throw Unsupported{};
  }

  // sin x and cos x, computed together the first time either is asked for.
  std::pair<Reg, Reg> sincos(Reg x) {
    if (auto it = sincos_.find(x.index); it != sincos_.end()) return it->second;
    const Reg c = fresh(Shape::scalar);
    const Reg s = emit(Code::s_sincos, Shape::scalar, x.index, c.index);
    return sincos_[x.index] = {s, c};
  }

  static Reg of_shape(Reg r, bool ok) {
    if (!ok) throw Unsupported{};
    return r;
  }
  static Reg scalar_arg(Reg r) { return of_shape(r, r.shape == Shape::scalar); }
  static Reg vector_arg(Reg r) { return of_shape(r, r.shape == Shape::vector); }
  static Reg matrix_arg(Reg r) { return of_shape(r, r.shape == Shape::matrix); }
  static Reg quaternion_arg(Reg r) { return of_shape(r, r.shape == Shape::quaternion); }

  Reg binary(const PerShape& p, Reg x, Reg y, Shape out) {
    if (file_of(x.shape) != file_of(y.shape)) throw Unsupported{};
    return emit(pick(p, x.shape), out, x.index, y.index);
  }

  // The matrix products the shapes allow: 3x3 3x3, 3x3 3x1, 1x3 3x3, 1x3 3x1, 3x1 1x3.
  Reg matmul(Reg x, Reg y, Shape out) {
    if (x.shape == Shape::matrix && y.shape == Shape::matrix)
      return emit(Code::m_mul, out, x.index, y.index);
    if (x.shape == Shape::matrix && y.shape == Shape::vector)
      return emit(Code::mv_mul, out, x.index, y.index);
    if (x.shape == Shape::row && y.shape == Shape::matrix)
      return emit(Code::rm_mul, out, x.index, y.index);
    if (x.shape == Shape::row && y.shape == Shape::vector)
      return emit(Code::dot, out, x.index, y.index);
    if (x.shape == Shape::vector && y.shape == Shape::row)
      return emit(Code::m_outer, out, x.index, y.index);
    throw Unsupported{};
  }

  // Column j is the vector with p = e_j, in a fresh memo (the tree walk's inner evaluator).
  Reg matrix_of(const core::Term& t, const Env& env) {
    const core::Term& p = *t.args[1];
    if (p.op != Op::vector_lit || p.args.size() != 3) throw Unsupported{};
    for (const auto& c : p.args)
      if (c->op != Op::symbol) throw Unsupported{};
    std::uint32_t col[3];
    for (unsigned j = 0; j < 3; ++j) {
      Env inner = env;
      for (unsigned k = 0; k < 3; ++k) inner[p.args[k]->atom] = constant(k == j ? 1.0 : 0.0);
      Memo memo;
      col[j] = vector_arg(term(*t.args[0], inner, memo)).index;
    }
    return emit(Code::m_cols, Shape::matrix, col[0], col[1], col[2]);
  }

  Tape& tape_;
  std::map<std::vector<std::int64_t>, Reg> cse_;
  std::map<std::uint64_t, Reg> constants_;
  std::optional<Reg> identity_;
  std::map<std::uint32_t, std::pair<Reg, Reg>> sincos_;  // by the argument's register
};

std::optional<Tape> Tape::compile(const std::vector<const core::Term*>& outputs) {
  Tape tape;
  TapeCompiler compiler(tape);
  try {
    Memo memo;  // shared by the outputs: both sides of a step reuse each other's values
    for (const core::Term* t : outputs) tape.outputs_.push_back(compiler.term(*t, {}, memo));
  } catch (const Unsupported&) {
    return std::nullopt;
  }
  return tape;
}

int Tape::input_index(const GiNaC::symbol& s) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i)
    if (inputs_[i].is_equal(s)) return int(i);
  return -1;
}

unsigned Tape::components(Shape s) {
  switch (s) {
    case Shape::scalar: return 1;
    case Shape::vector:
    case Shape::row: return 3;
    case Shape::matrix: return 9;
    case Shape::quaternion: return 4;
  }
  return 0;
}

}  // namespace dc::numeric
