#pragma once
// The contact speed rule of the StringNet defenders (docs/method.md "Speed bounds in contact"): a
// defender whose disc, or one of whose strings, is near an attacker does not move towards that
// attacker faster than the attacker can be pushed within its speed bound v̄_a, and no two
// defenders close on each other faster than they can brake to rest before their discs touch.
// Applied to the finished commands of every defender, in every phase.
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "stringnet/controllers/spatial_grid.hpp"
#include "stringnet/model/observation.hpp"
#include "stringnet/model/scenario.hpp"

namespace stringnet {

/// A pushed attacker may reach at most kContactSpeedShare·v̄_a: half of the 2% the run invariant
/// allows (tools/check_run.py), the other half for the tick of latency and the solver's
/// penetration recovery.
inline constexpr double kContactSpeedShare = 1.01;

struct ContactSpeedParams {
  double drag = 0.0;        // C_D [1/m]
  double dt = 0.0;          // tick [s]
  double u_d = 0.0;         // ū_d [m/s²]
  double v_d = 0.0;         // v̄_d [m/s]
  double v_a = 0.0;         // v̄_a [m/s]
  double rho_a = 0.0;       // attacker radius [m]
  double rho_d = 0.0;       // defender radius [m]
  double thickness = 0.0;   // the string rod's radius [m]
  double max_length = 0.0;  // the chord at which a string is taut: R̄_s (a rope: R̄_s·slack) [m]
  /// The tension [N] from which a string counts as taut whatever its chord (a rope: a share of
  /// a defender's thrust, rope_taut_tension; infinite: the chord alone decides).
  double taut_tension = std::numeric_limits<double>::infinity();
  /// m_d [kg], and whether a string's tension T tows its ends at T/m_d [m/s²] (ideal and
  /// elastic strings: T is the pull of the joint between the two ends; not a rope, whose tension
  /// at an end also carries its links' own motion).
  double mass_d = 1.0;
  bool tension_tows = true;
};
ContactSpeedParams contact_speed_params(const Scenario& s);

/// The largest speed b [m/s] at which a pusher may advance along the contact normal into an
/// attacker whose velocity has the component v_t [m/s] across that normal. The pushed attacker
/// moves at b along the normal and, at most, at its own v_t across it: ‖v‖² = b² + v_t² ≤ κ²v̄_a²
/// gives b = sqrt(κ²v̄_a² − v_t²). Its floor β v̄_a holds whatever the attacker does: thrusting
/// wholly across the normal it settles at C_D‖v‖v_t = ū_a [T21 eq 1-3] with ‖v‖² = b² + v_t²,
/// i.e. x² − β²x − 1 = 0 for x = ‖v‖²/v̄_a², so ‖v‖ ≤ κ v̄_a iff β² ≤ (κ⁴ − 1)/κ² (β = 0.1995
/// at κ = 1.01). κ = kContactSpeedShare.
double contact_push_bound(double v_a, double v_t);

/// The largest speed [m/s] along the normal at which a defender a gap g [m] from the attacker's
/// surface may still approach it, when the attacker closes at w ≥ 0 [m/s]: braking at ū_d from v
/// to b while the gap closes at v + w takes (v² − b²)/(2ū_d) + w(v − b)/ū_d ≤ g, so
/// v = sqrt((b + w)² + 2ū_d g) − w (= b at contact). Drag only helps the brake.
double contact_approach_bound(double b, double gap, double w, double u_d);

/// How much faster [m/s] an attacker touching a string (gap ≤ 0 [m]) moves along the contact
/// normal, v_n, than the chord's point, s (interpolated from the string's ends): max(0, v_n − s),
/// and 0 when it does not touch. The attacker moves with the collision rod, not with the chord:
/// Box2D's iterative solver (8 velocity iterations, warm-started) resolves the light rod's joints
/// to its defenders only partly, so the rod's push lags the one the ends' motion asks for and
/// carries a braking string's attacker ahead of the chord for several ticks (docs/method.md
/// "Speed bounds in contact", "The solver's lead"). The lead persists from tick to tick, so the
/// string's push bound is lowered by it.
double contact_solver_lead(double v_n, double s, double gap);

/// The largest speed [m/s] at which a string may meet an attacker moving at v_n [m/s] along the
/// contact normal so that the attacker leaves the contact at no more than b [m/s] along it, when
/// the contact answers as an elastic one: v_n' = 2s − v_n ≤ b, so s ≤ (b + v_n)/2 (b itself when
/// v_n ≥ b, and never below 0: a string at rest returns at most the attacker's own speed). Box2D
/// gives no restitution here, but its iterative solve of the light rod and its joints hands a
/// closing speed on over several ticks and overshoots: after an impact at closing speed c the
/// attacker ran ahead of the chord by up to c (docs/method.md "Speed bounds in contact", "The
/// solver's lead").
double contact_impact_bound(double b, double v_n);

/// The largest normal speed [m/s] of a pusher whose contact normal makes cos θ = c with that of
/// another contact on the same attacker, pushing at s_other along its own normal, so that the
/// attacker's least velocity meeting both, v·n ≥ s and v·n_o ≥ s_other, stays within v_max: the
/// attacker is pinched (two strings in a V, a string and a disc). With both active
/// ‖v‖² = (s² − 2 s s_other c + s_other²)/(1 − c²), so s ≤ s_other c + sqrt((1 − c²)(v_max² −
/// s_other²)); v_max when at s = v_max the other contact is not reached (v_max c ≥ s_other).
double contact_pinch_bound(double c, double s_other, double v_max);

/// The distance from an attacker's surface [m] beyond which the rule never binds:
/// contact_approach_bound reaches v̄_d there for w = v̄_a and b = 0, plus the one tick in which
/// the gap closes at up to v̄_d + v̄_a before the command acts.
double contact_margin(const ContactSpeedParams& p);

/// A disc gives way (docs/method.md "Invariants of herded runs"): a defender's disc touching an
/// attacker is the broken invariant Δ_d^a ≥ 1, and an attacker closing at w runs into a disc that
/// only stops. So the disc's bound is contact_approach_bound(−w, g, w, ū_b) = sqrt(2ū_b g) − w:
/// at the attacker's surface it moves away at w. Moving away at up to w its drag C_D w² acts
/// towards the attacker [T21 eq 1-3], so it brakes the closing at ū_b = ū_d − C_D w² [m/s²].
double disc_brake(double u_d, double drag, double w);

/// The distance from an attacker's surface [m] beyond which a disc's bound never binds:
/// sqrt(2 disc_brake(w) g) − w reaches v̄_d there for every w ≤ v̄_a (the largest at w = v̄_a),
/// plus the tick of latency.
double disc_margin(const ContactSpeedParams& p);

/// The slack below max_length [m] beyond which the taut-string part never binds: two ends
/// separating at up to 2v̄_d brake it at ū_d (one end alone), plus one tick of latency.
double taut_margin(const ContactSpeedParams& p);

/// The gap [m] between two defenders' discs at which the pair part of the rule brings their
/// approach to rest, and between a defender's disc and an attacker's at which the disc's part
/// does: a margin over Box2D's contact slop (5 mm) and over the speed a tick of rounding leaves,
/// far below the pair's avoidance band (herding.avoid_distance).
inline constexpr double kDefenderStopGap = 0.25;

/// The share of ū_d each defender of a pair is assumed to brake with: the rest is the reserve
/// against a taut string pulling it with its neighbour's thrust until the neighbour's own limit
/// brakes it, and against the other defender's limits that it cannot meet.
inline constexpr double kPairBrakeShare = 0.5;

/// The share of a defender's thrust m_d ū_d from which a rope's tension makes it taut
/// (docs/method.md "Speed bounds in contact", "Ropes"). A rope is never quite straight (its
/// links' damping against its motion, waves left from earlier jerks), so it pulls its ends while
/// its chord is still short of R̄_s·slack, where the chord alone sees slack. Half of the reserve
/// 1 − kPairBrakeShare that the pair part keeps against a pulling string; the other half for the
/// tick of latency and the links' momentum.
inline constexpr double kRopeTautShare = 0.5 * (1.0 - kPairBrakeShare);

/// The tension [N] at which a rope counts as taut: kRopeTautShare m_d ū_d.
double rope_taut_tension(double mass_d, double u_d);

/// The distance between two defenders' surfaces [m] beyond which the pair part never binds:
/// each one's bound contact_approach_bound(0, g/2, 0, ū_d) = sqrt(ū_d g) reaches v̄_d at
/// g = v̄_d²/ū_d = 1/C_D, plus kDefenderStopGap and the tick in which the gap closes at up to
/// 2v̄_d before the command acts.
double defender_pair_margin(const ContactSpeedParams& p);

/// The contact rule's part of the attach rule (docs/method.md "Speed bounds in contact"): may the
/// string a–b attach now? A string appears whole, as a rod on its chord, on the tick it attaches,
/// too late for the rule to brake its ends. So it attaches only when the rule would already hold
/// for it: its chord passes no attacker in play (gap > 0), and towards every attacker within the
/// margin each end's speed along the normal is at most contact_approach_bound at that gap (with
/// the push bound, and the gap after the tick of latency, as the rule has them).
bool chord_may_attach(const Observation& obs, int a, int b, const ContactSpeedParams& p);

/// A bound on an agent's velocity component along the unit normal n [m/s].
struct SpeedLimit {
  Vec2 n;
  double v_max = 0.0;
  /// A taut string's limit: yields to the contact limits (attackers, other defenders) when the
  /// command that meets them all is not the one limit_speeds finds (a collision is worse than a
  /// string pulling its end: the pulling end's own limit brakes it on the next tick).
  bool yields = false;
};

/// A limit counts as met within this much of its command bound [m/s²] (rounding).
inline constexpr double kLimitTolerance = 1e-9;

/// Limits the command u [m/s²] of an agent at velocity v so that, for every limit, its velocity
/// component along n after one tick, v_n + dt(u_n − C_D‖v‖v_n) [T21 eq 1-3, explicit Euler], is at
/// most v_max: the command nearest u that meets them all (each a half-plane of commands; in 2-D
/// the nearest is on one line or where two meet). Beyond ū_d: with one active limit its normal
/// part keeps priority (the part across n is shortened); with two it is scaled to ū_d; when no
/// command meets them all, −ū_d along the sum of the normals. Unchanged when no limit binds.
Vec2 limit_speeds(Vec2 u, Vec2 v, std::span<const SpeedLimit> limits, const ContactSpeedParams& p);

/// True when the command u at velocity v meets every limit (within kLimitTolerance).
bool meets_limits(Vec2 u, Vec2 v, std::span<const SpeedLimit> limits, const ContactSpeedParams& p);

/// The rule on a team's commands: for every defender, every attacker in play within the margin
/// of its disc or of one of its strings (the segment to a neighbour; the chord's points move at
/// (1 − λ)v_a + λv_b, so bounding both ends bounds every point; a rope: every local minimum of
/// the distance along its path, its point moving at that plus its sensed own velocity, whose
/// part towards the attacker comes off both ends' bound), with the push bound lowered by
/// the pinch bound for every other contact on the same attacker (at κ v̄_a) and, for an ideal or
/// elastic string (not a rope's path), by the attacker's lead over the chord while it touches
/// (contact_solver_lead) or to the impact bound before it does (contact_impact_bound);
/// a disc does not push
/// and gives way (a defender touching an attacker is a broken invariant, Δ_d^a ≥ 1: it may follow
/// an attacker but not drive into it, and moves away from one closing on it, disc_brake, coming
/// to rest kDefenderStopGap short of its surface). Attackers are found
/// through a grid (linear cost). And for every string near taut: an inextensible string at its
/// limit passes one end's thrust to the other, whose speed then exceeds v̄_d (docs/method.md); each
/// end keeps the chord's growth rate (v_self − v_other)·e at most contact_approach_bound(0, slack,
/// 0, ū_d), so a string reaches its limit with its ends not separating and never pulls.
/// And for every pair of defenders within defender_pair_margin (through a grid of defenders):
/// each approaches the other at most at contact_approach_bound(0, g/2, 0, ū_d) = sqrt(ū_d g), g
/// the gap short of kDefenderStopGap after the tick: each brakes at ū_d over its half of the gap,
/// whatever the other does within its own half (a bound on each end's approach, where a bound
/// on one end given the other's speed lets the other speed up into it), so the closing speed
/// stays within 2 sqrt(ū_d g) and the pair comes to rest before the discs touch, whatever the
/// phases' laws or the avoidance terms ask of them. When a defender's limits are met only without
/// its taut-string limits (a string pulling it into another defender), those yield.
class ContactSpeedRule {
 public:
  explicit ContactSpeedRule(const ContactSpeedParams& p) : p_(p) {}
  const ContactSpeedParams& params() const { return p_; }
  void apply(const Observation& obs, std::vector<Vec2>& u_defenders);

