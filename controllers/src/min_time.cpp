// Bang-bang minimum time along a straight line under quadratic drag [A21 eq 12].
#include "stringnet/controllers/min_time.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace stringnet {
namespace {

/// atanh(sqrt(tanh z)) for z ≥ 0, accurate for large z (tanh z rounds to 1 from z ≈ 19, where the
/// plain formula gives ∞, and loses digits well before; λ = e^{2C_D ρ̄} of the paper's form
/// overflows for ρ̄ ≳ 1.8 km at C_D = 0.2).
double atanh_sqrt_tanh(double z) {
  if (z > 1.0) {
    // 1 − y = (1 − t)/(1 + √t), ln(1 − t) = ln 2 − 2z − log1p(e^{−2z}).
    const double t = std::tanh(z);
    const double y = std::sqrt(t);
    const double log_one_minus_y =
        std::log(2.0) - 2.0 * z - std::log1p(std::exp(-2.0 * z)) - std::log1p(y);
    return 0.5 * (std::log1p(y) - log_one_minus_y);
  }
  return std::atanh(std::sqrt(std::tanh(z)));
}

}  // namespace

double braking_distance(double v, double u_max, double drag) {
  return std::log1p(drag * v * v / u_max) / (2.0 * drag);
}

double braking_time(double v, double u_max, double drag) {
  return std::atan(std::abs(v) / terminal_speed(u_max, drag)) / std::sqrt(u_max * drag);
}

BangBangProfile bang_bang_profile(double distance, double u_max, double drag) {
  assert(distance >= 0.0 && u_max > 0.0 && drag > 0.0);
  const double v_bar = terminal_speed(u_max, drag);
  const double lambda0 = std::sqrt(u_max * drag);
  // (λ−1)/(λ+1) = tanh(C_D ρ̄) with λ = e^{2C_D ρ̄}: v_sw = v̄ sqrt(tanh(C_D ρ̄)).
  const double z = drag * distance;
  BangBangProfile p;
  p.v_switch = v_bar * std::sqrt(std::tanh(z));
  p.t_switch = atanh_sqrt_tanh(z) / lambda0;
  p.T = p.t_switch + std::atan(p.v_switch / v_bar) / lambda0;
  return p;
}

double min_time_straight(double distance, double u_max, double drag) {
  return bang_bang_profile(distance, u_max, drag).T;
}

double min_time_straight(double distance, double v0, double u_max, double drag) {
  assert(distance >= 0.0);
  const double v_bar = terminal_speed(u_max, drag);
  const double lambda0 = std::sqrt(u_max * drag);
  if (v0 < 0.0) {
    // Moving away: brake to rest (going further away), then the rest-to-rest move.
    return braking_time(v0, u_max, drag) +
           min_time_straight(distance + braking_distance(v0, u_max, drag), u_max, drag);
  }
  const double s_stop = braking_distance(v0, u_max, drag);
  if (s_stop >= distance) {
    // Too fast to stop in time: brake to rest past the goal, then come back.
    return braking_time(v0, u_max, drag) + min_time_straight(s_stop - distance, u_max, drag);
  }
  // Accelerate from v0 to v_peak, then brake to rest: (1+x)/(1−x) = e^{2C_D ρ̄}·ū/(ū − C_D v0²)
  // with x = C_D v_peak²/ū (the authors' MATLAB code has a minus sign in its middle segment;
  // the plus sign is the one the dynamics give).
  const double v0c = std::min(v0, (1.0 - 1e-12) * v_bar);
  const double z = drag * distance + 0.5 * std::log(u_max / (u_max - drag * v0c * v0c));
  const double v_peak = v_bar * std::sqrt(std::tanh(z));
  return (atanh_sqrt_tanh(z) - std::atanh(v0c / v_bar)) / lambda0 +
         std::atan(v_peak / v_bar) / lambda0;
}

double bang_bang_accel(double remaining, double v_along, double u_max, double drag) {
  if (v_along > 0.0 && braking_distance(v_along, u_max, drag) >= remaining) return -u_max;
  return u_max;
}

}  // namespace stringnet
