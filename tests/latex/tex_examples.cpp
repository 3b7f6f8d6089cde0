// Prints every usage example of every allowlisted raw-TeX command (sema/tex_allowlist.h), one
// per line, for allowlist_test.sh to typeset: each command the validator lets through must
// compile with pdflatex, in each way the validator lets it through.
#include <iostream>

#include "sema/tex_allowlist.h"

int main() {
  for (const auto& command : dc::sema::tex_allowlist())
    for (const auto& example : dc::sema::usage_examples(command)) std::cout << example << "\n";
}
