// URDF hand import (compiler/urdf_import.h): sah.urdf must give the kinematics of sah.yaml,
// element by element and by forward kinematics, and bad URDF must fail with a clear SpecError.

#include "taskgrasp/compiler/urdf_import.h"
#include "taskgrasp/grammar/loader.h"

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include <unistd.h>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef TASKGRASP_SOURCE_DIR
#error "TASKGRASP_SOURCE_DIR must name the repository root"
#endif

namespace {

namespace fs = std::filesystem;
using taskgrasp::compiler::import_urdf_hand;
using taskgrasp::grammar::GeometrySpec;
using taskgrasp::grammar::HandSpec;
using taskgrasp::grammar::JointSpec;
using taskgrasp::grammar::JointType;
using taskgrasp::grammar::SourceLocation;
using taskgrasp::grammar::SpecError;
using taskgrasp::grammar::UrdfRequest;

const fs::path kHands = fs::path(TASKGRASP_SOURCE_DIR) / "specs" / "hands";
const SourceLocation kWhere{"hand.yaml", 7, 7};  // stands for the `urdf:` key of a hand document

UrdfRequest sah_request() {
  UrdfRequest request;
  request.path = kHands / "sah.urdf";
  request.root = "palm";
  request.universal = {"ring.mcp", "middle.mcp", "index.mcp", "thumb.mcp"};
  request.where = kWhere;
  return request;
}

HandSpec load_hand(const fs::path& path) {
  taskgrasp::grammar::LoadOptions options;
  options.urdf_importer = import_urdf_hand;
  auto loaded = taskgrasp::grammar::load_spec_file(path, options);
  return std::get<HandSpec>(loaded.spec);
}

const JointSpec& joint_named(const HandSpec& hand, const std::string& name) {
  for (const auto& j : hand.joints)
    if (j.name == name) return j;
  throw std::runtime_error("no joint " + name);
}

std::vector<std::string> link_names(const HandSpec& hand) {
  std::vector<std::string> names;
  for (const auto& l : hand.links) names.push_back(l.name);
  return names;
}

std::vector<std::string> joint_names(const HandSpec& hand) {
  std::vector<std::string> names;
  for (const auto& j : hand.joints) names.push_back(j.name);
  return names;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// --- forward kinematics per the "Joint kinematics" convention of docs/spec-language.md ---------

struct Frame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm
};

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

std::map<std::string, Frame> forward_kinematics(const HandSpec& hand, const std::map<std::string, double>& q) {
  std::map<std::string, Frame> frames{{hand.root, Frame{}}};
  std::vector<bool> done(hand.joints.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t k = 0; k < hand.joints.size(); ++k) {
      const JointSpec& j = hand.joints[k];
      if (done[k] || !frames.count(j.parent)) continue;
      const Frame& p = frames.at(j.parent);
      Frame c;
      c.position = p.position + p.rotation * j.point_mm;
      switch (j.type) {
        case JointType::kRevolute:
          c.rotation = p.rotation * rot(j.axis_parent, q.at(j.angles.at(0).name)) * j.reference;
          break;
        case JointType::kUniversal:
          c.rotation = p.rotation * rot(j.axis_parent, q.at(j.angles.at(0).name)) * j.reference *
                       rot(j.axis_child, q.at(j.angles.at(1).name));
          break;
        case JointType::kPrismatic:
          c.rotation = p.rotation * j.reference;
          c.position += p.rotation * (q.at(j.angles.at(0).name) * j.axis_parent);
          break;
        case JointType::kFixed:
          c.rotation = p.rotation * j.reference;
          break;
      }
      frames[j.child] = c;
      done[k] = progress = true;
    }
  }
  EXPECT_EQ(frames.size(), hand.links.size()) << "some links are not connected to the root";
  return frames;
}

/// The same from the URDF itself (T_child = T_parent Origin Motion(axis, q)), independent of
/// the importer; the intermediate links of universal joints are in it too.
std::map<std::string, Frame> urdf_forward_kinematics(const urdf::ModelInterface& model,
                                                     const std::map<std::string, double>& q) {
  std::map<std::string, Frame> frames;
  std::vector<urdf::LinkConstSharedPtr> stack{model.getRoot()};
  frames[model.getRoot()->name] = Frame{};
  while (!stack.empty()) {
    const auto link = stack.back();
    stack.pop_back();
    const Frame parent = frames.at(link->name);
    for (const auto& joint : link->child_joints) {
      const auto& o = joint->parent_to_joint_origin_transform;
      const Eigen::Matrix3d ro = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).toRotationMatrix();
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      Frame c;
      c.position = parent.position + parent.rotation * (1000.0 * Eigen::Vector3d(o.position.x, o.position.y, o.position.z));
      c.rotation = parent.rotation * ro;
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
        c.rotation = c.rotation * rot(axis, q.at(joint->name));
      } else if (joint->type == urdf::Joint::PRISMATIC) {
        c.position += c.rotation * (q.at(joint->name) * axis.normalized());
      }
      frames[joint->child_link_name] = c;
      stack.push_back(model.getLink(joint->child_link_name));
    }
  }
  return frames;
}

