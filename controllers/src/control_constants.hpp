#pragma once
// The defenders' control-law constants that are not scenario parameters, each with its reason.
// (The tunable ones are in HerdingParams, model/scenario.hpp, with their sources.)

namespace stringnet {

/// Velocity gain of the braking law u = Ω_ū(C_D‖v‖v − k v) [1/s]: stops a defender from v̄_d
/// within a few seconds without saturating for long (used before gathering and by a group with no
/// swarm).
inline constexpr double kBrakeGain = 2.0;

/// ū^s_df at most this share of ū_d per channel (two channels), so that the defenders keep a
/// tracking budget while the seeking centre moves [T21 Assumption 4a].
inline constexpr double kCentreBudgetShare = 0.3;

/// Share of the seeking budget ū_d − 2ū^s_df kept for the line's rotation [the authors' code:
/// the "+1" of ū_d = 7.5 + 5 + 2·4.32 + 1].
inline constexpr double kRotationBudgetShare = 0.1;

/// Gathering hands a defender over from the bang-bang to the tracking law once it is within
/// max(kHandoffMin, kHandoffTicks·‖v‖·dt) of its slot: about what one tick covers, so the
/// bang-bang never overshoots by a tick [m, ticks].
inline constexpr double kHandoffMin = 0.25;
inline constexpr double kHandoffTicks = 2.0;
/// ... and re-arms the bang-bang beyond kRearmFactor·handoff + kRearmSlack (pushed far away
/// again; hysteresis so that the two laws do not alternate) [-, m].
inline constexpr double kRearmFactor = 20.0;
inline constexpr double kRearmSlack = 5.0;

/// Line strings attach once both ends are within max(kNearTolerances·gather_tolerance,
/// kNearSpacing·spacing) of their slots: near enough that the string is not stretched by the
/// last metres of the approach, early enough that the line is strung when it is formed.
inline constexpr double kNearTolerances = 4.0;
inline constexpr double kNearSpacing = 0.1;

/// Defender–defender contact distance 2ρ_d plus this margin [m], where the avoidance potential
/// blows up: keeps the discs apart by more than Box2D's contact slop.
inline constexpr double kContactMargin = 0.5;

/// The heading loop's rate reference is followed with 4× its bandwidth (an inner loop faster than
/// the outer one), and the rotation budget is split evenly between φ̈ and φ̇² terms.
inline constexpr double kHeadingInnerLoop = 4.0;
inline constexpr double kRotationSplit = 0.5;
/// Smallest bound on φ̇ [rad/s], so a very long line can still turn.
inline constexpr double kMinHeadingRate = 1e-4;

/// The tracking gain k0 is sized for a slot speed of at most this share of v̄_d: the
/// T21 Thm 3 gain C_D v̄_d²/(v̄_d − η̄)^α2 grows without bound as η̄ → v̄_d.
inline constexpr double kSlotSpeedCap = 0.95;

/// Large teams (docs/method.md "Large teams"): a line that cannot be formed in time holds at most
/// this many times the defenders of its swarm's net. A swarm split into m parts of equal size
/// needs about √m times its own net's defenders (each part's net has radius ≈ ρ/√m and chords at
/// the spacing), 1.7 for m = 3; the rest is margin for uneven parts and the 3-defender minimum.
inline constexpr int kLineNets = 3;

}  // namespace stringnet
