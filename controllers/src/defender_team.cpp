// The defenders' team controller: multi-swarm StringNet herding [C20; T21]. docs/method.md
// explains every choice made here and every deviation from the papers and the MATLAB reference.
#include "stringnet/controllers/defender_team.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include "stringnet/controllers/c2gap.hpp"
#include "stringnet/controllers/formations.hpp"
#include "stringnet/controllers/min_time.hpp"
#include "stringnet/controllers/potentials.hpp"

namespace stringnet {
namespace {

constexpr double pi = std::numbers::pi;

/// Index of defender j in the group's line order, or -1.
int slot_of(const DefenderGroup& g, int j) {
  for (std::size_t l = 0; l < g.members.size(); ++l)
    if (g.members[l] == j) return static_cast<int>(l);
  return -1;
}

bool has_string(const Observation& obs, int a, int b) {
  const StringLink l = make_link(a, b);
  return std::binary_search(obs.strings.begin(), obs.strings.end(), l);
}

nlohmann::json vec_json(Vec2 v) { return nlohmann::json::array({v.x, v.y}); }

const char* solver_kind_name(AssignmentSolverKind k) {
  switch (k) {
    case AssignmentSolverKind::milp: return "milp";
    case AssignmentSolverKind::exact: return "exact";
    case AssignmentSolverKind::hierarchical: return "hierarchical";
  }
  return "?";
}

/// Brakes to rest: u = Ω_ū(C_D‖v‖v − k v).
Vec2 brake(const AgentState& s, double drag, double u_max) {
  return saturate(drag * norm(s.v) * s.v - 2.0 * s.v, u_max);
}

}  // namespace

// --- allocation helpers ----------------------------------------------------------------

std::vector<int> defenders_per_swarm(int m, const std::vector<int>& sizes) {
  const int K = static_cast<int>(sizes.size());
  assert(3 * K <= m || K <= 1);
  int N = 0;
  for (int n : sizes) N += n;
  if (N == m) return sizes;  // R_d(|A_k|) = |A_k| [C20 §IV-B]
  std::vector<int> R(K);
  std::vector<double> target(K);
  for (int k = 0; k < K; ++k) {
    target[k] = static_cast<double>(m) * sizes[k] / std::max(N, 1);
    R[k] = std::max(3, static_cast<int>(std::floor(target[k])));
  }
  int sum = 0;
  for (int r : R) sum += r;
  while (sum > m) {  // take from the most over-allocated swarm that can spare one
    int pick = -1;
    for (int k = 0; k < K; ++k)
      if (R[k] > 3 && (pick < 0 || R[k] - target[k] > R[pick] - target[pick])) pick = k;
    assert(pick >= 0);
    --R[pick];
    --sum;
  }
  while (sum < m) {  // give to the largest remainder
    int pick = 0;
    for (int k = 1; k < K; ++k)
      if (target[k] - R[k] > target[pick] - R[pick]) pick = k;
    ++R[pick];
    ++sum;
  }
  return R;
}

AssignmentChain solve_with_fallback(const AssignmentProblem& problem, AssignmentSolverKind first,
                                    int leaf_swarms, Budget budget, Vec2 line_axis) {
  const std::vector<AssignmentSolverKind> order{
      AssignmentSolverKind::milp, AssignmentSolverKind::exact, AssignmentSolverKind::hierarchical};
  std::size_t c = 0;
  while (c < order.size() && order[c] != first) ++c;
  AssignmentChain out;
  for (; c < order.size(); ++c) {
    std::unique_ptr<AssignmentSolver> s = make_assignment_solver(order[c], leaf_swarms);
    const AssignmentSolver::Outcome o = s->solve(problem, budget);
    if ((o.status == SolveStatus::optimal || o.status == SolveStatus::feasible) &&
        is_feasible(problem, o.result.swarm_of_defender)) {
      out.result = o.result;
      out.solver = solver_kind_name(order[c]);
      out.status = status_name(o.status);
      return out;
    }
    out.failures.push_back({solver_kind_name(order[c]), status_name(o.status),
                            o.message.empty() ? std::string("infeasible result") : o.message});
  }
  // Last resort: contiguous runs in the order the swarms appear along the line.
  const int K = static_cast<int>(problem.swarms.size());
  std::vector<int> by_angle(K);
  for (int k = 0; k < K; ++k) by_angle[k] = k;
  auto key = [&](int k) {
    const double d = dot(problem.swarms[k].center, line_axis);
    return std::isfinite(d) ? d : -std::numeric_limits<double>::infinity();
  };
  std::stable_sort(by_angle.begin(), by_angle.end(), [&](int a, int b) { return key(a) > key(b); });
  for (int k : by_angle)
    for (int r = 0; r < problem.swarms[k].size; ++r) out.result.swarm_of_defender.push_back(k);
  out.result.cost = assignment_cost(problem, out.result.swarm_of_defender);
  out.solver = "angle_order";
  out.status = "feasible";
  return out;
}

// --- construction ---------------------------------------------------------------------------

DefenderTeam::DefenderTeam(const Scenario& s)
    : tracker_(SwarmTrackingParams{s.strings.max_length, s.num_defenders(), s.num_attackers(),
                                   s.herding.dbscan_min_pts, s.herding.dbscan_phi}) {
  p_.h = s.herding;
  p_.drag = s.drag;
  p_.dt = s.dt;
  p_.u_d = s.defenders.u_max;
  p_.v_d = terminal_speed(p_.u_d, p_.drag);
  p_.u_a = s.attackers.u_max;
  p_.v_a = terminal_speed(p_.u_a, p_.drag);
  p_.rho_d = s.defenders.radius;
  p_.R_s = s.strings.max_length;
  p_.attach_distance = s.attach_distance();
  p_.strict_attach = s.strings.strict_attach;
  p_.strict_distance = s.strings.strict_attach_distance > 0 ? s.strings.strict_attach_distance
                                                            : 0.95 * s.strings.max_length;
  p_.strict_speed = s.strings.strict_attach_speed;
  p_.protected_area = s.protected_area;
  p_.safe_areas = s.safe_areas;
  p_.num_attackers = s.num_attackers();
  p_.num_defenders = s.num_defenders();

  const HerdingParams& h = p_.h;
  p_.spacing = h.line_spacing * p_.R_s;  // T23 eq 7: R̂ ≤ R̄_sb
  p_.u_gather = h.gather_u_share * p_.u_d;
  // ū^s1_df = ū^s2_df = share·ū_a [T21 eq 14; code 0.6 ū_a]; at most 30 % of ū_d each so that the
  // defenders keep a tracking budget (Assumption 4a).
  p_.u_df = std::min(h.centre_u_share * p_.u_a, 0.3 * p_.u_d);
  p_.v_df = std::sqrt(2.0 * p_.u_df / p_.drag);  // v̄^s_df = sqrt((ū^s1 + ū^s2)/C_D)
  p_.k2_df = h.centre_k2 > 0 ? h.centre_k2 : p_.u_df / p_.v_a;
  p_.k1_df = h.centre_k1 > 0 ? h.centre_k1 : 0.25 * p_.k2_df * p_.k2_df;
  // Seeking budget [T21 Assumption 4a]: ū_d > ‖η̇‖ + ū1 + ū2 with ‖η̇‖ ≤ ū^s1_df + ū^s2_df plus
  // the rotation of the line; 10 % of what is left is kept for the rotation [code: the "+1" of
  // ū_d = 7.5 + 5 + 2·4.32 + 1].
  const double rest = p_.u_d - 2.0 * p_.u_df;
  p_.u_rot = 0.1 * rest;
  p_.u_track_seek = rest - p_.u_rot;
  p_.u_h = h.herd_speed_share * p_.u_a;  // ū^h1_df < ū_a [T21 §III-D]

  DefenderGroup g;
  g.id = 0;
  g.phase = Phase::gathering;
  for (int j = 0; j < p_.num_defenders; ++j) g.members.push_back(j);
  g.swarm = 0;  // the attackers start as one swarm, id 0 [C20 §III-1]
  g.timeline.push_back({Phase::gathering, 0.0});
  groups_.push_back(std::move(g));
}

std::unique_ptr<Controller> DefenderTeam::clone() const {
  return std::make_unique<DefenderTeam>(*this);
}

void DefenderTeam::drain_events(EventLog& out) {
  for (Event& e : events_) out.push_back(std::move(e));
  events_.clear();
}

void DefenderTeam::event(double t, const std::string& type, nlohmann::json data) {
  events_.push_back(Event{t, type, std::move(data)});
}

void DefenderTeam::set_phase(DefenderGroup& g, Phase to, double t) {
  if (g.phase == to) return;
  event(t, "phase", {{"group", g.id}, {"from", phase_name(g.phase)}, {"to", phase_name(to)}});
  g.phase = to;
  g.timeline.push_back({to, t});
}

void DefenderTeam::act(const Observation& obs, Commands& cmd) {
  perceive(obs);
  allocate(obs);
  control(obs, cmd);
}

// --- perceive: swarm tracking [C20 §IV-A] --------------------------------------------------

void DefenderTeam::perceive(const Observation& obs) {
  // Swarms held in a closed net are not re-clustered: the net contains them, whatever their
  // spread inside it.
  std::vector<int> frozen;
  for (const DefenderGroup& g : groups_)
    if (g.closed || g.phase == Phase::herding || g.phase == Phase::done) frozen.push_back(g.swarm);
  std::vector<SwarmSplit> splits;
  if (p_.h.sensing_radius < 1e8) {
    // Only attackers inside the central sensing zone Z_d are seen [T21 Assumption 1].
    Observation sensed = obs;
    sensed.attacker_active.resize(obs.attackers.size(), true);
    for (std::size_t i = 0; i < obs.attackers.size(); ++i)
      if (distance(obs.attackers[i].r, p_.protected_area.center) > p_.h.sensing_radius)
        sensed.attacker_active[i] = false;
    splits = tracker_.update(sensed, frozen);
  } else {
    splits = tracker_.update(obs, frozen);
  }
  for (const SwarmSplit& s : splits) {
    nlohmann::json children = nlohmann::json::array();
    for (std::size_t k = 0; k < s.children.size(); ++k)
      children.push_back({{"swarm", s.children[k]}, {"size", s.sizes[k]}});
    event(obs.t, "swarm_split", {{"parent", s.parent}, {"children", children}});
  }
}

// --- allocate: C2GAP on a split [C20 §IV-B] ------------------------------------------------

void DefenderTeam::allocate(const Observation& obs) {
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    DefenderGroup& g = groups_[gi];
    // Not while gathering (the line is not formed yet; the split is handled when it is), and
    // not once the net is closed.
    if (g.phase == Phase::gathering || g.closed || g.phase == Phase::herding ||
        g.phase == Phase::done || g.swarm < 0)
      continue;
    // The swarms that came out of this group's swarm and no other group has taken (nor was
    // given up for lack of defenders).
    std::vector<int> desc = tracker_.descendants(g.swarm);
    desc.erase(std::remove_if(desc.begin(), desc.end(),
                              [&](int id) {
                                if (std::count(unassigned_.begin(), unassigned_.end(), id))
                                  return true;
                                for (const DefenderGroup& o : groups_)
                                  if (o.id != g.id && o.swarm == id) return true;
                                return false;
                              }),
               desc.end());
    if (desc.empty()) {
      // Nothing left to herd (every attacker of the swarm is out of play).
      event(obs.t, "swarm_lost", {{"group", g.id}, {"swarm", g.swarm}});
      g.swarm = -1;
      set_phase(g, Phase::done, obs.t);
      continue;
    }
    if (desc.size() == 1) {
      if (desc[0] != g.swarm) g.swarm = desc[0];  // the swarm's id moved to its only child
      continue;
    }
    split_group(gi, desc, obs);
  }
}

