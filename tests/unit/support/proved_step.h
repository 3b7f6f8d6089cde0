#pragma once
// A StepResult proved the only way there is, by a core::Theorem about its own terms (x = x):
// for tests of what comes after the checker (exit codes, isolation, reports).
#include <ginac/ginac.h>

#include "check/result.h"
#include "core/theorem.h"

namespace dc::test {

inline check::StepResult proved_step() {
  const core::TermPtr x =
      core::Term::make(core::Op::symbol, core::Type::scalar(), {}, GiNaC::symbol("x"));
  check::StepResult r = check::StepResult::for_step(x, x);
  if (!r.set_proved(*core::prove_equal(x, x))) throw std::logic_error("proved_step: refused");
  return r;
}

}  // namespace dc::test
