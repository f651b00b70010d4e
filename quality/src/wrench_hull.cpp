#include "taskgrasp/quality/wrench_hull.h"

#include <Eigen/SVD>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

namespace taskgrasp::quality {
namespace {

constexpr double kRankTolerance = 1e-9;  // singular values below this times the largest are 0
constexpr double kInsideTolerance = 1e-12;  // a facet this close to the origin passes through it

// qhull's messages go to a memory buffer, never to the terminal: a failure is reported as an
// exception carrying them.
class MessageBuffer {
 public:
  MessageBuffer() : file_(open_memstream(&text_, &size_)) {
    if (!file_) throw std::runtime_error("qhull: cannot open a message buffer");
  }
  ~MessageBuffer() {
    std::fclose(file_);
    std::free(text_);
  }
  MessageBuffer(const MessageBuffer&) = delete;
  MessageBuffer& operator=(const MessageBuffer&) = delete;
  FILE* file() const { return file_; }
  std::string text() {
    std::fflush(file_);
    return text_ ? std::string(text_, size_) : std::string();
  }

 private:
  char* text_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_;
};

}  // namespace

WrenchHull wrench_hull(const Eigen::MatrixXd& wrenches) {
  WrenchHull h;
  h.dims = static_cast<int>(wrenches.rows());
  if (wrenches.cols() == 0 || h.dims == 0) return h;
  // The hull's own dimension: the rank of the wrenches about their mean (wrenches in a
  // hyperplane that misses the origin span the space but their hull is flat).
  const Eigen::MatrixXd centred = wrenches.colwise() - wrenches.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  const auto& s = svd.singularValues();
  const double scale = wrenches.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s(i) > kRankTolerance * scale) ++h.rank;
  if (h.rank < h.dims) return h;  // flat: no interior, no volume

  // qhull reads points row by row: one wrench a row.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> points = wrenches.transpose();
  std::vector<coordT> coords(points.data(), points.data() + points.size());
  MessageBuffer messages;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, messages.file());
  char options[] = "qhull Qt";
  const int exit_code = qh_new_qhull(qh, h.dims, static_cast<int>(wrenches.cols()), coords.data(), False, options, nullptr, messages.file());
  if (exit_code == 0) {
    double nearest = std::numeric_limits<double>::infinity();
    bool inside = true;
    facetT* facet;
    FORALLfacets {
      ++h.facets;
      // Outward unit normal n and offset o: n.x + o = 0 on the facet, < 0 inside.
      if (!(facet->offset < -kInsideTolerance)) inside = false;
      nearest = std::min(nearest, -facet->offset);
    }
    qh_getarea(qh, qh->facet_list);
    h.volume = qh->totvol;
    h.origin_inside = inside;
    h.epsilon = inside ? nearest : 0.0;
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0, total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  if (exit_code == qh_ERRsingular) {  // flat to qhull's precision, if not to the rank test's
    h.rank = h.dims - 1;
    return h;
  }
  if (exit_code != 0) throw std::runtime_error("qhull failed on the wrenches: " + messages.text());
  return h;
}

}  // namespace taskgrasp::quality
