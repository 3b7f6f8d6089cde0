#include "core/evaluate.h"

#include <map>

#include "core/algebra.h"
#include "core/fraction.h"

namespace dc::core {

namespace {

class Evaluator {
 public:
  Evaluator(Domain& d, const Limits& l) : domain_(d), limits_(l) {}

  Value eval(const Term& t) {
    if (auto it = memo_.find(&t); it != memo_.end()) return it->second;
    Value v = compute_or_explain(t);
    memo_.emplace(&t, v);
    return v;
  }

 private:
  GiNaC::ex scalar(const TermPtr& t) { return eval(*t).s(); }

  GiNaC::ex nonzero_divisor(const GiNaC::ex& s, const char* what = "division by zero") {
    // FLINT decides rational functions without GiNaC's expand (slow on the squared norm of a
    // product of quaternions)
    const auto zero = equal_rational_functions(s, 0);
    if (zero ? *zero : GiNaC::expand(s).is_zero())
      throw EvalError(EvalError::Kind::division_by_zero, what);
    return s;
  }

  // x, refused if |x|^2 is identically zero (N(x) and inv(x) divide by it)
  const Value& nonzero_norm(const Value& x) {
    nonzero_divisor(alg::norm2(x));
    return x;
  }

  // GiNaC signals 0^0, poles (tan(pi/2)) and the like with std exceptions from its automatic
  // evaluation: those are bad input at this term, not internal errors
  Value compute_or_explain(const Term& t) {
    try {
      return compute(t);
    } catch (const EvalError&) {
      throw;
    } catch (const LimitError&) {
      throw;
    } catch (const GiNaC::pole_error& e) {
      throw EvalError(EvalError::Kind::undefined,
                      std::string("undefined value (a pole): ") + e.what());
    } catch (const std::domain_error& e) {
      throw EvalError(EvalError::Kind::undefined, std::string("undefined value: ") + e.what());
    } catch (const std::range_error& e) {
      throw EvalError(EvalError::Kind::undefined, std::string("undefined value: ") + e.what());
    } catch (const std::runtime_error& e) {
      throw EvalError(EvalError::Kind::undefined, std::string("cannot evaluate: ") + e.what());
    }
  }

