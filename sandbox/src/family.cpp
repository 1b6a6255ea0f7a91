// Scenario families: load, validate, draw one member (docs/scenario-format.md "Scenario
// families").
#include "stringnet/sandbox/family.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

#include "stringnet/controllers/solver_registry.hpp"
#include "stringnet/model/random.hpp"
#include "stringnet/physics/barrier_model.hpp"
#include "stringnet/sandbox/input_file.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

namespace stringnet {
namespace {

using nlohmann::json;

constexpr int kMaxSplits = 4;
constexpr int kMaxSafeAreas = 4;
constexpr int kMaxTeam = 100000;
constexpr int kPlacementAttempts = 200;  // redraws of one position before it is taken anyway
constexpr double kSwarmGap = 50.0;       // clearance between the packs of two swarms [m]
constexpr double kMetre = 1e-3;          // drawn coordinates are rounded to this [m]

/// A value of the family document with its path, for messages.
struct Field {
  const json* value;  // nullptr: absent
  std::string path;
  const std::string& file;

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file, path, problem);
  }
  Field child(const std::string& key) const {
    const json* v = value && value->is_object() && value->contains(key) ? &value->at(key) : nullptr;
    return {v, path.empty() ? key : path + "." + key, file};
  }
  bool present() const { return value != nullptr; }
  const json& need() const {
    if (!value) fail("is missing");
    return *value;
  }
  /// An object with no key but `allowed` (keys starting with '_' are notes).
  void keys(const std::vector<std::string>& allowed) const {
    if (!need().is_object()) fail("must be an object, got " + std::string(value->type_name()));
    for (const auto& [key, v] : value->items()) {
      if (key.starts_with('_') || std::find(allowed.begin(), allowed.end(), key) != allowed.end())
        continue;
      std::string list;
      for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
      child(key).fail("unknown key (expected one of: " + list + ")");
    }
  }
  double number() const {
    if (!need().is_number()) fail("must be a number, got " + std::string(value->type_name()));
    const double v = value->get<double>();
    if (!std::isfinite(v)) fail("must be finite");
    return v;
  }
};

RealRange real_range(const Field& f, double min, double max) {
  const json& v = f.need();
  if (!v.is_array() || v.size() != 2)
    f.fail("must be a range [lo, hi], got " +
           (v.is_array() ? "an array of " + std::to_string(v.size()) : std::string(v.type_name())));
  const Field lo{&v[0], f.path + "[0]", f.file}, hi{&v[1], f.path + "[1]", f.file};
  RealRange r{lo.number(), hi.number()};
  if (r.lo > r.hi) f.fail("lo must not exceed hi");
  if (r.lo < min || r.hi > max) {
    std::ostringstream m;
    m << "must lie within [" << min << ", " << max << "]";
    f.fail(m.str());
  }
  return r;
}

IntRange int_range(const Field& f, int min, int max) {
  const RealRange r = real_range(f, min, max);
  if (r.lo != std::floor(r.lo) || r.hi != std::floor(r.hi)) f.fail("must be integers");
  return {static_cast<int>(r.lo), static_cast<int>(r.hi)};
}

double positive(const Field& f) {
  const double v = f.number();
  if (v <= 0) f.fail("must be > 0");
  return v;
}

std::vector<std::string> choices(const Field& f, const std::vector<std::string>& allowed) {
  const json& v = f.need();
  if (!v.is_array() || v.empty()) f.fail("must be a non-empty array of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Field e{&v[i], f.path + "[" + std::to_string(i) + "]", f.file};
    if (!v[i].is_string() ||
        std::find(allowed.begin(), allowed.end(), v[i].get<std::string>()) == allowed.end()) {
      std::string list;
      for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
      e.fail("must be one of: " + list);
    }
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

// ------------------------------------------------------------------------------------- drawing

double draw(std::mt19937_64& g, RealRange r) { return r.lo + (r.hi - r.lo) * uniform01(g); }

int draw(std::mt19937_64& g, IntRange r) {
  const int n = r.hi - r.lo + 1;
  return r.lo + std::min(n - 1, static_cast<int>(uniform01(g) * n));
}

template <class T>
const T& pick(std::mt19937_64& g, const std::vector<T>& v) {
  return v[static_cast<std::size_t>(draw(g, IntRange{0, static_cast<int>(v.size()) - 1}))];
}

double rounded(double x) { return std::round(x / kMetre) / (1.0 / kMetre); }

json point(Vec2 p) { return json::array({rounded(p.x), rounded(p.y)}); }

Vec2 at_bearing(Vec2 center, double distance, double bearing_deg) {
  const double th = bearing_deg * std::numbers::pi / 180.0;
  return center + distance * Vec2{std::cos(th), std::sin(th)};
}

/// The first n points of a hexagonal lattice of the given spacing around `center`, ring by ring
/// (integer axial coordinates, so the order is exact).
std::vector<Vec2> hex_pack(Vec2 center, int n, double spacing) {
  struct Cell {
    int ring, q, r;
  };
  std::vector<Cell> cells;
  for (int k = 0; static_cast<int>(cells.size()) < n; ++k) {
    cells.clear();
    for (int q = -k; q <= k; ++q)
      for (int r = -k; r <= k; ++r) {
        const int ring = std::max({std::abs(q), std::abs(r), std::abs(q + r)});
        if (ring <= k) cells.push_back({ring, q, r});
      }
  }
  std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    return std::tie(a.ring, a.q, a.r) < std::tie(b.ring, b.q, b.r);
  });
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    out.push_back(center +
                  spacing * Vec2{cells[i].q + 0.5 * cells[i].r, 0.5 * std::sqrt(3.0) * cells[i].r});
  return out;
}

