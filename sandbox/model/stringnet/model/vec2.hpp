#pragma once
// A plain 2-D vector of doubles. All positions are in metres, velocities in m/s,
// accelerations in m/s², angles in radians (counter-clockwise from +x).
#include <algorithm>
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

/// Orientation of c relative to the directed line a→b: (b − a) × (c − a), > 0 when c is on its
/// left, < 0 on its right, 0 on it (twice the signed area of the triangle a, b, c).
constexpr double orientation(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }

/// Projection parameter λ of p on the segment a→b, unclamped: the projection is a + λ(b − a)
/// (0 for a segment of zero length).
inline double segment_param(Vec2 p, Vec2 a, Vec2 b) {
  const double l2 = norm2(b - a);
  return l2 > 0.0 ? dot(p - a, b - a) / l2 : 0.0;
}

/// Closest point of the segment [a, b] to p (vector projection with λ clamped to [0, 1]; the
/// slope–intercept form of the authors' MATLAB code, methods/controlAttacker4.m, fails on vertical
/// strings). Inline: it runs for every agent–string pair every tick. Its zero-length test differs
/// from segment_param's on purpose: a segment shorter than 1e-12 m (L2 < 1e-24) counts as its end
/// a, where the clamped segment_param would give a point within 1e-12 m of a; the two agree on
/// every longer segment, and the controllers' results are kept bit for bit.
inline Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double L2 = norm2(ab);
  if (L2 < 1e-24) return a;
  const double lambda = std::clamp(dot(p - a, ab) / L2, 0.0, 1.0);
  return a + lambda * ab;
}

}  // namespace stringnet
