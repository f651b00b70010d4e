// Internal to the planner library: the race that decides the winner of the Algorithm 7.4
// planner's portfolio (PlannerParameters::instances), so that the answer is the same whatever
// the threads' timing. The instances' threads are run_instances' (portfolio.h); this is only
// the shared record of who has joined x_i and x_f after how many samples.
#pragma once

#include <chrono>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <vector>

namespace taskgrasp::planner {

/// The portfolio of PlannerParameters::instances: instances run side by side, each on its own
/// seed, and the answer is the one that solved after the fewest samples c (ties: the lowest
/// index). An instance's run depends on its seed alone; the race only pauses or stops it (before
/// a sample, and between the edges a sample tries), and only when another instance has joined
/// x_i and x_f after no more samples than it has drawn so far (so that it could no longer win):
/// paused while that instance checks its path, stopped once the path is returned. Which
/// instance wins is therefore the same whatever the threads' timing, and so is its path.
/// Instance 0 first draws PlannerParameters::solo_draws alone: the others start (their threads
/// are created) when it has, and not at all if it ends before. That too depends on instance 0's
/// run alone.
class Race {
 public:
  explicit Race(int instances);

  /// Instance k joined x_i and x_f after c samples and checks the path.
  void claim(int k, long c);
  /// The path failed its checks; instance k searches on.
  void withdraw(int k);
  /// Instance k returns its path.
  void finish(int k);
  /// Instance k, with c samples drawn (so it can only win with c or more): false once another
  /// instance j has returned a path found after c_j samples, (c_j, j) < (c, k); waits while one
  /// is checking such a path (until the deadline, when the caller's time limit takes over).
  bool may_continue(int k, long c, std::chrono::steady_clock::time_point deadline);
  /// The claim of instance k (its samples when it returned a path), kNone if it did not.
  long samples_of(int k) const;

  static constexpr long kNone = std::numeric_limits<long>::max();

 private:
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::vector<long> claim_;
  std::vector<char> done_;
};

}  // namespace taskgrasp::planner