/// Random angles within the limits of `hand`, then its couplings applied.
std::map<std::string, double> random_angles(const HandSpec& hand, std::mt19937& rng) {
  std::map<std::string, double> q;
  for (const auto& j : hand.joints) {
    for (const auto& a : j.angles) {
      const double lo = a.limited ? a.limits.lo : -std::numbers::pi;
      const double hi = a.limited ? a.limits.hi : std::numbers::pi;
      q[a.name] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
  }
  for (const auto& c : hand.couplings) q[c.follower] = c.ratio * q.at(c.leader) + c.offset;
  return q;
}

void expect_same_kinematics(const HandSpec& expected, const HandSpec& actual, double tolerance) {
  EXPECT_EQ(actual.root, expected.root);
  EXPECT_EQ(link_names(actual), link_names(expected));
  ASSERT_EQ(joint_names(actual), joint_names(expected));
  for (std::size_t k = 0; k < expected.joints.size(); ++k) {
    const JointSpec& e = expected.joints[k];
    const JointSpec& a = actual.joints[k];
    SCOPED_TRACE("joint " + e.name);
    EXPECT_EQ(a.type, e.type);
    EXPECT_EQ(a.parent, e.parent);
    EXPECT_EQ(a.child, e.child);
    EXPECT_LT(max_abs(a.point_mm - e.point_mm), tolerance);
    EXPECT_LT(max_abs(a.axis_parent - e.axis_parent), tolerance);
    EXPECT_LT(max_abs(a.axis_child - e.axis_child), tolerance);
    EXPECT_LT(max_abs(a.reference - e.reference), tolerance);
    ASSERT_EQ(a.angles.size(), e.angles.size());
    for (std::size_t i = 0; i < e.angles.size(); ++i) {
      EXPECT_EQ(a.angles[i].name, e.angles[i].name);
      EXPECT_NEAR(a.angles[i].limits.lo, e.angles[i].limits.lo, tolerance);
      EXPECT_NEAR(a.angles[i].limits.hi, e.angles[i].limits.hi, tolerance);
      EXPECT_EQ(a.angles[i].limited, e.angles[i].limited);
    }
  }
  ASSERT_EQ(actual.couplings.size(), expected.couplings.size());
  for (std::size_t k = 0; k < expected.couplings.size(); ++k) {
    EXPECT_EQ(actual.couplings[k].leader, expected.couplings[k].leader);
    EXPECT_EQ(actual.couplings[k].follower, expected.couplings[k].follower);
    EXPECT_DOUBLE_EQ(actual.couplings[k].ratio, expected.couplings[k].ratio);
    EXPECT_DOUBLE_EQ(actual.couplings[k].offset, expected.couplings[k].offset);
  }
}

// --- temporary URDF files ------------------------------------------------------------------------

fs::path scratch_dir() {
  const fs::path dir = fs::path(::testing::TempDir()) / "taskgrasp_urdf_import_test";
  fs::create_directories(dir);
  return dir;
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path path = scratch_dir() / name;
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
  return path;
}

std::string robot(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n"; }

std::string revolute(const std::string& name, const std::string& parent, const std::string& child,
                     const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
                     const std::string& axis = "0 0 1", const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"revolute\">\n    <parent link=\"" + parent + "\"/>\n    <child link=\"" +
         child + "\"/>\n    <origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/>\n    <axis xyz=\"" + axis +
         "\"/>\n    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n" + extra + "  </joint>\n";
}

UrdfRequest request_for(const fs::path& path, std::vector<std::string> universal = {}) {
  UrdfRequest request;
  request.path = path;
  request.universal = std::move(universal);
  request.where = kWhere;
  return request;
}

/// Runs the import, expecting a SpecError at kWhere whose message contains `needle`.
void expect_import_error(const UrdfRequest& request, const std::string& needle) {
  try {
    import_urdf_hand(request);
    ADD_FAILURE() << "no error; expected one mentioning '" << needle << "'";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.where(), kWhere);
    EXPECT_NE(e.message().find(needle), std::string::npos) << "message: " << e.message();
  }
}

int line_of(const fs::path& file, const std::string& needle) {
  std::ifstream in(file);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find(needle) != std::string::npos) return n;
  return 0;
}

