#include "core/side_cache.h"

#include <array>

namespace dc::core {

namespace {

struct Side {
  TermPtr term;
  Limits limits;
  Value value;
  Domain recorded;  // what evaluating the term required, in the order it did
};

void replay(const Domain& from, Domain& into) {
  for (const auto& e : from.nonzero) into.require_nonzero(e);
  for (const auto& e : from.nonnegative) into.require_nonnegative(e);
}

}  // namespace

Value evaluate_side(const TermPtr& t, Domain& domain, const Limits& limits) {
  thread_local std::array<Side, 2> last;  // the last statement's two sides
  thread_local std::size_t next = 0;
  for (const Side& s : last)
    if (s.term == t && s.limits.max_symbolic_exponent == limits.max_symbolic_exponent &&
        s.limits.max_exponent == limits.max_exponent) {
      replay(s.recorded, domain);
      return s.value;
    }
  Side fresh{t, limits, {}, {}};
  fresh.value = evaluate(*t, fresh.recorded, limits);  // throws before anything is kept
  replay(fresh.recorded, domain);
  Side& slot = last[next];
  next = (next + 1) % last.size();
  slot = std::move(fresh);
  return slot.value;
}

}  // namespace dc::core
