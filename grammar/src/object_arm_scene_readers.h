// Internal: the readers of object, arm and scene documents.
//
// The documents a task places its hand among: the object to grasp (contact patches and
// collision geometry, in the object frame), the arm that carries the hand (a URDF chain from
// base_link to flange_link) and the scene (obstacles and where the arm and the object stand).
// Read on their own by `validate`, or through a task's read_reference().
#pragma once

#include "reader.h"

namespace taskgrasp::grammar::detail {

/// An object document. Sets ctx.patches_complete.
ObjectSpec read_object(const Value& v, ReadContext& ctx);
ArmSpec read_arm(const Value& v, ReadContext& ctx);
SceneSpec read_scene(const Value& v, ReadContext& ctx);

}  // namespace taskgrasp::grammar::detail
