// Internal: the reader of hand documents: links, joints, couplings, patches, collision, postures.
//
// A hand is written out in YAML or imported from a URDF file (LoadOptions::urdf_importer). Going
// on after errors, its links, joints and couplings are read item by item, each name checked
// where it is written; the kinematic tree is checked as a whole only when none was left out.
// A task reads its hand through read_reference(), and its plan block resolves posture files as
// a hand's `postures` does.
#pragma once

#include "reader.h"

#include <string>

namespace taskgrasp::grammar::detail {

/// A hand document. Sets ctx.patches_complete and ctx.angles_complete.
HandSpec read_hand(const Value& v, ReadContext& ctx);
/// A posture CSV's path as written, resolved from the file it is written in; it must exist.
std::string read_posture_file(const Value& v, const std::string& what);

}  // namespace taskgrasp::grammar::detail
