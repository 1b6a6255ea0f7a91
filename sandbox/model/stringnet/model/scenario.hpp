#pragma once
// The scenario model: everything a run is made of that does not change while it runs
// (areas, agent parameters, gains, solver choices, seed). Loaded and validated by
// sandbox/scenario_file.hpp; read by physics, controllers and render; never written after load.
//
// Defaults cite their source: [T21] T-RO 2021, [C20] CDC 2020 (the seed paper), [code] the
// authors' MATLAB configuration of the T21 simulations, [ours] a choice of
// this project, explained in docs/method.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stringnet/model/barrier_traits.hpp"
#include "stringnet/model/vec2.hpp"

namespace stringnet {

/// A disc-shaped area (protected area P or a safe area S_m).
struct DiscArea {
  Vec2 center;          // [m]
  double radius = 0.0;  // [m]
  bool contains(Vec2 p) const { return norm2(p - center) < radius * radius; }
};

/// What triggers one split-plan entry (docs/scenario-format.md "Split plan").
struct SplitTrigger {
  // `sensed`: not a plan trigger; the `adaptive` attackers' own split
  // (controllers/attacker_adaptive.hpp).
  enum class Kind { time, nearest_defender_within, sensed };
  Kind kind = Kind::time;
  double value = 0.0;  // simulated time [s] or distance [m]
};

/// One entry of attackers.split_plan: when `trigger` first holds, the attackers of `swarm`
/// divide into the parts of `into` (a partition of `swarm`).
struct SplitPlanEntry {
  SplitTrigger trigger;
  std::vector<int> swarm;              // attacker ids
  std::vector<std::vector<int>> into;  // a partition of swarm
};

/// Attacker team parameters: the demonstration attacker model (docs/method.md "Attacker model").
struct AttackerParams {
  double radius = 0.5;            // ρ_a [m] [T21 §V-A]
  double mass = 1.0;              // [kg] (forces are m·u; the value only scales impulses) [ours]
  double u_max = 7.2;             // ū_a [m/s²] (v̄_a = 6 m/s at C_D = 0.2) [T21 §V-A]
  double sensing_radius = 150.0;  // ϱ_a, range at which an attacker senses defenders [code ρ_c_A]
  std::vector<Vec2> positions;    // initial positions [m]; ids are indices
  std::vector<Vec2> velocities;   // initial velocities [m/s] (empty: at rest)
  double position_jitter = 0.0;   // initial positions moved uniformly within this radius [m],
                                 // drawn from the seed's "spawn" stream (Monte-Carlo sweeps) [ours]
  std::vector<SplitPlanEntry> split_plan;
  // Model gains (controllers/attacker_swarm.hpp and docs/method.md "Attacker model" explain
  // each term). Goal: a velocity loop on the cruise velocity towards P (or a detour waypoint).
  double goal_gain = 0.4;           // k_g, velocity-loop gain of the goal term [1/s] [ours]
  double cruise_speed_share = 0.9;  // χ_v: cruise speed v_c = χ_v·v̄_a [ours]
  double goal_u_share = 0.8;  // χ_g: the goal term is saturated at χ_g·ū_a [code 0.8 ū_a]
  // Flocking within a sub-swarm: the T21 pairwise term on W [T21 eq (7)-(8)].
  double separation_distance =
      10.0;  // R̆_a, nominal spacing (minimum of W) [m] [ours; code RA0 ≈ 10]
  double attacker_min_distance = 3.0;  // R_lo∞ of W between attackers [m] [ours; code R_m_AA ≈ 6]
  double neighbour_range = 20.0;  // attackers interact below this distance [m] [code R_u_AA ≈ 22.5]
  double neighbour_band =
      5.0;  // σ blends the pairwise term over the last metres of a range [m] [code 3.5]
  double separation_gain = 3.0;  // μ_a [m²/s²] [ours]
  double alignment_gain = 0.3;   // ζ_a, velocity alignment with the own flock group [1/s] [ours]
  double cohesion_gain = 0.05;   // k_c, pull towards own sub-swarm centre [1/s²] [ours]
  double cohesion_max = 2.0;     // ū_coh, bound of the cohesion term [m/s²] [ours]
  double split_gap =
      20.0;  // attackers of different sub-swarms repel below this [m] [ours; > ε_nb ≈ 13.3]
  // Defenders and strings: σ-blended T21 barrier with damping of the closing speed [C19 eq
  // (10)-(11)].
  double defender_repulsion_range =
      60.0;  // R̄_a^d: repulsion from sensed defenders below this [m] [code R_bar_AD ≈ 61]
  double defender_min_distance = 8.4;  // R_lo∞ of W against defenders [m] [code R_m_AD ≈ 8.37]
  double defender_repulsion_gain = 6.0;  // μ_d [m²/s²] [ours]
  double defender_damping = 0.5;         // ζ_d, gain on the closing speed [1/s] [code k_ADv = 0.5]
  double string_repulsion_range =
      30.0;                            // repulsion from the projection on sensed strings [m] [ours]
  double string_min_distance = 3.0;    // R_lo∞ of W against strings [m] [ours]
  double string_repulsion_gain = 6.0;  // μ_s [m²/s²] [ours]
  double string_damping = 0.5;         // ζ_s [1/s] [code k_ADv = 0.5]
  double repulsion_band =
      10.0;                  // width of the σ band of defender/string repulsion [m] [ours; code 5]
  double net_damping = 0.5;  // k_n: inside a closed net, v → v_net at this rate [1/s] [ours]
  // Pair braking: an attacker closing fast on another brakes to stop at R_lo∞ of W, the demand
  // ahead of the other terms in the saturation (docs/method.md "Pair braking") [ours]; false:
  // the papers' saturation alone.
  bool pair_braking = true;
  // Splitting (ours: the papers give no split law).
  double split_lateral_offset =
      150.0;  // how far beyond the defenders on its side a split part aims [m] [ours]
};

/// Defender team parameters.
struct DefenderParams {
  double radius = 0.5;           // ρ_d [m] [T21 §V-A]
  double mass = 1.0;             // [kg] [ours]
  double u_max = 22.14;          // ū_d [m/s²] (v̄_d ≈ 10.52 m/s) [code umd]
  std::vector<Vec2> positions;   // initial positions [m]; ids are indices
  std::vector<Vec2> velocities;  // initial velocities [m/s] (empty: at rest)
  double position_jitter = 0.0;  // as AttackerParams::position_jitter [m] [ours]
};

/// String-barrier parameters: a string of length ≤ R̄_s joins two defenders [T21 §II].
struct StringParams {
  double max_length = 40.0;  // R̄_s [m]
  BarrierModel model = BarrierModel::ideal;
  std::optional<double> attach_distance;  // attach when ‖r_j − r_j'‖ ≤ this [m]; unset: R̄_s
                                          // [code]
  bool strict_attach = false;  // paper rule: ‖Δr‖ ≤ R̲_s and ‖Δv‖ ≤ ε [T21 §III]
  std::optional<double> strict_attach_distance;  // R̲_s [m]; unset: 0.95 R̄_s [ours]
  double strict_attach_speed = 1.0;              // ε [m/s]
  double thickness = 0.1;                        // radius of the collision segment [m] [ours]
  // rope model only
  int rope_links = 20;           // links per string
  double rope_link_mass = 0.05;  // [kg] per link
  double rope_slack = 1.0;       // rope length / R̄_s (1: taut at R̄_s)
  double rope_damping = 0.5;     // linear and angular damping of the links [1/s] [ours: the
                                 // paper run keeps ‖v‖ ≤ v̄ with 0.5; undamped links whip
                                 // agents to 1.22 v̄, 2 and more drag the nets (docs/method.md)]
  // elastic model only: a spring–damper beyond the rest length (the chord at attach time)
  double stiffness = 0.0;      // k [N/m]; required (> 0) with model "elastic"
  double damping_ratio = 0.0;  // ζ (0: undamped; 1: critically damped pair)
  // Breaking (every model): a string breaks when its tension stays above break_tension [N]
  // for break_duration [s]. Absent: the string never breaks.
  std::optional<double> break_tension;
  double break_duration = 0.0;  // 0: it breaks at the first substep above break_tension

