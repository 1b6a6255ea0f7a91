// Formation slots and their kinematics [C20 §III; T21 eq 15-16].
#include "stringnet/controllers/formations.hpp"

#include <cassert>
#include <numbers>

namespace stringnet {
namespace {

constexpr double pi = std::numbers::pi;

/// The slot f.r + rho·ô(φ + c) and its first two time derivatives for the moving frame.
Slot rotating_offset(const FormationFrame& f, double rho, double c) {
  const double psi = f.phi + c;
  const Vec2 e = heading(psi);  // ô(ψ)
  const Vec2 n = perp(e);       // ô(ψ + π/2)
  return {f.r + rho * e, f.v + (rho * f.phi_dot) * n,
          f.a + rho * (f.phi_ddot * n - (f.phi_dot * f.phi_dot) * e)};
}

}  // namespace

double line_offset(int n, int i, double spacing) {
  // R_l = 0.5(n − 2l + 1)·spacing, l = i + 1 [C20 §III-1]
  return 0.5 * (n - 2 * i - 1) * spacing;
}

double ring_angle(FormationShape shape, double phi, int n, int i) {
  assert(n >= 1 && i >= 0 && i < n);
  switch (shape) {
    case FormationShape::semicircle:
      // φ + π/2 + π(l−1)/(n−1) [C20 eq 3]
      return n >= 2 ? phi + pi / 2 + pi * i / (n - 1) : phi + pi;
    case FormationShape::circle:
      // φ + π(2l−1)/n [C20 §III-3]
      return phi + pi * (2 * i + 1) / n;
    case FormationShape::line: break;
  }
  assert(false && "ring_angle: not a ring shape");
  return phi;
}

Slot line_slot(const FormationFrame& f, int n, int i, double spacing) {
  return rotating_offset(f, line_offset(n, i, spacing), pi / 2);
}

Slot semicircle_slot(const FormationFrame& f, int n, int i, double rho) {
  return rotating_offset(f, rho, ring_angle(FormationShape::semicircle, 0.0, n, i));
}

Slot circle_slot(const FormationFrame& f, int n, int i, double rho) {
  return rotating_offset(f, rho, ring_angle(FormationShape::circle, 0.0, n, i));
}

Slot formation_slot(FormationShape shape, const FormationFrame& f, int n, int i, double size) {
  switch (shape) {
    case FormationShape::line: return line_slot(f, n, i, size);
    case FormationShape::semicircle: return semicircle_slot(f, n, i, size);
    case FormationShape::circle: return circle_slot(f, n, i, size);
  }
  return {};
}

std::vector<Slot> formation_slots(FormationShape shape, const FormationFrame& f, int n,
                                  double size) {
  std::vector<Slot> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) out.push_back(formation_slot(shape, f, n, i, size));
  return out;
}

}  // namespace stringnet
