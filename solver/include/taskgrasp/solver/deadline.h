// The solve stage's time limit (--max-time) as the solver's loops see it.
//
// A limit checked only between boxes of the search overshoots by the cost of one box, and on a
// badly scaled task one box can cost seconds (64 LPs of the LP contractor's budget: a probe's
// box in metres instead of millimetres took 1.2 s, and `--max-time 2` returned after 3.4 s).
// So the deadline is consulted inside every loop that can run long: the contractor fixpoint of
// each box, between the LPs of the LP contractor (and by CLP itself within one LP), between the
// local searches of a box and the root attempts, and in every iteration of a local search.
// What stops at the deadline leaves a valid state behind (a box contracted by fewer
// contractors is still a box that holds every solution), and the search then reports the time
// limit: nothing stopped by the deadline is ever taken as a proof.
//
// Not interrupted: Newton's polish of a converged posture and the Krawczyk certification of a
// found point. Both are short and bounded (30 iterations; one QR, at most 7 interval steps) and
// cutting them would make a found answer depend on timing (a point rejected, or left
// uncertified).
//
// The clock is replaceable, so tests can consult the deadline on a fake clock instead of timing
// the solver.
#pragma once

#include <chrono>
#include <functional>
#include <limits>

namespace taskgrasp::solver {

/// Seconds on a monotonic clock. Empty means std::chrono::steady_clock. Called from the search's
/// worker threads concurrently: a fake clock must be thread-safe.
using Clock = std::function<double()>;

class Deadline {
 public:
  /// Never passes, and never reads a clock.
  Deadline() = default;
  /// `seconds` from now on `clock` (an infinite `seconds`: never).
  explicit Deadline(double seconds, Clock clock = {}) : clock_(std::move(clock)) {
    start_ = now();
    at_ = start_ + seconds;
  }

  double now() const {
    if (clock_) return clock_();
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
  /// True once the clock has moved past the limit.
  bool passed() const { return at_ != kNever && now() > at_; }
  /// Seconds left (negative once passed; infinite for a deadline that never passes).
  double remaining() const { return at_ == kNever ? kNever : at_ - now(); }
  /// Seconds since the deadline was set.
  double elapsed() const { return now() - start_; }
  const Clock& clock() const { return clock_; }

 private:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  Clock clock_;
  double start_ = 0.0;
  double at_ = kNever;
};

}  // namespace taskgrasp::solver