void DefenderTeam::split_group(std::size_t gi, const std::vector<int>& swarm_ids_in,
                               const Observation& obs) {
  const DefenderGroup parent = groups_[gi];
  const int m = static_cast<int>(parent.members.size());
  // Swarms by size (largest first, then id) so that, when the group is too small for all of them
  // (3 per swarm), the largest are kept.
  std::vector<int> swarm_ids = swarm_ids_in;
  std::stable_sort(swarm_ids.begin(), swarm_ids.end(), [&](int a, int b) {
    return tracker_.find(a)->size() > tracker_.find(b)->size();
  });
  const int K_max = m / 3;
  if (static_cast<int>(swarm_ids.size()) > K_max) {
    for (std::size_t k = std::max(K_max, 1); k < swarm_ids.size(); ++k) {
      event(obs.t, "swarm_unassigned",
            {{"swarm", swarm_ids[k]},
             {"group", parent.id},
             {"reason", "fewer than 3 defenders per swarm"}});
      unassigned_.push_back(swarm_ids[k]);
    }
    swarm_ids.resize(std::max(K_max, 1));
  }
  std::sort(swarm_ids.begin(), swarm_ids.end());
  if (swarm_ids.size() < 2) {
    groups_[gi].swarm = swarm_ids[0];
    return;
  }
  std::vector<int> sizes;
  for (int id : swarm_ids) sizes.push_back(tracker_.find(id)->size());
  const std::vector<int> R = defenders_per_swarm(m, sizes);

  AssignmentProblem problem;
  for (int j : parent.members) problem.defenders.push_back(obs.defenders[j].r);
  for (std::size_t k = 0; k < swarm_ids.size(); ++k)
    problem.swarms.push_back({tracker_.find(swarm_ids[k])->center, R[k]});

  // The scenario's solver first, then the ones below it (solve_with_fallback).
  const AssignmentChain chain =
      solve_with_fallback(problem, p_.h.assignment, p_.h.leaf_swarms,
                          Budget{p_.h.assignment_budget_s}, heading(parent.phi + pi / 2));
  for (const AssignmentChain::Failure& f : chain.failures)
    event(obs.t, "solver_fallback", {{"solver", f.solver}, {"status", f.status}, {"why", f.why}});
  const AssignmentResult& result = chain.result;
  const std::string& solver = chain.solver;
  const std::string& status = chain.status;

  // Runs → groups. The run of the swarm that kept the parent's swarm id keeps the group id.
  std::vector<DefenderGroup> made;
  int l = 0;
  while (l < m) {
    const int k = result.swarm_of_defender[l];
    DefenderGroup g;
    g.swarm = swarm_ids[k];
    while (l < m && result.swarm_of_defender[l] == k) g.members.push_back(parent.members[l++]);
    made.push_back(std::move(g));
  }
  std::size_t keep = 0;
  bool found = false;
  for (std::size_t r = 0; r < made.size(); ++r)
    if (made[r].swarm == parent.swarm) {
      keep = r;
      found = true;
    }
  if (!found)
    for (std::size_t r = 1; r < made.size(); ++r)
      if (made[r].members.size() > made[keep].members.size()) keep = r;

  nlohmann::json groups_json = nlohmann::json::array();
  nlohmann::json children_json = nlohmann::json::array();
  std::vector<DefenderGroup> fresh;
  for (std::size_t r = 0; r < made.size(); ++r) {
    DefenderGroup& g = made[r];
    g.id = r == keep ? parent.id : next_group_id_++;
    g.phase = r == keep ? parent.phase : Phase::seeking;
    g.timeline = r == keep ? parent.timeline : std::vector<PhaseStart>{{Phase::seeking, obs.t}};
    // Own formation centre at the midpoint of the run, moving with it; the parent's heading
    // (the run's defenders are on the parent's line, so its slots start where they are).
    const Vec2 a = obs.defenders[g.members.front()].r, b = obs.defenders[g.members.back()].r;
    g.r_df = 0.5 * (a + b);
    Vec2 v;
    for (int j : g.members) v += obs.defenders[j].v;
    g.v_df = v / static_cast<double>(g.members.size());
    g.phi = parent.phase == Phase::enclosing ? parent.phi_e : parent.phi;
    g.phi_dot = 0.0;
    nlohmann::json members = g.members;
    groups_json.push_back({{"group", g.id}, {"swarm", g.swarm}, {"members", members}});
    children_json.push_back({{"group", g.id}, {"size", g.members.size()}});
    if (r == keep) {
      set_phase(g, Phase::seeking, obs.t);
      groups_[gi] = g;
    } else {
      event(obs.t, "phase",
            {{"group", g.id}, {"from", phase_name(parent.phase)}, {"to", "seeking"}});
      fresh.push_back(g);
    }
  }
  for (DefenderGroup& g : fresh) groups_.push_back(std::move(g));
  event(obs.t, "assignment",
        {{"solver", solver},
         {"status", status},
         {"cost", result.cost},
         {"solve_ms", result.solve_ms},
         {"parent_group", parent.id},
         {"groups", groups_json}});
  event(obs.t, "group_split", {{"parent", parent.id}, {"children", children_json}});
}