/// Radius of the pack of n attackers [m].
double pack_radius(int n, double spacing) { return spacing * (std::sqrt(n / 3.0) + 1.0); }

}  // namespace

Family family_from_json(const json& doc, const std::string& file) {
  const Field root{&doc, "", file};
  root.keys(
      {"name", "scenario", "attackers", "defenders", "splits", "safe_areas", "strings", "herding"});
  Family f;
  f.source_path = file;
  const Field name = root.child("name");
  if (!name.need().is_string() || name.value->get<std::string>().empty())
    name.fail("must be a non-empty string");
  f.name = name.value->get<std::string>();
  const Field base = root.child("scenario");
  if (!base.need().is_object()) base.fail("must be an object (scenario keys)");
  f.base = *base.value;

  const Field a = root.child("attackers");
  a.keys({"count", "distance", "bearing_deg", "spacing", "swarms", "swarm_bearing_spread_deg"});
  f.attackers = int_range(a.child("count"), 1, kMaxTeam);
  f.attacker_distance = real_range(a.child("distance"), 0, 1e7);
  f.attacker_bearing = real_range(a.child("bearing_deg"), -360, 720);
  if (a.child("spacing").present()) f.attacker_spacing = positive(a.child("spacing"));
  if (a.child("swarms").present()) f.swarms = int_range(a.child("swarms"), 1, 16);
  if (f.swarms.hi > f.attackers.lo)
    a.child("swarms").fail("more swarms than attackers (attackers.count lo " +
                           std::to_string(f.attackers.lo) + ")");
  if (a.child("swarm_bearing_spread_deg").present())
    f.swarm_bearing_spread = real_range(a.child("swarm_bearing_spread_deg"), -360, 360);

  const Field d = root.child("defenders");
  d.keys({"ratio", "distance", "min_separation"});
  if (d.child("ratio").present()) {
    f.defenders_equal = false;
    f.defender_ratio = real_range(d.child("ratio"), 0.01, 100);
  }
  f.defender_distance = real_range(d.child("distance"), 0, 1e7);
  if (d.child("min_separation").present())
    f.defender_min_separation = positive(d.child("min_separation"));

  const Field s = root.child("splits");
  if (s.present()) {
    s.keys({"count", "time_share", "time", "nearest_defender_within", "parts", "part_size"});
    f.splits = int_range(s.child("count"), 0, kMaxSplits);
    const Field share = s.child("time_share");
    if (share.present()) {
      f.time_trigger_share = share.number();
      if (f.time_trigger_share < 0 || f.time_trigger_share > 1) share.fail("must be in [0, 1]");
    }
    if (f.time_trigger_share > 0) f.split_time = real_range(s.child("time"), 0, 1e7);
    if (f.time_trigger_share < 1)
      f.split_distance = real_range(s.child("nearest_defender_within"), 0, 1e7);
    if (s.child("parts").present()) f.parts = int_range(s.child("parts"), 2, 8);
    f.part_size = int_range(s.child("part_size"), 1, kMaxTeam);
  }

  const Field sa = root.child("safe_areas");
  sa.keys({"count", "distance", "bearing_deg", "radius"});
  f.safe_areas = int_range(sa.child("count"), 1, kMaxSafeAreas);
  f.safe_distance = real_range(sa.child("distance"), 0, 1e7);
  f.safe_bearing = real_range(sa.child("bearing_deg"), -360, 720);
  f.safe_radius = real_range(sa.child("radius"), 1e-3, 1e7);

  const Field st = root.child("strings");
  st.keys({"max_length", "model"});
  f.string_length = real_range(st.child("max_length"), 1e-3, 1e6);
  // Every model and solver a scenario accepts, by the barrier-model and solver registries.
  if (st.child("model").present())
    f.barrier_models = choices(st.child("model"), physics::barrier_model_names());

  const Field h = root.child("herding");
  if (h.present()) {
    h.keys({"assignment"});
    if (h.child("assignment").present())
      f.solvers = choices(h.child("assignment"), assignment_solver_names());
  }

  // The base keys are validated in a member (the smallest seed): their errors name the family's
  // "scenario" section. It is validated once more with each other listed barrier model (a
  // model's own keys, e.g. strings.stiffness of "elastic", come from the base).
  const json member = generate_scenario(f, 0);
  const auto validate = [&](const json& m, const std::string& which) {
    try {
      scenario_from_json(m, file);
    } catch (const InputError& e) {
      throw InputError(file, "scenario." + e.field(),
                       e.problem() + " (in the member of seed 0" + which + ")");
    }
  };
  validate(member, "");
  for (const std::string& model : f.barrier_models) {
    if (member["strings"]["model"] == model) continue;
    json other = member;
    other["strings"]["model"] = model;
    validate(other, " with strings.model \"" + model + "\"");
  }
  return f;
}