 private:
  /// A disc (b = −1) or a string's chord point near an attacker.
  struct Contact {
    int attacker, a, b;
    Vec2 n;      // unit normal from the disc or chord towards the attacker
    double gap;  // between the surfaces [m]
    double s;    // the pusher's point's speed along n [m/s]
    /// A rope's contact on its path: its links are not the ideal string's rod, so the rod's
    /// solver lead and impact bound (contact_solver_lead, contact_impact_bound) are not applied.
    bool path = false;
    double own = 0.0;  // a rope's point's speed along n beyond its ends' interpolation [m/s]
  };
  /// Lists the contact of the attacker with the disc of a (b = −1) or with the chord a–b at its
  /// point q = a + λ(b − a), when within `margin` (contact_margin) [m]; `reach` is the sum of
  /// the radii [m]. A rope's point q moves at (1 − λ)v_a + λv_b plus `own` [m/s] (its links'
  /// motion beyond its ends', sensed).
  void add_contact(const Observation& obs, int attacker, int a, int b, Vec2 q, double lambda,
                   double reach, double margin, Vec2 own = {});
  /// Lists the contacts of the attackers within `margin` of a rope's path (its polyline, from
  /// the string's end a to b, and its points' velocities, or none; docs/method.md "Speed bounds
  /// in contact", "Ropes"): one at every local minimum of the distance along the path.
  void add_path_contacts(const Observation& obs, const StringLink& l, std::span<const Vec2> path,
                         std::span<const Vec2> velocities, Vec2 box, double reach, double margin);
  /// Adds defender j's limit for contact c: the approach bound at push bound b, braking at
  /// u_brake [m/s²], less the rope point's own speed towards the attacker (c.own > 0), which its
  /// ends do not brake.
  void limit(const Observation& obs, int j, const Contact& c, double b, double u_brake);
  /// apply's stages, in order: the contacts of this tick (discs, chords, rope paths); each
  /// contact's limits (push, pinch, give-way); the taut strings' limits; the defender pairs'
  /// limits; every defender's limits met together on its command.
  void find_contacts(const Observation& obs);
  void add_contact_limits(const Observation& obs);
  void add_taut_limits(const Observation& obs);
  /// Adds the pair limits of every two defenders within defender_pair_margin.
  void add_defender_pairs(const Observation& obs);
  void enforce_limits(const Observation& obs, std::vector<Vec2>& u_defenders);
  ContactSpeedParams p_;
  SpatialGrid attackers_, defenders_;
  // This tick's, rewritten by apply() (kept so that a tick does not allocate).
  std::vector<Contact> contacts_;
  std::vector<std::pair<int, SpeedLimit>> limits_;  // by defender
  std::vector<SpeedLimit> one_;                     // one defender's limits
  std::vector<SpeedLimit> firm_;                    // ... those that do not yield
  struct PathPoint {
    Vec2 q, own;  // a point of a rope's path nearest an attacker, its own velocity [m, m/s]
    double lambda;
  };
  std::vector<PathPoint> near_;  // one attacker's, along a rope's path
};

}  // namespace stringnet
