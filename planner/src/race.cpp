#include "race.h"

namespace taskgrasp::planner {

Race::Race(int instances) : claim_(static_cast<std::size_t>(instances), kNone), done_(static_cast<std::size_t>(instances), 0) {}

void Race::claim(int k, long c) {
  std::lock_guard lock(m_);
  claim_[static_cast<std::size_t>(k)] = c;
}

void Race::withdraw(int k) {
  {
    std::lock_guard lock(m_);
    claim_[static_cast<std::size_t>(k)] = kNone;
  }
  cv_.notify_all();
}

void Race::finish(int k) {
  {
    std::lock_guard lock(m_);
    done_[static_cast<std::size_t>(k)] = 1;
  }
  cv_.notify_all();
}

bool Race::may_continue(int k, long c, std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(m_);
  for (;;) {
    bool pending = false;
    for (std::size_t j = 0; j < claim_.size(); ++j) {
      const int jj = static_cast<int>(j);
      if (jj == k || claim_[j] > c || (claim_[j] == c && jj > k)) continue;
      if (done_[j]) return false;
      pending = true;
    }
    if (!pending || cv_.wait_until(lock, deadline) == std::cv_status::timeout) return true;
  }
}

long Race::samples_of(int k) const {
  std::lock_guard lock(m_);
  return done_[static_cast<std::size_t>(k)] ? claim_[static_cast<std::size_t>(k)] : kNone;
}

}  // namespace taskgrasp::planner
