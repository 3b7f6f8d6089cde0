#pragma once
// Running derivcheck's work on a thread with a large stack. The passes after the parser (type
// checking, the core's evaluation, GiNaC) recurse over expression trees, whose height the
// parser bounds (syntax/parser.h: 3000 operations in a row, 200 levels of nesting). Measured
// with ulimit -s: a 3000-long chain of ^T or of signs needs between 2 and 4 MiB, close to the
// usual 8 MiB main-thread stack, and sanitizer builds need more. On its own thread the margin
// does not depend on the caller's ulimit.
#include <cstddef>
#include <functional>

namespace dc::cli {

inline constexpr std::size_t kWorkStackBytes = std::size_t(256) << 20;

/// Runs `work` on a new thread with a stack of `bytes` and returns its result; if the thread
/// cannot be created, runs it on the calling thread.
int run_with_stack(std::size_t bytes, const std::function<int()>& work);

}  // namespace dc::cli
