// Scenario files: load and validate (docs/scenario-format.md; every key is described in
// docs/scenario-format.md).
//
// The loader is table-driven: `fields()` has one line per key (dotted path, required or optional,
// reader with its constraint). Before any value is read, the document's keys are checked against
// that table, so a misspelt key is an error rather than a silently ignored value. Keys starting
// with '_' and keys named "comment" or "source" are annotations and are ignored anywhere.
#include "stringnet/sandbox/scenario_file.hpp"

#include "stringnet/model/limits.hpp"
#include "stringnet/sandbox/input_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>
#include <variant>
#include <vector>

#include "stringnet/controllers/registry.hpp"
#include "stringnet/controllers/solver_registry.hpp"
#include "stringnet/model/names.hpp"
#include "stringnet/model/terminal_speed.hpp"
#include "stringnet/physics/barrier_model.hpp"

namespace stringnet {
namespace {

using nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();

// ------------------------------------------------------------------------------------ messages

std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

/// What a value is, for "got ..." in messages.
std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::string: {
      std::string s = v.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "string \"" + s + "\"";
    }
    case json::value_t::boolean: return v.get<bool>() ? "boolean true" : "boolean false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "number " + v.dump();
    case json::value_t::number_float: return "number " + format_number(v.get<double>());
    case json::value_t::array: return "array of " + std::to_string(v.size());
    default: return v.type_name();  // null, object
  }
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string indexed(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// Keys that carry notes rather than values (docs/scenario-format.md, "Comments and sources").
bool is_annotation(const std::string& key) {
  return key.starts_with('_') || key == "comment" || key == "source";
}

/// Levenshtein distance, for "did you mean" on unknown keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string unknown_key_problem(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_distance = 3;  // suggest only close matches
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  if (!best.empty()) return "unknown key (did you mean \"" + best + "\"?)";
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  return "unknown key (expected one of: " + list + ")";
}

// ---------------------------------------------------------------------------------- the nodes

/// A value of the document with its field path, for messages.
struct Node {
  const json& value;
  std::string path;
  const std::string& file;

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file, path, problem);
  }
  Node element(std::size_t i) const { return {value.at(i), indexed(path, i), file}; }
  bool has(const std::string& key) const { return value.contains(key); }
  /// The child `key`, which must be present.
  Node required(const std::string& key) const {
    if (!value.contains(key)) throw InputError(file, join(path, key), "is missing");
    return {value.at(key), join(path, key), file};
  }
};

void require_object(const Node& n) {
  if (!n.value.is_object()) n.fail("must be an object, got " + describe(n.value));
}

void require_array(const Node& n) {
  if (!n.value.is_array()) n.fail("must be an array, got " + describe(n.value));
}

/// An object with no key but `allowed` (and annotations).
void check_keys(const Node& n, const std::vector<std::string>& allowed) {
  require_object(n);
  for (const auto& [key, value] : n.value.items()) {
    if (is_annotation(key) || std::find(allowed.begin(), allowed.end(), key) != allowed.end())
      continue;
    throw InputError(n.file, join(n.path, key), unknown_key_problem(key, allowed));
  }
}

// ------------------------------------------------------------------------------ constraints

/// An interval constraint on a number.
struct Bound {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
};
constexpr Bound any_value() { return {}; }
constexpr Bound above(double lo) { return {lo, kInf, true, false}; }  // > lo
constexpr Bound positive() { return above(0.0); }
constexpr Bound at_least(double lo) { return {lo, kInf, false, false}; }
constexpr Bound non_negative() { return at_least(0.0); }
constexpr Bound open_unit() { return {0.0, 1.0, true, true}; }    // (0, 1)
constexpr Bound upper_unit() { return {0.0, 1.0, true, false}; }  // (0, 1]

void check_bound(const Node& n, double v, const Bound& b) {
  const bool low_ok = b.lo_open ? v > b.lo : v >= b.lo;
  const bool high_ok = b.hi_open ? v < b.hi : v <= b.hi;
  if (low_ok && high_ok) return;
  const std::string got = ", got " + format_number(v);
  if (b.hi == kInf)
    n.fail(std::string("must be ") + (b.lo_open ? "> " : ">= ") + format_number(b.lo) + got);
  if (b.lo == -kInf)
    n.fail(std::string("must be ") + (b.hi_open ? "< " : "<= ") + format_number(b.hi) + got);
  n.fail(std::string("must be in ") + (b.lo_open ? "(" : "[") + format_number(b.lo) + ", " +
         format_number(b.hi) + (b.hi_open ? ")" : "]") + got);
}

// ------------------------------------------------------------------------------ typed reads

double read_number(const Node& n, const Bound& b) {
  if (!n.value.is_number()) n.fail("must be a number, got " + describe(n.value));
  const double v = n.value.get<double>();
  if (!std::isfinite(v)) n.fail("must be finite, got " + format_number(v));
  if (std::abs(v) > limits::kMaxMagnitude)  // docs/scenario-format.md "Limits"
    n.fail("must be within ±1e12, got " + format_number(v));
  check_bound(n, v, b);
  return v;
}

int read_int(const Node& n, const Bound& b) {
  const double v = read_number(n, any_value());
  if (v != std::floor(v)) n.fail("must be an integer, got " + format_number(v));
  check_bound(n, v, b);
  check_bound(n, v, {std::numeric_limits<int>::min(), std::numeric_limits<int>::max()});
  return static_cast<int>(v);
}

