#pragma once
// An 8-bit image in memory: RGB or RGBA, rows top first, no padding.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace stringnet::render {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;                  // 3: RGB, 4: RGBA
  std::vector<std::uint8_t> pixels;  // width * height * channels bytes, top row first

  Image() = default;
  Image(int w, int h, int c)
      : width(w),
        height(h),
        channels(c),
        pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
               static_cast<std::size_t>(c)) {}

  std::size_t stride() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  }
  std::uint8_t* row(int y) { return pixels.data() + stride() * static_cast<std::size_t>(y); }
  const std::uint8_t* row(int y) const {
    return pixels.data() + stride() * static_cast<std::size_t>(y);
  }
  const std::uint8_t* at(int x, int y) const {
    return row(y) + static_cast<std::size_t>(x) * static_cast<std::size_t>(channels);
  }
  bool empty() const { return pixels.empty(); }
  bool operator==(const Image&) const = default;
};

}  // namespace stringnet::render
