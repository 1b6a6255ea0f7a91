// Pixel comparison of two frames (image_compare.hpp).
#include "stringnet/render/image_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace stringnet::render {

ImageComparison compare_images(const Image& expected, const Image& actual,
                               const ImageTolerance& tolerance, bool make_diff) {
  if (expected.width != actual.width || expected.height != actual.height)
    throw std::invalid_argument("sizes differ: " + std::to_string(expected.width) + "x" +
                                std::to_string(expected.height) + " and " +
                                std::to_string(actual.width) + "x" + std::to_string(actual.height));
  ImageComparison c;
  c.pixels = std::int64_t{expected.width} * expected.height;
  if (make_diff) c.diff = Image(expected.width, expected.height, 3);
  const int ce = expected.channels, ca = actual.channels;
  for (int y = 0; y < expected.height; ++y) {
    const std::uint8_t* e = expected.row(y);
    const std::uint8_t* a = actual.row(y);
    std::uint8_t* o = make_diff ? c.diff.row(y) : nullptr;
    for (int x = 0; x < expected.width; ++x, e += ce, a += ca) {
      const int d = std::max({std::abs(int(e[0]) - int(a[0])), std::abs(int(e[1]) - int(a[1])),
                              std::abs(int(e[2]) - int(a[2]))});
      c.max_delta = std::max(c.max_delta, d);
      const bool differs = d > tolerance.channel;
      c.differing += differs;
      if (o) {
        for (int k = 0; k < 3; ++k)
          o[k] = differs ? (k == 0 ? 255 : 0) : static_cast<std::uint8_t>(191 + e[k] / 4);
        o += 3;
      }
    }
  }
  return c;
}

}  // namespace stringnet::render
