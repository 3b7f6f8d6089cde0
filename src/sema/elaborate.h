#pragma once
// The type checker: resolves names, checks shapes, inlines `let` and `def`, and turns every
// block into typed core terms. Errors go to the sink with the span of the culprit; a block with
// an error is marked not well-typed and the rest of the file is still checked.
#include "diag/diagnostic.h"
#include "sema/expansion.h"
#include "sema/program.h"
#include "sema/raw_tex.h"
#include "syntax/ast.h"

namespace dc::sema {

/// `tex_trust`: whether notation strings and emit titles are held to the allowlist of raw_tex.h
/// (the default) or trusted (--unsafe-tex). `expander` writes the steps of `expand` blocks
/// (sema/expansion.h); without one, an expand block is an error (E310).
Program elaborate(const syntax::File& file, const syntax::SourceFile& source, diag::Sink& sink,
                  TexTrust tex_trust = TexTrust::untrusted, const Expander* expander = nullptr);

/// The exact rational value of a number literal: "0.25" is 1/4, never a float.
GiNaC::numeric parse_number(std::string_view literal);

}  // namespace dc::sema