// --- sah.urdf against sah.yaml --------------------------------------------------------------------

TEST(UrdfImport, SahUrdfHasTheKinematicsOfSahYaml) {
  const HandSpec yaml = load_hand(kHands / "sah.yaml");
  const HandSpec urdf = import_urdf_hand(sah_request());
  expect_same_kinematics(yaml, urdf, 1e-12);
  EXPECT_TRUE(urdf.patches.empty());
  // Universal joints keep the URDF joint names as their (full) angle names.
  const JointSpec& mcp = joint_named(urdf, "index.mcp");
  EXPECT_EQ(mcp.type, JointType::kUniversal);
  ASSERT_EQ(mcp.angles.size(), 2u);
  EXPECT_EQ(mcp.angles[0].name, "index.mcp.abduction");
  EXPECT_EQ(mcp.angles[1].name, "index.mcp.flexion");
  // The intermediate links are gone.
  for (const auto& name : link_names(urdf)) EXPECT_EQ(name.find(".cross"), std::string::npos) << name;
}

TEST(UrdfImport, SahForwardKinematicsAgreeWithYamlAndWithTheUrdf) {
  const HandSpec yaml = load_hand(kHands / "sah.yaml");
  const HandSpec urdf = import_urdf_hand(sah_request());
  const auto model = urdf::parseURDFFile((kHands / "sah.urdf").string());
  ASSERT_TRUE(model);
  std::mt19937 rng(20120101);
  for (int sample = 0; sample < 200; ++sample) {
    const auto q = random_angles(yaml, rng);
    const auto from_yaml = forward_kinematics(yaml, q);
    const auto from_import = forward_kinematics(urdf, q);
    const auto from_urdf = urdf_forward_kinematics(*model, q);
    for (const auto& [link, frame] : from_yaml) {
      SCOPED_TRACE("sample " + std::to_string(sample) + ", link " + link);
      ASSERT_TRUE(from_import.count(link));
      ASSERT_TRUE(from_urdf.count(link));
      EXPECT_LT(max_abs(from_import.at(link).rotation - frame.rotation), 1e-9);
      EXPECT_LT(max_abs(from_import.at(link).position - frame.position), 1e-9);
      EXPECT_LT(max_abs(from_urdf.at(link).rotation - frame.rotation), 1e-9);
      EXPECT_LT(max_abs(from_urdf.at(link).position - frame.position), 1e-9);
    }
  }
}

TEST(UrdfImport, SahCollisionIsSahYamlsWithCapsulesAsCylindersAndSpheres) {
  const HandSpec yaml = load_hand(kHands / "sah.yaml");
  const HandSpec urdf = import_urdf_hand(sah_request());
  std::size_t expected_count = 0;
  const auto find = [&](const std::string& link, GeometrySpec::Shape shape, const Eigen::Vector3d& size,
                        const Eigen::Vector3d& position, const Eigen::Matrix3d* rotation) {
    for (const auto& g : urdf.collision) {
      if (g.link == link && g.shape == shape && max_abs(g.size_mm - size) < 1e-9 &&
          max_abs(g.pose.position_mm - position) < 1e-9 &&
          (rotation == nullptr || max_abs(g.pose.rotation - *rotation) < 1e-9)) {
        return true;
      }
    }
    return false;
  };
  for (const auto& g : yaml.collision) {
    SCOPED_TRACE("collision on " + g.link);
    if (g.shape == GeometrySpec::Shape::kCapsule) {
      expected_count += 3;
      const Eigen::Vector3d half = g.pose.rotation * Eigen::Vector3d(0, 0, g.size_mm.y() / 2);
      const Eigen::Vector3d sphere(g.size_mm.x(), 0, 0);
      EXPECT_TRUE(find(g.link, GeometrySpec::Shape::kCylinder, g.size_mm, g.pose.position_mm, &g.pose.rotation));
      EXPECT_TRUE(find(g.link, GeometrySpec::Shape::kSphere, sphere, g.pose.position_mm - half, nullptr));
      EXPECT_TRUE(find(g.link, GeometrySpec::Shape::kSphere, sphere, g.pose.position_mm + half, nullptr));
    } else {
      expected_count += 1;
      EXPECT_TRUE(find(g.link, g.shape, g.size_mm, g.pose.position_mm, &g.pose.rotation));
    }
  }
  EXPECT_EQ(urdf.collision.size(), expected_count);
}

