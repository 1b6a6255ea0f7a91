#pragma once
// Comparing two trees of frames, frame by frame by relative path, for users' visual regression
// tests (`stringnet compare`): a run folder (its frames/ tree) or any folder of PNGs on each
// side. Files with the same bytes are the same frame without decoding; the others are decoded
// and compared with compare_images (image_compare.hpp) on worker threads. With a report folder,
// each frame beyond tolerance gets its expected, actual and diff images there and a row in
// index.html.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stringnet/render/image_compare.hpp"

namespace stringnet::render {

enum class FrameVerdict {
  same,     // equal within tolerance (or byte-identical files)
  differs,  // beyond tolerance
  missing,  // in the expected tree only
  extra,    // in the actual tree only
};
const char* verdict_name(FrameVerdict v);

struct FrameResult {
  std::string name;  // relative path, '/'-separated
  FrameVerdict verdict = FrameVerdict::same;
  bool identical_file = false;  // same bytes: not decoded
  std::int64_t differing = 0;   // pixels beyond the channel tolerance
  double differing_share = 0.0;
  int max_delta = 0;
};

struct FrameCompareOptions {
  ImageTolerance tolerance;
  int threads = 0;                   // 0: one per hardware thread
  std::filesystem::path report_dir;  // empty: no report
};

struct FrameTreeComparison {
  std::filesystem::path expected_dir, actual_dir;  // the folders compared (a run's frames/)
  std::vector<FrameResult> frames;                 // sorted by name
  int count(FrameVerdict v) const;
  /// True when every frame is on both sides and within tolerance.
  bool same() const;
};

/// The folder of frames of `path`: path/frames when it is there (a run folder), else `path`.
/// Throws std::invalid_argument when `path` is not a folder.
std::filesystem::path frames_root(const std::filesystem::path& path);

/// Compares the PNGs under frames_root(expected) with those under frames_root(actual).
/// Throws std::invalid_argument for bad input: a missing folder, a folder with no PNG, an
/// unreadable PNG, or frames of different sizes (each such frame named).
FrameTreeComparison compare_frame_trees(const std::filesystem::path& expected,
                                        const std::filesystem::path& actual,
                                        const FrameCompareOptions& options = {});

}  // namespace stringnet::render
