#include "graspkit/models/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace graspkit {

bool Progress::ShouldShow() {
  const char* ci = std::getenv("CI");
  if (ci && *ci) return false;
  return ::isatty(STDERR_FILENO) != 0;
}

Progress::Progress(std::string label, std::size_t total, int enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled < 0 ? ShouldShow() : enabled != 0) {
  start_ = last_draw_ = std::chrono::steady_clock::now();
}

Progress::~Progress() { Finish(); }

std::string Progress::Render(const std::string& label, std::size_t done, std::size_t total, double elapsed_s,
                             int width) {
  const double frac = total ? std::min(1.0, static_cast<double>(done) / static_cast<double>(total)) : 1.0;
  const int filled = static_cast<int>(std::lround(frac * width));
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width - filled), '-');
  const double rate = elapsed_s > 0 ? static_cast<double>(done) / elapsed_s : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - std::min(done, total)) / rate : 0.0;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s [%s] %zu/%zu  %.1f/s  ETA %.0fs", label.c_str(), bar.c_str(), done, total,
                rate, eta);
  return buf;
}

void Progress::Tick(std::size_t n) {
  done_ += n;
  if (enabled_) Draw(false);
}

void Progress::Draw(bool force) {
  std::lock_guard lock(mu_);
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double el = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%s", Render(label_, done_.load(), total_, el).c_str());
  std::fflush(stderr);
}

void Progress::Finish() {
  if (finished_) return;
  finished_ = true;
  if (enabled_) {
    Draw(true);
    std::fputc('\n', stderr);
  }
}

}  // namespace graspkit
