#pragma once
// `derivcheck expand FILE --expr E`: the expansion of E in FILE, appended to FILE as a
// derivation block and checked with it by the ordinary checker (check_source), with its LaTeX.
// This sits above check and report; the rewriting itself (expand.h) sits below check.
#include <string>

#include "check/options.h"
#include "check/result.h"
#include "expand/expand.h"

namespace dc::expand {

struct Request {
  std::string expr;    // the expression to expand
  std::string target;  // "" or the vector of matrix_of
  std::string name;  // the block's name; "" picks one that is free ("expansion", "expansion2", ...)
  std::string title;
  std::string version;  // derivcheck's, for the LaTeX header comment
};

struct Outcome {
  std::string name;             // the block's name
  std::string block;            // its text, to paste after the file's declarations
  check::FileResult checked;    // the file with the block appended, checked
  std::size_t block_index = 0;  // the generated block's verdicts: checked.blocks[block_index]
  bool proved = false;          // every generated step was proved
  std::string latex;            // the block's LaTeX fragment, in the file's notation

  const check::BlockResult& result() const { return checked.blocks.at(block_index); }
};

/// Reads the file's declarations (parse and type check), expands the request in it, appends
/// the block and checks the combined text. ExpandError when the file has parse or type errors
/// or the expression cannot be expanded.
Outcome expand_in_file(const std::string& path, const std::string& text, const Request& request,
                       const check::CheckOptions& options);

}  // namespace dc::expand
