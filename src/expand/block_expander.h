#pragma once
// The expander sema calls for `expand` blocks (sema/expansion.h), which check_source passes to
// sema::elaborate: expand_steps' steps as syntax, every span on the block's expression.
#include "sema/expansion.h"

namespace dc::expand {

const sema::Expander& block_expander();

}  // namespace dc::expand