/// A seed: an integer in 0..2^64−1, exact (JSON integers are read as 64-bit integers, never
/// through a double); a number written with a fraction or an exponent only up to 2^53.
std::uint64_t read_seed(const Node& n) {
  const std::string range = "must be an integer in 0..18446744073709551615";
  if (n.value.is_number_unsigned()) return n.value.get<std::uint64_t>();
  if (n.value.is_number_integer()) {
    const std::int64_t v = n.value.get<std::int64_t>();
    if (v < 0) n.fail(range + ", got " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
  }
  if (!n.value.is_number_float()) n.fail(range + ", got " + describe(n.value));
  const double v = n.value.get<double>();
  if (!(v >= 0.0) || v != std::floor(v) || v > 9007199254740992.0)  // 2^53: exact in a double
    n.fail(range + " written without exponent, got " + format_number(v));
  return static_cast<std::uint64_t>(v);
}

bool read_bool(const Node& n) {
  if (!n.value.is_boolean()) n.fail("must be true or false, got " + describe(n.value));
  return n.value.get<bool>();
}

std::string read_text(const Node& n) {
  if (!n.value.is_string()) n.fail("must be a string, got " + describe(n.value));
  std::string s = n.value.get<std::string>();
  if (s.empty()) n.fail("must not be empty");
  return s;
}

Vec2 read_point(const Node& n) {
  if (!n.value.is_array() || n.value.size() != 2)
    n.fail("must be [x, y] (an array of 2 numbers), got " + describe(n.value));
  return {read_number(n.element(0), any_value()), read_number(n.element(1), any_value())};
}

std::vector<Vec2> read_points(const Node& n) {
  require_array(n);
  std::vector<Vec2> points;
  points.reserve(n.value.size());
  for (std::size_t i = 0; i < n.value.size(); ++i) points.push_back(read_point(n.element(i)));
  return points;
}

template <class E>
using Options = std::vector<std::pair<std::string, E>>;

/// The options of a named choice, from its one name table (model/names.hpp).
template <class E>
Options<E> options_of() {
  Options<E> out;
  for (const auto& row : Names<E>::table) out.emplace_back(row.name, row.value);
  return out;
}

template <class E>
E read_choice(const Node& n, const Options<E>& options) {
  if (!n.value.is_string()) n.fail("must be a string, got " + describe(n.value));
  const std::string s = n.value.get<std::string>();
  std::string expected;
  for (const auto& [name, value] : options) {
    if (name == s) return value;
    expected += (expected.empty() ? "" : " | ") + name;
  }
  n.fail("unknown value \"" + s + "\" (expected " + expected + ")");
}

std::vector<int> read_ids(const Node& n) {
  require_array(n);
  std::vector<int> ids;
  for (std::size_t i = 0; i < n.value.size(); ++i)
    ids.push_back(read_int(n.element(i), any_value()));
  return ids;
}

// ---------------------------------------------------------------------------------- spawning

/// `count` sites of the hexagonal lattice of spacing s nearest to `center`, nearest first: a
/// compact disc-shaped block, ids in placement order. Site (a, b) is center + a·e1 + b·e2 with e1 =
/// s(1, 0), e2 = s(1/2, √3/2); its squared distance is s²·q with the exact integer q = a² + ab +
/// b², ties broken by polar angle in [0, 2π) from +x (then by (a, b)), so the order is fully
/// deterministic.
std::vector<Vec2> hexagonal_spawn(Vec2 center, int count, double spacing) {
  struct Site {
    std::int64_t q, a, b;
    double angle;
  };
  const double half_sqrt3 = std::numbers::sqrt3 / 2.0;
  // About 2.72 k² sites have q ≤ 3k²/4 (a disc of radius (√3/2)k·s, (√3/2)s² per site): start
  // with enough for `count`, double when short.
  for (std::int64_t k = static_cast<std::int64_t>(0.65 * std::sqrt(static_cast<double>(count))) + 2;
       ; k *= 2) {
    // q = (b + a/2)² + 3a²/4 ≥ 3a²/4 (and likewise for b), so every site with q ≤ 3k²/4 lies in
    // the box |a|, |b| ≤ k: the sites kept below are all the sites of the lattice with q ≤ q_full.
    const std::int64_t q_full = 3 * k * k / 4;
    std::vector<Site> sites;
    for (std::int64_t a = -k; a <= k; ++a)
      for (std::int64_t b = -k; b <= k; ++b) {
        const std::int64_t q = a * a + a * b + b * b;
        if (q > q_full) continue;
        double angle = std::atan2(half_sqrt3 * static_cast<double>(b),
                                  static_cast<double>(a) + 0.5 * static_cast<double>(b));
        if (angle < 0) angle += 2.0 * std::numbers::pi;
        sites.push_back({q, a, b, angle});
      }
    if (sites.size() < static_cast<std::size_t>(count)) continue;
    const auto nearer = [](const Site& l, const Site& r) {
      if (l.q != r.q) return l.q < r.q;
      if (l.angle != r.angle) return l.angle < r.angle;
      return std::pair(l.a, l.b) < std::pair(r.a, r.b);
    };
    std::partial_sort(sites.begin(), sites.begin() + count, sites.end(), nearer);
    std::vector<Vec2> positions;
    positions.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
      const Site& site = sites[static_cast<std::size_t>(i)];
      const double a = static_cast<double>(site.a), b = static_cast<double>(site.b);
      positions.push_back(
          {center.x + spacing * (a + 0.5 * b), center.y + spacing * (half_sqrt3 * b)});
    }
    return positions;
  }
}

const std::vector<std::string> kSpawnKeys = {"center", "count", "spacing"};

std::vector<Vec2> read_spawn(const Node& n) {
  check_keys(n, kSpawnKeys);
  const Vec2 center = read_point(n.required("center"));
  const Node count_node = n.required("count");
  const int count = read_int(count_node, positive());
  // Before any site is made (docs/scenario-format.md "Limits").
  const bool defenders = n.path.starts_with("defenders");
  const int limit = defenders ? limits::kMaxDefenders : limits::kMaxAttackers;
  if (count > limit)
    count_node.fail("must be <= " + std::to_string(limit) + " (the limit of " +
                    (defenders ? "defenders" : "attackers") + "), got " + std::to_string(count));
  const double spacing = read_number(n.required("spacing"), positive());
  return hexagonal_spawn(center, count, spacing);
}

// ---------------------------------------------------------------------------- areas and plans

std::vector<DiscArea> read_safe_areas(const Node& n) {
  require_array(n);
  if (n.value.empty()) n.fail("must have at least one safe area");
  std::vector<DiscArea> areas;
  for (std::size_t i = 0; i < n.value.size(); ++i) {
    const Node area = n.element(i);
    check_keys(area, {"center", "radius"});
    areas.push_back(
        {read_point(area.required("center")), read_number(area.required("radius"), positive())});
  }
  return areas;
}

/// Structure and types of attackers.split_plan; ids are checked against the attacker count later
/// (check_split_plan), when the positions are known.
std::vector<SplitPlanEntry> read_split_plan(const Node& n) {
  require_array(n);
  std::vector<SplitPlanEntry> plan;
  for (std::size_t i = 0; i < n.value.size(); ++i) {
    const Node entry = n.element(i);
    check_keys(entry, {"trigger", "swarm", "into"});
    SplitPlanEntry e;
    const Node trigger = entry.required("trigger");
    check_keys(trigger, {"time", "nearest_defender_within"});
    const bool by_time = trigger.has("time"), by_distance = trigger.has("nearest_defender_within");
    if (by_time == by_distance)
      trigger.fail(std::string("must have exactly one of time | nearest_defender_within, got ") +
                   (by_time ? "both" : "neither"));
    e.trigger.kind =
        by_time ? SplitTrigger::Kind::time : SplitTrigger::Kind::nearest_defender_within;
    e.trigger.value =
        read_number(trigger.required(by_time ? "time" : "nearest_defender_within"), non_negative());
    e.swarm = read_ids(entry.required("swarm"));
    const Node into = entry.required("into");
    require_array(into);
    for (std::size_t j = 0; j < into.value.size(); ++j) e.into.push_back(read_ids(into.element(j)));
    plan.push_back(std::move(e));
  }
  return plan;
}

