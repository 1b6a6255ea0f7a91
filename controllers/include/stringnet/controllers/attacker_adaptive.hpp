#pragma once
// The adaptive attackers (docs/method.md "Adaptive attackers"): the motion model of the `swarm`
// controller (attacker_swarm.hpp, every term and bound unchanged, the pair braking included) and
// no scripted split plan; each sub-swarm decides by itself,
// from the defenders and strings it senses, when and how to split.
//
// The rule (ours; the papers give no attacker split law, C20 §II only says the attackers may split
// when they sense the defenders):
// - What a sub-swarm senses: the defenders within ϱ_a of one of its free members, and the strings
//   within ϱ_a of one of them (with their two end defenders).
// - Gaps: seen from the sub-swarm's centre c, with the bearing to P as 0, every sensed defender at
//   distance d blocks the bearings θ ± asin(min(1, R_lo∞ / d)) (R_lo∞ the attackers' defender
//   asymptote, attackers.defender_min_distance) and every sensed string the bearings between its
//   ends; the free intervals of the window [−90°, 90°] at least kMinGapWidth wide are the gaps.
// - First decision: the first tick it senses a defender. Again: at least kResplitCooldown after its
//   last decision, when its nearest sensed defender is within kResplitShare·ϱ_a and the bearing of
//   its current target (P, or its waypoint) is blocked (a net approaches across its path).
// - Decision: k = min(number of gaps, ⌊members / kMinPartSize⌋, kMaxParts) parts. Its members,
//   ranked by their lateral coordinate (right to left of the axis to P), are dealt into k parts of
//   near-equal size (the first parts one larger); the parts, in the same order, take the k widest
//   gaps ranked by bearing. Each part steers for the waypoint on its gap's bisector at the distance
//   of the farthest sensed defender plus attackers.split_lateral_offset (at most the distance to
//   P's centre), then for P (AttackerSwarm's detour rule). k ≥ 2 is a split (a `split` event,
//   entry −1, trigger "sensed"); k = 1 (one gap, or fewer than 2·kMinPartSize members) steers
//   the whole sub-swarm for the widest gap (no event); k = 0 (no gap) changes nothing.
#include <memory>
#include <numbers>
#include <vector>

#include "stringnet/controllers/attacker_swarm.hpp"
#include "stringnet/controllers/controller.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

/// A free interval of bearings [rad], measured from the axis to P (positive to its left).
struct BearingGap {
  double lo = 0.0, hi = 0.0;
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

/// What a set of attackers senses of the defenders' formation.
struct SensedFormation {
  std::vector<Vec2> defenders;  // positions of the sensed defenders (string ends included) [m]
  std::vector<std::pair<Vec2, Vec2>> strings;  // the sensed strings' end positions [m]
};

/// The defenders within `sensing_radius` of one of `members`, and the strings within it of one of
/// them (their end defenders count as sensed).
SensedFormation sense_formation(const std::vector<Vec2>& members, const Observation& obs,
                                double sensing_radius);

/// The gaps of `formation` seen from `centre` (bearing 0 along the unit vector `axis`): the free
/// intervals of [−π/2, π/2] at least `min_width` wide, widest first (ties: nearer the axis first).
std::vector<BearingGap> find_gaps(Vec2 centre, Vec2 axis, const SensedFormation& formation,
                                  double clearance, double min_width);

/// Whether the bearing `theta` [rad] from `centre` (0 along `axis`) is blocked by `formation`.
bool bearing_blocked(Vec2 centre, Vec2 axis, const SensedFormation& formation, double clearance,
                     double theta);

/// The `adaptive` attacker controller. Deterministic; its memory is the inner swarm's and the time
/// of each sub-swarm's last decision.
class AdaptiveAttackers final : public Controller {
 public:
  static constexpr int kMinPartSize = 3;  // parts of at least 3 (each needs a net)
  static constexpr int kMaxParts = 3;     // at most 3 parts per decision
  static constexpr double kMinGapWidth = std::numbers::pi / 18.0;  // 10° [rad]
  static constexpr double kResplitShare = 0.5;      // re-split within 0.5 ϱ_a of a defender
  static constexpr double kResplitCooldown = 10.0;  // [s] between two decisions of a sub-swarm

  explicit AdaptiveAttackers(const Scenario& scenario);

  void act(const Observation& obs, Commands& cmd) override;
  std::unique_ptr<Controller> clone() const override;
  void drain_events(EventLog& out) override;
  /// The inner swarm's loops on `threads` threads (AttackerSwarm::set_threads).
  void set_threads(int threads) override;

  const AttackerSwarm& swarm() const { return swarm_; }

 private:
  /// Decides for sub-swarm k this tick (the rule above); returns whether it split or redirected.
  void decide(int k, const Observation& obs);

  AttackerSwarm swarm_;          // the motion model, with an empty split plan
  AttackerParams p_;             // the attackers' parameters
  Vec2 goal_;                    // P's centre [m]
  std::vector<double> decided_;  // per sub-swarm: time of its last decision [s], NaN: none yet
};

}  // namespace stringnet
