#include "taskgrasp/planner/pmd.h"

#include "taskgrasp/compiler/kinematics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace taskgrasp::planner {
namespace {

using grammar::SourceLocation;
using grammar::SpecError;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

struct Cell {
  std::string text;
  int column = 1;  ///< 1-based column of the cell's first character
};

std::vector<Cell> split(const std::string& line) {
  std::vector<Cell> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t lead = raw.find_first_not_of(" \t");
    out.push_back({trim(raw), static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

PostureSet read_postures_csv(const std::string& path, const grammar::HandSpec& hand) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(SourceLocation{path, 0, 0}, "cannot read posture file '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_postures_csv(ss.str(), path, hand);
}

PostureSet parse_postures_csv(const std::string& text, const std::string& name, const grammar::HandSpec& hand) {
  std::map<std::string, grammar::Range> limits;
  const std::set<std::string> followers = compiler::coupled_followers(hand);
  std::vector<std::string> all;
  for (const auto& j : hand.joints)
    for (const auto& a : j.angles) {
      limits[a.name] = a.limited ? a.limits : grammar::Range{-std::numbers::pi, std::numbers::pi};
      all.push_back(a.name);
    }
  PostureSet set;
  set.source = name;
  set.joints = compiler::independent_angles(hand);
  std::map<std::string, int> index_of;
  for (std::size_t i = 0; i < set.joints.size(); ++i) index_of[set.joints[i]] = static_cast<int>(i);

  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<int> column_to_joint;  // -1: an ignored follower column
  std::vector<std::string> column_names;
  int header_line = 0;
  std::vector<std::vector<double>> rows;
  constexpr double kDeg = std::numbers::pi / 180.0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<Cell> cells = split(line);
    if (!header_line) {
      header_line = line_no;
      std::set<std::string> seen;
      for (const Cell& c : cells) {
        const SourceLocation at{name, line_no, c.column};
        if (c.text.empty()) throw SpecError(at, "empty column name in the posture header");
        if (!seen.insert(c.text).second) throw SpecError(at, "duplicate column '" + c.text + "'");
        if (!limits.count(c.text)) {
          // A misspelling gets its closest angle, as every other unknown name does; else the list.
          std::string known = grammar::closest_match(c.text, all);
          if (!known.empty()) throw SpecError(at, "hand '" + hand.name + "' has no angle '" + c.text + "' (did you mean '" + known + "'?)");
          for (const auto& n : all) known += (known.empty() ? "" : ", ") + n;
          throw SpecError(at, "hand '" + hand.name + "' has no angle '" + c.text + "' (angles: " + known + ")");
        }
        column_to_joint.push_back(followers.count(c.text) ? -1 : index_of.at(c.text));
        column_names.push_back(c.text);
      }
      for (const auto& j : set.joints)
        if (!seen.count(j))
          throw SpecError(SourceLocation{name, line_no, 1}, "the posture header has no column for angle '" + j + "'");
      continue;
    }
    if (cells.size() != column_to_joint.size())
      throw SpecError(SourceLocation{name, line_no, 1}, "a posture row has " + std::to_string(cells.size()) +
                                                            " cells, the header " + std::to_string(column_to_joint.size()));
    std::vector<double> row(set.joints.size(), 0.0);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const SourceLocation at{name, line_no, cells[k].column};
      const std::string& s = cells[k].text;
      double v = 0;
      std::size_t used = 0;
      try {
        v = std::stod(s, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (s.empty() || used != s.size() || !std::isfinite(v))
        throw SpecError(at, "'" + s + "' is not a number (angle '" + column_names[k] + "', degrees)");
      const grammar::Range r = limits.at(column_names[k]);
      const double rad = v * kDeg;
      if (rad < r.lo - 1e-6 * kDeg || rad > r.hi + 1e-6 * kDeg) {
        std::ostringstream m;
        m << "angle '" << column_names[k] << "' = " << s << " deg is outside its limits [" << r.lo / kDeg << ", "
          << r.hi / kDeg << "] deg";
        throw SpecError(at, m.str());
      }
      if (column_to_joint[k] >= 0) row[static_cast<std::size_t>(column_to_joint[k])] = rad;
    }
    rows.push_back(std::move(row));
  }
  if (!header_line) throw SpecError(SourceLocation{name, std::max(1, line_no), 1}, "the posture file has no header");
  if (rows.empty()) throw SpecError(SourceLocation{name, header_line, 1}, "the posture file has no postures");
  if (rows.size() < 2)  // principal_motion_directions needs a spread
    throw SpecError(SourceLocation{name, header_line, 1}, "the posture file has one posture; principal motion directions need at least 2");
  set.rad.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(set.joints.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < set.joints.size(); ++j)
      set.rad(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return set;
}

Eigen::VectorXd MotionDirections::map(const Eigen::VectorXd& eps) const {
  return mean_rad + directions.leftCols(eps.size()) * eps;
}

MotionDirections principal_motion_directions(const PostureSet& postures, const PmdOptions& options) {
  const Eigen::Index n = postures.rad.rows(), m = postures.rad.cols();
  if (n < 2) throw std::invalid_argument("principal motion directions need at least 2 postures");
  MotionDirections d;
  d.joints = postures.joints;
  d.mean_rad = postures.rad.colwise().mean().transpose();
  const Eigen::MatrixXd centred = postures.rad.rowwise() - d.mean_rad.transpose();
  if (!options.thumb_base.empty()) {
    const auto it = std::find(d.joints.begin(), d.joints.end(), options.thumb_base);
    if (it == d.joints.end())
      throw std::invalid_argument("the postures have no thumb-base angle '" + options.thumb_base + "'");
    d.thumb_base_index = static_cast<int>(it - d.joints.begin());
  }
  // The PCA over every other joint.
  std::vector<Eigen::Index> others;
  for (Eigen::Index j = 0; j < m; ++j)
    if (j != d.thumb_base_index) others.push_back(j);
  const auto p = static_cast<Eigen::Index>(others.size());
  Eigen::MatrixXd sub(n, p);
  for (Eigen::Index k = 0; k < p; ++k) sub.col(k) = centred.col(others[static_cast<std::size_t>(k)]);
  const Eigen::MatrixXd cov = sub.transpose() * sub / static_cast<double>(n - 1);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  const Eigen::Index extra = d.has_thumb_direction() ? 1 : 0;
  d.directions = Eigen::MatrixXd::Zero(m, p + extra);
  d.variance.resize(p + extra);
  d.explained = Eigen::VectorXd::Zero(p + extra);
  if (extra) {
    d.directions(d.thumb_base_index, 0) = 1.0;
    const double sd = std::sqrt(centred.col(d.thumb_base_index).squaredNorm() / static_cast<double>(n - 1));
    d.variance(0) = sd * sd;
  }
  const double total = std::max(1e-300, eig.eigenvalues().sum());
  double cumulative = 0.0;
  for (Eigen::Index k = 0; k < p; ++k) {
    const Eigen::Index src = p - 1 - k;  // eigenvalues ascend
    Eigen::VectorXd v = eig.eigenvectors().col(src);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    if (v(big) < 0) v = -v;
    for (Eigen::Index r = 0; r < p; ++r) d.directions(others[static_cast<std::size_t>(r)], k + extra) = v(r);
    const double var = std::max(0.0, eig.eigenvalues()(src));
    d.variance(k + extra) = var;
    cumulative += var;
    d.explained(k + extra) = cumulative / total;
  }
  d.lambda_rad = options.lambda_sigmas * d.variance.cwiseSqrt();
  return d;
}

}  // namespace taskgrasp::planner
