#pragma once
// An 8-bit RGBA colour (straight, not premultiplied alpha), the colour type of the draw list.
#include <algorithm>
#include <cstdint>

namespace stringnet::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  constexpr bool operator==(const Rgba&) const = default;
};

/// A colour from 0xRRGGBB and an alpha in [0, 255].
constexpr Rgba rgb(std::uint32_t hex, std::uint8_t alpha = 255) {
  return {static_cast<std::uint8_t>((hex >> 16) & 0xFF),
          static_cast<std::uint8_t>((hex >> 8) & 0xFF), static_cast<std::uint8_t>(hex & 0xFF),
          alpha};
}

/// The same colour with its alpha multiplied by `factor` in [0, 1].
constexpr Rgba faded(Rgba c, double factor) {
  const double f = std::clamp(factor, 0.0, 1.0);
  // a·f >= 0, so +0.5 rounds to nearest; std::lround is not constexpr.
  c.a = static_cast<std::uint8_t>(c.a * f + 0.5);  // NOLINT(bugprone-incorrect-roundings)
  return c;
}

/// The colour a share `f` in [0, 1] of the way from `a` to `b` (each channel rounded).
constexpr Rgba mixed(Rgba a, Rgba b, double f) {
  const double t = std::clamp(f, 0.0, 1.0);
  auto ch = [t](std::uint8_t x, std::uint8_t y) {
    const double v = x + (y - x) * t;           // in [0, 255], so +0.5 rounds to nearest
    return static_cast<std::uint8_t>(v + 0.5);  // NOLINT(bugprone-incorrect-roundings)
  };
  return {ch(a.r, b.r), ch(a.g, b.g), ch(a.b, b.b), ch(a.a, b.a)};
}

}  // namespace stringnet::render