// --- control ------------------------------------------------------------------------------

void DefenderTeam::start_gathering(const Observation& obs) {
  Vec2 acom;
  int n = 0;
  for (std::size_t i = 0; i < obs.attackers.size(); ++i)
    if (obs.attacker_active.empty() || obs.attacker_active[i]) {
      acom += obs.attackers[i].r;
      ++n;
    }
  if (n > 0) acom = acom / static_cast<double>(n);  // r_ac(0) [T21 Alg. 1 step 1]
  GatheringParams gp;
  gp.spacing = p_.spacing;
  gp.u_max = p_.u_gather;
  gp.drag = p_.drag;
  gp.attacker_speed = p_.v_a;
  gp.margin = p_.h.gather_margin;
  gp.protected_radius = p_.protected_area.radius;
  plan_ = plan_gathering(obs.defenders, acom, p_.protected_area.center, gp);
  planned_ = true;

  DefenderGroup& g = groups_.front();
  const int nd = p_.num_defenders;
  g.members.assign(nd, -1);
  for (int j = 0; j < nd; ++j) g.members[plan_.assignment.slot_of_defender[j]] = j;
  g.gather_slots = plan_.slots;
  g.gather_handoff.assign(nd, false);
  g.r_df = plan_.center;
  g.v_df = {};
  g.phi = plan_.phi;
  g.phi_dot = 0.0;
  g.gather_start = obs.t;
  event(obs.t, "phase", {{"group", g.id}, {"from", "none"}, {"to", "gathering"}});
  g.timeline.front().t = obs.t;
  // Past this time the attackers are at the line: gathering stops waiting for stragglers.
  g.gather_deadline = obs.t + plan_.t_gather + p_.h.gather_margin;
  nlohmann::json slots = nlohmann::json::array();
  for (Vec2 s : plan_.slots) slots.push_back(vec_json(s));
  event(obs.t, "gathering_plan",
        {{"center", vec_json(plan_.center)},
         {"phi", plan_.phi},
         {"gamma", plan_.gamma},
         {"path_length", plan_.path_length},
         {"t_gather", plan_.t_gather},
         {"lead", plan_.lead},
         {"feasible", plan_.feasible},
         {"iterations", plan_.iterations},
         {"exact_assignment", plan_.assignment.exact},
         {"members", g.members},
         {"slots", slots}});
}

