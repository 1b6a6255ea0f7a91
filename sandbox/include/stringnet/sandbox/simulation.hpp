#pragma once
// The step loop (docs/architecture.md "One tick"): perceive, allocate, control, act, step,
// observe, record; it calls the controllers only through the Controller interface.
// A Simulation owns the physics World, the controllers (whose memory is the controller state)
// and the run's bookkeeping (strings, outcome, invariants). The Recorder writes the logs.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stringnet/controllers/controller.hpp"
#include "stringnet/controllers/net_geometry.hpp"
#include "stringnet/controllers/spatial_grid.hpp"
#include "stringnet/model/event.hpp"
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/snapshot.hpp"
#include "stringnet/physics/world.hpp"
#include "stringnet/sandbox/closest_pairs.hpp"

namespace stringnet {

// error: a non-finite control or state stopped the run (Simulation::error() says which);
// interrupted: stopped from outside (SIGINT/SIGTERM, Simulation::interrupt()).
enum class Outcome { running, herded, breached, timeout, error, interrupted };
const char* outcome_name(Outcome o);

/// Wall time spent in each stage of the tick [s] (printed by `run --profile`).
struct StageProfile {
  double observe = 0, perceive = 0, allocate = 0, control = 0, act = 0, step = 0, record = 0;
  double total() const { return observe + perceive + allocate + control + act + step + record; }
};

/// Invariants and safety figures measured while running (docs/outputs.md).
struct RunFigures {
  int breached = 0;                       // attackers that entered P
  int herded = 0;                         // attackers inside a closed net inside a safe area (now)
  int captured = 0;                       // attackers captured by a defender (capture events)
  int string_crossings = 0;               // attackers that crossed a string
  double max_string_length = 0.0;         // longest string chord seen [m]
  double max_speed_ratio_attacker = 0.0;  // max ‖v‖/v̄_a
  double max_speed_ratio_defender = 0.0;  // max ‖v‖/v̄_d
  double max_u_attacker = 0.0;            // max applied ‖u‖ [m/s²]
  double max_u_defender = 0.0;
  // Critical distance ratios [T21 §V]: minimum allowed distance (the contact
  // distance of the two discs) over the smallest distance seen; all below 1 means no contact.
  double ratio_dd = 0.0;     // Δ_d^d
  double ratio_da = 0.0;     // Δ_d^a
  double ratio_aa = 0.0;     // Δ_a^a
  int nonfinite_states = 0;  // NaN/Inf states seen: the first stops the run (Outcome::error)
  int attach_rejected = 0;   // attach requests that failed the attach rule
  int string_breaks = 0;     // strings the World broke (strings.break_tension)
};

/// The largest tension a string (a defender pair) carried, over every tick it was attached.
struct TensionPeak {
  double tension = 0.0;  // [N]
  double t = 0.0;        // when [s]
};

/// An attacker touching a string during the last tick (physics::BarrierContact in loop ids).
struct StringContact {
  int attacker = 0;
  StringLink string;            // its two defenders
  Vec2 point;                   // contact point [m]
  double normal_impulse = 0.0;  // on the attacker over the tick [N·s]
};

/// A phase change of a defender group, for the summary's phase timeline.
struct PhaseMark {
  int group = 0;
  Phase phase = Phase::gathering;
  double t = 0.0;
};

class Simulation {
 public:
  /// Builds the world from the scenario. `attackers` and `defenders` default to the controllers
  /// the scenario names (scenario.controllers, from the registry: controllers/registry.hpp);
  /// an unregistered name throws InputError.
  explicit Simulation(const Scenario& scenario, std::unique_ptr<Controller> attackers = nullptr,
                      std::unique_ptr<Controller> defenders = nullptr);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One tick. Does nothing once finished().
  void tick();
  /// Ticks until the outcome is decided or t_max.
  void run_to_end();
  bool finished() const { return outcome_ != Outcome::running; }
  Outcome outcome() const { return outcome_; }
  /// With Outcome::error: the agent, the time and the stage that stopped the run.
  const std::string& error() const { return error_; }
  /// Ends a running simulation with Outcome::interrupted (at the time reached).
  void interrupt();