  /// The attach distance in force: attach_distance, or R̄_s when unset.
  double attach_distance_or_default() const { return attach_distance.value_or(max_length); }
  /// R̲_s in force: strict_attach_distance, or 0.95 R̄_s when unset.
  double strict_attach_distance_or_default() const {
    return strict_attach_distance.value_or(0.95 * max_length);
  }
};

enum class AssignmentSolverKind { exact, milp, hierarchical };

/// Smallest N̲_ac: a leaf of one swarm has no order to choose [ours]. The scenario file and
/// `assign --leaf-swarms` reject less; the hierarchical solver raises less to it.
constexpr int kMinLeafSwarms = 2;
/// Default N̲_ac, leaf size of the hierarchical solver [ours: the paper does not state its value].
constexpr int kDefaultLeafSwarms = 4;

/// multi: multi-swarm herding [C20]; single: the single-swarm StringNet baseline [T21], one net
/// for the whole swarm (no re-identification of swarms, no C2GAP).
enum class HerdingMethod { multi, single };

/// Defender (herding) parameters: the four phases and the multi-swarm layer.
struct HerdingParams {
  HerdingMethod method = HerdingMethod::multi;
  std::string assignment = "exact";  // the C2GAP solver, by registered name (built-ins: the names
                                     // of AssignmentSolverKind, model/names.hpp) [C20 §IV-B]
  int leaf_swarms = kDefaultLeafSwarms;  // N̲_ac, leaf size of the hierarchical solver [ours]
  double assignment_budget_s = 1.0;      // time budget per assignment solve [s]
  double dbscan_phi = 0.1;               // φ in M = diag(1,1,φ,φ) [ours; C20 gives φ < 1 only]
  int dbscan_min_pts = 3;                // m_pts [C20 §IV-A]
  std::optional<double> sensing_radius;  // ϱ_d: the central sensing zone around P [m]; unset:
                                         // every attacker is sensed [ours]
  std::optional<double> gather_trigger_radius;  // ϱ_d^a: gathering starts when an attacker is
                                                // this close to P [m]; unset: at once
  double gather_margin = 16.0;  // ΔT^g_d, lead of the defenders over the attackers [s] [code ΔT_s]
  double line_spacing = 0.95;   // line slot spacing / R̄_s [ours; T23 R̂ ≤ R̄_sb]
  double alpha2 = 0.9;          // α2; α1 = α2/(2−α2) [T21 §V-A]
  std::optional<double> k0;  // tracking gain; unset: C_D v̄_d²/(v̄_d − η̄)^α2 [T21 Thm 3]
  double u_pos_share = 0.6;  // ū^s1_d / (ū^s1_d + ū^s2_d) [code 7.5 : 5]
  double b_d = 4.0;          // b_d, closing tolerance of the net [m] [ours; code uses 15]
  std::optional<double> seek_distance;  // E^s_trans [m]; unset: 2 ρ_sn [code]
  double seek_heading = 0.35;           // E^s_rot [rad] [ours]
  double centre_u_share = 0.6;          // ū^s_df = share·ū_a per channel [code 0.6 ū_a]
  double herd_speed_share = 0.7;        // ū^h1_df = share·ū_a (< ū_a) [code 0.7 ū_a]
  double net_margin = 6.0;              // ρ_sn = swarm radius + b_d + margin [m] [ours]
  double avoid_distance = 6.0;          // defender–defender avoidance starts below this [m]
  double group_avoid_distance = 25.0;   // other groups' nets are avoided below this [m]
  double stall_window = 30.0;  // a seeking/enclosing group that makes no progress (b_d) over
                               // this re-gathers in front of its swarm [s] [ours]
  // Herding controller details (controllers/defender_team.hpp; docs/method.md "Parameters").
  double gather_tolerance =
      1.0;  // gathering ends when every defender is this close to its slot [m] [ours; code 1e-3 m]
  double gather_u_share = 0.95;  // ū_g = share·ū_d, along-track bound of the gathering bang-bang;
                                 // the rest corrects sideways [ours; code plans with 0.8 ū_d]
  std::optional<double> centre_k1;  // k1 of the seeking centre [T21 eq 14] [1/s²]; unset: k2²/4
                                    // (critical damping) [ours]
  std::optional<double> centre_k2;  // k2 of the seeking centre [1/s]; unset: ū^s1_df/v̄_a (closing
                                    // speed v̄_a while saturated) [ours]
  double heading_omega = 0.5;  // bandwidth of the heading loop towards the swarm [rad/s] [ours]
  double slot_speed_share = 0.9;  // η̄ ≤ share·v̄_d: bound on the seeking line's slot speeds [ours]
  double herd_k1 = 0.02;          // k1 of the herding centre towards S [T21 eq 23] [code k_DFphir]
  double herd_k2 = 0.2;     // damping of the herding centre near S [ours; code 0.1 within 3ρ_sn]
  double herd_ramp = 20.0;  // the herding centre's bound ramps up over this time [s] [code]
  double pd_k1 = 1.5;  // position gain of the bounded PD law used far from the slot [T21 eq 19-21]
                       // [code k_DDesr]
  double pd_k2 = 1.0;  // its velocity gain [code k_DDesv]
  double ft_radius = 2.0;  // the finite-time law acts alone within this slot error, the PD law
                           // beyond twice it [m] [ours]
};

/// What the camera frames (docs/rendering.md "The camera").
enum class ViewMode {
  follow,  // every agent, P and the safe areas herding groups head to, smoothly
  fixed,   // view_center and view_width
  groups,  // the defender groups and the identified swarms, leaving room for the insets
};

/// Rendering defaults (overridable on the command line).
/// How strings are coloured (docs/rendering.md "String tension").
enum class StringColor {
  plain,    // the paper's blue
  tension,  // by tension, from blue (0 N) to red (tension_max and above), with a colour bar
};

struct RenderParams {
  bool enabled = false;
  int width = 1280;
  int height = 720;
  double fps = 10.0;          // frames per simulated second
  double video_speed = 10.0;  // simulated seconds per second of video.mp4 [ours: the paper run's
                              // 453 s make a 45 s video]
  ViewMode view = ViewMode::follow;
  Vec2 view_center;            // fixed view centre [m]
  double view_width = 3400.0;  // fixed view width [m]
  StringColor string_color = StringColor::plain;
  double tension_max = 100.0;  // the colour bar's top [N] (string_color tension)
};

/// The capture rule of the loop: a defender that requests the capture of an attacker captures it
/// when their centres are within `distance` (docs/method.md "Interception").
struct CaptureParams {
  std::optional<double> distance;  // [m]; unset: 5 (ρ_a + ρ_d) (T23's capture radius
                                   // ρ^int_d = 5 m with ρ_a = ρ_d = 0.5 m [T23 §IV])
};

/// The teams' controllers by registered name (controllers/registry.hpp).
struct ControllerNames {
  std::string defenders = "stringnet";  // StringNet herding [C20]
  std::string attackers = "swarm";      // the attacker swarm model
};

/// The whole immutable scenario.
struct Scenario {
  std::string name;
  std::uint64_t seed = 1;
  std::string source_path;  // the file it was loaded from ("" when built in code)

  double dt = 0.01;            // time.dt [s]
  double t_max = 600.0;        // time.t_max [s]
  int log_every = 50;          // time.log_every [steps]
  bool stop_on_breach = true;  // time.stop_on_breach: the run ends at the first breach [ours]

  double drag = 0.2;            // world.drag, C_D [1/m] [T21 §V-A]
  int velocity_iterations = 8;  // Box2D solver iterations [Box2D default]
  int position_iterations = 3;
  int substeps = 1;  // physics substeps per tick (rope barriers want more)

  DiscArea protected_area;           // P
  std::vector<DiscArea> safe_areas;  // S_m

  AttackerParams attackers;
  DefenderParams defenders;
  StringParams strings;
  HerdingParams herding;
  CaptureParams capture;
  RenderParams render;
  ControllerNames controllers;

  int num_attackers() const { return static_cast<int>(attackers.positions.size()); }
  int num_defenders() const { return static_cast<int>(defenders.positions.size()); }
  /// The capture distance in force [m]: capture.distance, or 5 (ρ_a + ρ_d) when unset.
  double capture_distance() const {
    return capture.distance.value_or(5.0 * (attackers.radius + defenders.radius));
  }
};

}  // namespace stringnet