void DefenderTeam::control(const Observation& obs, Commands& cmd) {
  if (static_cast<int>(cmd.u_defenders.size()) < p_.num_defenders)
    cmd.u_defenders.resize(p_.num_defenders);
  if (!planned_) {
    bool trigger = false;
    for (std::size_t i = 0; i < obs.attackers.size(); ++i)
      if ((obs.attacker_active.empty() || obs.attacker_active[i]) &&
          distance(obs.attackers[i].r, p_.protected_area.center) <= p_.h.gather_trigger_radius)
        trigger = true;
    if (!trigger) {
      for (int j = 0; j < p_.num_defenders; ++j)
        cmd.u_defenders[j] = brake(obs.defenders[j], p_.drag, p_.u_d);
      return;
    }
    start_gathering(obs);
  }
  // Who is in which group this tick (collision_term's own-group test).
  owner_.assign(static_cast<std::size_t>(p_.num_defenders), -1);
  for (const DefenderGroup& g : groups_)
    for (int j : g.members) {
      assert(owner_[static_cast<std::size_t>(j)] < 0 && "a defender in two groups");
      owner_[static_cast<std::size_t>(j)] = g.id;
    }
  for (DefenderGroup& g : groups_) {
    switch (g.phase) {
      case Phase::gathering: control_gathering(g, obs, cmd); break;
      case Phase::seeking: control_seeking(g, obs, cmd); break;
      case Phase::enclosing: control_enclosing(g, obs, cmd); break;
      case Phase::herding:
      case Phase::done: control_herding(g, obs, cmd); break;
    }
  }
  // Strings: a group keeps the strings between its line neighbours and, once closing, the one
  // between its two ends. Anything else (strings between runs after a split) is cut.
  std::vector<StringLink>& allowed = allowed_;
  allowed.clear();
  for (const DefenderGroup& g : groups_) {
    const int n = static_cast<int>(g.members.size());
    for (int l = 0; l + 1 < n; ++l) allowed.push_back(make_link(g.members[l], g.members[l + 1]));
    const bool closing = (g.phase == Phase::enclosing && g.enclose_stage == 2) ||
                         g.phase == Phase::herding || g.phase == Phase::done;
    if (closing && n >= 3) allowed.push_back(make_link(g.members.front(), g.members.back()));
  }
  std::sort(allowed.begin(), allowed.end());
  for (const StringLink& l : obs.strings)
    if (!std::binary_search(allowed.begin(), allowed.end(), l)) cmd.cut.push_back(l);
}

TrackingGains DefenderTeam::gains(double eta_bar, double u_track) const {
  TrackingGains k;
  k.alpha2 = p_.h.alpha2;
  k.k0 = p_.h.k0 > 0 ? p_.h.k0
                     : tracking_gain(p_.drag, p_.v_d, std::min(eta_bar, 0.95 * p_.v_d), k.alpha2);
  k.u1 = p_.h.u_pos_share * u_track;
  k.u2 = (1.0 - p_.h.u_pos_share) * u_track;
  k.k1 = p_.h.pd_k1;
  k.k2 = p_.h.pd_k2;
  k.near = p_.h.ft_radius;
  k.far = 2.0 * p_.h.ft_radius;
  return k;
}

bool DefenderTeam::may_attach(const Observation& obs, int a, int b) const {
  const AgentState& da = obs.defenders[a];
  const AgentState& db = obs.defenders[b];
  const double d = distance(da.r, db.r);
  if (p_.strict_attach) return d <= p_.strict_distance && distance(da.v, db.v) <= p_.strict_speed;
  return d <= p_.attach_distance;
}

void DefenderTeam::request_attach(const Observation& obs, Commands& cmd, int a, int b) const {
  // Requested only while missing and while the attach rule holds, so the loop never has to
  // reject it; re-requested every tick while wanted.
  if (!has_string(obs, a, b) && may_attach(obs, a, b)) cmd.attach.push_back(make_link(a, b));
}

