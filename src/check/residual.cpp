#include "check/residual.h"

#include <stdexcept>

#include "check/recognise.h"
#include "core/fraction.h"

namespace dc::check {

core::Value normal_difference(const core::Value& lhs, const core::Value& rhs) {
  if (!(lhs.type == rhs.type)) throw std::logic_error("normal_difference: shapes differ");
  core::Value out{lhs.type, {}};
  out.c.reserve(lhs.c.size());
  for (size_t i = 0; i < lhs.c.size(); ++i) {
    const auto [num, den] = core::lowest_terms(lhs.c[i] - rhs.c[i]);
    out.c.push_back(num / den);
  }
  return out;
}

void show_residual(StepResult& r, const core::Value& difference, const sema::Program& program,
                   const TextPrinter& printer) {
  // reading back divides and normalises every component once per candidate: on a residual of
  // thousands of terms (double_angle_twin) that costs more than the step's budget
  if (r.residual_value.size() > 3000) return;
  if (const FormPtr f = recogniser_for(program).value(difference)) {
    r.residual_form = f;
    r.residual_shown = printer.print(*f);
  }
}

}  // namespace dc::check
