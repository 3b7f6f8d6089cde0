#pragma once
// The numeric twin compiled: typed terms become, once, a flat program (a tape) of Eigen
// operations on fixed-size values (double, Vector3d, Matrix3d, Quaterniond), which is then run
// for a batch of points at a time: no tree walk, no map lookup and no allocation per point.
//
// The tape performs the same Eigen operations as the tree walk (numeric/evaluate.h), in the
// same order, so the two give the same doubles (tests/unit/numeric/tape_test.cpp compares them
// bit for bit on the corpus). Terms the tape does not know (a new kind or shape) make compile()
// return nullopt: the caller then uses the tree walk, which stays the reference.
#include <ginac/ginac.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/term.h"

namespace dc::numeric {

/// The shapes a tape holds; a row vector is held in a Vector3d.
enum class Shape : std::uint8_t { scalar, vector, row, matrix, quaternion };

/// A value of the tape: a register in the file of its shape.
struct Reg {
  Shape shape = Shape::scalar;
  std::uint32_t index = 0;
};

enum class Code : std::uint8_t;

struct Instr {
  Code code;
  Reg out;
  std::uint32_t a = 0, b = 0, c = 0;  // operand registers (their files follow from the code)
  std::uint32_t lit = 0;  // literals: index of the first component in Tape::literal_args_
  long n = 0;             // exponent of a power
};

class Tape {
 public:
  /// The outputs in order, over the symbols they use (inputs(), in the order the compiler
  /// meets them; the p of matrix_of(e, p) is bound, not an input); nullopt when some term is of
  /// a kind or shape the tape does not compile.
  static std::optional<Tape> compile(const std::vector<const core::Term*>& outputs);

  const std::vector<GiNaC::symbol>& inputs() const { return inputs_; }
  /// Index of a symbol among inputs(), or -1.
  int input_index(const GiNaC::symbol& s) const;
  const std::vector<Reg>& outputs() const { return outputs_; }
  /// Components of an output in core::Value's order (row-major; quaternions w, x, y, z).
  static unsigned components(Shape s);
  std::size_t size() const { return program_.size(); }

 private:
  friend class TapeCompiler;
  friend class TapeRunner;
  std::vector<GiNaC::symbol> inputs_;
  std::vector<std::uint32_t> input_regs_;                    // their scalar registers
  std::vector<Instr> program_;                               // run for every batch, in order
  std::vector<std::pair<std::uint32_t, double>> constants_;  // scalar registers set once
  std::vector<std::uint32_t> identities_;                    // matrix registers set to I3 once
  std::vector<std::uint32_t> literal_args_;                  // scalar registers of literals
  std::vector<Reg> outputs_;
  std::uint32_t count_[5] = {0, 0, 0, 0, 0};  // registers per shape
};

/// The registers of one batch of points. Write the inputs, run(), read the outputs.
class TapeRunner {
 public:
  explicit TapeRunner(const Tape& tape, unsigned batch = 64);

  unsigned batch() const { return batch_; }
  /// The values of input i for lanes 0 .. batch() - 1.
  double* input(std::size_t i) { return S(tape_.input_regs_[i]); }
  /// Runs the program on lanes 0 .. lanes - 1 (at most batch()).
  void run(unsigned lanes);
  /// Component c of output k at a lane, in core::Value's order.
  double component(std::size_t k, unsigned c, unsigned lane) const;
  /// All components of output k at a lane, as NumValue::components() gives them.
  std::vector<double> components(std::size_t k, unsigned lane) const;
  /// The components of output k at a lane in storage order (Eigen's: column-major, and a
  /// quaternion's coeffs()), Tape::components(shape) of them: for what does not depend on the
  /// order, such as the largest difference of two outputs.
  const double* raw(std::size_t k, unsigned lane) const;
  /// The lane left the domain the exact evaluation would impose (a divisor, an inverted norm or
  /// the cosine under tan below 1e-3 in magnitude, a root of a value below 1e-9), as the
  /// cross-check's domain test does: its values say nothing about the identity.
  bool outside(unsigned lane) const { return outside_[lane] != 0; }

 private:
  void execute(const Instr& in, unsigned lanes);
  double* S(std::uint32_t r) { return &s_[r * batch_]; }
  Eigen::Vector3d* V(std::uint32_t r) { return &v_[r * batch_]; }
  Eigen::Matrix3d* M(std::uint32_t r) { return &m_[r * batch_]; }
  Eigen::Quaterniond* Q(std::uint32_t r) { return &q_[r * batch_]; }

  const Tape& tape_;
  unsigned batch_;
  std::vector<double> s_;
  std::vector<Eigen::Vector3d> v_;  // vectors and rows
  std::vector<Eigen::Matrix3d> m_;
  std::vector<Eigen::Quaterniond, Eigen::aligned_allocator<Eigen::Quaterniond>> q_;
  std::vector<std::uint8_t> outside_;
};

}  // namespace dc::numeric
