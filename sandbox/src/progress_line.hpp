#pragma once
// The progress line of `run` and `sweep` on stderr: done / total, percent, a rate and the ETA
// (remaining work at the rate so far). On a terminal one live line rewritten in place (\r);
// otherwise (a log file, CI) plain lines, at most one per `plain_step` of progress, so that a log
// stays short.
#include <chrono>
#include <cstdio>
#include <string>

namespace stringnet {

class ProgressLine {
 public:
  /// `unit`: what done and total count ("s" for simulated seconds, "runs"); `plain_step`:
  /// the fraction of total between two plain lines (0: a line per update).
  ProgressLine(std::string label, std::string unit, double total, double plain_step);

  /// Shows `done` of total (clamped to it) and `detail` (e.g. "herded 3/18").
  void update(double done, const std::string& detail);
  /// Ends the live line (a newline on a terminal); nothing otherwise.
  void finish();

  /// "1h02m03s", "4m05s" or "6s" for a duration [s]; "?" while there is no rate.
  static std::string duration(double seconds);

 private:
  std::string label_, unit_;
  double total_, plain_step_, next_plain_;
  bool tty_, live_ = false;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now(), last_draw_{};
};

}  // namespace stringnet