// ---------------------------------------------------------------------------------- the table

using Reader = std::function<void(Scenario&, const Node&)>;
enum class Need { required, optional };
using enum Need;

struct Field {
  std::string path;  // dotted key path in the document
  Need need;
  Reader read;
};

template <class Get>
Reader number(Get get, Bound b) {
  return [get, b](Scenario& s, const Node& n) { get(s) = read_number(n, b); };
}
/// A setting that may be left unset (std::optional). The file format keeps its documented
/// "automatic" values: a number for which `automatic` holds leaves the setting unset.
template <class Get, class Automatic>
Reader unless(Get get, Bound b, Automatic automatic) {
  return [get, b, automatic](Scenario& s, const Node& n) {
    const double v = read_number(n, b);
    if (automatic(v))
      get(s).reset();
    else
      get(s) = v;
  };
}
constexpr auto negative = [](double v) { return v < 0.0; };
constexpr auto not_positive = [](double v) { return v <= 0.0; };
template <class Get>
Reader integer(Get get, Bound b) {
  return [get, b](Scenario& s, const Node& n) { get(s) = read_int(n, b); };
}
template <class Get>
Reader flag(Get get) {
  return [get](Scenario& s, const Node& n) { get(s) = read_bool(n); };
}
template <class Get>
Reader text(Get get) {
  return [get](Scenario& s, const Node& n) { get(s) = read_text(n); };
}
template <class Get>
Reader point(Get get) {
  return [get](Scenario& s, const Node& n) { get(s) = read_point(n); };
}
template <class Get>
Reader points(Get get) {
  return [get](Scenario& s, const Node& n) { get(s) = read_points(n); };
}
template <class Get>
Reader spawn(Get get) {
  return [get](Scenario& s, const Node& n) { get(s) = read_spawn(n); };
}
template <class Get, class E>
Reader choice(Get get, Options<E> options) {
  return [get, options](Scenario& s, const Node& n) { get(s) = read_choice(n, options); };
}
/// A frame size: even (video encoders want even sizes) and positive.
template <class Get>
Reader even_size(Get get) {
  return [get](Scenario& s, const Node& n) {
    const int v = read_int(n, positive());
    if (v % 2 != 0) n.fail("must be an even positive integer, got " + std::to_string(v));
    get(s) = v;
  };
}
/// A name registered at run time (a controller, an assignment solver): `known` lists them.
template <class Get, class Known>
Reader registered(Get get, Known known) {
  return [get, known](Scenario& s, const Node& n) {
    const std::string name = read_text(n);
    const std::vector<std::string> names = known();
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      get(s) = name;
      return;
    }
    std::string expected;
    for (const std::string& k : names) expected += (expected.empty() ? "" : " | ") + k;
    n.fail("unknown value \"" + name + "\" (expected " + expected + ")");
  };
}
/// A barrier model, by its name in the registry (physics/barrier_model.hpp).
template <class Get>
Reader barrier_model(Get get) {
  return [get](Scenario& s, const Node& n) {
    if (!n.value.is_string()) n.fail("must be a string, got " + describe(n.value));
    const std::string name = n.value.get<std::string>();
    const std::optional<BarrierModel> model = physics::find_barrier_model(name);
    if (!model)
      n.fail("unknown value \"" + name + "\" (expected " + physics::barrier_model_names_list() +
             ")");
    get(s) = *model;
  };
}
template <class Get, class Parse>
Reader custom(Get get, Parse parse) {
  return [get, parse](Scenario& s, const Node& n) { get(s) = parse(n); };
}

// clang-format off
// The member of Scenario a key is read into.
#define AT(member) ([](Scenario& s) -> auto& { return s.member; })