Family load_family_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, "", "cannot open file (it is a directory)");
  return family_from_json(read_json_file(path), path);
}

namespace {

/// The attackers at t = 0: swarms of sizes as even as possible, each a hexagonal pack.
struct DrawnAttackers {
  std::vector<Vec2> positions;
  std::vector<std::vector<int>> swarms;  // attacker ids per swarm
};

DrawnAttackers draw_attackers(const Family& f, Vec2 P, std::mt19937_64& ga) {
  DrawnAttackers out;
  const int na = draw(ga, f.attackers);
  const int k_swarms = std::min(na, draw(ga, f.swarms));
  const double bearing0 = draw(ga, f.attacker_bearing);
  std::vector<Vec2> centres;
  for (int k = 0; k < k_swarms; ++k) {
    const int n = na / k_swarms + (k < na % k_swarms ? 1 : 0);
    const double rk = pack_radius(n, f.attacker_spacing);
    Vec2 c;
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const double bearing = bearing0 + (k == 0 ? 0.0 : draw(ga, f.swarm_bearing_spread));
      c = at_bearing(P, draw(ga, f.attacker_distance), bearing);
      bool clear = true;
      for (std::size_t j = 0; j < centres.size(); ++j)
        clear = clear &&
                distance(c, centres[j]) >
                    rk + pack_radius(static_cast<int>(out.swarms[j].size()), f.attacker_spacing) +
                        kSwarmGap;
      if (clear) break;
    }
    centres.push_back(c);
    out.swarms.emplace_back();
    for (Vec2 p : hex_pack(c, n, f.attacker_spacing)) {
      out.swarms.back().push_back(static_cast<int>(out.positions.size()));
      out.positions.push_back(p);
    }
  }
  return out;
}

/// The defenders: uniform in the annulus around P, redrawn when closer than min_separation.
std::vector<Vec2> draw_defenders(const Family& f, Vec2 P, int na, std::mt19937_64& gd) {
  const double ratio = f.defenders_equal ? 1.0 : draw(gd, f.defender_ratio);
  const int nd = std::max(3, static_cast<int>(std::lround(ratio * na)));
  std::vector<Vec2> defenders;
  const double r2lo = f.defender_distance.lo * f.defender_distance.lo,
               r2hi = f.defender_distance.hi * f.defender_distance.hi;
  for (int j = 0; j < nd; ++j) {
    Vec2 p;
    for (int attempt = 0; attempt < kPlacementAttempts; ++attempt) {
      const double rho = std::sqrt(r2lo + (r2hi - r2lo) * uniform01(gd));
      p = at_bearing(P, rho, 360.0 * uniform01(gd));
      bool clear = true;
      for (Vec2 q : defenders) clear = clear && distance(p, q) >= f.defender_min_separation;
      if (clear) break;
    }
    defenders.push_back(p);
  }
  return defenders;
}

