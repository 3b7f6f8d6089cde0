#include "diag/codes.h"

namespace dc::diag {

std::string_view code_name(Code c) {
  switch (c) {
    case Code::none: return "";
    case Code::invalid_character: return "E001";
    case Code::unterminated_string: return "E002";
    case Code::invalid_number: return "E003";
    case Code::unexpected_token: return "E101";
    case Code::unclosed_block: return "E102";
    case Code::nesting_too_deep: return "E103";
    case Code::unknown_statement: return "E104";
    case Code::unbalanced_bracket: return "E105";
    case Code::invalid_expectation: return "E106";
    case Code::unknown_name: return "E201";
    case Code::duplicate_name: return "E202";
    case Code::wrong_arity: return "E203";
    case Code::shape_mismatch: return "E204";
    case Code::non_integer_power: return "E205";
    case Code::division_by_non_scalar: return "E206";
    case Code::recursive_definition: return "E207";
    case Code::not_a_function: return "E208";
    case Code::reserved_name: return "E210";
    case Code::unknown_citation: return "E212";
    case Code::invalid_notation: return "E213";
    case Code::index_out_of_range: return "E214";
    case Code::non_constant_index: return "E215";
    case Code::bad_instance: return "E220";
    case Code::division_by_zero: return "E301";
    case Code::not_linear: return "E302";
    case Code::size_limit: return "E303";
    case Code::negative_root: return "E304";
    case Code::undefined_value: return "E305";
    case Code::cannot_expand: return "E310";
    case Code::uncited_assumption: return "W401";
    case Code::unneeded_citation: return "W402";
    case Code::no_admissible_point: return "W403";
    case Code::contradictory_assumptions: return "E404";
    case Code::instance_mismatch: return "E410";
    case Code::cannot_read: return "E501";
    case Code::cannot_write: return "E502";
    case Code::not_a_derivation: return "E503";
    case Code::tex_not_understood: return "W601";
    case Code::tex_stray_directive: return "W602";
  }
  return "";
}

}  // namespace dc::diag
