// URDF -> HandSpec, per the "Joint kinematics" convention of docs/spec-language.md.
//
// A URDF joint moves its child by  T_child = T_parent * Origin(p, R_o) * Motion(a, q),
// so for a revolute joint  R_child = R_parent R_o Rot(a, q) = R_parent Rot(R_o a, q) R_o:
// that is the convention's revolute joint with u = R_o a, v = a, R_ref = R_o. Two revolute
// joints in series through a massless "cross" link with no offset between them,
//   R_child = R_parent R_c Rot(a1, q1) R_k Rot(a2, q2) = R_parent Rot(R_c a1, q1) (R_c R_k) Rot(a2, q2),
// are the convention's universal joint with u = R_c a1, v = a2, R_ref = R_c R_k.

#include "taskgrasp/compiler/urdf_import.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace taskgrasp::compiler {
namespace {

namespace fs = std::filesystem;
using grammar::CouplingSpec;
using grammar::GeometrySpec;
using grammar::HandSpec;
using grammar::JointAngleSpec;
using grammar::JointSpec;
using grammar::JointType;
using grammar::LinkSpec;
using grammar::SourceLocation;
using grammar::SpecError;

constexpr double kMmPerMetre = 1000.0;
constexpr double kPi = 3.14159265358979323846;
/// Largest origin offset (m) between the two joints of a universal pair, and largest cosine
/// between their axes, that still count as zero.
constexpr double kUniversalTolerance = 1e-9;

// ---------------------------------------------------------------------------------------------
// Element locations. urdfdom keeps no line numbers, so the text is scanned once (after urdfdom
// accepted it) for the <robot>, top-level <link>/<joint> and <link><collision> start tags.

struct ElementLocations {
  SourceLocation robot;
  std::unordered_map<std::string, SourceLocation> links;
  std::unordered_map<std::string, SourceLocation> joints;
  std::unordered_map<std::string, std::size_t> joint_order;  ///< index of the <joint> in the file
  std::unordered_map<std::string, std::vector<SourceLocation>> collisions;  ///< per link, in order
  /// The first start tag nested kMaxElementDepth deep, if any (file empty when none).
  SourceLocation too_deep;
  /// What the file leaves open at its end, innermost first found: a comment, CDATA section,
  /// processing instruction or tag never ended ("comment", ...), else the innermost element
  /// never closed ("<link>", `unclosed_element`); `unclosed_at` has an empty file when nothing
  /// is left open. TinyXML-2 reports such an error at the line where the construct starts,
  /// without a column.
  std::string unclosed;
  bool unclosed_element = false;
  SourceLocation unclosed_at;
};

// urdfdom's TinyXML parses recursively: 60000 nested elements overflowed its stack (a
// segfault after 10 s), 30000 took 15 s. A URDF nests 4 or 5 deep; the scan, linear, stops
// one before urdfdom sees it.
constexpr int kMaxElementDepth = 1000;

std::string decode_xml_entities(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    static constexpr std::pair<std::string_view, char> kEntities[] = {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
    bool matched = false;
    for (const auto& [entity, c] : kEntities) {
      if (s.substr(i, entity.size()) == entity) {
        out += c;
        i += entity.size() - 1;
        matched = true;
        break;
      }
    }
    if (!matched) out += '&';
  }
  return out;
}

ElementLocations scan_element_locations(const std::string& text, const std::string& file) {
  ElementLocations out;
  out.robot = {file, 0, 0};
  std::vector<std::size_t> line_starts{0};
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_starts.push_back(i + 1);
  }
  const auto location_at = [&](std::size_t offset) {
    const auto it = std::upper_bound(line_starts.begin(), line_starts.end(), offset);
    const auto line = static_cast<std::size_t>(it - line_starts.begin());
    return SourceLocation{file, static_cast<int>(line), static_cast<int>(offset - line_starts[line - 1] + 1)};
  };
  const auto starts_with = [&](std::size_t at, std::string_view prefix) {
    return text.compare(at, prefix.size(), prefix) == 0;
  };
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };

  int depth = 0;
  std::vector<std::pair<std::string, std::size_t>> open;  // elements open, with their offsets
  std::string current_link;  // the top-level <link> being read, if any
  std::size_t joint_index = 0;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    const std::size_t construct_start = i;
    std::string construct;  // what `skip_past` skips, for the unclosed report
    const auto skip_past = [&](std::string_view terminator) {
      const std::size_t end = text.find(terminator, i);
      if (end == std::string::npos) {
        out.unclosed = construct;
        out.unclosed_at = location_at(construct_start);
        return std::string::npos;
      }
      return end + terminator.size();
    };
    if (starts_with(i, "<!--")) {
      construct = "comment";
      i = skip_past("-->");
    } else if (starts_with(i, "<![CDATA[")) {
      construct = "CDATA section";
      i = skip_past("]]>");
    } else if (starts_with(i, "<?")) {
      construct = "processing instruction";
      i = skip_past("?>");
    } else if (starts_with(i, "<!")) {
      construct = "declaration";
      i = skip_past(">");
    } else if (starts_with(i, "</")) {
      depth = std::max(0, depth - 1);
      if (!open.empty()) open.pop_back();
      if (depth <= 1) current_link.clear();
      construct = "end tag";
      i = skip_past(">");
    } else {
      // A start tag: its name, then attributes up to '>' or '/>' (quoted values may hold '>').
      const std::size_t tag_start = i;
      std::size_t p = i + 1;
      while (p < text.size() && !is_space(text[p]) && text[p] != '/' && text[p] != '>') ++p;
      const std::string tag = text.substr(i + 1, p - i - 1);
      if (tag.empty()) {  // a '<' that begins no tag: the XML parser's error, not an element
        ++i;
        continue;
      }
      std::map<std::string, std::string> attributes;
      bool self_closing = false;
      bool complete = false;
      while (p < text.size()) {
        while (p < text.size() && is_space(text[p])) ++p;
        if (p >= text.size()) break;
        if (text[p] == '>') {
          complete = true;
          break;
        }
        if (text[p] == '/' && p + 1 < text.size() && text[p + 1] == '>') {
          self_closing = true;
          complete = true;
          ++p;
          break;
        }
        const std::size_t name_start = p;
        while (p < text.size() && !is_space(text[p]) && text[p] != '=' && text[p] != '>' && text[p] != '/') ++p;
        const std::string attribute = text.substr(name_start, p - name_start);
        while (p < text.size() && is_space(text[p])) ++p;
        if (p < text.size() && text[p] == '=') {
          ++p;
          while (p < text.size() && is_space(text[p])) ++p;
          if (p < text.size() && (text[p] == '"' || text[p] == '\'')) {
            const char quote = text[p];
            const std::size_t end = text.find(quote, p + 1);
            if (end == std::string::npos) break;
            attributes[attribute] = decode_xml_entities(std::string_view(text).substr(p + 1, end - p - 1));
            p = end + 1;
            continue;
          }
        }
        if (p == name_start) ++p;  // stray character: make progress
      }
      if (!complete) {
        out.unclosed = "<" + tag + "> start tag";
        out.unclosed_at = location_at(tag_start);
        return out;
      }
      const SourceLocation where = location_at(tag_start);
      if (depth >= kMaxElementDepth) {
        out.too_deep = where;
        return out;
      }
      if (depth == 0 && tag == "robot") {
        out.robot = where;
      } else if (depth == 1) {
        current_link.clear();
        const auto name = attributes.find("name");
        if (name != attributes.end()) {
          if (tag == "link") {
            out.links.emplace(name->second, where);
            current_link = name->second;
          } else if (tag == "joint") {
            out.joints.emplace(name->second, where);
            out.joint_order.emplace(name->second, joint_index++);
          }
        }
      } else if (depth == 2 && tag == "collision" && !current_link.empty()) {
        out.collisions[current_link].push_back(where);
      }
      if (!self_closing) {
        ++depth;
        open.emplace_back(tag, tag_start);
      }
      i = p + 1;
    }
    if (i == std::string::npos) return out;
  }
  if (!open.empty()) {
    out.unclosed = "<" + open.back().first + ">";
    out.unclosed_element = true;
    out.unclosed_at = location_at(open.back().second);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// TinyXML-2's error, in words, and where. Its ErrorStr() is "Error=XML_ERROR_MISMATCHED_ELEMENT
// ErrorID=14 (0xe) Line number=18: XMLElement name=link", its line that of the construct in
// error's start, and it gives no column: the column is that construct's, found on the line (the
// element's start tag; what the scan left open at the file's end), else 0 (the line alone).
struct XmlError {
  int line = 0;
  int column = 0;
  std::string words;
};

XmlError xml_error(const tinyxml2::XMLDocument& xml, const std::string& text, const ElementLocations& scanned) {
  XmlError out;
  out.line = xml.ErrorLineNum();
  const std::string str = xml.ErrorStr() ? xml.ErrorStr() : "";
  std::string element;
  if (const auto at = str.find("XMLElement name="); at != std::string::npos) {
    element = str.substr(at + 16);
    element = element.substr(0, element.find_first_of(" \n"));
  }
  // A construct the file leaves open, starting on the error's line: the file ended inside it.
  if (!scanned.unclosed_at.file.empty() && scanned.unclosed_at.line == out.line &&
      xml.ErrorID() != tinyxml2::XML_ERROR_MISMATCHED_ELEMENT) {
    out.column = scanned.unclosed_at.column;
    out.words = scanned.unclosed_element ? "the " + scanned.unclosed + " element that starts here is never closed (the file ends first)"
                                         : "the " + scanned.unclosed + " that starts here never ends (the file ends first)";
    return out;
  }
  switch (xml.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      out.words = "the <" + element + "> element that starts here is closed by another element's end tag";
      break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      out.words = "an attribute of " + (element.empty() ? std::string("an element") : "<" + element + ">") +
                  " cannot be read (a value needs quotes at both ends)";
      break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
    case tinyxml2::XML_ERROR_PARSING:
      out.words = "an element here cannot be read (a tag left open, or a '<' that begins no tag)";
      break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
      out.words = "a comment here cannot be read (it needs '<!--' ... '-->')";
      break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      out.words = "the file holds no element";
      break;
    default:
      out.words = std::string(xml.ErrorName()) + (element.empty() ? "" : " (<" + element + ">)");
  }
  if (element.empty() || out.line < 1) return out;
  std::size_t start = 0;
  for (int line = 1; line < out.line && start != std::string::npos; ++line) {
    start = text.find('\n', start);
    if (start != std::string::npos) ++start;
  }
  if (start == std::string::npos) return out;
  const std::size_t end = text.find('\n', start);
  const std::size_t tag = text.substr(start, end == std::string::npos ? std::string::npos : end - start).find("<" + element);
  if (tag != std::string::npos) out.column = static_cast<int>(tag) + 1;
  return out;
}

// urdfdom reports its errors through console_bridge; collect them for the SpecError message.

class CollectingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

std::mutex& console_bridge_mutex() {
  static std::mutex mutex;
  return mutex;
}

urdf::ModelInterfaceSharedPtr parse_urdf_text(const std::string& text, std::vector<std::string>& errors) {
  const std::lock_guard<std::mutex> lock(console_bridge_mutex());
  CollectingOutputHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    handler.errors.emplace_back(e.what());
    model.reset();
  } catch (...) {
    handler.errors.emplace_back("unknown exception from urdfdom");
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  errors = std::move(handler.errors);
  return model;
}

// ---------------------------------------------------------------------------------------------

Eigen::Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Matrix3d to_eigen(const urdf::Rotation& r) {
  Eigen::Quaterniond q(r.w, r.x, r.y, r.z);
  if (q.norm() == 0.0) return Eigen::Matrix3d::Identity();
  q.normalize();
  return q.toRotationMatrix();
}

std::string format_vector(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

const char* urdf_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

/// One fused universal joint: its name and the two URDF joints, in kinematic order.
struct Fusion {
  std::string name;
  SourceLocation where;              ///< its name in the hand's `universal:` list
  urdf::JointConstSharedPtr first;   ///< parent -> cross
  urdf::JointConstSharedPtr second;  ///< cross -> child
  bool emitted = false;
};

class Importer {
 public:
  explicit Importer(const grammar::UrdfRequest& request) : request_(request) {}

  HandSpec run() {
    std::error_code ec;
    path_ = fs::absolute(request_.path, ec).lexically_normal();
    if (ec) path_ = request_.path;
    file_ = path_.string();
    shown_ = grammar::display_path(file_);
    read_and_parse();
    choose_root();
    prepare_fusions();
    traverse();
    add_couplings();
    for (const auto& fusion : fusions_) {
      if (!fusion.emitted) {
        throw SpecError(fusion.where, "universal joint '" + fusion.name + "': its URDF joints '" + fusion.first->name + "' and '" +
                                          fusion.second->name + "' are not below the root link '" + hand_.root + "'");
      }
    }
    hand_.name = model_->getName();
    hand_.source_file = file_;
    hand_.where = locations_.robot;
    return std::move(hand_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw SpecError(request_.where, message); }

  SourceLocation joint_location(const std::string& name) const {
    const auto it = locations_.joints.find(name);
    return it != locations_.joints.end() ? it->second : SourceLocation{file_, 0, 0};
  }
  SourceLocation link_location(const std::string& name) const {
    const auto it = locations_.links.find(name);
    return it != locations_.links.end() ? it->second : SourceLocation{file_, 0, 0};
  }
  std::string describe_joint(const std::string& name) const {
    return "URDF joint '" + name + "' (" + joint_location(name).str() + ")";
  }
  std::string describe_link(const std::string& name) const {
    return "URDF link '" + name + "' (" + link_location(name).str() + ")";
  }
  std::size_t file_order(const std::string& joint) const {
    const auto it = locations_.joint_order.find(joint);
    return it != locations_.joint_order.end() ? it->second : std::numeric_limits<std::size_t>::max();
  }
  std::vector<std::string> joint_names() const {
    std::vector<std::string> names;
    for (const auto& [name, joint] : model_->joints_) names.push_back(name);
    return names;
  }
  std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) const {
    const std::string best = grammar::closest_match(word, candidates);
    return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
  }

  void read_and_parse() {
    std::error_code ec;
    if (!fs::exists(path_, ec)) fail("URDF file '" + shown_ + "' not found");
    if (fs::is_directory(path_, ec)) fail("URDF path '" + shown_ + "' is a directory, not a file");
    std::ifstream in(path_, std::ios::binary);
    if (!in) fail("cannot read URDF file '" + shown_ + "'");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text_ = buffer.str();
    locations_ = scan_element_locations(text_, file_);
    if (!locations_.too_deep.file.empty())
      fail("URDF file '" + shown_ + "' nests elements more than " + std::to_string(kMaxElementDepth) + " deep (at line " +
           std::to_string(locations_.too_deep.line) + ", column " + std::to_string(locations_.too_deep.column) +
           "; a URDF needs about 5); it is not parsed");

    // Malformed XML, read first with TinyXML-2 (the parser urdfdom itself uses), is reported at
    // its line in the URDF: urdfdom would only say "Error reading end tag.".
    {
      tinyxml2::XMLDocument xml;
      if (xml.Parse(text_.data(), text_.size()) != tinyxml2::XML_SUCCESS) {
        grammar::IncludeChain chain = request_.chain;
        chain.push_back(request_.where);
        const XmlError error = xml_error(xml, text_, locations_);
        throw SpecError({path_.string(), error.line, error.column}, "URDF file '" + shown_ + "' is not well-formed XML: " + error.words,
                        chain);
      }
    }
    std::vector<std::string> errors;
    model_ = parse_urdf_text(text_, errors);
    if (!model_) {
      fail("cannot parse URDF file '" + shown_ + "': " + (errors.empty() ? std::string("urdfdom gave no details") : join(errors, "; ")));
    }
    if (!model_->getRoot()) fail("URDF file '" + shown_ + "' has no root link");
  }

  void choose_root() {
    const std::string urdf_root = model_->getRoot()->name;
    hand_.root = request_.root.empty() ? urdf_root : request_.root;
    if (!model_->getLink(hand_.root)) {
      std::vector<std::string> names;
      for (const auto& [name, link] : model_->links_) names.push_back(name);
      throw SpecError(request_.root_where.file.empty() ? request_.where : request_.root_where,
                      request_.root_key + " '" + hand_.root + "' is not a link of URDF file '" + shown_ + "'" + did_you_mean(hand_.root, names));
    }
  }

  void prepare_fusions() {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < request_.universal.size(); ++i) {
      const std::string& name = request_.universal[i];
      // A fusion's mistakes are reported at its name in `universal:`.
      const SourceLocation where = i < request_.universal_where.size() ? request_.universal_where[i] : request_.where;
      const auto fail = [&](const std::string& message) { throw SpecError(where, message); };
      if (!seen.insert(name).second) fail("universal joint '" + name + "' is listed twice");
      if (model_->joints_.count(name) != 0) {
        fail("universal joint '" + name + "' has the name of " + describe_joint(name) +
             "; the universal joint is made of URDF joints named '" + name + ".<angle>'");
      }
      std::vector<urdf::JointConstSharedPtr> pair;
      const std::string prefix = name + ".";
      for (const auto& [joint_name, joint] : model_->joints_) {
        if (joint_name.size() > prefix.size() && joint_name.compare(0, prefix.size(), prefix) == 0 &&
            joint_name.find('.', prefix.size()) == std::string::npos) {
          pair.push_back(joint);
        }
      }
      if (pair.size() != 2) {
        std::vector<std::string> found;
        for (const auto& j : pair) found.push_back("'" + j->name + "'");
        std::string hint;
        if (pair.empty()) {
          std::vector<std::string> stems;  // joint names without their last component
          for (const auto& [joint_name, joint] : model_->joints_) {
            const auto dot = joint_name.rfind('.');
            if (dot != std::string::npos && dot > 0) stems.push_back(joint_name.substr(0, dot));
          }
          hint = did_you_mean(name, stems);
        }
        fail("universal joint '" + name + "' needs exactly two URDF joints named '" + name +
             ".<angle>' (parent -> intermediate link -> child), found " + std::to_string(pair.size()) +
             (found.empty() ? std::string() : ": " + join(found, ", ")) + hint);
      }
      Fusion fusion{name, where, pair[0], pair[1]};
      if (pair[0]->child_link_name == pair[1]->parent_link_name) {
        // already in order
      } else if (pair[1]->child_link_name == pair[0]->parent_link_name) {
        std::swap(fusion.first, fusion.second);
      } else {
        fail("universal joint '" + name + "': " + describe_joint(pair[0]->name) + " (" + pair[0]->parent_link_name +
             " -> " + pair[0]->child_link_name + ") and " + describe_joint(pair[1]->name) + " (" +
             pair[1]->parent_link_name + " -> " + pair[1]->child_link_name +
             ") are not in series through one intermediate link");
      }
      const std::string what = "universal joint '" + name + "' (from URDF joints '" + fusion.first->name + "' and '" +
                               fusion.second->name + "')";
      for (const auto& j : {fusion.first, fusion.second}) {
        if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS) {
          fail(what + ": " + describe_joint(j->name) + " is " + urdf_type_name(j->type) +
               "; only revolute or continuous joints can be fused");
        }
      }
      const std::string cross = fusion.first->child_link_name;
      const urdf::LinkConstSharedPtr cross_link = model_->getLink(cross);
      if (cross == hand_.root) {
        fail(what + ": its intermediate " + describe_link(cross) + " is the root link");
      }
      if (cross_link->child_joints.size() != 1) {
        fail(what + ": its intermediate " + describe_link(cross) + " must carry only " +
             describe_joint(fusion.second->name) + ", but has " + std::to_string(cross_link->child_joints.size()) +
             " child joints");
      }
      if (!cross_link->collision_array.empty()) {
        fail(what + ": its intermediate " + describe_link(cross) +
             " is dropped on import and must not have collision geometry");
      }
      const Eigen::Vector3d offset = to_eigen(fusion.second->parent_to_joint_origin_transform.position);
      if (offset.norm() > kUniversalTolerance) {
        fail(what + ": " + describe_joint(fusion.second->name) +
             " must have a zero origin translation (both axes meet at the joint point), but it is " +
             format_vector(offset) + " m");
      }
      const Eigen::Vector3d a1 = to_eigen(fusion.first->axis);
      const Eigen::Vector3d a2 = to_eigen(fusion.second->axis);
      const Eigen::Matrix3d rk = to_eigen(fusion.second->parent_to_joint_origin_transform.rotation);
      if (a1.norm() > 0 && a2.norm() > 0 && std::abs(a1.normalized().dot(rk * a2.normalized())) > kUniversalTolerance) {
        fail(what + ": the axes of " + describe_joint(fusion.first->name) + " and " +
             describe_joint(fusion.second->name) + " are not orthogonal at zero angles");
      }
      fusion_by_first_.emplace(fusion.first->name, fusions_.size());
      fusions_.push_back(std::move(fusion));
    }
  }

  /// The joint's origin and unit axis: p (mm), R_o, a.
  void origin_and_axis(const urdf::Joint& joint, Eigen::Vector3d& point_mm, Eigen::Matrix3d& rotation,
                       Eigen::Vector3d& axis) const {
    point_mm = kMmPerMetre * to_eigen(joint.parent_to_joint_origin_transform.position);
    rotation = to_eigen(joint.parent_to_joint_origin_transform.rotation);
    axis = to_eigen(joint.axis);
    if (!point_mm.allFinite() || !rotation.allFinite()) fail(describe_joint(joint.name) + " has a non-finite origin");
    if (joint.type != urdf::Joint::FIXED) {
      if (!(axis.norm() > 1e-12) || !axis.allFinite()) fail(describe_joint(joint.name) + " has a zero axis");
    }
    if (axis.norm() > 1e-12) axis.normalize();
  }

  /// The angle (or displacement) of a revolute, continuous or prismatic URDF joint.
  JointAngleSpec make_angle(const urdf::Joint& joint) const {
    JointAngleSpec angle;
    angle.name = joint.name;
    angle.where = joint_location(joint.name);
    if (joint.type == urdf::Joint::CONTINUOUS) {
      angle.limited = false;
      angle.limits = {-kPi, kPi};
      return angle;
    }
    if (!joint.limits) fail(describe_joint(joint.name) + " is " + urdf_type_name(joint.type) + " but has no <limit>");
    const double scale = joint.type == urdf::Joint::PRISMATIC ? kMmPerMetre : 1.0;
    angle.limits = {scale * joint.limits->lower, scale * joint.limits->upper};
    if (!(angle.limits.lo <= angle.limits.hi)) {
      fail(describe_joint(joint.name) + " has lower limit " + std::to_string(joint.limits->lower) +
           " above its upper limit " + std::to_string(joint.limits->upper));
    }
    return angle;
  }

  JointSpec make_joint(const urdf::Joint& joint) {
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS &&
        joint.type != urdf::Joint::PRISMATIC && joint.type != urdf::Joint::FIXED) {
      fail(describe_joint(joint.name) + " has type " + urdf_type_name(joint.type) +
           ": only revolute, continuous, prismatic and fixed joints can be imported");
    }
    JointSpec spec;
    spec.name = joint.name;
    spec.parent = joint.parent_link_name;
    spec.child = joint.child_link_name;
    spec.where = joint_location(joint.name);
    Eigen::Matrix3d rotation;
    Eigen::Vector3d axis;
    origin_and_axis(joint, spec.point_mm, rotation, axis);
    spec.reference = rotation;
    spec.axis_child = axis;
    spec.axis_parent = rotation * axis;
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        spec.type = JointType::kRevolute;
        spec.angles.push_back(make_angle(joint));
        break;
      case urdf::Joint::PRISMATIC:
        spec.type = JointType::kPrismatic;
        spec.angles.push_back(make_angle(joint));
        break;
      case urdf::Joint::FIXED:
        spec.type = JointType::kFixed;
        if (joint.mimic) fail(describe_joint(joint.name) + " is fixed and cannot mimic another joint");
        break;
      default:
        break;  // rejected above
    }
    return spec;
  }

  JointSpec make_universal(const Fusion& fusion) {
    const urdf::Joint& first = *fusion.first;
    const urdf::Joint& second = *fusion.second;
    JointSpec spec;
    spec.name = fusion.name;
    spec.type = JointType::kUniversal;
    spec.parent = first.parent_link_name;
    spec.child = second.child_link_name;
    spec.where = joint_location(first.name);
    Eigen::Matrix3d rc;
    Eigen::Matrix3d rk;
    Eigen::Vector3d a1;
    Eigen::Vector3d a2;
    Eigen::Vector3d unused;
    origin_and_axis(first, spec.point_mm, rc, a1);
    origin_and_axis(second, unused, rk, a2);
    spec.axis_parent = rc * a1;
    spec.axis_child = a2;
    spec.reference = rc * rk;
    spec.angles.push_back(make_angle(first));
    spec.angles.push_back(make_angle(second));
    return spec;
  }

  void add_link(const std::string& name) {
    hand_.links.push_back(LinkSpec{name, link_location(name)});
    const urdf::LinkConstSharedPtr link = model_->getLink(name);
    const auto locations = locations_.collisions.find(name);
    for (std::size_t k = 0; k < link->collision_array.size(); ++k) {
      SourceLocation where = link_location(name);
      if (locations != locations_.collisions.end() && locations->second.size() == link->collision_array.size()) {
        where = locations->second[k];
      }
      hand_.collision.push_back(make_geometry(name, *link->collision_array[k], where));
    }
  }

  GeometrySpec make_geometry(const std::string& link, const urdf::Collision& collision, const SourceLocation& where) const {
    GeometrySpec g;
    g.link = link;
    g.where = where;
    g.pose.rotation = to_eigen(collision.origin.rotation);
    g.pose.position_mm = kMmPerMetre * to_eigen(collision.origin.position);
    const std::string what = "collision geometry of " + describe_link(link) + " at " + where.str();
    if (!collision.geometry) fail(what + " has no geometry");
    switch (collision.geometry->type) {
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(*collision.geometry);
        g.shape = GeometrySpec::Shape::kSphere;
        g.size_mm = {kMmPerMetre * s.radius, 0.0, 0.0};
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*collision.geometry);
        g.shape = GeometrySpec::Shape::kBox;
        g.size_mm = kMmPerMetre * to_eigen(b.dim);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*collision.geometry);
        g.shape = GeometrySpec::Shape::kCylinder;
        g.size_mm = {kMmPerMetre * c.radius, kMmPerMetre * c.length, 0.0};
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*collision.geometry);
        g.shape = GeometrySpec::Shape::kMesh;
        g.mesh_path = resolve_mesh(m.filename, what);
        const Eigen::Vector3d scale = to_eigen(m.scale);
        const double tolerance = 1e-12 * scale.cwiseAbs().maxCoeff();
        if (std::abs(scale.x() - scale.y()) > tolerance || std::abs(scale.x() - scale.z()) > tolerance) {
          fail(what + ": mesh scale " + format_vector(scale) + " is not uniform; only uniform scales are supported");
        }
        if (!(scale.x() > 0)) fail(what + ": mesh scale must be positive");
        g.mesh_scale = kMmPerMetre * scale.x();  // URDF meshes are in metres
        break;
      }
      default:
        fail(what + " has an unsupported geometry type");
    }
    return g;
  }

  std::string resolve_mesh(const std::string& filename, const std::string& what) const {
    constexpr std::string_view kPackage = "package://";
    constexpr std::string_view kFile = "file://";
    if (filename.compare(0, kPackage.size(), kPackage) == 0) {
      fail(what + ": mesh '" + filename +
           "' uses a package:// URI, which needs a ROS package path; use a path relative to the URDF file instead");
    }
    std::string local = filename;
    if (local.compare(0, kFile.size(), kFile) == 0) {
      local = local.substr(kFile.size());
    } else if (local.find("://") != std::string::npos) {
      fail(what + ": mesh '" + filename + "' is a URI; only file paths and file:// URIs are supported");
    }
    if (local.empty()) fail(what + ": mesh has an empty file name");
    fs::path mesh(local);
    if (mesh.is_relative()) mesh = path_.parent_path() / mesh;
    mesh = mesh.lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(mesh, ec)) fail(what + ": mesh file '" + mesh.string() + "' not found");
    return mesh.string();
  }

  /// Depth-first from the root, visiting child joints in file order.
  void traverse() {
    add_link(hand_.root);
    std::vector<urdf::JointConstSharedPtr> stack;
    const auto push_children = [&](const std::string& link_name) {
      const urdf::LinkConstSharedPtr link = model_->getLink(link_name);
      std::vector<urdf::JointConstSharedPtr> children(link->child_joints.begin(), link->child_joints.end());
      std::stable_sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
        const std::size_t oa = file_order(a->name);
        const std::size_t ob = file_order(b->name);
        return oa != ob ? oa < ob : a->name < b->name;
      });
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    };
    push_children(hand_.root);
    while (!stack.empty()) {
      const urdf::JointConstSharedPtr joint = stack.back();
      stack.pop_back();
      const auto fused = fusion_by_first_.find(joint->name);
      if (fused != fusion_by_first_.end()) {
        Fusion& fusion = fusions_[fused->second];
        fusion.emitted = true;
        hand_.joints.push_back(make_universal(fusion));
        angle_joints_.push_back(fusion.first);
        angle_joints_.push_back(fusion.second);
      } else {
        hand_.joints.push_back(make_joint(*joint));
        if (joint->type != urdf::Joint::FIXED) angle_joints_.push_back(joint);
      }
      const std::string& child = hand_.joints.back().child;
      add_link(child);
      push_children(child);
    }
  }

  void add_couplings() {
    std::unordered_map<std::string, urdf::JointConstSharedPtr> angles;
    for (const auto& joint : angle_joints_) angles.emplace(joint->name, joint);
    for (const auto& follower : angle_joints_) {
      if (!follower->mimic) continue;
      const std::string& leader_name = follower->mimic->joint_name;
      const auto leader = angles.find(leader_name);
      if (leader == angles.end()) {
        const urdf::JointConstSharedPtr known = model_->getJoint(leader_name);
        if (!known) {
          fail(describe_joint(follower->name) + " mimics unknown joint '" + leader_name + "'" +
               did_you_mean(leader_name, joint_names()));
        }
        if (known->type == urdf::Joint::FIXED) {
          fail(describe_joint(follower->name) + " mimics fixed joint '" + leader_name + "', which has no angle");
        }
        fail(describe_joint(follower->name) + " mimics joint '" + leader_name + "', which is not below the root link '" +
             hand_.root + "'");
      }
      if (leader_name == follower->name) fail(describe_joint(follower->name) + " mimics itself");
      // URDF: follower = multiplier * leader + offset, in m or rad; here in mm or rad.
      const double follower_scale = follower->type == urdf::Joint::PRISMATIC ? kMmPerMetre : 1.0;
      const double leader_scale = leader->second->type == urdf::Joint::PRISMATIC ? kMmPerMetre : 1.0;
      CouplingSpec coupling;
      coupling.leader = leader_name;
      coupling.follower = follower->name;
      coupling.ratio = follower->mimic->multiplier * follower_scale / leader_scale;
      coupling.offset = follower->mimic->offset * follower_scale;
      coupling.where = joint_location(follower->name);
      hand_.couplings.push_back(std::move(coupling));
    }
  }

  const grammar::UrdfRequest& request_;
  fs::path path_;
  std::string file_;   // the URDF's absolute path: its locations' file
  std::string shown_;  // the same as messages name it (grammar::display_path)
  std::string text_;
  urdf::ModelInterfaceSharedPtr model_;
  ElementLocations locations_;
  std::vector<Fusion> fusions_;
  std::unordered_map<std::string, std::size_t> fusion_by_first_;
  std::vector<urdf::JointConstSharedPtr> angle_joints_;  ///< URDF joints that became angles, in order
  HandSpec hand_;
};

}  // namespace

grammar::HandSpec import_urdf_hand(const grammar::UrdfRequest& request) { return Importer(request).run(); }

}  // namespace taskgrasp::compiler