Vec2 DefenderTeam::collision_term(const DefenderGroup& g, int j, const Observation& obs,
                                  const TrackedSwarm* swarm) const {
  const AgentState& me = obs.defenders[j];
  const double contact = 2.0 * p_.rho_d + 0.5;
  AvoidanceBand dd;  // defender–defender [T21 eq 18: Σ σ^{dj′} u_p]
  dd.R_contact = contact;
  dd.R_hi = std::max(p_.h.avoid_distance, contact + 1.0);
  dd.R_lo = 0.5 * (dd.R_contact + dd.R_hi);
  dd.gains = {1.0, 1.0, 20.0};
  AvoidanceBand other = dd;  // other groups' defenders and strings [C20 §III-2]
  other.R_hi = std::max(p_.h.group_avoid_distance, contact + 1.0);
  other.R_lo = 0.5 * (other.R_contact + other.R_hi);
  Vec2 u;
  // Defender k is in g iff owner_[k] == g.id (owner_ is filled by control() for this tick).
  auto mine = [&](int k) { return owner_[static_cast<std::size_t>(k)] == g.id; };
  for (std::size_t k = 0; k < obs.defenders.size(); ++k) {
    if (static_cast<int>(k) == j) continue;
    const Vec2 rel = me.r - obs.defenders[k].r;
    const AvoidanceBand& band = mine(static_cast<int>(k)) ? dd : other;
    if (norm2(rel) >= band.R_hi * band.R_hi) continue;
    u += avoidance_term(rel, me.v - obs.defenders[k].v, band);
  }
  // Other groups' strings; one whose bounding box is beyond the band gives zero and is skipped.
  const double cull = other.R_hi + kCullSlack;
  for (const StringLink& l : obs.strings) {
    if (mine(l.a) || mine(l.b)) continue;  // own net (and strings being cut from it)
    const Vec2 a = obs.defenders[l.a].r, b = obs.defenders[l.b].r;
    if (outside_segment_box(me.r, a, b, cull)) continue;
    const Vec2 q = closest_point_on_segment(me.r, a, b);
    const Vec2 rel = me.r - q;
    if (norm2(rel) >= other.R_hi * other.R_hi) continue;
    const double L2 = norm2(b - a);
    const double lam = L2 > 0 ? std::clamp(dot(q - a, b - a) / L2, 0.0, 1.0) : 0.0;
    const Vec2 vq = (1.0 - lam) * obs.defenders[l.a].v + lam * obs.defenders[l.b].v;
    u += avoidance_term(rel, me.v - vq, other);
  }
  if (swarm && swarm->size() > 0) {
    // The attackers' connectivity circle (δ_j,c of T21 eq 18): keeps the defender out of the
    // disc of radius ρ_ac around the swarm centre, acting in the band up to b_d outside it.
    const Vec2 d = me.r - swarm->center;
    const double b = std::max(p_.h.b_d, 1.0);
    // Signed distance to the circle shifted by b so that W's contact point sits b inside it.
    const double R = norm(d) - swarm->radius + b;
    AvoidanceBand c;
    c.R_contact = 0.0;
    c.R_lo = b;
    c.R_hi = 2.0 * b;
    c.gains = {1.0, 1.0, 20.0};
    if (R < c.R_hi) {
      const Vec2 n = norm(d) > 1e-9 ? d / norm(d) : Vec2{1.0, 0.0};
      u += avoidance_term(std::max(R, 1e-3) * n, dot(me.v - swarm->velocity, n) * n, c);
    }
  }
  return u;
}

void DefenderTeam::hold(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  for (int j : g.members) cmd.u_defenders[j] = brake(obs.defenders[j], p_.drag, p_.u_d);
}