/// Every key of a scenario file, one line each (docs/scenario-format.md has the same table with
/// units and sources). To add a field of the model: add its line here and its row in the docs.
const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      {"name", required, text(AT(name))},
      {"seed", required, custom(AT(seed), read_seed)},

      {"time.dt", required, number(AT(dt), positive())},
      {"time.t_max", required, number(AT(t_max), positive())},
      {"time.log_every", required, integer(AT(log_every), positive())},
      {"time.stop_on_breach", optional, flag(AT(stop_on_breach))},

      {"world.drag", required, number(AT(drag), positive())},
      {"world.velocity_iterations", optional, integer(AT(velocity_iterations), positive())},
      {"world.position_iterations", optional, integer(AT(position_iterations), positive())},
      {"world.substeps", optional, integer(AT(substeps), positive())},

      {"protected_area.center", required, point(AT(protected_area.center))},
      {"protected_area.radius", required, number(AT(protected_area.radius), positive())},
      {"safe_areas", required, custom(AT(safe_areas), read_safe_areas)},

      {"attackers.radius", required, number(AT(attackers.radius), positive())},
      {"attackers.mass", optional, number(AT(attackers.mass), positive())},
      {"attackers.u_max", required, number(AT(attackers.u_max), positive())},
      {"attackers.sensing_radius", required, number(AT(attackers.sensing_radius), positive())},
      {"attackers.positions", optional, points(AT(attackers.positions))},  // or spawn: check_agents
      {"attackers.spawn", optional, spawn(AT(attackers.positions))},
      {"attackers.velocities", optional, points(AT(attackers.velocities))},
      {"attackers.split_plan", optional, custom(AT(attackers.split_plan), read_split_plan)},
      {"attackers.position_jitter", optional, number(AT(attackers.position_jitter), non_negative())},
      {"attackers.goal_gain", optional, number(AT(attackers.goal_gain), non_negative())},
      {"attackers.cruise_speed_share", optional, number(AT(attackers.cruise_speed_share), upper_unit())},
      {"attackers.goal_u_share", optional, number(AT(attackers.goal_u_share), upper_unit())},
      {"attackers.separation_distance", optional, number(AT(attackers.separation_distance), non_negative())},
      {"attackers.attacker_min_distance", optional, number(AT(attackers.attacker_min_distance), non_negative())},
      {"attackers.neighbour_range", optional, number(AT(attackers.neighbour_range), non_negative())},
      {"attackers.neighbour_band", optional, number(AT(attackers.neighbour_band), positive())},
      {"attackers.separation_gain", optional, number(AT(attackers.separation_gain), non_negative())},
      {"attackers.alignment_gain", optional, number(AT(attackers.alignment_gain), non_negative())},
      {"attackers.cohesion_gain", optional, number(AT(attackers.cohesion_gain), non_negative())},
      {"attackers.cohesion_max", optional, number(AT(attackers.cohesion_max), non_negative())},
      {"attackers.split_gap", optional, number(AT(attackers.split_gap), non_negative())},
      {"attackers.defender_repulsion_range", optional, number(AT(attackers.defender_repulsion_range), non_negative())},
      {"attackers.defender_min_distance", optional, number(AT(attackers.defender_min_distance), non_negative())},
      {"attackers.defender_repulsion_gain", optional, number(AT(attackers.defender_repulsion_gain), non_negative())},
      {"attackers.defender_damping", optional, number(AT(attackers.defender_damping), non_negative())},
      {"attackers.string_repulsion_range", optional, number(AT(attackers.string_repulsion_range), non_negative())},
      {"attackers.string_min_distance", optional, number(AT(attackers.string_min_distance), non_negative())},
      {"attackers.string_repulsion_gain", optional, number(AT(attackers.string_repulsion_gain), non_negative())},
      {"attackers.string_damping", optional, number(AT(attackers.string_damping), non_negative())},
      {"attackers.repulsion_band", optional, number(AT(attackers.repulsion_band), positive())},
      {"attackers.net_damping", optional, number(AT(attackers.net_damping), non_negative())},
      {"attackers.pair_braking", optional, flag(AT(attackers.pair_braking))},
      {"attackers.split_lateral_offset", optional, number(AT(attackers.split_lateral_offset), non_negative())},

      {"defenders.radius", required, number(AT(defenders.radius), positive())},
      {"defenders.mass", optional, number(AT(defenders.mass), positive())},
      {"defenders.u_max", required, number(AT(defenders.u_max), positive())},
      {"defenders.positions", optional, points(AT(defenders.positions))},  // or spawn: check_agents
      {"defenders.spawn", optional, spawn(AT(defenders.positions))},
      {"defenders.velocities", optional, points(AT(defenders.velocities))},
      {"defenders.position_jitter", optional, number(AT(defenders.position_jitter), non_negative())},

      {"strings.max_length", required, number(AT(strings.max_length), positive())},
      {"strings.model", required, barrier_model(AT(strings.model))},
      {"strings.attach_distance", optional, unless(AT(strings.attach_distance), any_value(), negative)},  // ≤ R̄_s: check_strings
      {"strings.strict_attach", optional, flag(AT(strings.strict_attach))},
      {"strings.strict_attach_distance", optional, unless(AT(strings.strict_attach_distance), non_negative(), not_positive)},
      {"strings.strict_attach_speed", optional, number(AT(strings.strict_attach_speed), positive())},
      {"strings.thickness", optional, number(AT(strings.thickness), positive())},
      {"strings.rope_links", optional, integer(AT(strings.rope_links), positive())},
      {"strings.rope_link_mass", optional, number(AT(strings.rope_link_mass), positive())},
      {"strings.rope_slack", optional, number(AT(strings.rope_slack), positive())},
      {"strings.rope_damping", optional, number(AT(strings.rope_damping), non_negative())},
      {"strings.stiffness", optional, number(AT(strings.stiffness), positive())},  // elastic: check_strings
      {"strings.damping_ratio", optional, number(AT(strings.damping_ratio), non_negative())},
      {"strings.break_tension", optional, number(AT(strings.break_tension), positive())},
      {"strings.break_duration", optional, number(AT(strings.break_duration), non_negative())},

      {"herding.assignment", required, registered(AT(herding.assignment), assignment_solver_names)},
      {"herding.method", optional, choice(AT(herding.method), options_of<HerdingMethod>())},
      {"herding.leaf_swarms", optional, integer(AT(herding.leaf_swarms), at_least(kMinLeafSwarms))},
      {"herding.assignment_budget_s", optional, number(AT(herding.assignment_budget_s), positive())},
      {"herding.dbscan_phi", required, number(AT(herding.dbscan_phi), non_negative())},
      {"herding.dbscan_min_pts", optional, integer(AT(herding.dbscan_min_pts), at_least(2))},
      {"herding.sensing_radius", optional, number(AT(herding.sensing_radius), positive())},
      {"herding.gather_trigger_radius", optional, number(AT(herding.gather_trigger_radius), positive())},
      {"herding.gather_margin", optional, number(AT(herding.gather_margin), non_negative())},
      {"herding.line_spacing", optional, number(AT(herding.line_spacing), upper_unit())},
      {"herding.alpha2", optional, number(AT(herding.alpha2), open_unit())},
      {"herding.k0", optional, unless(AT(herding.k0), any_value(), not_positive)},
      {"herding.u_pos_share", optional, number(AT(herding.u_pos_share), open_unit())},
      {"herding.b_d", optional, number(AT(herding.b_d), positive())},
      {"herding.seek_distance", optional, unless(AT(herding.seek_distance), any_value(), not_positive)},
      {"herding.seek_heading", optional, number(AT(herding.seek_heading), positive())},
      {"herding.centre_u_share", optional, number(AT(herding.centre_u_share), positive())},
      {"herding.herd_speed_share", optional, number(AT(herding.herd_speed_share), open_unit())},
      {"herding.net_margin", optional, number(AT(herding.net_margin), non_negative())},
      {"herding.avoid_distance", optional, number(AT(herding.avoid_distance), non_negative())},
      {"herding.group_avoid_distance", optional, number(AT(herding.group_avoid_distance), non_negative())},
      {"herding.stall_window", optional, number(AT(herding.stall_window), positive())},
      {"herding.gather_tolerance", optional, number(AT(herding.gather_tolerance), positive())},
      {"herding.gather_u_share", optional, number(AT(herding.gather_u_share), upper_unit())},
      {"herding.centre_k1", optional, unless(AT(herding.centre_k1), any_value(), not_positive)},
      {"herding.centre_k2", optional, unless(AT(herding.centre_k2), any_value(), not_positive)},
      {"herding.heading_omega", optional, number(AT(herding.heading_omega), positive())},
      {"herding.slot_speed_share", optional, number(AT(herding.slot_speed_share), upper_unit())},
      {"herding.herd_k1", optional, number(AT(herding.herd_k1), non_negative())},
      {"herding.herd_k2", optional, number(AT(herding.herd_k2), non_negative())},
      {"herding.herd_ramp", optional, number(AT(herding.herd_ramp), non_negative())},
      {"herding.pd_k1", optional, number(AT(herding.pd_k1), positive())},
      {"herding.pd_k2", optional, number(AT(herding.pd_k2), positive())},
      {"herding.ft_radius", optional, number(AT(herding.ft_radius), positive())},

      {"capture.distance", optional, number(AT(capture.distance), positive())},

      {"render.enabled", optional, flag(AT(render.enabled))},
      {"render.width", optional, even_size(AT(render.width))},
      {"render.height", optional, even_size(AT(render.height))},
      {"render.fps", optional, number(AT(render.fps), positive())},
      {"render.video_speed", optional, number(AT(render.video_speed), positive())},
      {"render.view", optional, choice(AT(render.view), Options<ViewMode>{
           {"follow", ViewMode::follow}, {"fixed", ViewMode::fixed}, {"groups", ViewMode::groups}})},
      {"render.view_center", optional, point(AT(render.view_center))},
      {"render.view_width", optional, number(AT(render.view_width), positive())},
      {"render.string_color", optional, choice(AT(render.string_color), Options<StringColor>{
           {"plain", StringColor::plain}, {"tension", StringColor::tension}})},
      {"render.tension_max", optional, number(AT(render.tension_max), positive())},

      {"controllers.defenders", optional, registered(AT(controllers.defenders), [] { return controller_names(Team::defender); })},
      {"controllers.attackers", optional, registered(AT(controllers.attackers), [] { return controller_names(Team::attacker); })},
  };
  return table;
}

