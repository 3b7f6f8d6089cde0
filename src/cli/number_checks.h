#pragma once
// Range checks of numeric options that say what is wanted. CLI11's PositiveNumber and
// NonNegativeNumber print the range they test: "Value 0 not in range 0.000000 to 1797...",
// the largest double written out in 309 digits.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <string>

namespace dc::cli {

namespace detail {

// `minimum` excluded (greater than) or included (at least); text that is not a number passes,
// so that CLI11's conversion reports it ("Could not convert")
inline CLI::Validator at_least(double minimum, bool strictly, const char* wanted) {
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return {};
        if (strictly ? v > minimum : v >= minimum) return {};
        return std::string("must be ") + wanted + ", not " + text;
      },
      wanted);
}

}  // namespace detail

inline const CLI::Validator kPositive = detail::at_least(0, true, "greater than 0");
inline const CLI::Validator kNonNegative = detail::at_least(0, false, "0 or more");

}  // namespace dc::cli
