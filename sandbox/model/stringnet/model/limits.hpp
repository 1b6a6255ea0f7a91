#pragma once
// The limits of what a run can represent: the one table of them (docs/scenario-format.md
// "Limits" derives each). Scenario validation (sandbox/src/scenario_file.cpp, check_limits) and
// the command line check against these; physics/src/world.cpp asserts at compile time that the
// Box2D constants below are the engine's.
#include <cstdint>

namespace stringnet::limits {

// Box2D 2.4.1 (b2_common.h, b2_settings.h with b2_lengthUnitsPerMeter = 1): positions,
// velocities and masses are float.
inline constexpr double kBox2dLinearSlop = 0.005;    // b2_linearSlop: contact tolerance [m]
inline constexpr double kBox2dMaxTranslation = 2.0;  // b2_maxTranslation: per step [m]

/// |x|, |y| of every position at t = 0 (agents, with their jitter; areas; spawn sites) [m]. A
/// float's spacing below 2^15 is at most 2^-8 m = 3.9 mm, under b2_linearSlop, so contacts stay
/// resolvable everywhere inside the bound.
inline constexpr double kWorldBound = 32768.0;

/// |v| of every number of a scenario file: no quantity of the model comes near it, and
/// products of a few such numbers stay finite in double.
inline constexpr double kMaxMagnitude = 1e12;

/// Agent bodies [m]: at least 10 b2_linearSlop (Box2D's tolerances are visually
/// insignificant against the body), at most 50 m (Box2D is tuned for moving bodies of 0.1 to
/// 10 m).
inline constexpr double kMinRadius = 10.0 * kBox2dLinearSlop;
inline constexpr double kMaxRadius = 50.0;
/// String barriers' collision radius [m]: Box2D's polygon skin (2 b2_linearSlop) at least.
inline constexpr double kMinThickness = 2.0 * kBox2dLinearSlop;
inline constexpr double kMaxThickness = kMaxRadius;

/// Masses [kg] (agents and rope links): float keeps m, m·u and 1/m within ±10^6 of 1.
inline constexpr double kMinMass = 1e-6;
inline constexpr double kMaxMass = 1e6;

/// C_D [1/m] and ū [m/s²]: the speed bound v̄ = √(ū/C_D) and the stability bounds below do the
/// real work; these keep each within float range on its own.
inline constexpr double kMinDrag = 1e-6;
inline constexpr double kMaxDrag = 1e3;
inline constexpr double kMaxControl = 1e6;

/// Stability of a (sub)step h = dt/substeps with v_max = max(v̄, ‖v(0)‖) over both teams:
///  - Box2D moves a body at most b2_maxTranslation per step (it clamps the velocity beyond):
///    v_max·h ≤ kBox2dMaxTranslation;
///  - two discs closing at 2 v_max move at most the smaller radius per step (no tunnelling,
///    shallow contacts): 2 v_max·h ≤ ρ_min;
///  - the drag v' = −C_D‖v‖v integrated by Box2D's explicit velocity update decays without
///    overshoot when its linear rate 2 C_D v_max times h is at most 1: 2 C_D v_max·h ≤ 1.
inline constexpr double kMaxDragRateStep = 1.0;

/// Box2D solver work per tick.
inline constexpr int kMaxSolverIterations = 1000;  // velocity or position iterations
inline constexpr int kMaxSubsteps = 100;

/// Agents per team, listed or spawned (checked before spawning). Defenders are fewer: the
/// gathering plan (controllers/gathering.cpp) bisects the gathering point over up to about 20
/// slot assignments of all defenders to all slots, each a threshold search that grows about as n³
/// (its uncrossing). Measured (2026-12-15, CPU time): one assignment of 437 defenders 1.6 s, of
/// 1000 2.3 s; a whole plan of 158 defenders (12 assignments) 1.5 s. 500, the `large` family's top,
/// keeps a plan within about 40 CPU-s.
inline constexpr int kMaxAttackers = 10000;
inline constexpr int kMaxDefenders = 500;
/// Links per rope string.
inline constexpr int kMaxRopeLinks = 1000;
/// Memory, estimated up front: every agent a Box2D body with its fixture, contacts and the
/// controllers' state, every rope link a body and a joint (at most one string per defender).
/// Within the counts above a run needs at most about 530 MiB.
inline constexpr std::int64_t kBytesPerAgent = 4096;
inline constexpr std::int64_t kBytesPerRopeLink = 1024;
inline constexpr std::int64_t kMaxMemoryBytes = std::int64_t{1} << 30;  // 1 GiB
static_assert((kMaxAttackers + kMaxDefenders) * kBytesPerAgent +
                  std::int64_t{kMaxDefenders} * kMaxRopeLinks * kBytesPerRopeLink <=
              kMaxMemoryBytes);

/// `stringnet assign`: at most kMaxAssignDefenders defenders (so as many swarms); the memory of a
/// solve is estimated from N defenders and K swarms: every solver keeps the costs ‖r_ac,k − r_dj‖
/// and C_k(s) (2 doubles per pair), milp adds GLPK's 2 columns and 5 non-zeros per pair, exact a
/// K×K table of children.
inline constexpr int kMaxAssignDefenders = 10000;
inline constexpr std::int64_t kBytesPerCostPair = 16;
inline constexpr std::int64_t kBytesPerMilpPair = 512;
inline constexpr std::int64_t kBytesPerExactSwarmPair = 8;

/// Frames: a side of at most 8192 px and at most 8K UHD's pixels (33 MP, 133 MB RGBA).
inline constexpr int kMaxFrameSide = 8192;
inline constexpr std::int64_t kMaxFramePixels = std::int64_t{7680} * 4320;
/// Frames per simulated second (one per tick at most is drawn).
inline constexpr double kMaxFps = 1000.0;

/// Ticks per run (t_max/dt): above this the file certainly has a unit mistake.
inline constexpr double kMaxSteps = 1e9;

}  // namespace stringnet::limits
