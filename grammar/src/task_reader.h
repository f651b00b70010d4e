// Internal: the reader of task documents: references, contacts, quality and stage blocks.
//
// A task ties the other documents together: it reads its hand, object, arm and scene through
// read_reference(), then checks its contacts against the patches of its hand and object (only
// those read complete), its quality criteria, and its stage blocks, typing the solve and plan
// blocks and checking the plan block's start and goal against the hand. It warns of stage
// blocks the pipeline will not run.
#pragma once

#include "reader.h"

namespace taskgrasp::grammar::detail {

TaskSpec read_task(const Value& v, ReadContext& ctx);

}  // namespace taskgrasp::grammar::detail
