#pragma once
// The quaternion level: a product split into its quaternion factors, each unfolded into a pair
// (scalar, vector), and pairs multiplied by the product rule (a, A)(b, B) = (ab - A.B, aB + bA + A x B).
#include <string>
#include <utility>
#include <vector>

#include "expand/build.h"
#include "expand/rules.h"
#include "expand/types.h"

namespace dc::expand {

/// A quaternion as (scalar part, vector part).
using Pair = std::pair<ExprPtr, ExprPtr>;

/// The quaternion factors of a product, left to right; ExpandError for a factor that is not a
/// quaternion.
std::vector<ExprPtr> quaternion_factors(const ExprPtr& e, const Types& types);

/// A factor as a pair: a named quaternion by its declaration, pure(x) = (0, x),
/// conj((s, w)) = (s, -w), a pair as it is. The rules used are added to `said`.
Pair unfold(const ExprPtr& f, const Facts& facts, std::vector<std::string>& said);

/// (a, A)(b, B) = (ab - A.B, aB + bA + A x B), dropping terms with a literal 0.
Pair product(const Pair& x, const Pair& y);

/// The pairs written as their product.
ExprPtr chain(const std::vector<Pair>& pairs);

}  // namespace dc::expand
