#pragma once
// The parser: tokens to a File. Errors are reported to the sink; the parser then recovers at
// the next line (inside a block) or the next declaration or block (at file level), so that one
// run lists every error. It never throws to its caller.
#include "diag/diagnostic.h"
#include "syntax/ast.h"

namespace dc::syntax {

struct ParseLimits {
  unsigned max_nesting = 200;  // levels of ( ), [ ], | | and calls inside one expression
  unsigned max_height = 3000;  // operations on the longest path of one expression: long sums,
                               // chains of signs, powers (x^2^2) and transposes (A^T^T)
};

File parse(const SourceFile& file, diag::Sink& sink, const ParseLimits& limits = {});

/// The words that start statements and so cannot name anything.
bool is_keyword(std::string_view word);

}  // namespace dc::syntax