#undef AT
// clang-format on

bool is_field(const std::string& path) {
  const auto& table = fields();
  return std::any_of(table.begin(), table.end(), [&](const Field& f) { return f.path == path; });
}

/// A key path that is a section (an object holding fields), like "attackers" or "" (the root).
bool is_section(const std::string& path) {
  const auto& table = fields();
  const std::string prefix = path.empty() ? "" : path + ".";
  return std::any_of(table.begin(), table.end(), [&](const Field& f) {
    return f.path.size() > prefix.size() && f.path.starts_with(prefix);
  });
}

/// The direct children of a section, in table order.
std::vector<std::string> section_keys(const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> keys;
  for (const Field& f : fields()) {
    if (!f.path.starts_with(prefix) || f.path.size() == prefix.size()) continue;
    const std::string rest = f.path.substr(prefix.size());
    std::string key = rest.substr(0, rest.find('.'));
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(std::move(key));
  }
  return keys;
}

/// Every key of a section is a field or a section of the table (or an annotation). Fields check
/// the keys inside their own values (spawn, safe areas, split plan).
void check_section(const Node& n) {
  require_object(n);
  for (const auto& [key, value] : n.value.items()) {
    if (is_annotation(key)) continue;
    const std::string path = join(n.path, key);
    if (is_field(path)) continue;
    if (!is_section(path))
      throw InputError(n.file, path, unknown_key_problem(key, section_keys(n.path)));
    check_section({value, path, n.file});
  }
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = path.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(path.substr(start, dot - start));
  parts.push_back(path.substr(start));
  return parts;
}

// ------------------------------------------------------------------------ cross-field checks

/// Where a team's positions came from, for messages.
std::string positions_key(const json& doc, const std::string& team) {
  return doc.at(team).contains("spawn") ? team + ".spawn.count" : team + ".positions";
}

void check_team(const json& doc, const std::string& file, const std::string& team,
                std::size_t count, std::size_t min_count, std::size_t velocities) {
  const json& section = doc.at(team);
  const bool listed = section.contains("positions"), spawned = section.contains("spawn");
  if (listed && spawned)
    throw InputError(file, team + ".spawn", "cannot be given together with " + team + ".positions");
  if (!listed && !spawned)
    throw InputError(file, team + ".positions",
                     "is missing (give " + team + ".positions or " + team + ".spawn)");
  if (count < min_count)
    throw InputError(file, positions_key(doc, team),
                     "must give at least " + std::to_string(min_count) + " " +
                         (min_count == 1 ? team.substr(0, team.size() - 1) : team) + ", got " +
                         std::to_string(count));
  if (section.contains("velocities") && velocities != count)
    throw InputError(file, team + ".velocities",
                     "has " + std::to_string(velocities) + " entries, but there are " +
                         std::to_string(count) + " " + team);
}

void check_agents(const Scenario& s, const json& doc, const std::string& file) {
  check_team(doc, file, "attackers", s.attackers.positions.size(), 1,
             s.attackers.velocities.size());
  check_team(doc, file, "defenders", s.defenders.positions.size(), 3,
             s.defenders.velocities.size());
  // Attackers start outside P (a breach at t = 0 is meaningless); defenders may start inside.
  const DiscArea& p = s.protected_area;
  const bool spawned = doc.at("attackers").contains("spawn");
  for (std::size_t i = 0; i < s.attackers.positions.size(); ++i) {
    const Vec2 r = s.attackers.positions[i];
    if (!p.contains(r)) continue;
    const std::string where = "attacker " + std::to_string(i) + " at (" + format_number(r.x) +
                              ", " + format_number(r.y) + ")";
    throw InputError(file, spawned ? "attackers.spawn" : indexed("attackers.positions", i),
                     (spawned ? where + " starts" : std::string("starts")) +
                         " inside protected_area (distance " +
                         format_number(distance(r, p.center)) + " from its center, radius " +
                         format_number(p.radius) + ")");
  }
}

// ------------------------------------------------------------------------------ the limits

/// v in [lo, hi], else "must be in [lo, hi] (why), got v" (docs/scenario-format.md "Limits").
void check_range(const std::string& file, const std::string& field, double v, double lo, double hi,
                 const std::string& why) {
  if (v >= lo && v <= hi) return;
  throw InputError(file, field,
                   "must be in [" + format_number(lo) + ", " + format_number(hi) + "] (" + why +
                       "), got " + format_number(v));
}

/// Every position of a team at t = 0 (with its jitter) inside the world bound.
void check_team_in_world(const std::vector<Vec2>& positions, double jitter, const json& doc,
                         const std::string& team, const std::string& file) {
  const bool spawned = doc.at(team).contains("spawn");
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec2 r = positions[i];
    const double reach = std::max(std::abs(r.x), std::abs(r.y)) + jitter;
    if (reach <= limits::kWorldBound) continue;
    throw InputError(file, spawned ? team + ".spawn" : indexed(team + ".positions", i),
                     (spawned ? "site " + std::to_string(i) + " " : std::string()) + "at (" +
                         format_number(r.x) + ", " + format_number(r.y) + ")" +
                         (jitter > 0 ? " with position_jitter " + format_number(jitter) : "") +
                         " reaches beyond the world bound |x|, |y| <= " +
                         format_number(limits::kWorldBound) + " m (Box2D float precision)");
  }
}

/// The fastest an agent moves: max over both teams of v̄ = √(ū/C_D) [T21 eq (3)] and of the
/// initial speeds; `what` says which it is, for messages.
double fastest_speed(const Scenario& s, std::string& what) {
  double v_max = 0.0;
  const auto consider = [&](double v, const std::string& name) {
    if (v > v_max) v_max = v, what = name;
  };
  consider(terminal_speed(s.attackers.u_max, s.drag), "the attackers' v̄ = √(ū_a/C_D)");
  consider(terminal_speed(s.defenders.u_max, s.drag), "the defenders' v̄ = √(ū_d/C_D)");
  for (const Vec2 v : s.attackers.velocities) consider(norm(v), "an attacker's initial speed");
  for (const Vec2 v : s.defenders.velocities) consider(norm(v), "a defender's initial speed");
  return v_max;
}