TEST(UrdfImport, SahUrdfYamlLoadsAsSahYaml) {
  const HandSpec yaml = load_hand(kHands / "sah.yaml");
  const HandSpec via_urdf = load_hand(kHands / "sah_urdf.yaml");
  EXPECT_EQ(via_urdf.name, "sah");
  expect_same_kinematics(yaml, via_urdf, 1e-12);
  ASSERT_EQ(via_urdf.patches.size(), yaml.patches.size());
  for (std::size_t k = 0; k < yaml.patches.size(); ++k) {
    EXPECT_EQ(via_urdf.patches[k].name, yaml.patches[k].name);
    EXPECT_EQ(via_urdf.patches[k].link, yaml.patches[k].link);
    EXPECT_EQ(via_urdf.patches[k].patch, yaml.patches[k].patch);
  }
}

// An arm spec loaded with the URDF importer: "ok", or its error report.
std::string arm_report(const fs::path& arm_yaml) {
  taskgrasp::grammar::LoadOptions options;
  options.urdf_importer = import_urdf_hand;
  try {
    taskgrasp::grammar::load_spec_file(arm_yaml, options);
  } catch (const taskgrasp::grammar::SpecError& e) {
    return e.report();
  }
  return "ok";
}

TEST(UrdfImport, AnArmsLinksAreCheckedWhereTheyAreWritten) {
  // `validate` reads the arm's URDF too: a base_link or flange_link that is not there is an
  // error at its value, as the hand's `root:` is.
  const fs::path dir = fs::temp_directory_path() / ("tg_arm_links_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string urdf = (fs::path(TASKGRASP_SOURCE_DIR) / "specs/arms/tx90.urdf").string();
  const auto error_of = [&](const std::string& base, const std::string& flange) {
    std::ofstream(dir / "arm.yaml") << "kind: arm\nname: a\nurdf: " << urdf << "\nbase_link: " << base << "\nflange_link: " << flange << "\n";
    return arm_report(dir / "arm.yaml");
  };
  const std::string arm = (dir / "arm.yaml").string();
  const std::string shown = taskgrasp::grammar::display_path(urdf);  // as every message names the URDF
  EXPECT_EQ(error_of("base_link", "flange"), "ok");
  EXPECT_EQ(error_of("base_lnk", "flange"),
            arm + ":4:12: error: base_link 'base_lnk' is not a link of URDF file '" + shown + "' (did you mean 'base_link'?)");
  EXPECT_EQ(error_of("base_link", "flang"),
            arm + ":5:14: error: flange_link 'flang' is not a link below base_link 'base_link' in URDF file '" + shown + "' (did you mean 'flange'?)");
  // Both misspelt: a load that goes on after errors tells both, the flange checked against
  // every link of the URDF (a bad base_link hid it before).
  std::ofstream(dir / "arm.yaml") << "kind: arm\nname: a\nurdf: " << urdf << "\nbase_link: base_lnk\nflange_link: flang\n";
  taskgrasp::grammar::LoadOptions options;
  options.urdf_importer = import_urdf_hand;
  options.max_errors = 20;
  try {
    taskgrasp::grammar::load_spec_file(dir / "arm.yaml", options);
    ADD_FAILURE() << "loaded";
  } catch (const taskgrasp::grammar::SpecError& e) {
    EXPECT_EQ(e.report(), arm + ":4:12: error: base_link 'base_lnk' is not a link of URDF file '" + shown + "' (did you mean 'base_link'?)\n" +
                              arm + ":5:14: error: flange_link 'flang' is not a link of URDF file '" + shown + "' (did you mean 'flange'?)");
  }
  fs::remove_all(dir);
}

TEST(UrdfImport, MalformedXmlIsReportedAtItsUrdfLine) {
  // urdfdom says only "Error reading end tag."; TinyXML-2, read first, gives the line, and the
  // error is included from the `urdf:` that names the file. The column is the construct's in
  // error: the element a wrong end tag closes, or what the file's end leaves open.
  const fs::path dir = fs::temp_directory_path() / ("tg_arm_xml_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "arm.yaml") << "kind: arm\nname: a\nurdf: arm.urdf\nbase_link: a\nflange_link: a\n";
  const auto report_of = [&](const std::string& urdf_text) {
    std::ofstream(dir / "arm.urdf") << urdf_text;
    return arm_report(dir / "arm.yaml");
  };
  const std::string urdf = taskgrasp::grammar::display_path(fs::canonical(dir / "arm.yaml").parent_path().string() + "/arm.urdf");
  const std::string tail = "\n  included from " + taskgrasp::grammar::display_path((dir / "arm.yaml").string()) + ":3:7";
  const std::string head = ": error: URDF file '" + urdf + "' is not well-formed XML: ";
  EXPECT_EQ(report_of("<robot name=\"x\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n"),
            urdf + ":2:3" + head + "the <link> element that starts here is closed by another element's end tag" + tail);
  // A file cut short: TinyXML-2 names the innermost open element's line.
  EXPECT_EQ(report_of("<robot name=\"x\">\n  <link name=\"a\">\n    <visual>\n"),
            urdf + ":3:5" + head + "the <visual> element that starts here is never closed (the file ends first)" + tail);
  EXPECT_EQ(report_of("<robot name=\"x\">\n  <link name=\"a\"/> <!-- the base\n</robot>\n"),
            urdf + ":2:20" + head + "the comment that starts here never ends (the file ends first)" + tail);
  // No construct to point at: the line alone.
  EXPECT_EQ(report_of("<robot name=\"x\">\n  <link name=\"a\"/> <\n</robot>\n"),
            urdf + ":2" + head + "an element here cannot be read (a tag left open, or a '<' that begins no tag)" + tail);
  fs::remove_all(dir);
}

TEST(UrdfImport, AUniversalJointsMistakeIsReportedAtItsName) {
  // A misspelt name in `universal:` is an error at that name, not at the `urdf:` key.
  const fs::path dir = fs::temp_directory_path() / ("tg_universal_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string urdf = fs::absolute(kHands / "sah.urdf").lexically_normal().string();
  std::ofstream(dir / "hand.yaml") << "kind: hand\nname: h\nurdf: " << urdf << "\nroot: palm\n"
                                   << "universal: [ring.mcp, middle.mcp,\n            index.mpc, thumb.mcp]\n";
  taskgrasp::grammar::LoadOptions options;
  options.urdf_importer = import_urdf_hand;
  std::string report = "ok";
  try {
    taskgrasp::grammar::load_spec_file(dir / "hand.yaml", options);
  } catch (const taskgrasp::grammar::SpecError& e) {
    report = e.report();
  }
  EXPECT_EQ(report.substr(0, report.find(" error:")), (dir / "hand.yaml").string() + ":6:13:") << report;
  EXPECT_NE(report.find("universal joint 'index.mpc' needs exactly two URDF joints"), std::string::npos) << report;
  fs::remove_all(dir);
}

TEST(UrdfImport, ElementsPointAtTheirUrdfLines) {
  const HandSpec urdf = import_urdf_hand(sah_request());
  const fs::path file = fs::absolute(kHands / "sah.urdf").lexically_normal();
  const JointSpec& pip = joint_named(urdf, "index.pip");
  EXPECT_EQ(pip.where.file, file.string());
  EXPECT_EQ(pip.where.line, line_of(file, "<joint name=\"index.pip\""));
  EXPECT_EQ(pip.where.column, 3);
  const JointSpec& mcp = joint_named(urdf, "thumb.mcp");
  EXPECT_EQ(mcp.where.line, line_of(file, "<joint name=\"thumb.mcp.abduction\""));
  EXPECT_EQ(mcp.angles.at(1).where.line, line_of(file, "<joint name=\"thumb.mcp.flexion\""));
  EXPECT_EQ(urdf.links.at(0).where.line, line_of(file, "<link name=\"palm\""));
  ASSERT_FALSE(urdf.couplings.empty());
  EXPECT_EQ(urdf.couplings[0].where.line, line_of(file, "<joint name=\"ring.dip\""));
  EXPECT_GT(urdf.collision.at(0).where.line, urdf.links.at(0).where.line);
}

// --- the mapping on small URDFs -------------------------------------------------------------------

TEST(UrdfImport, LinksAreListedDepthFirstInFileOrder) {
  // Joints appear in the file in the order z_joint, a_joint (not alphabetical).
  const fs::path path = write_file("order.urdf", robot(
      "  <link name=\"base\"/>\n  <link name=\"zz\"/>\n  <link name=\"zz2\"/>\n  <link name=\"aa\"/>\n"
      "  <!-- <joint name=\"commented\" type=\"floating\"> is not a joint -->\n" +
      revolute("z_joint", "base", "zz") + revolute("a_joint", "base", "aa") + revolute("z2_joint", "zz", "zz2")));
  const HandSpec hand = import_urdf_hand(request_for(path));
  EXPECT_EQ(hand.root, "base");
  EXPECT_EQ(link_names(hand), (std::vector<std::string>{"base", "zz", "zz2", "aa"}));
  EXPECT_EQ(joint_names(hand), (std::vector<std::string>{"z_joint", "z2_joint", "a_joint"}));
  EXPECT_EQ(joint_named(hand, "a_joint").where.line, line_of(path, "<joint name=\"a_joint\""));
}

TEST(UrdfImport, MapsJointTypesUnitsMimicAndGeometry) {
  write_file("meshes/part.stl", "solid part\nendsolid part\n");
  const fs::path path = write_file("types.urdf", robot(
      "  <link name=\"base\">\n"
      "    <collision><origin xyz=\"0.01 0.02 0.03\" rpy=\"0 0 1.5707963267948966\"/>"
      "<geometry><box size=\"0.1 0.2 0.3\"/></geometry></collision>\n"
      "    <collision><geometry><mesh filename=\"meshes/part.stl\" scale=\"0.001 0.001 0.001\"/></geometry></collision>\n"
      "  </link>\n"
      "  <link name=\"a\"><collision><geometry><cylinder radius=\"0.005\" length=\"0.04\"/></geometry></collision></link>\n"
      "  <link name=\"b\"><collision><geometry><sphere radius=\"0.002\"/></geometry></collision></link>\n"
      "  <link name=\"c\"/>\n  <link name=\"d\"/>\n"
      "  <joint name=\"spin\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/>"
      "<origin xyz=\"0.1 0 0\" rpy=\"0 0 0\"/><axis xyz=\"0 0 2\"/></joint>\n"
      "  <joint name=\"slide\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
      "<origin xyz=\"0 0.05 0\" rpy=\"1.5707963267948966 0 0\"/><axis xyz=\"1 0 0\"/>"
      "<limit lower=\"-0.01\" upper=\"0.02\" effort=\"1\" velocity=\"1\"/>"
      "<mimic joint=\"spin\" multiplier=\"0.5\" offset=\"0.001\"/></joint>\n"
      "  <joint name=\"weld\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/>"
      "<origin xyz=\"0 0 0.001\" rpy=\"0 0 0\"/></joint>\n" +
      revolute("bend", "c", "d", "0 0 0", "0 0 0", "0 1 0", "    <mimic joint=\"spin\" multiplier=\"-2\" offset=\"0.25\"/>\n")));
  const HandSpec hand = import_urdf_hand(request_for(path));
  ASSERT_EQ(joint_names(hand), (std::vector<std::string>{"spin", "slide", "weld", "bend"}));

  const JointSpec& spin = joint_named(hand, "spin");
  EXPECT_EQ(spin.type, JointType::kRevolute);
  EXPECT_LT(max_abs(spin.point_mm - Eigen::Vector3d(100, 0, 0)), 1e-12);
  EXPECT_LT(max_abs(spin.axis_child - Eigen::Vector3d::UnitZ()), 1e-15);  // normalised
  ASSERT_EQ(spin.angles.size(), 1u);
  EXPECT_FALSE(spin.angles[0].limited);

  const JointSpec& slide = joint_named(hand, "slide");
  EXPECT_EQ(slide.type, JointType::kPrismatic);
  EXPECT_LT(max_abs(slide.point_mm - Eigen::Vector3d(0, 50, 0)), 1e-12);
  EXPECT_NEAR(slide.angles.at(0).limits.lo, -10, 1e-12);
  EXPECT_NEAR(slide.angles.at(0).limits.hi, 20, 1e-12);
  EXPECT_TRUE(slide.angles.at(0).limited);
  // Rx(90 deg): R_ref = R_o, v = a, u = R_o a.
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_LT(max_abs(slide.reference - rx), 1e-12);
  EXPECT_LT(max_abs(slide.axis_parent - rx * Eigen::Vector3d::UnitX()), 1e-12);

  const JointSpec& weld = joint_named(hand, "weld");
  EXPECT_EQ(weld.type, JointType::kFixed);
  EXPECT_TRUE(weld.angles.empty());
  EXPECT_LT(max_abs(weld.point_mm - Eigen::Vector3d(0, 0, 1)), 1e-12);

  ASSERT_EQ(hand.couplings.size(), 2u);
  EXPECT_EQ(hand.couplings[0].leader, "spin");
  EXPECT_EQ(hand.couplings[0].follower, "slide");
  EXPECT_DOUBLE_EQ(hand.couplings[0].ratio, 500.0);  // mm per rad
  EXPECT_DOUBLE_EQ(hand.couplings[0].offset, 1.0);   // mm
  EXPECT_EQ(hand.couplings[1].follower, "bend");
  EXPECT_DOUBLE_EQ(hand.couplings[1].ratio, -2.0);
  EXPECT_DOUBLE_EQ(hand.couplings[1].offset, 0.25);

  ASSERT_EQ(hand.collision.size(), 4u);
  const GeometrySpec& box = hand.collision[0];
  EXPECT_EQ(box.link, "base");
  EXPECT_EQ(box.shape, GeometrySpec::Shape::kBox);
  EXPECT_LT(max_abs(box.size_mm - Eigen::Vector3d(100, 200, 300)), 1e-12);
  EXPECT_LT(max_abs(box.pose.position_mm - Eigen::Vector3d(10, 20, 30)), 1e-12);
  EXPECT_LT(max_abs(box.pose.rotation - Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()), 1e-12);
  EXPECT_EQ(box.where.line, line_of(path, "rpy=\"0 0 1.5707963267948966\"/>"));
  const GeometrySpec& mesh = hand.collision[1];
  EXPECT_EQ(mesh.shape, GeometrySpec::Shape::kMesh);
  EXPECT_EQ(mesh.mesh_path, (scratch_dir() / "meshes" / "part.stl").lexically_normal().string());
  EXPECT_TRUE(fs::path(mesh.mesh_path).is_absolute());
  EXPECT_DOUBLE_EQ(mesh.mesh_scale, 1.0);  // vertices in mm
  EXPECT_EQ(hand.collision[2].shape, GeometrySpec::Shape::kCylinder);
  EXPECT_LT(max_abs(hand.collision[2].size_mm - Eigen::Vector3d(5, 40, 0)), 1e-12);
  EXPECT_EQ(hand.collision[3].shape, GeometrySpec::Shape::kSphere);
  EXPECT_LT(max_abs(hand.collision[3].size_mm - Eigen::Vector3d(2, 0, 0)), 1e-12);
}

TEST(UrdfImport, RootMayBeALinkBelowTheUrdfRoot) {
  const fs::path path = write_file("world.urdf", robot(
      "  <link name=\"world\"/>\n  <link name=\"palm\"/>\n  <link name=\"finger\"/>\n"
      "  <joint name=\"mount\" type=\"floating\"><parent link=\"world\"/><child link=\"palm\"/></joint>\n" +
      revolute("knuckle", "palm", "finger")));
  UrdfRequest request = request_for(path);
  request.root = "palm";
  const HandSpec hand = import_urdf_hand(request);
  EXPECT_EQ(hand.root, "palm");
  EXPECT_EQ(link_names(hand), (std::vector<std::string>{"palm", "finger"}));
  // From the URDF root, the floating joint is in the way.
  expect_import_error(request_for(path), "floating");
}

// --- errors ---------------------------------------------------------------------------------------

TEST(UrdfImportErrors, MissingFile) {
  expect_import_error(request_for(scratch_dir() / "no_such_hand.urdf"), "not found");
}

TEST(UrdfImportErrors, UnparsableFile) {
  // Malformed XML: at its line in the URDF, included from the request's `urdf:`.
  const fs::path garbage = write_file("garbage.urdf", "<robot name=\"x\">\n<link name=\"a\">");
  try {
    import_urdf_hand(request_for(garbage));
    ADD_FAILURE() << "no error";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.where(), (taskgrasp::grammar::SourceLocation{garbage.string(), 2, 1})) << "the <link> left open";
    EXPECT_EQ(e.chain(), taskgrasp::grammar::IncludeChain{kWhere});
    EXPECT_NE(e.message().find("is not well-formed XML"), std::string::npos) << e.message();
  }
  expect_import_error(request_for(write_file("two_roots.urdf", robot("  <link name=\"a\"/>\n  <link name=\"b\"/>\n"))),
                      "cannot parse");
}

// urdfdom's TinyXML recurses per element: 60000 deep crashed it. Refused before it parses,
// at once; 1000 deep (one inside the robot less than the bound) still parses.
TEST(UrdfImportErrors, NestingDeeperThan1000ElementsIsRefusedBeforeParsing) {
  const auto nested = [](int n) {
    std::string s = "<robot name=\"x\"><link name=\"a\"/>";
    for (int i = 0; i < n; ++i) s += "<a>";
    for (int i = 0; i < n; ++i) s += "</a>";
    return s + "</robot>";
  };
  const auto start = std::chrono::steady_clock::now();
  expect_import_error(request_for(write_file("deep.urdf", nested(100000))), "nests elements more than 1000 deep (at line 1, column 3030;");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  try {
    import_urdf_hand(request_for(write_file("deep_ok.urdf", nested(999))));
  } catch (const SpecError& e) {
    EXPECT_EQ(e.message().find("nests"), std::string::npos) << e.message();
  }
}

TEST(UrdfImportErrors, UniversalPairNotFound) {
  UrdfRequest request = sah_request();
  request.universal.push_back("index.knuckle");
  expect_import_error(request, "universal joint 'index.knuckle' needs exactly two URDF joints");
  request = sah_request();
  request.universal.push_back("index.pip");  // a real joint, not a pair
  expect_import_error(request, "index.pip");
  request = sah_request();
  request.universal.push_back("index.mcp");
  expect_import_error(request, "listed twice");
}

TEST(UrdfImportErrors, UniversalPairNotInSeries) {
  const fs::path path = write_file("parallel.urdf", robot(
      "  <link name=\"palm\"/>\n  <link name=\"a\"/>\n  <link name=\"b\"/>\n" + revolute("j.x", "palm", "a", "0 0 0", "0 0 0", "1 0 0") +
      revolute("j.y", "palm", "b", "0 0 0", "0 0 0", "0 1 0")));
  expect_import_error(request_for(path, {"j"}), "not in series");
}

TEST(UrdfImportErrors, UniversalPairWithOffsetOrParallelAxes) {
  const std::string links = "  <link name=\"palm\"/>\n  <link name=\"cross\"/>\n  <link name=\"finger\"/>\n";
  const fs::path offset = write_file("offset.urdf", robot(
      links + revolute("j.x", "palm", "cross", "0 0 0", "0 0 0", "1 0 0") +
      revolute("j.y", "cross", "finger", "0.01 0 0", "0 0 0", "0 1 0")));
  expect_import_error(request_for(offset, {"j"}), "zero origin translation");
  const fs::path parallel = write_file("parallel_axes.urdf", robot(
      links + revolute("j.x", "palm", "cross", "0 0 0", "0 0 0", "1 0 0") +
      revolute("j.y", "cross", "finger", "0 0 0", "0 0 0", "1 0 0")));
  expect_import_error(request_for(parallel, {"j"}), "not orthogonal");
  const fs::path good = write_file("good_universal.urdf", robot(
      links + revolute("j.x", "palm", "cross", "0 0 0.1", "0 0 0", "1 0 0") +
      revolute("j.y", "cross", "finger", "0 0 0", "0 0 0", "0 1 0")));
  const HandSpec hand = import_urdf_hand(request_for(good, {"j"}));
  EXPECT_EQ(link_names(hand), (std::vector<std::string>{"palm", "finger"}));
  ASSERT_EQ(hand.joints.size(), 1u);
  EXPECT_EQ(hand.joints[0].type, JointType::kUniversal);
  EXPECT_EQ(hand.joints[0].child, "finger");
  EXPECT_LT(max_abs(hand.joints[0].point_mm - Eigen::Vector3d(0, 0, 100)), 1e-12);
}

TEST(UrdfImportErrors, UnsupportedJointTypes) {
  for (const std::string type : {"floating", "planar"}) {
    const fs::path path = write_file(type + ".urdf", robot(
        "  <link name=\"palm\"/>\n  <link name=\"a\"/>\n  <joint name=\"odd\" type=\"" + type +
        "\"><parent link=\"palm\"/><child link=\"a\"/><axis xyz=\"0 0 1\"/>"
        "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"));
    expect_import_error(request_for(path), "has type " + type);
  }
}

TEST(UrdfImportErrors, MimicOfUnknownJoint) {
  const fs::path path = write_file("mimic.urdf", robot(
      "  <link name=\"palm\"/>\n  <link name=\"a\"/>\n" +
      revolute("follower", "palm", "a", "0 0 0", "0 0 0", "0 0 1", "    <mimic joint=\"leader\"/>\n")));
  expect_import_error(request_for(path), "mimics unknown joint 'leader'");
}

TEST(UrdfImportErrors, PackageUriAndMissingMesh) {
  const fs::path package = write_file("package.urdf", robot(
      "  <link name=\"palm\"><collision><geometry><mesh filename=\"package://sah/palm.stl\"/></geometry></collision></link>\n"));
  expect_import_error(request_for(package), "package://");
  const fs::path missing = write_file("missing_mesh.urdf", robot(
      "  <link name=\"palm\"><collision><geometry><mesh filename=\"nowhere/palm.stl\"/></geometry></collision></link>\n"));
  expect_import_error(request_for(missing), "not found");
}

TEST(UrdfImportErrors, UnknownRoot) {
  UrdfRequest request = sah_request();
  request.root = "plam";
  expect_import_error(request, "did you mean 'palm'");
}

}  // namespace
