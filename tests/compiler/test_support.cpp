#include "test_support.h"

#include <Eigen/Geometry>

namespace taskgrasp::testing {

grammar::HandSpec load_hand(const std::string& rel) {
  auto loaded = grammar::load_spec_file(source_path(rel));
  return std::get<grammar::HandSpec>(loaded.spec);
}

grammar::TaskSpec planted_task(const grammar::HandSpec& hand, const std::vector<std::string>& patches,
                               const std::map<std::string, double>& angles, compiler::Configuration& config) {
  grammar::TaskSpec t;
  t.name = "planted";
  t.hand = hand;
  t.object.name = "planted";
  config = {};
  config.angles = angles;
  const auto poses = compiler::forward_kinematics(hand, angles);
  for (const auto& name : patches) {
    const grammar::PatchSpec* hp = nullptr;
    for (const auto& p : hand.patches)
      if (p.name == name) hp = &p;
    const auto& pose = poses.at(hp->link);
    const double u = 0.4, v = 0.6;
    const Eigen::Vector3d h = pose.position_mm + pose.rotation * hp->patch.evaluate(u, v);
    const Eigen::Vector3d m = (pose.rotation * hp->patch.normal(u, v)).normalized();
    // An object patch through h with normal -m: e1 x e2 = -m.
    Eigen::Vector3d e1 = m.unitOrthogonal();
    Eigen::Vector3d e2 = (-m).cross(e1);
    const double a = 20.0;
    std::vector<Eigen::Vector3d> cps;
    for (int i = 0; i <= 1; ++i)
      for (int j = 0; j <= 1; ++j) cps.push_back(h + a * (i - 0.5) * e1 + a * (j - 0.5) * e2);
    grammar::PatchSpec op;
    op.name = "target." + name;
    op.patch = grammar::BezierPatch(1, 1, cps);
    t.object.patches.push_back(op);
    grammar::ContactSpec c;
    c.hand_patch = name;
    c.object_patch = op.name;
    t.contacts.push_back(c);
    config.contact_params[c.name()] = {u, v, 0.5, 0.5};
  }
  return t;
}

}  // namespace taskgrasp::testing
