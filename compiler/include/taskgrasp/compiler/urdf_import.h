// Importing a hand's kinematics and collision geometry from URDF (docs/spec-language.md, "Hands"
// and "Joint kinematics").
//
// import_urdf_hand() is the grammar::UrdfHandImporter the CLI passes to the loader for
// `kind: hand` documents with `urdf:`. It parses the file with urdfdom and maps
//  - URDF revolute / continuous / prismatic / fixed joints to JointSpec, per the binding
//    convention: origin (xyz = p, rpy = R_o), axis a  ->  point p, reference R_o, v = a,
//    u = R_o a. Lengths are converted from metres to millimetres; angles stay in radians.
//    `continuous` joints get limited = false and limits [-pi, pi].
//  - `mimic` to a CouplingSpec: follower = ratio * leader + offset (units converted when a
//    prismatic joint is involved: mm instead of m).
//  - for each J in request.universal, the URDF revolute (or continuous) joints "J.<a1>"
//    (parent -> cross) and "J.<a2>" (cross -> child, zero origin translation, axes orthogonal)
//    to one universal JointSpec J with angles "J.<a1>", "J.<a2>" (full names); the
//    intermediate "cross" link is dropped (it must carry no collision geometry and no other
//    joint).
//  - <collision> box / cylinder / sphere / mesh to GeometrySpec (mesh paths resolved relative
//    to the URDF file and made absolute; `file://` accepted; `package://` rejected; mesh
//    vertices are taken to be in metres, so mesh_scale = 1000 * scale, which must be uniform).
// The root is request.root, or the URDF's root link when empty; only the subtree below it is
// imported. Links are listed root first, then depth-first, visiting each link's child joints
// in the order the <joint> elements appear in the file; joints and couplings follow the same
// order. Every imported element's SourceLocation points at its element in the URDF file
// (line and column found by a light scan of the text, since urdfdom keeps none).
//
// The result has no patches, and `name` is the URDF robot name and `source_file` the URDF
// path: the loader fills in or overrides those from the YAML document.
// Bad input (missing or unparsable file, unsupported joint type, a universal pair that is not
// there or not a proper pair, a mimic of an unknown joint, ...) throws grammar::SpecError at
// request.where, with the URDF element's file:line:col in the message.
#pragma once

#include "taskgrasp/grammar/loader.h"
#include "taskgrasp/grammar/spec.h"

namespace taskgrasp::compiler {

/// Builds links, joints, couplings and collision geometry of a hand from a URDF file.
grammar::HandSpec import_urdf_hand(const grammar::UrdfRequest& request);

}  // namespace taskgrasp::compiler
