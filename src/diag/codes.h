#pragma once
// The table of diagnostic codes. Codes are stable: tests, docs/diagnostics.md and users' CI
// logs refer to them. E0xx: lexical; E1xx: syntax; E2xx: names and types; E3xx: evaluation;
// W4xx: warnings about assumptions; E5xx: files and output.
#include <string_view>

namespace dc::diag {

enum class Code {
  none,
  // lexical
  invalid_character,    // E001
  unterminated_string,  // E002
  invalid_number,       // E003
  // syntax
  unexpected_token,     // E101
  unclosed_block,       // E102
  nesting_too_deep,     // E103
  unknown_statement,    // E104
  unbalanced_bracket,   // E105
  invalid_expectation,  // E106
  // names and types
  unknown_name,            // E201
  duplicate_name,          // E202
  wrong_arity,             // E203
  shape_mismatch,          // E204
  non_integer_power,       // E205
  division_by_non_scalar,  // E206
  recursive_definition,    // E207
  not_a_function,          // E208
  reserved_name,           // E210
  unknown_citation,        // E212
  invalid_notation,        // E213
  index_out_of_range,      // E214
  non_constant_index,      // E215
  bad_instance,            // E220
  // evaluation
  division_by_zero,  // E301
  not_linear,        // E302
  size_limit,        // E303
  negative_root,     // E304
  undefined_value,   // E305
  cannot_expand,     // E310: an expand block whose expression the expander's rules do not cover
  // warnings
  uncited_assumption,         // W401
  unneeded_citation,          // W402
  no_admissible_point,        // W403
  contradictory_assumptions,  // E404
  instance_mismatch,          // E410
  // files and output
  cannot_read,       // E501
  cannot_write,      // E502
  not_a_derivation,  // E503
  // LaTeX sources (derivcheck tex)
  tex_not_understood,   // W601
  tex_stray_directive,  // W602
};

/// "E204" and so on; "" for Code::none.
std::string_view code_name(Code c);

}  // namespace dc::diag