/// Step length against the speeds, radii and drag (docs/scenario-format.md "Limits").
void check_stability(const Scenario& s, const std::string& file) {
  std::string what;
  const double v_max = fastest_speed(s, what);
  const double h = s.dt / s.substeps;
  const double rho_min = std::min(s.attackers.radius, s.defenders.radius);
  const std::string step = "a (sub)step h = time.dt/world.substeps = " + format_number(h) + " s";
  const std::string speed = " (v_max = " + format_number(v_max) + " m/s, " + what + ")";
  const std::string fix = ": lower time.dt, raise world.substeps or lower the speeds";
  if (v_max * h > limits::kBox2dMaxTranslation)
    throw InputError(file, "time.dt",
                     step + " moves the fastest agent" + speed + " " + format_number(v_max * h) +
                         " m, more than Box2D's b2_maxTranslation = 2 m per step" + fix);
  if (2.0 * v_max * h > rho_min)
    throw InputError(
        file, "time.dt",
        step + " lets two discs close by 2 v_max h = " + format_number(2.0 * v_max * h) + " m" +
            speed + ", more than the smaller radius " + format_number(rho_min) + " m" + fix);
  if (2.0 * s.drag * v_max * h > limits::kMaxDragRateStep)
    throw InputError(file, "time.dt",
                     step + " integrates the drag with 2 C_D v_max h = " +
                         format_number(2.0 * s.drag * v_max * h) + speed +
                         ", more than 1 (the speed would overshoot)" + fix);
}

/// Agent counts (the memory they need is bounded in model/limits.hpp).
void check_counts(const Scenario& s, const json& doc, const std::string& file) {
  for (const std::string team : {"attackers", "defenders"}) {
    const bool defenders = team == "defenders";
    const std::size_t count = (defenders ? s.defenders.positions : s.attackers.positions).size();
    const int limit = defenders ? limits::kMaxDefenders : limits::kMaxAttackers;
    if (count > static_cast<std::size_t>(limit))
      throw InputError(file, positions_key(doc, team),
                       "has " + std::to_string(count) + " " + team + ", more than the limit " +
                           std::to_string(limit));
  }
}

}  // namespace

void check_frame_limits(int width, int height, double fps, const std::string& file,
                        const std::array<std::string, 3>& fields) {
  const std::string side =
      "a frame side is at most " + std::to_string(limits::kMaxFrameSide) + " px";
  check_range(file, fields[0], width, 2, limits::kMaxFrameSide, side);
  check_range(file, fields[1], height, 2, limits::kMaxFrameSide, side);
  const std::int64_t pixels = std::int64_t{width} * height;
  if (pixels > limits::kMaxFramePixels)
    throw InputError(file, fields[0] + "/" + fields[1],
                     "a frame of " + std::to_string(width) + "x" + std::to_string(height) +
                         " has " + std::to_string(pixels) + " pixels, more than the limit " +
                         std::to_string(limits::kMaxFramePixels) + " (8K UHD)");
  if (!(fps > 0.0)) throw InputError(file, fields[2], "must be > 0, got " + format_number(fps));
  check_range(file, fields[2], fps, 0.0, limits::kMaxFps, "frames per simulated second");
}

namespace {

/// Whatever passes here a run can represent (docs/scenario-format.md "Limits", the table in
/// model/limits.hpp): ranges of the physical parameters, positions inside the world bound,
/// consistency of the time fields, the step against speeds and radii, counts and memory,
/// frames.
void check_limits(const Scenario& s, const json& doc, const std::string& file) {
  using namespace limits;
  if (s.dt > s.t_max)
    throw InputError(
        file, "time.dt",
        "must be <= time.t_max (" + format_number(s.t_max) + "), got " + format_number(s.dt));
  const double steps = s.t_max / s.dt;
  if (steps > kMaxSteps)
    throw InputError(file, "time.t_max",
                     "t_max/dt = " + format_number(steps) +
                         " steps, more than 1e9 (time.dt = " + format_number(s.dt) + ")");

  check_range(file, "world.drag", s.drag, kMinDrag, kMaxDrag, "C_D, float range");
  check_range(file, "world.velocity_iterations", s.velocity_iterations, 1, kMaxSolverIterations,
              "Box2D solver work per step");
  check_range(file, "world.position_iterations", s.position_iterations, 1, kMaxSolverIterations,
              "Box2D solver work per step");
  check_range(file, "world.substeps", s.substeps, 1, kMaxSubsteps, "Box2D steps per tick");
  const std::string body = "Box2D bodies of 10 b2_linearSlop to 50 m";
  check_range(file, "attackers.radius", s.attackers.radius, kMinRadius, kMaxRadius, body);
  check_range(file, "defenders.radius", s.defenders.radius, kMinRadius, kMaxRadius, body);
  const std::string mass = "float masses";
  check_range(file, "attackers.mass", s.attackers.mass, kMinMass, kMaxMass, mass);
  check_range(file, "defenders.mass", s.defenders.mass, kMinMass, kMaxMass, mass);
  check_range(file, "strings.rope_link_mass", s.strings.rope_link_mass, kMinMass, kMaxMass, mass);
  check_range(file, "attackers.u_max", s.attackers.u_max, 0.0, kMaxControl, "float forces");
  check_range(file, "defenders.u_max", s.defenders.u_max, 0.0, kMaxControl, "float forces");
  check_range(file, "strings.thickness", s.strings.thickness, kMinThickness, kMaxThickness,
              "Box2D's polygon skin 2 b2_linearSlop at least");
  check_range(file, "strings.rope_links", s.strings.rope_links, 1, kMaxRopeLinks, "links per rope");
  check_range(file, "strings.max_length", s.strings.max_length, 0.0, 2.0 * kWorldBound,
              "the world's width");

  const std::string world = "the world bound |x|, |y| <= " + format_number(kWorldBound) + " m";
  const auto check_area = [&](const DiscArea& a, const std::string& path) {
    check_range(file, path + ".center[0]", a.center.x, -kWorldBound, kWorldBound, world);
    check_range(file, path + ".center[1]", a.center.y, -kWorldBound, kWorldBound, world);
    check_range(file, path + ".radius", a.radius, 0.0, 2.0 * kWorldBound, "the world's width");
  };
  check_area(s.protected_area, "protected_area");
  for (std::size_t m = 0; m < s.safe_areas.size(); ++m)
    check_area(s.safe_areas[m], indexed("safe_areas", m));
  check_counts(s, doc, file);
  check_team_in_world(s.attackers.positions, s.attackers.position_jitter, doc, "attackers", file);
  check_team_in_world(s.defenders.positions, s.defenders.position_jitter, doc, "defenders", file);
  check_stability(s, file);
  check_frame_limits(s.render.width, s.render.height, s.render.fps, file,
                     {"render.width", "render.height", "render.fps"});
}

void check_strings(const Scenario& s, const std::string& file) {
  const StringParams& st = s.strings;
  if (st.attach_distance > st.max_length)
    throw InputError(file, "strings.attach_distance",
                     "must be <= strings.max_length (" + format_number(st.max_length) + "), got " +
                         format_number(*st.attach_distance));
  if (has_spring(st.model) && st.stiffness <= 0.0)
    throw InputError(
        file, "strings.stiffness",
        "required (> 0) with strings.model \"" + physics::barrier_model_name(st.model) + "\"");
  if (st.strict_attach_distance > st.max_length)
    throw InputError(file, "strings.strict_attach_distance",
                     "must be <= strings.max_length (" + format_number(st.max_length) + "), got " +
                         format_number(*st.strict_attach_distance));
}

/// ids in 0..n-1, no id twice; returns the sorted ids.
std::vector<int> check_ids(const std::vector<int>& ids, int n, const std::string& path,
                           const std::string& file) {
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int id = ids[k];
    if (id < 0 || id >= n)
      throw InputError(
          file, indexed(path, k),
          "attacker id " + std::to_string(id) + " out of range 0.." + std::to_string(n - 1));
    if (seen[static_cast<std::size_t>(id)])
      throw InputError(file, indexed(path, k), "id " + std::to_string(id) + " appears twice");
    seen[static_cast<std::size_t>(id)] = true;
  }
  std::vector<int> sorted = ids;
  std::sort(sorted.begin(), sorted.end());
  return sorted;
}

