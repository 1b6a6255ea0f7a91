#pragma once
// The terminal speed of the agents' dynamics ṙ = v, v̇ = u − C_D‖v‖v [T21 eq 1]: with ‖u‖ ≤ ū
// the speed tends to v̄ = sqrt(ū/C_D) and never exceeds it from rest.
#include <cmath>

namespace stringnet {

/// v̄ = sqrt(ū/C_D) [m/s] for the control bound ū [m/s²] and the drag C_D [1/m].
inline double terminal_speed(double u_max, double drag) { return std::sqrt(u_max / drag); }

}  // namespace stringnet
