#pragma once
// A typed term written back in the language, for messages and reports: a declared name where
// the term is that name's value (q1, not (q10, [q11, q12, q13])), built-ins by their names.
// Definitions are already inlined in terms, so R(q) prints as the matrix_of it stands for.
#include <string>

#include "core/term.h"
#include "sema/program.h"

namespace dc::check {

std::string term_text(const core::Term& t, const sema::Program& program);

}  // namespace dc::check