void DefenderTeam::integrate_centre(DefenderGroup& g, Vec2 u_df) const {
  // ṙ = v, v̇ = u − C_D‖v‖v [T21 eq 13], RK4 with u held over the tick (as the MATLAB reference).
  const double h = p_.dt, cd = p_.drag;
  auto acc = [&](Vec2 v) { return u_df - cd * norm(v) * v; };
  const Vec2 r0 = g.r_df, v0 = g.v_df;
  const Vec2 k1r = v0, k1v = acc(v0);
  const Vec2 k2r = v0 + 0.5 * h * k1v, k2v = acc(v0 + 0.5 * h * k1v);
  const Vec2 k3r = v0 + 0.5 * h * k2v, k3v = acc(v0 + 0.5 * h * k2v);
  const Vec2 k4r = v0 + h * k3v, k4v = acc(v0 + h * k3v);
  g.r_df = r0 + (h / 6.0) * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
  g.v_df = v0 + (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

// Gathering [T21 §III-A; C20 §III-1]: each defender runs the straight-line bang-bang towards its
// slot (accelerate at ū_g until the braking distance ln(1 + C_D v²/ū_g)/(2C_D) reaches the
// remaining distance, then brake), with the rest of ū_d killing the sideways velocity; near the
// slot it hands over to the tracking law of T21 eq 17-18 on the static slot.
void DefenderTeam::control_gathering(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const int n = static_cast<int>(g.members.size());
  const double tol = p_.h.gather_tolerance;
  bool all_in = true;
  for (int l = 0; l < n; ++l)
    all_in = all_in && distance(obs.defenders[g.members[l]].r, g.gather_slots[l]) <= tol;
  bool all_strings = true;
  for (int l = 0; l + 1 < n; ++l)
    all_strings = all_strings && has_string(obs, g.members[l], g.members[l + 1]);
  const bool timeout = obs.t >= g.gather_deadline;
  if ((all_in && all_strings) || timeout) {
    if (timeout && !(all_in && all_strings))
      event(obs.t, "gathering_timeout",
            {{"group", g.id}, {"all_in_slots", all_in}, {"all_strings", all_strings}});
    // Seeking starts from the gathering formation at rest [T21 Alg. 2 step 2].
    g.r_df = plan_.center;
    g.v_df = {};
    g.phi = plan_.phi;
    g.phi_dot = 0.0;
    set_phase(g, Phase::seeking, obs.t);
    control_seeking(g, obs, cmd);
    return;
  }
  const double u_lat_max = std::sqrt(std::max(0.0, p_.u_d * p_.u_d - p_.u_gather * p_.u_gather));
  const TrackingGains k = gains(0.0, p_.u_d);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const AgentState& s = obs.defenders[j];
    const Vec2 goal = g.gather_slots[l];
    const Vec2 d = goal - s.r;
    const double L = norm(d);
    // Hand over once the remaining distance is about what one tick covers (or 0.25 m); re-arm
    // the bang-bang if the defender is pushed far away again.
    const double handoff = std::max(0.25, 2.0 * norm(s.v) * p_.dt);
    if (!g.gather_handoff[l] && L < handoff) g.gather_handoff[l] = true;
    if (g.gather_handoff[l] && L > 20.0 * handoff + 5.0) g.gather_handoff[l] = false;
    const Vec2 u_col = collision_term(g, j, obs, nullptr);
    Vec2 u;
    if (g.gather_handoff[l]) {
      u = slot_tracking(s.r, s.v, Slot{goal, {}, {}}, u_col, k, p_.drag, p_.u_d);
    } else {
      const Vec2 e = d / L;
      const double v_along = dot(s.v, e);
      const Vec2 v_lat = s.v - v_along * e;
      const double a = bang_bang_accel(L, v_along, p_.u_gather, p_.drag);
      // Avoidance first, the bang-bang and the sideways correction in what is left.
      const Vec2 col = saturate(u_col, p_.u_d);
      u = col + saturate(a * e + saturate(-2.0 * v_lat, u_lat_max), p_.u_d - norm(col));
    }
    cmd.u_defenders[j] = u;
  }
  // Strings attach between line neighbours once both are near their slots (Open-StringNet).
  const double near = std::max(4.0 * tol, 0.1 * p_.spacing);
  for (int l = 0; l + 1 < n; ++l) {
    const int a = g.members[l], b = g.members[l + 1];
    if (distance(obs.defenders[a].r, g.gather_slots[l]) <= near &&
        distance(obs.defenders[b].r, g.gather_slots[l + 1]) <= near)
      request_attach(obs, cmd, a, b);
  }
}

double DefenderTeam::net_radius(const DefenderGroup& g, double rho_ac, double t, bool log) {
  const int n = static_cast<int>(g.members.size());
  // ρ_sn ≥ ρ_ac + b_d + margin [C20 §III-3: ρ̄_ac,k + b_d < ρ_sn,k] ...
  const double required = rho_ac + p_.h.b_d + p_.h.net_margin;
  // ... with chords 2ρ_sn sin(π/n) below R̄_s (kept at the line spacing, line_spacing·R̄_s).
  const double chord_max = p_.spacing;
  const double rho_max = n >= 2 ? chord_max / (2.0 * std::sin(pi / n)) : required;
  if (required <= rho_max) return required;
  if (log)
    event(t, "net_radius_limited",
          {{"group", g.id}, {"required", required}, {"used", rho_max}, {"swarm_radius", rho_ac}});
  return rho_max;
}

// Enclosure re-plan (ours, issue 10 item 4): while the net is open, ρ_sn follows the swarm's
// current radius. C20 fixes ρ_sn at the start of enclosing; the semicircle then pushes the swarm,
// attackers slip round its ends and the measured radius grows past ρ_sn: the slots lie inside the
// swarm's connectivity circle (which the defenders avoid), the net never closes, or closes with
// attackers outside. The net is re-planned when the swarm needs b_d more than it has (the margin
// net_margin is then down to net_margin − b_d); it only grows (a shrinking net would squeeze the
// swarm). One `net_replanned` event per re-plan.
void DefenderTeam::regrow_net(DefenderGroup& g, const TrackedSwarm& s, double t) {
  const double needed = net_radius(g, s.radius, t, false);
  if (needed <= g.rho_sn + p_.h.b_d) return;
  event(t, "net_replanned",
        {{"group", g.id},
         {"swarm", g.swarm},
         {"stage", g.enclose_stage},
         {"swarm_radius", s.radius},
         {"from", g.rho_sn},
         {"to", needed}});
  g.rho_sn = needed;
}

// Seeking [T21 §III-B; C20 §III-2]: the line on a virtual centre with bounded dynamics
// [T21 eq 13-14] and a bounded heading loop towards the swarm, tracked with T21 eq 17-18.
void DefenderTeam::control_seeking(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const TrackedSwarm* s = tracker_.find(g.swarm);
  if (!s) {
    hold(g, obs, cmd);
    return;
  }
  const int n = static_cast<int>(g.members.size());
  const Vec2 d = s->center - g.r_df;
  const double dist = norm(d);
  const double theta = std::atan2(d.y, d.x);
  // Transition [T21 §III-B]: ‖r_df − r_ac‖ < E^s_trans and |φ − θ| < E^s_rot (both).
  const double rho_now = net_radius(g, s->radius, obs.t, false);
  const double e_trans = p_.h.seek_distance > 0 ? p_.h.seek_distance : 2.0 * rho_now;
  if (dist < e_trans && std::abs(wrap_angle(g.phi - theta)) < p_.h.seek_heading) {
    g.rho_sn = net_radius(g, s->radius, obs.t, true);
    g.phi_e = g.phi;  // θ^{e*}_df,k = φ_k at the start of enclosing [C20 eq 3]
    g.enclose_stage = 1;
    g.closed = false;
    set_phase(g, Phase::enclosing, obs.t);
    control_enclosing(g, obs, cmd);
    return;
  }
  // Centre [T21 eq 14]: u_df = Ω_ū1(−k1(r_df − r_ac)) + Ω_ū2(C_D‖v_df‖v_df − k2(v_df − v_ac)).
  const Vec2 u_df =
      saturate(-p_.k1_df * (g.r_df - s->center), p_.u_df) +
      saturate(p_.drag * norm(g.v_df) * g.v_df - p_.k2_df * (g.v_df - s->velocity), p_.u_df);
  const Vec2 a_df = u_df - p_.drag * norm(g.v_df) * g.v_df;  // v̇_df: the slots' feed-forward
  // Heading: φ turns towards θ with bounded φ̇ and φ̈, sized so that the line's end slots stay
  // within the rotation budget: R_max(φ̈_max + φ̇_max²) ≤ u_rot and v̄_df + R_max φ̇_max ≤ η̄.
  const double R_max = std::max(0.5 * (n - 1) * p_.spacing, 1.0);
  const double eta_cap = p_.h.slot_speed_share * p_.v_d;
  const double phi_ddot_max = 0.5 * p_.u_rot / R_max;
  const double phi_dot_max =
      std::max(1e-4, std::min(std::sqrt(0.5 * p_.u_rot / R_max), (eta_cap - p_.v_df) / R_max));
  const double theta_dot = dist > 1e-6 ? cross(d, s->velocity - g.v_df) / (dist * dist) : 0.0;
  const double e = wrap_angle(g.phi - theta);
  const double w = p_.h.heading_omega;
  // A PD on the heading error with a braking-curve shaping of the rate reference, so that the
  // bounded angular acceleration does not overshoot: φ̇_ref = θ̇ − sign(e)·min(ω|e|, sqrt(φ̈_max|e|)).
  const double rate = std::min(w * std::abs(e), std::sqrt(phi_ddot_max * std::abs(e)));
  const double phi_dot_ref =
      std::clamp(theta_dot - std::copysign(rate, e), -phi_dot_max, phi_dot_max);
  const double phi_ddot =
      std::clamp(4.0 * w * (phi_dot_ref - g.phi_dot), -phi_ddot_max, phi_ddot_max);

  FormationFrame f{g.r_df, g.v_df, a_df, g.phi, g.phi_dot, phi_ddot};
  const TrackingGains k = gains(std::min(p_.v_df + R_max * phi_dot_max, eta_cap), p_.u_track_seek);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const Slot slot = line_slot(f, n, l, p_.spacing);  // ξ_l = r_df + R_l ô(φ + π/2) [C20]
    cmd.u_defenders[j] = slot_tracking(obs.defenders[j].r, obs.defenders[j].v, slot,
                                       collision_term(g, j, obs, s), k, p_.drag, p_.u_d);
  }
  for (int l = 0; l + 1 < n; ++l) request_attach(obs, cmd, g.members[l], g.members[l + 1]);
  integrate_centre(g, u_df);
  g.phi_dot = std::clamp(g.phi_dot + phi_ddot * p_.dt, -phi_dot_max, phi_dot_max);
  g.phi = wrap_angle(g.phi + g.phi_dot * p_.dt);
}

