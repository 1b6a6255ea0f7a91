#pragma once
// A plain 2-D vector of doubles. All positions are in metres, velocities in m/s,
// accelerations in m/s², angles in radians (counter-clockwise from +x).
#include <cmath>

namespace stringnet {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr Vec2 operator*(double s, Vec2 v) { return {s * v.x, s * v.y}; }
constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z-component of the 3-D cross product a × b.
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
// sqrt(x² + y²), not std::hypot: hypot guards against overflow at ~5x the cost, and no quantity
// here comes near 1e154.
inline double norm(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
constexpr double norm2(Vec2 a) { return a.x * a.x + a.y * a.y; }
inline double distance(Vec2 a, Vec2 b) { return norm(a - b); }
/// Unit vector of a, or zero when a is (numerically) zero.
inline Vec2 unit(Vec2 a) {
  const double n = norm(a);
  return n > 1e-15 ? a / n : Vec2{};
}
/// ô(θ) = [cos θ, sin θ]ᵀ, the papers' unit heading vector.
inline Vec2 heading(double theta) { return {std::cos(theta), std::sin(theta)}; }
/// a rotated by +90°.
constexpr Vec2 perp(Vec2 a) { return {-a.y, a.x}; }
/// Ω_ū(g) = min(‖g‖, ū)·g/‖g‖, the saturation of [T21 eq (6)].
inline Vec2 saturate(Vec2 g, double u_bar) {
  const double n = norm(g);
  return n > u_bar ? g * (u_bar / n) : g;
}
inline bool is_finite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

}  // namespace stringnet