/// docs/scenario-format.md "Split plan": `swarm` is the whole attacker set or a part produced by an
/// earlier entry; `into` partitions it; entries may fire in any order. So the entries form a tree
/// rooted at the whole set: every swarm is split by one entry only, and is the whole set or a part
/// of exactly one other entry. (A cycle is impossible: a part of a partition into ≥ 2 non-empty
/// parts is strictly smaller than the swarm it comes from.)
void check_split_plan(const Scenario& s, const std::string& file) {
  const auto& plan = s.attackers.split_plan;
  const int n = s.num_attackers();
  std::vector<std::vector<int>> swarms;              // sorted
  std::vector<std::vector<std::vector<int>>> parts;  // sorted
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const std::string entry = indexed("attackers.split_plan", i);
    const SplitPlanEntry& e = plan[i];
    if (e.swarm.empty()) throw InputError(file, entry + ".swarm", "must not be empty");
    swarms.push_back(check_ids(e.swarm, n, entry + ".swarm", file));
    std::vector<bool> in_swarm(static_cast<std::size_t>(n), false),
        covered(static_cast<std::size_t>(n), false);
    for (int id : e.swarm) in_swarm[static_cast<std::size_t>(id)] = true;
    if (e.into.size() < 2)
      throw InputError(file, entry + ".into",
                       "must have at least 2 parts, got " + std::to_string(e.into.size()));
    std::vector<std::vector<int>> sorted_parts;
    for (std::size_t j = 0; j < e.into.size(); ++j) {
      const std::string part = indexed(entry + ".into", j);
      if (e.into[j].empty()) throw InputError(file, part, "is empty");
      for (std::size_t k = 0; k < e.into[j].size(); ++k) {
        const int id = e.into[j][k];
        const std::string at = indexed(part, k);
        if (id < 0 || id >= n)
          throw InputError(
              file, at,
              "attacker id " + std::to_string(id) + " out of range 0.." + std::to_string(n - 1));
        if (!in_swarm[static_cast<std::size_t>(id)])
          throw InputError(
              file, at,
              "is not a partition of swarm: id " + std::to_string(id) + " is not in swarm");
        if (covered[static_cast<std::size_t>(id)])
          throw InputError(
              file, at, "is not a partition of swarm: id " + std::to_string(id) + " appears twice");
        covered[static_cast<std::size_t>(id)] = true;
      }
      std::vector<int> sorted = e.into[j];
      std::sort(sorted.begin(), sorted.end());
      sorted_parts.push_back(std::move(sorted));
    }
    for (int id : e.swarm)
      if (!covered[static_cast<std::size_t>(id)])
        throw InputError(file, entry + ".into",
                         "is not a partition of swarm: id " + std::to_string(id) + " missing");
    parts.push_back(std::move(sorted_parts));
  }
  for (std::size_t i = 0; i < plan.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (swarms[j] == swarms[i])
        throw InputError(file, indexed("attackers.split_plan", i) + ".swarm",
                         "the same swarm is already split by attackers.split_plan[" +
                             std::to_string(j) + "] (a swarm splits once)");
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const std::string swarm = indexed("attackers.split_plan", i) + ".swarm";
    if (swarms[i].size() == static_cast<std::size_t>(n)) continue;  // the whole set
    std::vector<std::size_t> producers;
    for (std::size_t j = 0; j < plan.size(); ++j)
      if (j != i && std::find(parts[j].begin(), parts[j].end(), swarms[i]) != parts[j].end())
        producers.push_back(j);
    if (producers.empty())
      throw InputError(
          file, swarm,
          "is neither the whole attacker set nor a part in the `into` of another entry");
    if (producers.size() > 1)
      throw InputError(file, swarm,
                       "is a part of both attackers.split_plan[" + std::to_string(producers[0]) +
                           "] and attackers.split_plan[" + std::to_string(producers[1]) + "]");
  }
}

// ---------------------------------------------------------------------------------- parsing