  double time() const;
  std::int64_t steps() const { return steps_; }
  const Scenario& scenario() const { return scenario_; }
  const Observation& observation() const { return obs_; }
  const Commands& commands() const { return cmd_; }
  const RunFigures& figures() const { return figures_; }
  const StageProfile& profile() const { return profile_; }
  /// Times every stage of every tick into profile() (off by default: clock reads are not free).
  void set_profiling(bool on) { profiling_ = on; }
  /// How many threads each controller's act() may use (Controller::set_threads; 1 by default):
  /// the results are the same for any count. Call before the first tick.
  void set_threads(int threads);
  const std::vector<PhaseMark>& phase_marks() const { return phase_marks_; }
  /// Events raised during the last tick (phase, split, assignment, strings, breach, herded).
  const EventLog& tick_events() const { return tick_events_; }
  /// Length and tension of each string of observation().strings, after the last step.
  const std::vector<StringLoad>& string_loads() const { return loads_; }
  /// Attacker–string contacts of the last tick, sorted by string, then attacker.
  const std::vector<StringContact>& string_contacts() const { return contacts_; }
  /// Peak tension per defender pair that has had a string (a break's tension included).
  const std::map<StringLink, TensionPeak>& tension_peaks() const { return peaks_; }
  /// The state as plain data (agents with group/phase, strings, swarms, groups).
  Snapshot snapshot() const;
  /// Hash of the physics state (bodies' bits): equal for equal runs.
  std::uint64_t state_hash() const { return world_.state_hash(); }
  physics::World& world() { return world_; }

  /// The applied attach rule: can a string join defenders a and b now?
  bool may_attach(int a, int b) const;

 private:
  void observe();
  void perceive();
  void allocate();
  void control();
  /// Grants the defenders' capture requests: a defender within capture_distance() of an attacker
  /// in play captures it (out of play, body inert, `capture` event).
  void capture();
  void final_round();
  void act();
  void step();
  void record();
  /// Stops the run with Outcome::error naming the agent (team, id), the time and the stage.
  bool stop_nonfinite(const char* stage, const char* what, const char* team, std::size_t id);
  bool stop_if_nonfinite(const char* stage, const char* what, const std::vector<Vec2>& attackers,
                         const std::vector<Vec2>& defenders);
  bool nonfinite_state();
  /// The invariant figures of this tick (`before`: the observation before the step).
  void check_invariants(const Observation& before);
  void check_speeds();                            // ‖v‖/v̄ and ‖u‖ per team
  void check_distances();                         // the critical ratios Δ_d^d, Δ_d^a, Δ_a^a
  void check_strings(const Observation& before);  // longest chord, tensions, crossings
  /// Fills crossing_grid_ with the attackers' positions before the step; the largest step [m].
  double index_crossing_candidates(const Observation& before);
  /// Raises the pair's peak tension to `tension` [N] at time t [s] when it is larger.
  void note_tension(StringLink l, double tension, double t);
  void decide_outcome();
  void emit(EventData e);

  Scenario scenario_;
  physics::World world_;
  std::unique_ptr<Controller> attackers_;
  std::unique_ptr<Controller> defenders_;
  int first_defender_ = 0;                // World id of defender 0 (attackers come first)
  std::map<StringLink, int> string_ids_;  // attached strings → World string id
  StringCycleCache nets_;                 // the closed nets of the attached strings
  Observation obs_;
  Observation before_;                   // the observation before the step (for the crossing check)
  std::vector<StringLoad> loads_;        // per obs_.strings[k]
  std::vector<StringContact> contacts_;  // of the last tick
  std::map<StringLink, TensionPeak> peaks_;  // per defender pair
  Commands cmd_;
  bool profiling_ = false;
  std::vector<bool> breached_;
  std::vector<bool> herded_;
  std::vector<bool> captured_;
  std::vector<bool> crossed_;
  // The smallest squared distances seen so far [m²] (the critical ratios are their images:
  // max over ticks of c/√d² is c/√(min over ticks of d²)), and what finds the pairs below them
  // (defender–defender, defender–attacker, attacker–attacker).
  double min_dd2_ = 1e300, min_da2_ = 1e300, min_aa2_ = 1e300;
  double vbar_a_ = 0.0, vbar_d_ = 0.0;  // v̄ of each team, terminal_speed(ū, C_D) [m/s]
  ClosestPairs closest_dd_, closest_da_, closest_aa_;
  SpatialGrid crossing_grid_;                 // the attackers before the step (crossing test)
  std::vector<int> all_attackers_;            // 0 … N_a − 1
  std::vector<AgentState> in_play_;           // the attackers, captured ones at NaN
  std::vector<std::vector<Vec2>> net_polys_;  // the closed nets' polygons of this tick
  RunFigures figures_;
  StageProfile profile_;
  std::vector<PhaseMark> phase_marks_;
  EventLog tick_events_;
  Outcome outcome_ = Outcome::running;
  std::string error_;
  std::int64_t steps_ = 0;
};

}  // namespace stringnet
