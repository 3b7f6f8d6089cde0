#pragma once
// The rule table: the comment each kind of generated step carries (docs/expand.md lists the
// same), and the facts of the file the last steps rewrite with: the quaternions declared as
// pairs (to unfold), a claim x x^T = S(x)^2 + |x|^2 I3 (to cite), and the unit assumptions
// |x| = 1 (to apply and cite).
#include <map>
#include <string>
#include <vector>

#include "expand/build.h"
#include "expand/polynomial.h"
#include "sema/program.h"

namespace dc::expand::rule {

inline constexpr const char* unfold = "unfold: ";
inline constexpr const char* product = "product rule (a, A)(b, B) = (ab - A.B, aB + bA + A x B)";
inline constexpr const char* on_the_right_pair = " on the right pair";
inline constexpr const char* vector_algebra =
    "vector algebra: linearity, a x a = 0, a.(a x b) = 0, a x (b x c) = b(a.c) - c(a.b)";
inline constexpr const char* matrix_form =
    "vector algebra; matrix form: a x p = S_a p, (a.p)b = b a^T p, c p = c I3 p, a x (b x p) = S_a "
    "S_b p; collect (...)p";
inline constexpr const char* combine = "combine like terms";
inline constexpr const char* outer = "x x^T = S_x^2 + |x|^2 I3";

}  // namespace dc::expand::rule

namespace dc::expand {

class Facts {
 public:
  /// The facts of the program: its declarations, the claims and assumptions it has so far.
  explicit Facts(const sema::Program& program);

  /// The pair a quaternion was declared as (`quaternion q = (q0, v)`), or null.
  ExprPtr quaternion_pair(const std::string& name) const;
  /// The name of a claim stating x*x^T = S(x)^2 + |x|^2*I3 for a vector x, or "".
  const std::string& outer_claim() const { return outer_claim_; }

  /// t with |x|^2 = 1 applied for every unit vector x; the assumptions used are added to `by`.
  ScalarTerm unit_vectors(ScalarTerm t, std::vector<std::string>& by) const;
  /// c with s^2 + |w|^2 = 1 applied for every unit quaternion (s, w), and |x|^2 = 1 for every
  /// unit vector, like terms combined.
  ScalarSum units(ScalarSum c, std::vector<std::string>& by) const;
  /// "|q| = 1 (unit)" for each assumption named.
  std::string unit_rules(const std::vector<std::string>& assumptions) const;

 private:
  struct Unit {
    std::string of;          // the vector or quaternion
    std::string assumption;  // its name
  };
  ScalarSum unit_quaternion(ScalarSum c, const ExprPtr& pair, const std::string& assumption,
                            std::vector<std::string>& by) const;

  std::map<std::string, ExprPtr> quaternions_;
  std::string outer_claim_;
  std::vector<Unit> units_;
};

/// Adds s to v unless it is there already.
void add_once(std::vector<std::string>& v, const std::string& s);
std::string join(const std::vector<std::string>& v, const std::string& separator);

}  // namespace dc::expand