/// Builds the document like nlohmann's own parser, but keeps the field path and the byte position
/// of an error: a number out of double range (1e999) becomes "attackers.u_max: must be finite", a
/// repeated key an error naming it, a syntax error a message with line and column.
class DocumentBuilder final : public json::json_sax_t {
 public:
  bool null() override { return put(json(nullptr)); }
  bool boolean(bool v) override { return put(json(v)); }
  bool number_integer(number_integer_t v) override { return put(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return put(json(v)); }
  bool string(string_t& v) override { return put(json(std::move(v))); }
  bool binary(binary_t& v) override { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Level& top = levels_.back();
    top.key = k;
    if (top.container->contains(k)) {
      duplicate_ = true;
      return false;
    }
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const json::exception& ex) override {
    error_position_ = position;
    error_token_ = last_token;
    error_id_ = ex.id;
    error_what_ = ex.what();
    return false;
  }

  json& document() { return root_; }

  /// The InputError for a failed parse of `text`.
  InputError error(const std::string& text, const std::string& file) const {
    if (duplicate_) return {file, path(false), "appears twice in the same object"};
    // position counts the characters read, the offending one included; an out-of-range number is
    // reported where it starts.
    std::size_t at = std::min(error_position_ > 0 ? error_position_ - 1 : 0, text.size());
    if (error_id_ == 406 && error_token_.size() <= at + 1) at = at + 1 - error_token_.size();
    const std::size_t line =
        1 + static_cast<std::size_t>(
                std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    const std::size_t line_start = at == 0 ? 0 : text.rfind('\n', at - 1) + 1;  // npos + 1 = 0
    const std::string where =
        "line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1);
    if (error_id_ == 406)  // out_of_range.406: number overflow
      return {file, path(true), "must be finite, got " + error_token_ + " (" + where + ")"};
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 8: <detail>".
    std::string detail = error_what_;
    if (const std::size_t colon = detail.find(": "); colon != std::string::npos)
      detail = detail.substr(colon + 2);
    return {file, "", "invalid JSON at " + where + ": " + detail};
  }

 private:
  struct Level {
    json* container;
    std::string key;  // of the value being read, when container is an object
  };

  json* insert(json v) {
    if (levels_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Level& top = levels_.back();
    if (top.container->is_array()) {
      top.container->push_back(std::move(v));
      return &top.container->back();
    }
    json& slot = (*top.container)[top.key];
    slot = std::move(v);
    return &slot;
  }
  bool put(json v) {
    insert(std::move(v));
    return true;
  }
  bool open(json v) {
    levels_.push_back({insert(std::move(v)), {}});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return true;
  }
  /// Path of the value being read; `pending`: the innermost array's next element (not yet added).
  std::string path(bool pending) const {
    std::string p;
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const Level& l = levels_[i];
      if (l.container->is_array()) {
        const std::size_t size = l.container->size();
        p = indexed(p, i + 1 == levels_.size() && pending ? size : size - 1);
      } else if (!l.key.empty()) {
        p = join(p, l.key);
      }
    }
    return p;
  }

  json root_;
  std::vector<Level> levels_;
  bool duplicate_ = false;
  std::size_t error_position_ = 0;
  std::string error_token_, error_what_;
  int error_id_ = 0;
};

json parse_document(const std::string& text, const std::string& file) {
  DocumentBuilder builder;
  if (!json::sax_parse(text, &builder)) throw builder.error(text, file);
  return std::move(builder.document());
}

/// "a.b[2].c" → {"a", "b", 2, "c"}.
using Segment = std::variant<std::string, std::size_t>;

std::vector<Segment> parse_key_path(const std::string& key, const std::string& file) {
  std::vector<Segment> segments;
  std::size_t i = 0;
  const auto bad = [&] {
    return InputError(
        file, key,
        "is not a key path (expected e.g. herding.gather_margin or safe_areas[0].radius)");
  };
  while (i < key.size()) {
    const std::size_t end = key.find_first_of(".[", i);
    const std::string name = key.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (name.empty()) throw bad();
    segments.emplace_back(name);
    i = end == std::string::npos ? key.size() : end;
    while (i < key.size() && key[i] == '[') {
      const std::size_t close = key.find(']', i);
      const std::string digits = close == std::string::npos ? "" : key.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.size() > 9 ||
          !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        throw bad();
      segments.emplace_back(static_cast<std::size_t>(std::stoul(digits)));
      i = close + 1;
    }
    if (i < key.size()) {
      if (key[i] != '.' || i + 1 == key.size()) throw bad();
      ++i;
    }
  }
  if (segments.empty()) throw bad();
  return segments;
}

}  // namespace

Scenario scenario_from_json(const nlohmann::json& doc, const std::string& file) {
  const Node root{doc, "", file};
  if (!doc.is_object()) root.fail("the document must be a JSON object, got " + describe(doc));
  check_section(root);

  Scenario s;
  s.source_path = file;
  for (const Field& f : fields()) {
    // Walk to the key; a missing section is reported as itself ("time: is missing").
    const json* value = &doc;
    std::string path;
    bool present = true;
    for (const std::string& key : split_path(f.path)) {
      path = join(path, key);
      if (!value->contains(key)) {
        if (f.need == required) throw InputError(file, path, "is missing");
        present = false;
        break;
      }
      value = &value->at(key);
    }
    if (present) f.read(s, {*value, f.path, file});
  }

  check_agents(s, doc, file);
  check_limits(s, doc, file);
  check_strings(s, file);
  check_split_plan(s, file);
  return s;
}

Scenario load_scenario_file(const std::string& path) {
  return scenario_from_text(read_input_file(path), path);
}

std::pair<Scenario, json> load_scenario_document(const std::string& path) {
  json doc = parse_document(read_input_file(path), path);
  Scenario s = scenario_from_json(doc, path);
  return {std::move(s), std::move(doc)};
}

Scenario scenario_from_text(const std::string& text, const std::string& file) {
  return scenario_from_json(parse_document(text, file), file);
}

void apply_override(nlohmann::json& doc, const std::string& assignment, const std::string& file) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    throw InputError(file, assignment,
                     "an override must be key=value (e.g. herding.assignment=milp)");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  const std::vector<Segment> segments = parse_key_path(key, file);

  // A key absent from the document may be created when it is a field or a section of the
  // scenario format (only through object keys: array elements must exist).
  std::string schema_path;  // the key path while it has no index
  bool indexed_path = false;
  json* at = &doc;
  for (const Segment& segment : segments) {
    if (const auto* index = std::get_if<std::size_t>(&segment)) {
      indexed_path = true;
      if (!at->is_array() || *index >= at->size())
        throw InputError(file, key, "unknown key (no such element in the scenario)");
      at = &(*at)[*index];
      continue;
    }
    const std::string& name = std::get<std::string>(segment);
    schema_path = join(schema_path, name);
    if (at->is_object() && at->contains(name)) {
      at = &(*at)[name];
      continue;
    }
    const bool spawn_key =
        (schema_path.starts_with("attackers.spawn.") ||
         schema_path.starts_with("defenders.spawn.")) &&
        std::find(kSpawnKeys.begin(), kSpawnKeys.end(), name) != kSpawnKeys.end();
    // Annotations may be set anywhere, as in a file.
    const bool known =
        is_annotation(name) ||
        (!indexed_path && (is_field(schema_path) || is_section(schema_path) || spawn_key));
    if (!known || !(at->is_object() || at->is_null())) {
      const std::string section =
          schema_path.substr(0, schema_path.size() - name.size() - (schema_path == name ? 0 : 1));
      const std::vector<std::string> keys =
          schema_path.ends_with("spawn." + name) ? kSpawnKeys : section_keys(section);
      throw InputError(
          file, key,
          indexed_path || keys.empty()
              ? "unknown key (not in the scenario and not a field of the scenario format)"
              : unknown_key_problem(name, keys));
    }
    at = &(*at)[name];  // creates the object or the key
  }

  json value;
  try {
    value = json::parse(text);
  } catch (const json::exception&) {
    value = text;  // a plain string: name=demo, herding.assignment=milp
  }
  *at = std::move(value);
}

}  // namespace stringnet
