#pragma once
// derivcheck's front end and evaluator recurse over expressions, and legal input can be deep:
// a sum of 100,000 terms parses to a tree 100,000 levels deep, a chain of 10,000 `let`s inlines
// into a term as deep. Rather than rewrite every pass iteratively, the whole run gets a stack
// of its own that is large enough for the size limits (virtual memory: only the pages used are
// ever touched), and the limits (nesting, terms, input bytes) keep the depth below it.
#include <functional>

namespace dc::cli {

/// Runs `body` on a thread with a stack of `bytes` bytes and returns its result.
int run_on_large_stack(const std::function<int()>& body, std::size_t bytes = std::size_t(1) << 30);

}  // namespace dc::cli