  Value compute(const Term& t) {
    namespace A = alg;
    const auto& a = t.args;
    switch (t.op) {
      case Op::number:
      case Op::symbol: return Value::scalar(t.atom);
      case Op::pi: return Value::scalar(GiNaC::Pi);
      case Op::vector_lit: return Value::vector(scalar(a[0]), scalar(a[1]), scalar(a[2]));
      case Op::matrix_lit: {
        std::vector<GiNaC::ex> e;
        for (const auto& x : a) e.push_back(scalar(x));
        return Value::matrix(t.type.rows, t.type.cols, std::move(e));
      }
      case Op::pair: return A::pair(eval(*a[0]), eval(*a[1]));
      case Op::add: return A::add(eval(*a[0]), eval(*a[1]));
      case Op::sub: return A::sub(eval(*a[0]), eval(*a[1]));
      case Op::neg: return A::neg(eval(*a[0]));
      case Op::scale: return A::scale(scalar(a[0]), eval(*a[1]));
      case Op::div: return A::divide(eval(*a[0]), nonzero_divisor(scalar(a[1])), domain_);
      case Op::matmul: return A::matmul(eval(*a[0]), eval(*a[1]));
      case Op::hamilton: return A::hamilton(eval(*a[0]), eval(*a[1]));
      case Op::power: return power(t);
      case Op::transpose: return A::transpose(eval(*a[0]));
      case Op::dot: return Value::scalar(A::dot(eval(*a[0]), eval(*a[1])));
      case Op::cross: return A::cross(eval(*a[0]), eval(*a[1]));
      case Op::skew: return A::skew(eval(*a[0]));
      case Op::normalize: return A::normalize(nonzero_norm(eval(*a[0])), domain_);
      case Op::pure: return A::pure(eval(*a[0]));
      case Op::promote: return A::promote(eval(*a[0]));
      case Op::conj: return A::conj(eval(*a[0]));
      case Op::inv: return A::inv(nonzero_norm(eval(*a[0])), domain_);
      case Op::re: return A::re(eval(*a[0]));
      case Op::vec: return A::vec(eval(*a[0]));
      case Op::norm: return Value::scalar(A::norm(eval(*a[0]), domain_));
      case Op::norm2: return Value::scalar(A::norm2(eval(*a[0])));
      case Op::det: return Value::scalar(A::det(eval(*a[0])));
      case Op::trace: return Value::scalar(A::trace(eval(*a[0])));
      case Op::identity: return A::identity(t.type.rows);
      case Op::sin: return Value::scalar(GiNaC::sin(scalar(a[0])));
      case Op::cos: return Value::scalar(GiNaC::cos(scalar(a[0])));
      case Op::tan: {
        const GiNaC::ex x = scalar(a[0]);
        domain_.require_nonzero(GiNaC::cos(x));
        return Value::scalar(GiNaC::tan(x));
      }
      case Op::sqrt: {
        const GiNaC::ex x = scalar(a[0]);
        if (is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_negative())
          throw EvalError(EvalError::Kind::negative_root, "square root of a negative number");
        domain_.require_nonnegative(x);
        return Value::scalar(GiNaC::sqrt(x));
      }
      case Op::abs: return Value::scalar(GiNaC::abs(scalar(a[0])));
      case Op::matrix_of: {
        try {
          return A::matrix_of(eval(*a[0]), eval(*a[1]));
        } catch (const A::NotLinear& e) {
          throw EvalError(EvalError::Kind::not_linear, std::string("matrix_of: ") + e.what());
        }
      }
      case Op::entry: return Value::scalar(eval(*a[0]).c.at(static_cast<std::size_t>(t.n)));
      case Op::matinv: {
        Value m = eval(*a[0]);
        nonzero_divisor(A::det(m),
                        "inv: the matrix is singular (its determinant is identically 0)");
        return A::matrix_inverse(m, domain_);
      }
      case Op::exp: return Value::scalar(GiNaC::exp(scalar(a[0])));
      case Op::log: {
        const GiNaC::ex x = scalar(a[0]);
        if (is_a<GiNaC::numeric>(x) && !GiNaC::ex_to<GiNaC::numeric>(x).is_positive())
          throw EvalError(EvalError::Kind::undefined, "logarithm of a number that is not positive");
        domain_.require_nonzero(x);
        domain_.require_nonnegative(x);
        return Value::scalar(GiNaC::log(x));
      }
      case Op::acos: {
        const GiNaC::ex x = scalar(a[0]);
        if (is_a<GiNaC::numeric>(x) && GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(x)) > 1)
          throw EvalError(EvalError::Kind::undefined, "acos of a number outside [-1, 1]");
        return Value::scalar(A::arccos(x, domain_));
      }
      case Op::atan2: {
        const GiNaC::ex y = scalar(a[0]), x = scalar(a[1]);
        if (is_a<GiNaC::numeric>(y) && y.is_zero() && is_a<GiNaC::numeric>(x) &&
            !GiNaC::ex_to<GiNaC::numeric>(x).is_positive())
          throw EvalError(EvalError::Kind::undefined,
                          "atan2(0, x) for x <= 0 is outside the branch used (docs/language.md)");
        return Value::scalar(A::arctan2(y, x, domain_));
      }
      case Op::qexp: return A::quaternion_exp(eval(*a[0]), domain_);
      case Op::qlog: {
        Value q = eval(*a[0]);
        nonzero_norm(A::vec(q));
        return A::quaternion_log(q, domain_);
      }
    }
    throw std::logic_error("evaluate: unknown op");
  }

  Value power(const Term& t) {
    const long n = t.n;
    const long mag = n < 0 ? -n : n;
    if (mag > limits_.max_exponent)
      throw LimitError("exponent " + std::to_string(n) + " exceeds the limit of " +
                       std::to_string(limits_.max_exponent));
    Value base = eval(*t.args[0]);
    const bool atomic =
        base.type.is_scalar() && (is_a<GiNaC::symbol>(base.s()) || is_a<GiNaC::numeric>(base.s()));
    if (!atomic && mag > limits_.max_symbolic_exponent)
      throw LimitError("exponent " + std::to_string(n) +
                       " of a compound expression exceeds the limit of " +
                       std::to_string(limits_.max_symbolic_exponent));
    if (n < 0) {
      if (base.type.is_scalar()) nonzero_divisor(base.s());
      if (base.type.is_quaternion()) nonzero_divisor(alg::norm2(base));
    }
    return alg::power(base, n, domain_);
  }

  Domain& domain_;
  const Limits& limits_;
  std::map<const Term*, Value> memo_;
};

}  // namespace

Value evaluate(const Term& t, Domain& domain, const Limits& limits) {
  return Evaluator(domain, limits).eval(t);
}

}  // namespace dc::core