// Enclosing [C20 §III-3]: stage 1 the semicircle ξ = r̂_ac + ρ_sn ô(φ_e + π/2 + π(l−1)/(n−1)),
// stage 2 the circle ξ = r̂_ac + ρ_sn ô(φ_e + π(2l−1)/n), both moving with the swarm (η = v_ac);
// tracked with T21 eq 17-18 (C20 keeps the finite-time law here).
void DefenderTeam::control_enclosing(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const TrackedSwarm* s = tracker_.find(g.swarm);
  if (!s) {
    hold(g, obs, cmd);
    return;
  }
  const int n = static_cast<int>(g.members.size());
  const int first = g.members.front(), last = g.members.back();
  regrow_net(g, *s, obs.t);
  FormationFrame f;
  f.r = s->center;
  f.v = s->velocity;
  f.phi = g.phi_e;
  auto shape = [&] {
    return g.enclose_stage == 1 ? FormationShape::semicircle : FormationShape::circle;
  };
  auto err = [&](int l) {
    return distance(obs.defenders[g.members[l]].r, formation_slot(shape(), f, n, l, g.rho_sn).r);
  };
  if (g.enclose_stage == 1 && n >= 3 && err(0) < p_.h.b_d && err(n - 1) < p_.h.b_d) {
    g.enclose_stage = 2;  // both ends within b_d of their stage-1 slots [C20 §III-3]
    event(obs.t, "enclosing_stage", {{"group", g.id}, {"stage", 2}});
  }
  if (g.enclose_stage == 2) {
    if (err(0) <= p_.h.b_d && err(n - 1) <= p_.h.b_d) request_attach(obs, cmd, first, last);
    g.closed = has_string(obs, first, last);
    bool all_in = g.closed;
    for (int l = 0; l < n && all_in; ++l) all_in = err(l) <= p_.h.b_d;
    if (all_in) {
      // StringNet achieved [C20 §III-3]: herd from the swarm's centre [T21 §III-D].
      g.r_df = s->center;
      g.v_df = s->velocity;
      g.phi = g.phi_e;
      g.phi_dot = 0.0;
      g.herd_start = obs.t;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t m = 0; m < p_.safe_areas.size(); ++m) {
        const double dm = distance(g.r_df, p_.safe_areas[m].center);  // ς(k) [C20 §III-4]
        if (dm < best) {
          best = dm;
          g.safe_area = static_cast<int>(m);
        }
      }
      set_phase(g, Phase::herding, obs.t);
      control_herding(g, obs, cmd);
      return;
    }
  }
  g.r_df = s->center;
  g.v_df = s->velocity;
  // η̇ = 0 (the swarm's acceleration is unknown, a bounded disturbance): the whole ū_d is left
  // for the two channels.
  const TrackingGains k = gains(std::min(p_.v_a, p_.h.slot_speed_share * p_.v_d), p_.u_d);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const Slot slot = formation_slot(shape(), f, n, l, g.rho_sn);
    cmd.u_defenders[j] = slot_tracking(obs.defenders[j].r, obs.defenders[j].v, slot,
                                       collision_term(g, j, obs, s), k, p_.drag, p_.u_d);
  }
  for (int l = 0; l + 1 < n; ++l) request_attach(obs, cmd, g.members[l], g.members[l + 1]);
}

double DefenderTeam::footprint(const DefenderGroup& g) const {
  switch (g.phase) {
    case Phase::gathering: return 0.0;
    case Phase::seeking: return 0.5 * (static_cast<double>(g.members.size()) - 1.0) * p_.spacing;
    default: return g.rho_sn;
  }
}

Vec2 DefenderTeam::centre_avoidance(const DefenderGroup& g, Vec2 goal) const {
  // δ-agent avoidance of the herding centre [T21 eq 23]: the projection of r_df on the disc of P
  // (and on the footprints of the other groups) inflated by ρ_sn. A tangential part turns the
  // centre round the disc towards its goal (the radial term alone can stall it in front of P).
  AvoidanceBand band;
  band.R_contact = 0.0;
  band.R_hi = std::max(2.0 * p_.h.group_avoid_distance, g.rho_sn);
  band.R_lo = 0.25 * band.R_hi;
  band.gains = {0.5, p_.u_h, 2.0};
  auto disc = [&](Vec2 c, double radius, Vec2 v_other) {
    const Vec2 dv = g.r_df - c;
    const double dn = norm(dv);
    const Vec2 n = dn > 1e-9 ? dv / dn : Vec2{1.0, 0.0};
    const double R = dn - radius - g.rho_sn;
    if (R >= band.R_hi) return Vec2{};
    const Vec2 rel = std::max(R, 1e-3) * n;
    Vec2 t = perp(n);
    if (dot(t, goal - g.r_df) < 0) t = -t;
    return avoidance_term(rel, g.v_df - v_other, band) +
           blend(R, band.R_lo, band.R_hi) * p_.u_h * t;
  };
  Vec2 u = disc(p_.protected_area.center, p_.protected_area.radius, {});
  for (const DefenderGroup& o : groups_) {
    if (o.id == g.id || o.phase == Phase::gathering) continue;
    u += disc(o.r_df, footprint(o), o.v_df);
  }
  return u;
}

