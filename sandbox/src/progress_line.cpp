#include "progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace stringnet {

namespace {
using Clock = std::chrono::steady_clock;
constexpr auto kRedraw = std::chrono::milliseconds(200);  // a live line at most 5 times a second
constexpr int kBarWidth = 24;                             // characters of the live bar
}  // namespace

ProgressLine::ProgressLine(std::string label, std::string unit, double total, double plain_step)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(std::max(0.0, total)),
      plain_step_(plain_step),
      next_plain_(plain_step),  // the first plain line after one step of progress
      tty_(isatty(STDERR_FILENO) == 1) {}

std::string ProgressLine::duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm%02lds", s / 3600, s / 60 % 60, s % 60);
  else if (s >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", s);
  return buf;
}

void ProgressLine::update(double done, const std::string& detail) {
  done = std::clamp(done, 0.0, total_);
  const double fraction = total_ > 0 ? done / total_ : 1.0;
  const bool last = fraction >= 1.0;
  const auto now = Clock::now();
  if (tty_) {
    if (!last && live_ && now - last_draw_ < kRedraw) return;
  } else {
    if (!last && fraction < next_plain_) return;
    if (plain_step_ > 0) next_plain_ = (std::floor(fraction / plain_step_) + 1.0) * plain_step_;
  }
  last_draw_ = now;
  const double wall = std::chrono::duration<double>(now - t0_).count();
  // ETA: the remaining work at the mean rate so far (unknown until some work is done).
  const double eta = done > 0 ? wall * (total_ - done) / done : -1.0;
  const int pct = static_cast<int>(100.0 * fraction);
  char head[160];
  std::snprintf(head, sizeof head, "%s: %.1f/%.1f %s %3d%%", label_.c_str(), done, total_,
                unit_.c_str(), pct);
  const std::string tail = "  " + detail + "  elapsed " + duration(wall) + "  ETA " +
                           (last ? std::string("0s") : duration(eta));
  if (tty_) {
    const int fill = static_cast<int>(kBarWidth * fraction);
    std::fprintf(stderr, "\r[%s%s] %s%s\x1b[K", std::string(fill, '#').c_str(),
                 std::string(kBarWidth - fill, '.').c_str(), head, tail.c_str());
    live_ = true;
  } else {
    std::fprintf(stderr, "%s%s\n", head, tail.c_str());
  }
}

void ProgressLine::finish() {
  if (tty_ && live_) std::fprintf(stderr, "\n");
  live_ = false;
}

}  // namespace stringnet
