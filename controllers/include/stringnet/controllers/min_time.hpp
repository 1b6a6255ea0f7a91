#pragma once
// Straight-line minimum-time motion of the damped double integrator v̇ = u − C_D|v|v, |u| ≤ ū
// [T21 eq 1; A21 eq 12]: full acceleration, then full braking (bang-bang).
//   accelerating v0 → v covers  ln((ū − C_D v0²)/(ū − C_D v²))/(2C_D) in (atanh(v/v̄) −
//   atanh(v0/v̄))/λ0, braking      v → 0  covers  ln(1 + C_D v²/ū)/(2C_D)               in
//   atan(v/v̄)/λ0,
// with v̄ = sqrt(ū/C_D) and λ0 = sqrt(ū C_D). From rest to rest over ρ̄: λ = e^{2C_D ρ̄},
// v_sw = sqrt((λ−1)ū/((λ+1)C_D)), T = (atanh(v_sw/v̄) + atan(v_sw/v̄))/λ0.
#include "stringnet/model/terminal_speed.hpp"

namespace stringnet {

/// Distance to stop from speed v under full braking: ln(1 + C_D v²/ū)/(2C_D) [T21 Assumption 3].
double braking_distance(double v, double u_max, double drag);
/// Time to stop from speed v under full braking: atan(v/v̄)/λ0.
double braking_time(double v, double u_max, double drag);

/// One bang-bang move along a straight line: the switch speed, the switch time and the total time.
struct BangBangProfile {
  double v_switch = 0.0;  // peak speed, where the control switches from +ū to −ū [m/s]
  double t_switch = 0.0;  // time of the switch [s]
  double T = 0.0;         // arrival time, at rest [s]
};

/// Minimum time from rest to rest over `distance` ≥ 0 [A21 eq 12].
BangBangProfile bang_bang_profile(double distance, double u_max, double drag);
double min_time_straight(double distance, double u_max, double drag);

/// Minimum time to come to rest at a point `distance` ≥ 0 ahead when starting with signed speed
/// v0 along the line (|v0| < v̄; v0 < 0 moves away first). Used to account for a nonzero initial
/// defender speed (T21 starts at rest): brake first when needed, then the bang-bang move.
double min_time_straight(double distance, double v0, double u_max, double drag);

/// The bang-bang control along the line for the remaining distance `remaining` and the speed
/// v_along towards the goal: −ū once the braking distance reaches the remaining distance, else +ū.
double bang_bang_accel(double remaining, double v_along, double u_max, double drag);

}  // namespace stringnet