/// One split entry's parts: `swarm` sliced along a random direction (coherent slices, the
/// attackers furthest along it first), each part sorted by id.
std::vector<std::vector<int>> draw_parts(const Family& f, const std::vector<int>& swarm,
                                         const std::vector<Vec2>& positions, std::mt19937_64& gs) {
  const double th = 2.0 * std::numbers::pi * uniform01(gs);
  const Vec2 dir{std::cos(th), std::sin(th)};
  std::vector<int> order = swarm;
  std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
    return dot(positions[static_cast<std::size_t>(i)], dir) >
           dot(positions[static_cast<std::size_t>(j)], dir);
  });
  const int n_parts = draw(gs, f.parts);
  std::vector<std::vector<int>> into;
  std::size_t used = 0;
  for (int p = 0; p + 1 < n_parts; ++p) {
    const std::size_t left = order.size() - used;
    if (left < 2) break;
    const std::size_t size =
        std::min<std::size_t>(static_cast<std::size_t>(draw(gs, f.part_size)), left - 1);
    into.emplace_back(order.begin() + static_cast<std::ptrdiff_t>(used),
                      order.begin() + static_cast<std::ptrdiff_t>(used + size));
    used += size;
  }
  into.emplace_back(order.begin() + static_cast<std::ptrdiff_t>(used), order.end());
  for (auto& part : into) std::sort(part.begin(), part.end());
  return into;
}

/// The split plan: the swarms at t = 0 first, then entries on random current parts.
json draw_split_plan(const Family& f, const DrawnAttackers& a, std::mt19937_64& gs) {
  const int na = static_cast<int>(a.positions.size());
  json plan = json::array();
  std::vector<std::vector<int>> parts = a.swarms;
  std::vector<int> all_ids(static_cast<std::size_t>(na));
  for (int i = 0; i < na; ++i) all_ids[static_cast<std::size_t>(i)] = i;
  if (a.swarms.size() > 1)
    plan.push_back({{"trigger", {{"time", 0.0}}}, {"swarm", all_ids}, {"into", a.swarms}});
  else
    parts = {all_ids};
  const int n_splits = draw(gs, f.splits);
  for (int e = 0; e < n_splits; ++e) {
    std::vector<std::size_t> eligible;
    for (std::size_t k = 0; k < parts.size(); ++k)
      if (parts[k].size() >= 2) eligible.push_back(k);
    if (eligible.empty()) break;
    const std::size_t k = pick(gs, eligible);
    const std::vector<int> swarm = parts[k];
    std::vector<std::vector<int>> into = draw_parts(f, swarm, a.positions, gs);
    const bool by_time = uniform01(gs) < f.time_trigger_share;
    json trigger = by_time ? json{{"time", rounded(draw(gs, f.split_time))}}
                           : json{{"nearest_defender_within", rounded(draw(gs, f.split_distance))}};
    plan.push_back({{"trigger", trigger}, {"swarm", swarm}, {"into", into}});
    parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(k));
    for (auto& part : into) parts.push_back(std::move(part));
  }
  return plan;
}

json draw_safe_areas(const Family& f, Vec2 P, std::mt19937_64& gz) {
  const int n_safe = draw(gz, f.safe_areas);
  json areas = json::array();
  for (int m = 0; m < n_safe; ++m) {
    const Vec2 c = at_bearing(P, draw(gz, f.safe_distance), draw(gz, f.safe_bearing));
    areas.push_back({{"center", point(c)}, {"radius", rounded(draw(gz, f.safe_radius))}});
  }
  return areas;
}

json points_json(const std::vector<Vec2>& points) {
  json out = json::array();
  for (Vec2 p : points) out.push_back(point(p));
  return out;
}

}  // namespace

json generate_scenario(const Family& f, std::uint64_t seed) {
  // One stream per drawn quantity, so that a change to one distribution leaves the others' draws.
  const std::string prefix = "family/" + f.name + "/";
  auto stream = [&](const char* what) { return random_stream(seed, prefix + what); };
  json doc = f.base;
  doc["name"] = f.name + "_" + std::to_string(seed);
  doc["seed"] = seed;
  const Vec2 P{doc["protected_area"]["center"][0].get<double>(),
               doc["protected_area"]["center"][1].get<double>()};
  std::mt19937_64 ga = stream("attackers");
  const DrawnAttackers attackers = draw_attackers(f, P, ga);
  doc["attackers"]["positions"] = points_json(attackers.positions);
  std::mt19937_64 gd = stream("defenders");
  const int na = static_cast<int>(attackers.positions.size());
  doc["defenders"]["positions"] = points_json(draw_defenders(f, P, na, gd));
  std::mt19937_64 gs = stream("splits");
  doc["attackers"]["split_plan"] = draw_split_plan(f, attackers, gs);
  std::mt19937_64 gz = stream("safe_areas");
  doc["safe_areas"] = draw_safe_areas(f, P, gz);
  std::mt19937_64 gt = stream("strings");
  doc["strings"]["max_length"] = rounded(draw(gt, f.string_length));
  doc["strings"]["model"] = pick(gt, f.barrier_models);
  std::mt19937_64 gh = stream("herding");
  doc["herding"]["assignment"] = pick(gh, f.solvers);
  return doc;
}

}  // namespace stringnet
