#pragma once
// Progress for long work (batches, tuning, sweeps): a bar with rate and ETA on a terminal,
// silent when stderr is not a TTY or when the CI environment variable is set. Thread-safe Tick().
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace graspkit {

class Progress {
 public:
  /// `enabled` = -1: decide from the environment (TTY and no CI); 0 off; 1 on.
  Progress(std::string label, std::size_t total, int enabled = -1);
  ~Progress();
  void Tick(std::size_t n = 1);
  void Finish();
  bool enabled() const { return enabled_; }
  std::size_t done() const { return done_.load(); }
  /// The text of the bar for `done` of `total` after `elapsed_s` (exposed for tests).
  static std::string Render(const std::string& label, std::size_t done, std::size_t total, double elapsed_s,
                            int width = 30);
  /// True if a bar should be shown: stderr is a TTY and CI is unset.
  static bool ShouldShow();

 private:
  void Draw(bool force);
  std::string label_;
  std::size_t total_;
  bool enabled_;
  std::atomic<std::size_t> done_{0};
  std::mutex mu_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool finished_ = false;
};

}  // namespace graspkit
