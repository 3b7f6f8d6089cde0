#pragma once
// Printing exact expressions and points for reports (plain text, GiNaC's syntax).
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "check/result.h"
#include "check/sampler.h"
#include "core/value.h"

namespace dc::check {

std::string to_text(const GiNaC::ex& e);

/// A value as the author would write it: a scalar, [a, b, c], (w, [x, y, z]) or [[...], ...].
std::string to_text(const core::Value& v);

/// The components of a value, each printed.
std::vector<std::string> component_texts(const core::Value& v);

/// The point grouped the way the file declared it: x = [1, 0, 2] rather than x1, x2, x3.
std::vector<Assignment> describe_point(const ExactPoint& p, const sema::Program& program);

}  // namespace dc::check