// Herding [T21 §III-D, eq 23-25; C20 §III-4]: the closed circle ξ = r_df + ρ_sn ô(φ + π(2l−1)/n)
// on a virtual centre driven to the closest safe area, tracked with T21 eq 17-18 (s → h).
void DefenderTeam::control_herding(DefenderGroup& g, const Observation& obs, Commands& cmd) {
  const int n = static_cast<int>(g.members.size());
  if (g.safe_area < 0 || n == 0) {
    hold(g, obs, cmd);
    return;
  }
  if (g.phase == Phase::herding) {
    const TrackedSwarm* s = tracker_.find(g.swarm);
    bool all_safe = true;
    if (s)
      for (int i : s->members)
        all_safe = all_safe && p_.safe_areas[g.safe_area].contains(obs.attackers[i].r);
    if (all_safe) {
      // Done: the net holds where it is, moved in just enough for the whole net (ρ_sn + b_d)
      // to lie inside the safe area, leaving the rest of it to other groups.
      const DiscArea& S = p_.safe_areas[g.safe_area];
      g.hold_point =
          S.center + saturate(g.r_df - S.center, std::max(0.0, S.radius - g.rho_sn - p_.h.b_d));
      set_phase(g, Phase::done, obs.t);
    }
  }
  const Vec2 goal = g.phase == Phase::done ? g.hold_point : p_.safe_areas[g.safe_area].center;
  // u_df = Ω_ū^h1(−k1(r_df − r_sa) + avoidance) [T21 eq 23], plus damping once in the linear
  // zone of the attraction [code: within 3ρ_sn], the bound ramped up over herd_ramp [code].
  // The avoidance has priority over the attraction (T21 eq 23 saturates their sum, where the
  // attraction, k1‖r_df − r_s‖ ≫ ū^h1_df far from S, swamps it and the net is dragged across P).
  const Vec2 e = g.r_df - goal;
  Vec2 attraction = -p_.h.herd_k1 * e;
  if (norm(e) * p_.h.herd_k1 < p_.u_h) attraction -= p_.h.herd_k2 * g.v_df;
  const double ramp =
      p_.h.herd_ramp > 0 ? std::min(1.0, (obs.t - g.herd_start) / p_.h.herd_ramp) : 1.0;
  const double bound = ramp * p_.u_h;
  const Vec2 col = saturate(centre_avoidance(g, goal), bound);
  const Vec2 u_df = col + saturate(attraction, bound - norm(col));
  const Vec2 a_df = u_df - p_.drag * norm(g.v_df) * g.v_df;
  FormationFrame f{g.r_df, g.v_df, a_df, g.phi, 0.0, 0.0};
  // The feed-forward η̇ + C_D‖η‖η is exactly u_df here (η = v_df), at most ū^h1_df: the rest of
  // ū_d is the tracking budget.
  const TrackingGains k =
      gains(std::min(std::sqrt(p_.u_h / p_.drag), p_.h.slot_speed_share * p_.v_d), p_.u_d - p_.u_h);
  for (int l = 0; l < n; ++l) {
    const int j = g.members[l];
    const Slot slot = circle_slot(f, n, l, g.rho_sn);
    cmd.u_defenders[j] = slot_tracking(obs.defenders[j].r, obs.defenders[j].v, slot,
                                       collision_term(g, j, obs, nullptr), k, p_.drag, p_.u_d);
  }
  for (int l = 0; l + 1 < n; ++l) request_attach(obs, cmd, g.members[l], g.members[l + 1]);
  if (n >= 3) request_attach(obs, cmd, g.members.front(), g.members.back());
  integrate_centre(g, u_df);
}

// --- status ------------------------------------------------------------------------------

std::vector<GroupSnapshot> DefenderTeam::groups() const {
  std::vector<GroupSnapshot> out;
  for (const DefenderGroup& g : groups_) {
    GroupSnapshot s;
    s.id = g.id;
    s.phase = g.phase;
    s.defenders = g.members;
    s.swarm = g.swarm;
    s.closed = g.closed || g.phase == Phase::herding || g.phase == Phase::done;
    s.formation_center = g.r_df;
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end(),
            [](const GroupSnapshot& a, const GroupSnapshot& b) { return a.id < b.id; });
  return out;
}

std::vector<SwarmSnapshot> DefenderTeam::swarms() const {
  std::vector<SwarmSnapshot> out;
  for (const TrackedSwarm& s : tracker_.swarms())
    out.push_back({s.id, s.center, s.radius, s.size()});
  return out;
}

std::vector<std::pair<int, std::vector<PhaseStart>>> DefenderTeam::timelines() const {
  std::vector<std::pair<int, std::vector<PhaseStart>>> out;
  for (const DefenderGroup& g : groups_) out.emplace_back(g.id, g.timeline);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

void DefenderTeam::fill_snapshot(Snapshot& snap) const {
  snap.groups = groups();
  snap.swarms = swarms();
  const int na = p_.num_attackers;
  const std::vector<int> swarm_of = tracker_.swarm_of_attacker(na);
  for (AgentSnapshot& a : snap.agents) {
    if (a.team == Team::defender) {
      for (const DefenderGroup& g : groups_)
        if (slot_of(g, a.id) >= 0) {
          a.group = g.id;
          a.phase = g.phase;
        }
    } else if (a.id >= 0 && a.id < na) {
      a.group = swarm_of[a.id];
      a.phase = Phase::gathering;
      for (const DefenderGroup& g : groups_)
        if (g.swarm >= 0 && g.swarm == a.group) a.phase = g.phase;
    }
  }
}

}  // namespace stringnet
