#include "check/inverse_labels.h"

#include <functional>

#include "check/shown_conditions.h"
#include "check/term_text.h"
#include "core/algebra.h"
#include "core/evaluate.h"

namespace dc::check {

namespace {

// every matinv node of the term (M^-k is matinv(M)^k after type checking), outermost first
void collect(const core::Term& t, std::vector<const core::Term*>& out) {
  if (t.op == core::Op::matinv && !t.args.empty()) out.push_back(t.args[0].get());
  for (const auto& a : t.args) collect(*a, out);
}

}  // namespace

std::vector<InverseLabel> inverse_labels(const std::vector<const core::Term*>& terms,
                                         const sema::Program& program) {
  std::vector<const core::Term*> matrices;
  for (const auto* t : terms)
    if (t) collect(*t, matrices);
  std::vector<InverseLabel> out;
  for (const auto* m : matrices) {
    try {
      core::Domain domain;
      const GiNaC::ex d = GiNaC::normal(core::alg::det(core::evaluate(*m, domain)));
      const GiNaC::ex n = GiNaC::expand(d.numer());
      if (label_for(out, n)) continue;
      std::string text = "det(";
      text += term_text(*m, program);
      text += ")";
      out.push_back({n, text});
    } catch (const std::exception&) {
      // a matrix the evaluator refuses (or past its limits): its condition stays a polynomial
    }
  }
  return out;
}

const InverseLabel* label_for(const std::vector<InverseLabel>& labels, const GiNaC::ex& c) {
  for (const auto& l : labels)
    if (proportional(GiNaC::expand(c), l.determinant)) return &l;
  return nullptr;
}

}  // namespace dc::check
