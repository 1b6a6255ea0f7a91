#pragma once
// Comparing two frames pixel by pixel, for visual regression (the golden-frame tests and
// `stringnet compare`). A pixel differs when one of its R, G, B channels is off by more than the
// channel tolerance; a frame differs when more than the pixel tolerance (a share of its pixels)
// differ. The defaults absorb the edge anti-aliasing differences between Mesa versions.
#include <cstdint>

#include "stringnet/render/image.hpp"

namespace stringnet::render {

struct ImageTolerance {
  int channel = 24;            // largest |Δ| of a channel that still counts as equal, 0..255
  double pixel_share = 0.005;  // share of a frame's pixels that may differ, 0..1
};

struct ImageComparison {
  std::int64_t pixels = 0;     // width × height
  std::int64_t differing = 0;  // pixels off by more than the channel tolerance
  int max_delta = 0;           // largest channel difference seen, 0..255
  Image diff;                  // with make_diff: differing pixels red on a faded copy of `expected`

  double differing_share() const { return pixels ? double(differing) / double(pixels) : 0.0; }
  /// True when the share of differing pixels is within the tolerance.
  bool within(const ImageTolerance& tol) const { return differing_share() <= tol.pixel_share; }
};

/// Compares two images of the same size (RGB or RGBA; alpha is ignored). Throws
/// std::invalid_argument when the sizes differ.
ImageComparison compare_images(const Image& expected, const Image& actual,
                               const ImageTolerance& tolerance = {}, bool make_diff = false);

}  // namespace stringnet::render
