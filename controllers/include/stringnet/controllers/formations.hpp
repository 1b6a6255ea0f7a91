#pragma once
// Desired positions ("slots") of the StringNet formations, with their velocities and accelerations
// for a formation frame that translates and rotates:
//   line (Open-StringNet, gathering and seeking)  ξ_l = r + R_l ô(φ + π/2),
//        R_l = 0.5(n − 2l + 1)·spacing                              [C20 §III-1; T23 eq 7]
//   semicircle (stage 1 of enclosing)             ξ_l = r + ρ ô(φ + π/2 + π(l−1)/(n−1))  [C20 eq 3]
//   circle (Closed-StringNet, stage 2, herding)   ξ_l = r + ρ ô(φ + π(2l−1)/n)         [C20 §III-3]
// with l = 1..n. The functions take the 0-based index i = l − 1.
// For a slot r + ρ ô(φ + c):  η = v + ρ φ̇ ô(φ + c + π/2),
//                             η̇ = a + ρ (φ̈ ô(φ + c + π/2) − φ̇² ô(φ + c))   [T21 eq 15-16]
// (per slot offset ρ: the MATLAB reference used the base spacing R₀ for every slot's
// rotational feed-forward, the authors' MATLAB code defDesiredOpenForm.m; fixed here).
#include <vector>

#include "stringnet/model/vec2.hpp"

namespace stringnet {

/// The moving frame of a formation: centre r_df (state and acceleration) and heading φ.
struct FormationFrame {
  Vec2 r;                 // centre [m]
  Vec2 v;                 // centre velocity [m/s]
  Vec2 a;                 // centre acceleration [m/s²]
  double phi = 0.0;       // heading φ [rad] (points from the formation towards the attackers)
  double phi_dot = 0.0;   // φ̇ [rad/s]
  double phi_ddot = 0.0;  // φ̈ [rad/s²]
};

/// A desired state: ξ, η = ξ̇, η̇ = ξ̈.
struct Slot {
  Vec2 r;  // ξ [m]
  Vec2 v;  // η [m/s]
  Vec2 a;  // η̇ [m/s²]
};

enum class FormationShape { line, semicircle, circle };

/// R_l = 0.5(n − 2l + 1)·spacing with l = i + 1: slot 1 on the +ô(φ + π/2) side.
double line_offset(int n, int i, double spacing);
/// The angle of slot i of a semicircle (φ + π/2 + π i/(n−1)) or circle (φ + π(2i+1)/n).
double ring_angle(FormationShape shape, double phi, int n, int i);

/// Slot i of n of a line with the given spacing [m].
Slot line_slot(const FormationFrame& f, int n, int i, double spacing);
/// Slot i of n of a semicircle of radius rho [m] (n ≥ 2; a single defender sits at φ + π).
Slot semicircle_slot(const FormationFrame& f, int n, int i, double rho);
/// Slot i of n of a circle of radius rho [m].
Slot circle_slot(const FormationFrame& f, int n, int i, double rho);

/// Slot i of n of a shape; `size` is the spacing (line) or the radius (semicircle, circle).
Slot formation_slot(FormationShape shape, const FormationFrame& f, int n, int i, double size);
/// All n slots of a shape.
std::vector<Slot> formation_slots(FormationShape shape, const FormationFrame& f, int n,
                                  double size);

}  // namespace stringnet
