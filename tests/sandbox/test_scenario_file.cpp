// Scenario files (docs/scenario-format.md): a valid file loads with its
// values and the model's defaults; every kind of bad input is an InputError naming the file, the
// full field path and the problem, and nothing else ever escapes the loader.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "stringnet/physics/barrier_model.hpp"
#include "stringnet/sandbox/scenario_file.hpp"

#include "sandbox_files.hpp"

using namespace stringnet;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kSource = STRINGNET_SOURCE_DIR;

/// A copy of `doc` with the value at JSON pointer `pointer` replaced.
json with(json doc, const std::string& pointer, const json& value) {
  doc[json::json_pointer(pointer)] = value;
  return doc;
}

/// A copy of `doc` without the value at `pointer`.
json without(json doc, const std::string& pointer) {
  const json::json_pointer p(pointer);
  json& parent = doc[p.parent_pointer()];
  if (parent.is_array())
    parent.erase(std::stoul(p.back()));
  else
    parent.erase(p.back());
  return doc;
}

/// "/attackers/split_plan/0/trigger" → "attackers.split_plan[0].trigger".
std::string field_path(const std::string& pointer) {
  std::string path;
  std::stringstream in(pointer.substr(1));
  for (std::string part; std::getline(in, part, '/');) {
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    path += index ? "[" + part + "]" : (path.empty() ? "" : ".") + part;
  }
  return path;
}

/// The InputError `doc` is rejected with (fails the test when it loads).
InputError rejection(const json& doc) {
  try {
    (void)scenario_from_json(doc, "case.json");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("the document was accepted: " << doc.dump());
  throw std::logic_error("unreachable");
}

void check_rejected(const json& doc, const std::string& field, const std::string& problem) {
  const InputError e = rejection(doc);
  INFO("message: " << e.what());
  CHECK(e.file() == "case.json");
  CHECK(e.field() == field);
  CHECK_THAT(e.problem(), Catch::Contains(problem));
  CHECK_THAT(std::string(e.what()), Catch::StartsWith("case.json: " + field + ": "));
}

/// `value` at `pointer` in the document is rejected with `field` and `problem`.
struct Case {
  std::string pointer;
  json value;
  std::string field, problem;
};

void check_cases(const json& doc, const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    INFO(c.pointer << " = " << c.value.dump());
    check_rejected(with(doc, c.pointer, c.value), c.field, c.problem);
  }
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(STRINGNET_BINARY_DIR) / "test-runs" / "scenario_file";
  fs::create_directories(dir);
  std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

InputError file_rejection(const std::string& path) {
  try {
    (void)load_scenario_file(path);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("the file was accepted: " << path);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("the minimal fixture loads with its values and the model's defaults", "[sandbox]") {
  const Scenario s = load_scenario_file(kMinimal);
  const Scenario defaults;
  CHECK(s.name == "minimal");
  CHECK(s.seed == 7);
  CHECK(s.source_path == kMinimal);
  CHECK(s.dt == 0.02);
  CHECK(s.t_max == 60.0);
  CHECK(s.log_every == 10);
  CHECK(s.drag == 0.2);
  CHECK(s.protected_area.center == Vec2{0, 0});
  CHECK(s.protected_area.radius == 20.0);
  REQUIRE(s.safe_areas.size() == 1);
  CHECK(s.safe_areas[0].center == Vec2{300, 300});
  CHECK(s.safe_areas[0].radius == 60.0);
  REQUIRE(s.num_attackers() == 3);
  CHECK(s.attackers.positions[2] == Vec2{4.0, 406.928});
  REQUIRE(s.attackers.velocities.size() == 3);
  CHECK(s.attackers.velocities[1] == Vec2{0, -1});
  CHECK(s.attackers.u_max == 7.2);
  CHECK(s.attackers.sensing_radius == 150.0);
  CHECK(s.attackers.pair_braking);  // on unless false (docs/method.md "Pair braking")
  REQUIRE(s.num_defenders() == 4);
  CHECK(s.defenders.positions[3] == Vec2{60, 40});
  CHECK(s.defenders.velocities.empty());
  CHECK(s.defenders.u_max == 22.14);
  CHECK(s.strings.max_length == 40.0);
  CHECK(s.strings.model == BarrierModel::ideal);
  CHECK(s.herding.assignment == "exact");
  CHECK(s.herding.dbscan_phi == 0.1);

  REQUIRE(s.attackers.split_plan.size() == 2);
  const SplitPlanEntry& first = s.attackers.split_plan[0];
  CHECK(first.trigger.kind == SplitTrigger::Kind::nearest_defender_within);
  CHECK(first.trigger.value == 80.0);
  CHECK(first.swarm == std::vector<int>{0, 1, 2});
  CHECK(first.into == std::vector<std::vector<int>>{{0}, {1, 2}});
  CHECK(s.attackers.split_plan[1].trigger.kind == SplitTrigger::Kind::time);
  CHECK(s.attackers.split_plan[1].trigger.value == 30.0);

  // Everything the file does not give keeps the model's default.
  CHECK(s.velocity_iterations == defaults.velocity_iterations);
  CHECK(s.substeps == defaults.substeps);
  CHECK(s.attackers.mass == defaults.attackers.mass);
  CHECK(s.attackers.goal_gain == defaults.attackers.goal_gain);
  CHECK(s.attackers.split_lateral_offset == defaults.attackers.split_lateral_offset);
  CHECK(s.defenders.mass == defaults.defenders.mass);
  CHECK(s.strings.attach_distance == defaults.strings.attach_distance);
  CHECK(s.strings.rope_links == defaults.strings.rope_links);
  CHECK(s.herding.gather_margin == defaults.herding.gather_margin);
  CHECK(s.herding.line_spacing == defaults.herding.line_spacing);
  CHECK(s.herding.leaf_swarms == defaults.herding.leaf_swarms);
  CHECK(s.render.fps == defaults.render.fps);
  CHECK(s.render.width == defaults.render.width);
  CHECK(s.render.view_center == defaults.render.view_center);
}

TEST_CASE("optional keys are read into the model", "[sandbox]") {
  json doc = minimal_doc();
  doc["world"]["substeps"] = 4;
  doc["attackers"]["goal_gain"] = 0.25;
  doc["attackers"]["pair_braking"] = false;
  doc["defenders"]["mass"] = 2.5;
  doc["strings"]["model"] = "rope";
  doc["strings"]["rope_links"] = 12;
  doc["strings"]["strict_attach"] = true;
  doc["herding"]["assignment"] = "hierarchical";
  doc["herding"]["gather_margin"] = 9.0;
  doc["render"] = {{"fps", 25},
                   {"view_center", {10, -20}},
                   {"view", "groups"},
                   {"width", 640},
                   {"video_speed", 4.5}};
  const Scenario s = scenario_from_json(doc, "case.json");
  CHECK(s.substeps == 4);
  CHECK(s.attackers.goal_gain == 0.25);
  CHECK_FALSE(s.attackers.pair_braking);
  CHECK(s.defenders.mass == 2.5);
  CHECK(s.strings.model == BarrierModel::rope);
  CHECK(s.strings.rope_links == 12);
  CHECK(s.strings.strict_attach);
  CHECK(s.herding.assignment == "hierarchical");
  CHECK(s.herding.gather_margin == 9.0);
  CHECK(s.render.fps == 25.0);
  CHECK(s.render.view_center == Vec2{10, -20});
  CHECK(s.render.view == ViewMode::groups);
  CHECK(s.render.video_speed == 4.5);
  CHECK(s.render.width == 640);
  CHECK(s.render.height == Scenario{}.render.height);
}

TEST_CASE("the elastic model and breaking are read into the model", "[sandbox]") {
  json doc = minimal_doc();
  const Scenario plain = scenario_from_json(doc, "case.json");
  CHECK_FALSE(plain.strings.break_tension.has_value());  // absent: strings never break
  CHECK(plain.strings.break_duration == 0.0);
  doc["strings"]["model"] = "elastic";
  doc["strings"]["stiffness"] = 80.0;
  doc["strings"]["damping_ratio"] = 0.7;
  doc["strings"]["break_tension"] = 120.0;
  doc["strings"]["break_duration"] = 0.25;
  const Scenario s = scenario_from_json(doc, "case.json");
  CHECK(s.strings.model == BarrierModel::elastic);
  CHECK(s.strings.stiffness == 80.0);
  CHECK(s.strings.damping_ratio == 0.7);
  CHECK(s.strings.break_tension == 120.0);
  CHECK(s.strings.break_duration == 0.25);
  // bad values name the field (the CLI exits 2 on an InputError)
  check_rejected(with(doc, "/strings/stiffness", 0), "strings.stiffness", "must be > 0, got 0");
  check_rejected(with(doc, "/strings/damping_ratio", -0.5), "strings.damping_ratio",
                 "must be >= 0, got -0.5");
  check_rejected(with(doc, "/strings/break_tension", -3), "strings.break_tension",
                 "must be > 0, got -3");
  check_rejected(with(doc, "/strings/break_duration", -1), "strings.break_duration",
                 "must be >= 0, got -1");
  check_rejected(with(doc, "/strings/break_tension", "strong"), "strings.break_tension",
                 "must be a number");
  json no_k = doc;
  no_k["strings"].erase("stiffness");
  check_rejected(no_k, "strings.stiffness", "required (> 0) with strings.model \"elastic\"");
}

TEST_CASE("a registered barrier model is a strings.model, its traits decide its keys",
          "[sandbox]") {
  // Loading never builds a string: a factory that makes none is enough here.
  const auto none = [](const physics::BarrierSite&) { return std::unique_ptr<physics::Barrier>{}; };
  const std::optional<BarrierModel> sprung =
      physics::register_barrier_model("sprung_test", {.spring = true}, none);
  REQUIRE(sprung);
  json doc = minimal_doc();
  doc["strings"]["model"] = "sprung_test";
  check_rejected(doc, "strings.stiffness", "required (> 0) with strings.model \"sprung_test\"");
  doc["strings"]["stiffness"] = 50.0;
  const Scenario s = scenario_from_json(doc, "case.json");
  CHECK(s.strings.model == *sprung);
  CHECK(has_spring(s.strings.model));
  CHECK_FALSE(has_collision_rod(s.strings.model));
  check_rejected(with(doc, "/strings/model", "chain"), "strings.model",
                 "unknown value \"chain\" (expected ideal | elastic | rope | sprung_test)");
}

TEST_CASE("capture.distance is read, defaults to 5 (rho_a + rho_d), and is validated",
          "[sandbox]") {
  json doc = minimal_doc();
  const Scenario plain = scenario_from_json(doc, "case.json");
  CHECK_FALSE(plain.capture.distance.has_value());
  CHECK(plain.capture_distance() == 5.0 * (plain.attackers.radius + plain.defenders.radius));
  doc["capture"] = {{"distance", 2.5}};
  CHECK(scenario_from_json(doc, "case.json").capture_distance() == 2.5);
  check_rejected(with(doc, "/capture/distance", 0), "capture.distance", "must be > 0, got 0");
  check_rejected(with(doc, "/capture/distance", "near"), "capture.distance", "must be a number");
}

TEST_CASE("the tension colouring keys are read and validated", "[sandbox]") {
  json doc = minimal_doc();
  const Scenario plain = scenario_from_json(doc, "case.json");
  CHECK(plain.render.string_color == StringColor::plain);  // default: the golden frames' look
  CHECK(plain.render.tension_max == 100.0);
  doc["render"]["string_color"] = "tension";
  doc["render"]["tension_max"] = 40.0;
  const Scenario s = scenario_from_json(doc, "case.json");
  CHECK(s.render.string_color == StringColor::tension);
  CHECK(s.render.tension_max == 40.0);
  check_rejected(with(doc, "/render/string_color", "stress"), "render.string_color",
                 "unknown value \"stress\" (expected plain | tension)");
  check_rejected(with(doc, "/render/tension_max", 0), "render.tension_max", "must be > 0, got 0");
}

TEST_CASE("every required key, removed, is an error naming it", "[sandbox]") {
  const std::vector<std::string> required = {"/name",
                                             "/seed",
                                             "/time",
                                             "/time/dt",
                                             "/time/t_max",
                                             "/time/log_every",
                                             "/world",
                                             "/world/drag",
                                             "/protected_area",
                                             "/protected_area/center",
                                             "/protected_area/radius",
                                             "/safe_areas",
                                             "/safe_areas/0/center",
                                             "/safe_areas/0/radius",
                                             "/attackers",
                                             "/attackers/radius",
                                             "/attackers/u_max",
                                             "/attackers/sensing_radius",
                                             "/attackers/positions",
                                             "/attackers/split_plan/0/trigger",
                                             "/attackers/split_plan/0/swarm",
                                             "/attackers/split_plan/0/into",
                                             "/defenders",
                                             "/defenders/radius",
                                             "/defenders/u_max",
                                             "/defenders/positions",
                                             "/strings",
                                             "/strings/max_length",
                                             "/strings/model",
                                             "/herding",
                                             "/herding/assignment",
                                             "/herding/dbscan_phi"};
  const json doc = minimal_doc();
  for (const std::string& pointer : required) {
    json broken = doc;
    const json::json_pointer p(pointer);
    broken[p.parent_pointer()].erase(p.back());
    INFO("removed " << pointer);
    check_rejected(broken, field_path(pointer), "is missing");
  }
  // Optional keys may go.
  for (const char* pointer : {"/attackers/velocities", "/attackers/split_plan"}) {
    json fine = doc;
    const json::json_pointer p(pointer);
    fine[p.parent_pointer()].erase(p.back());
    CHECK_NOTHROW(scenario_from_json(fine, "case.json"));
  }
}

TEST_CASE("wrong JSON types name the field and what was found", "[sandbox]") {
  const json doc = minimal_doc();
  const std::vector<Case> cases = {
      {"/time/dt", "0.01", "time.dt", "must be a number, got string \"0.01\""},
      {"/attackers/u_max", nullptr, "attackers.u_max", "must be a number, got null"},
      {"/world/drag", true, "world.drag", "must be a number, got boolean"},
      {"/name", 3, "name", "must be a string, got number 3"},
      {"/name", "", "name", "must not be empty"},
      {"/seed", -1, "seed", "must be an integer in 0..18446744073709551615, got -1"},
      {"/seed", 2.5, "seed", "must be an integer"},
      {"/time/log_every", 2.5, "time.log_every", "must be an integer, got 2.5"},
      {"/time", json::array(), "time", "must be an object, got array of 0"},
      {"/protected_area/center",
       {1.0},
       "protected_area.center",
       "must be [x, y] (an array of 2 numbers), got array of 1"},
      {"/protected_area/center",
       {1.0, "a"},
       "protected_area.center[1]",
       "must be a number, got string"},
      {"/safe_areas", json::object(), "safe_areas", "must be an array, got object"},
      {"/safe_areas", json::array(), "safe_areas", "must have at least one safe area"},
      {"/safe_areas/0", 5, "safe_areas[0]", "must be an object, got number 5"},
      {"/attackers/positions", json::object(), "attackers.positions",
       "must be an array, got object"},
      {"/attackers/positions/1", {1, 2, 3}, "attackers.positions[1]", "must be [x, y]"},
      {"/attackers/positions/2/0", "4", "attackers.positions[2][0]",
       "must be a number, got string"},
      {"/attackers/velocities/0", 1.0, "attackers.velocities[0]", "must be [x, y]"},
      {"/attackers/split_plan", json::object(), "attackers.split_plan", "must be an array"},
      {"/attackers/split_plan/0/swarm/1", "1", "attackers.split_plan[0].swarm[1]",
       "must be a number"},
      {"/attackers/split_plan/0/swarm/1", 1.5, "attackers.split_plan[0].swarm[1]",
       "must be an integer"},
      {"/attackers/split_plan/0/into/1", 1, "attackers.split_plan[0].into[1]", "must be an array"},
      {"/attackers/split_plan/0/trigger", 80, "attackers.split_plan[0].trigger",
       "must be an object"},
      // The built-in models first; a model another test case registered in this process
      // (sprung_test) may follow them.
      {"/strings/model", "chain", "strings.model",
       "unknown value \"chain\" (expected ideal | elastic | rope"},
      {"/strings/model", 1, "strings.model", "must be a string"},
      {"/herding/assignment", "greedy", "herding.assignment",
       "unknown value \"greedy\" (expected exact | milp | hierarchical)"},
      {"/controllers/defenders", "swarm", "controllers.defenders",
       "unknown value \"swarm\" (expected stringnet | plain | held_line)"},
      {"/controllers/attackers", "stringnet", "controllers.attackers",
       "unknown value \"stringnet\" (expected swarm | plain | pushing | adaptive)"},
      {"/render", 5, "render", "must be an object, got number 5"},
      {"/render/enabled", 1, "render.enabled", "must be true or false, got number 1"},
      {"/attackers/pair_braking", "yes", "attackers.pair_braking",
       "must be true or false, got string \"yes\""},
      {"/render/view", "wide", "render.view",
       "unknown value \"wide\" (expected follow | fixed | groups)"},
      {"/render/video_speed", 0, "render.video_speed", "must be > 0"},
      {"/strings/rope_links", 1e10, "strings.rope_links", "must be in [-2147483648, 2147483647]"},
  };
  check_cases(doc, cases);
}

TEST_CASE("numbers must be finite: NaN, Inf and 1e999 are rejected with the field", "[sandbox]") {
  const json doc = minimal_doc();
  const double inf = std::numeric_limits<double>::infinity(),
               nan = std::numeric_limits<double>::quiet_NaN();
  check_rejected(with(doc, "/time/dt", nan), "time.dt", "must be finite, got nan");
  check_rejected(with(doc, "/attackers/u_max", inf), "attackers.u_max", "must be finite, got inf");
  check_rejected(with(doc, "/defenders/positions/1/1", -inf), "defenders.positions[1][1]",
                 "must be finite");
  check_rejected(with(doc, "/herding/k0", nan), "herding.k0", "must be finite");

  // In a file: nlohmann refuses 1e999 while parsing; the loader still names the field.
  // The message points at the number: line and column (1-based) of its first character.
  const auto where = [](const std::string& text, std::size_t offset) {
    const std::size_t line_start = text.rfind('\n', offset) + 1;
    return "(line " +
           std::to_string(
               1 + std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n')) +
           ", column " + std::to_string(offset - line_start + 1) + ")";
  };
  std::string text = with(doc, "/attackers/u_max", "@HUGE@").dump(2);
  std::size_t offset = text.find("\"@HUGE@\"");
  text.replace(offset, 8, "1e999");
  InputError e = file_rejection(write_temp("huge.json", text));
  CHECK(e.field() == "attackers.u_max");
  CHECK(e.problem() == "must be finite, got 1e999 " + where(text, offset));
  text = with(doc, "/attackers/positions/1/0", "@HUGE@").dump(2);
  offset = text.find("\"@HUGE@\"");
  text.replace(offset, 8, "-1e999");
  e = file_rejection(write_temp("huge_position.json", text));
  CHECK(e.field() == "attackers.positions[1][0]");
  CHECK(e.problem() == "must be finite, got -1e999 " + where(text, offset));
}

TEST_CASE("values out of range are rejected with the bound and the value", "[sandbox]") {
  const json doc = minimal_doc();
  for (const char* pointer :
       {"/time/dt", "/time/t_max", "/time/log_every", "/world/drag", "/protected_area/radius",
        "/safe_areas/0/radius", "/attackers/radius", "/attackers/u_max",
        "/attackers/sensing_radius", "/defenders/radius", "/defenders/u_max", "/strings/max_length",
        "/attackers/mass", "/world/substeps", "/render/fps", "/strings/thickness",
        "/herding/assignment_budget_s"}) {
    INFO(pointer);
    check_rejected(with(doc, pointer, -1), field_path(pointer), "must be > 0, got -1");
    check_rejected(with(doc, pointer, 0), field_path(pointer), "must be > 0, got 0");
  }
  struct Case {
    std::string pointer;
    json value;
    std::string problem;
  };
  const std::vector<Case> cases = {
      {"/herding/dbscan_phi", -0.1, "must be >= 0, got -0.1"},
      {"/herding/line_spacing", 0, "must be in (0, 1], got 0"},
      {"/herding/line_spacing", 1.5, "must be in (0, 1], got 1.5"},
      {"/herding/alpha2", 1, "must be in (0, 1), got 1"},
      {"/herding/alpha2", 0, "must be in (0, 1), got 0"},
      {"/herding/leaf_swarms", 1, "must be >= 2, got 1"},
      {"/herding/dbscan_min_pts", 1, "must be >= 2, got 1"},
      {"/herding/herd_speed_share", 1, "must be in (0, 1), got 1"},
      {"/herding/gather_margin", -1, "must be >= 0, got -1"},
      {"/attackers/goal_gain", -0.5, "must be >= 0, got -0.5"},
      {"/attackers/position_jitter", -1, "must be >= 0"},
      {"/render/width", 721, "must be an even positive integer, got 721"},
      {"/render/height", 0, "must be > 0, got 0"},
      {"/strings/attach_distance", 41, "must be <= strings.max_length (40), got 41"},
      {"/strings/strict_attach_distance", 50, "must be <= strings.max_length (40), got 50"},
      {"/attackers/split_plan/1/trigger/time", -1, "must be >= 0, got -1"},
  };
  for (const Case& c : cases) {
    INFO(c.pointer << " = " << c.value.dump());
    check_rejected(with(doc, c.pointer, c.value), field_path(c.pointer), c.problem);
  }
  // 1e9 steps is the most a run may have.
  check_rejected(with(with(doc, "/time/t_max", 1e8), "/time/dt", 0.01), "time.t_max",
                 "t_max/dt = 10000000000 steps, more than 1e9");
  CHECK_NOTHROW(
      scenario_from_json(with(with(doc, "/time/t_max", 1e7), "/time/dt", 0.01), "case.json"));
  // Values documented as "automatic" are accepted and leave the setting unset.
  CHECK_FALSE(scenario_from_json(with(doc, "/strings/attach_distance", -1), "case.json")
                  .strings.attach_distance.has_value());
  CHECK_FALSE(scenario_from_json(with(doc, "/herding/k0", -1), "case.json").herding.k0.has_value());
  CHECK(scenario_from_json(with(doc, "/herding/k0", 2.5), "case.json").herding.k0 == 2.5);
}

TEST_CASE("team sizes, velocities and starting positions are checked", "[sandbox]") {
  const json doc = minimal_doc();
  check_rejected(with(doc, "/attackers/positions", json::array()), "attackers.positions",
                 "must give at least 1 attacker, got 0");
  check_rejected(without(doc, "/attackers/velocities/0"), "attackers.velocities",
                 "has 2 entries, but there are 3 attackers");
  json three = doc;
  three["defenders"]["positions"].erase(3);
  CHECK_NOTHROW(scenario_from_json(three, "case.json"));
  three["defenders"]["positions"].erase(2);
  check_rejected(three, "defenders.positions", "must give at least 3 defenders, got 2");
  check_rejected(with(doc, "/defenders/velocities", {{0, 0}}), "defenders.velocities",
                 "has 1 entries, but there are 4 defenders");
  // An attacker may not start inside P; a defender may.
  check_rejected(with(doc, "/attackers/positions/1", {5.0, 5.0}), "attackers.positions[1]",
                 "starts inside protected_area");
  CHECK_NOTHROW(scenario_from_json(with(doc, "/defenders/positions/0", {1.0, 1.0}), "case.json"));
}

TEST_CASE("the split plan: ids in range, into a partition of swarm, swarm a known part",
          "[sandbox]") {
  const json doc = minimal_doc();
  const std::string plan = "/attackers/split_plan";
  const std::vector<Case> cases = {
      {plan + "/1/into/0/0", 25, "attackers.split_plan[1].into[0][0]",
       "attacker id 25 out of range 0..2"},
      {plan + "/0/swarm/2", -1, "attackers.split_plan[0].swarm[2]",
       "attacker id -1 out of range 0..2"},
      {plan + "/0/swarm", {0, 1, 1}, "attackers.split_plan[0].swarm[2]", "id 1 appears twice"},
      {plan + "/0/swarm", json::array(), "attackers.split_plan[0].swarm", "must not be empty"},
      {plan + "/0/into",
       {{0, 1}, {1, 2}},
       "attackers.split_plan[0].into[1][0]",
       "is not a partition of swarm: id 1 appears twice"},
      {plan + "/0/into",
       {{0}, {1}},
       "attackers.split_plan[0].into",
       "is not a partition of swarm: id 2 missing"},
      {plan + "/1/into",
       {{1}, {2, 0}},
       "attackers.split_plan[1].into[1][1]",
       "is not a partition of swarm: id 0 is not in swarm"},
      {plan + "/0/into",
       {{0}, json::array(), {1, 2}},
       "attackers.split_plan[0].into[1]",
       "is empty"},
      {plan + "/0/into",
       {{0, 1, 2}},
       "attackers.split_plan[0].into",
       "must have at least 2 parts, got 1"},
      {plan + "/1",
       {{"trigger", {{"time", 1}}}, {"swarm", {0, 2}}, {"into", {{0}, {2}}}},
       "attackers.split_plan[1].swarm",
       "is neither the whole attacker set nor a part"},
      {plan + "/1/trigger",
       {{"time", 3}, {"nearest_defender_within", 5}},
       "attackers.split_plan[1].trigger",
       "must have exactly one of time | nearest_defender_within, got both"},
      {plan + "/1/trigger", json::object(), "attackers.split_plan[1].trigger", "got neither"},
      {plan + "/1/trigger",
       {{"_note", "no trigger"}},
       "attackers.split_plan[1].trigger",
       "got neither"},
      {plan + "/0/trigger/nearest_defender_within", -5,
       "attackers.split_plan[0].trigger.nearest_defender_within", "must be >= 0, got -5"},
  };
  check_cases(doc, cases);
  // A swarm splits once.
  json twice = doc;
  twice["attackers"]["split_plan"].push_back(doc["attackers"]["split_plan"][0]);
  check_rejected(twice, "attackers.split_plan[2].swarm",
                 "already split by attackers.split_plan[0]");
  // Entries may come in any order: the part {1, 2} is split before the entry that makes it.
  json reversed = doc;
  std::swap(reversed["attackers"]["split_plan"][0], reversed["attackers"]["split_plan"][1]);
  CHECK(scenario_from_json(reversed, "case.json").attackers.split_plan[0].swarm ==
        std::vector<int>{1, 2});
  // Entries that would refer to each other cannot both be valid: a part is smaller than its swarm.
  json mutual = doc;
  mutual["attackers"]["split_plan"] = json::parse(R"([
      {"trigger": {"time": 1}, "swarm": [1, 2], "into": [[1], [2]]},
      {"trigger": {"time": 2}, "swarm": [1], "into": [[1, 2], [0]]}])");
  check_rejected(mutual, "attackers.split_plan[1].into[0][1]", "id 2 is not in swarm");
}

TEST_CASE("unknown keys are errors; annotations are allowed anywhere", "[sandbox]") {
  const json doc = minimal_doc();
  check_rejected(with(doc, "/nmae", "x"), "nmae", "unknown key (did you mean \"name\"?)");
  check_rejected(with(doc, "/attackers/u_mx", 7), "attackers.u_mx",
                 "unknown key (did you mean \"u_max\"?)");
  check_rejected(with(doc, "/herding/zzzzzzzz", 1), "herding.zzzzzzzz",
                 "unknown key (expected one of: assignment,");
  check_rejected(with(doc, "/safe_areas/0/colour", "red"), "safe_areas[0].colour", "unknown key");
  check_rejected(with(doc, "/attackers/split_plan/0/when", 1), "attackers.split_plan[0].when",
                 "unknown key");
  check_rejected(with(doc, "/attackers/split_plan/0/trigger/at", 1),
                 "attackers.split_plan[0].trigger.at", "unknown key");
  check_rejected(with(doc, "/time/t_max_", 1), "time.t_max_", "unknown key");

  json annotated = doc;
  for (const char* pointer :
       {"/_source", "/comment", "/source", "/time/comment", "/herding/_source",
        "/safe_areas/0/source", "/attackers/split_plan/1/trigger/_why", "/render/_note",
        "/attackers/_source/u_max"})
    annotated = with(annotated, pointer, "T21 §V-A");
  annotated["strings"]["_source"] = {{"max_length", "R̄_s [T21 §V-A]"},
                                     {"nested", {1, 2, {{"x", 3}}}}};
  CHECK_NOTHROW(scenario_from_json(annotated, "case.json"));
}

TEST_CASE("spawn places a compact hexagonal block, deterministically, at the given spacing",
          "[sandbox]") {
  json doc = minimal_doc();
  doc["attackers"].erase("positions");
  doc["attackers"].erase("velocities");
  doc["attackers"].erase("split_plan");
  doc["attackers"]["spawn"] = {{"center", {10.0, 500.0}}, {"count", 7}, {"spacing", 10.0}};
  const Scenario seven = scenario_from_json(doc, "case.json");
  REQUIRE(seven.num_attackers() == 7);
  const Vec2 c{10.0, 500.0};
  CHECK(seven.attackers.positions[0] == c);
  for (int i = 1; i < 7; ++i)
    CHECK(distance(seven.attackers.positions[i], c) == Approx(10.0).epsilon(1e-12));
  CHECK(seven.attackers.positions[1].x ==
        Approx(20.0));  // first neighbour on +x, then counter-clockwise
  CHECK(seven.attackers.positions[1].y == Approx(500.0));

  for (int count : {1, 2, 19, 50, 200, 1000}) {
    doc["attackers"]["spawn"]["count"] = count;
    const Scenario a = scenario_from_json(doc, "case.json"),
                   b = scenario_from_json(doc, "case.json");
    INFO("count " << count);
    REQUIRE(a.num_attackers() == count);
    CHECK(a.attackers.positions == b.attackers.positions);  // bit for bit
    double nearest = 1e300, farthest = 0.0;
    for (int i = 0; i < count; ++i) {
      const Vec2 p = a.attackers.positions[i];
      if (i > 0)  // placed nearest to the centre first
        CHECK(distance(p, c) >= distance(a.attackers.positions[i - 1], c) - 1e-9);
      farthest = std::max(farthest, distance(p, c));
      for (int j = i + 1; j < count; ++j)
        nearest = std::min(nearest, distance(p, a.attackers.positions[j]));
    }
    if (count > 1) CHECK(nearest == Approx(10.0).epsilon(1e-12));
    // Compact: n sites of a hexagonal lattice fill a disc of area n·(√3/2)s².
    CHECK(farthest <= 10.0 * (std::sqrt(count * std::sqrt(3.0) / (2.0 * std::numbers::pi)) + 1.0));
    // The n sites nearest to the centre: every lattice site nearer than the farthest one placed is
    // placed (counted here by brute force over the lattice).
    int nearer_sites = 0, nearer_placed = 0;
    for (int ia = -40; ia <= 40; ++ia)
      for (int ib = -40; ib <= 40; ++ib)
        if (10.0 * std::hypot(ia + 0.5 * ib, std::sqrt(3.0) / 2.0 * ib) < farthest - 1e-6)
          ++nearer_sites;
    for (const Vec2 p : a.attackers.positions)
      nearer_placed += distance(p, c) < farthest - 1e-6 ? 1 : 0;
    CHECK(nearer_placed == nearer_sites);
  }

  json defenders = minimal_doc();
  defenders["defenders"].erase("positions");
  defenders["defenders"]["spawn"] = {{"center", {0.0, -100.0}}, {"count", 5}, {"spacing", 30.0}};
  CHECK(scenario_from_json(defenders, "case.json").num_defenders() == 5);
}

TEST_CASE("a bad spawn names the field", "[sandbox]") {
  json doc = minimal_doc();
  doc["defenders"].erase("positions");
  doc["defenders"]["spawn"] = {{"center", {0.0, -100.0}}, {"count", 5}, {"spacing", 30.0}};
  check_rejected(with(doc, "/defenders/spawn/count", 0), "defenders.spawn.count",
                 "must be > 0, got 0");
  check_rejected(with(doc, "/defenders/spawn/count", 2), "defenders.spawn.count",
                 "must give at least 3 defenders, got 2");
  check_rejected(with(doc, "/defenders/spawn/count", 2.5), "defenders.spawn.count",
                 "must be an integer");
  // A million spawned agents would eat the memory: the count is checked before any site is made.
  check_rejected(with(doc, "/defenders/spawn/count", 1000000), "defenders.spawn.count",
                 "must be <= 500 (the limit of defenders), got 1000000");
  check_rejected(with(doc, "/defenders/spawn/spacing", -1), "defenders.spawn.spacing",
                 "must be > 0, got -1");
  check_rejected(with(doc, "/defenders/spawn/spacing", 0), "defenders.spawn.spacing",
                 "must be > 0, got 0");
  check_rejected(with(doc, "/defenders/spawn/center", "origin"), "defenders.spawn.center",
                 "must be [x, y]");
  check_rejected(without(doc, "/defenders/spawn/center"), "defenders.spawn.center", "is missing");
  check_rejected(with(doc, "/defenders/spawn/radius", 3), "defenders.spawn.radius", "unknown key");
  check_rejected(with(doc, "/defenders/spawn", 5), "defenders.spawn", "must be an object");
  check_rejected(with(doc, "/defenders/positions", {{0, 0}, {1, 1}, {2, 2}}), "defenders.spawn",
                 "cannot be given together with defenders.positions");
  check_rejected(with(doc, "/defenders/velocities", {{0, 0}}), "defenders.velocities",
                 "has 1 entries, but there are 5");
  // A spawned attacker inside P is named by its id.
  json attackers = minimal_doc();
  attackers["attackers"].erase("positions");
  attackers["attackers"].erase("velocities");
  attackers["attackers"]["spawn"] = {{"center", {0.0, 22.0}}, {"count", 7}, {"spacing", 4.0}};
  check_rejected(attackers, "attackers.spawn",
                 "attacker 5 at (-2, 18.5358983848622) starts inside protected_area");
}

TEST_CASE("JSON syntax errors give line and column; unreadable files say so", "[sandbox]") {
  InputError e =
      file_rejection(write_temp("syntax.json", "{\n  \"name\": \"x\",\n  \"seed\" 1\n}\n"));
  CHECK(e.field().empty());
  CHECK_THAT(e.problem(), Catch::StartsWith("invalid JSON at line 3, column 10: "));
  CHECK_THAT(std::string(e.what()), Catch::Contains("syntax.json: invalid JSON at line 3"));

  e = file_rejection(write_temp("truncated.json", "{\n  \"name\": \"x\",\n"));
  CHECK_THAT(e.problem(), Catch::StartsWith("invalid JSON at line 3, column 1: "));
  e = file_rejection(write_temp("empty.json", ""));
  CHECK_THAT(e.problem(), Catch::StartsWith("invalid JSON at line 1, column 1: "));
  e = file_rejection(write_temp("trailing.json", slurp(kMinimal) + "\n}"));
  CHECK_THAT(e.problem(), Catch::StartsWith("invalid JSON at line "));
  e = file_rejection(write_temp("array.json", "[1, 2]"));
  CHECK_THAT(e.problem(), Catch::StartsWith("the document must be a JSON object, got array of 2"));

  // A repeated key would silently replace the first value: it is an error.
  e = file_rejection(write_temp("duplicate.json", "{\"attackers\": {\"u_max\": 1, \"u_max\": 2}}"));
  CHECK(e.field() == "attackers.u_max");
  CHECK(e.problem() == "appears twice in the same object");

  e = file_rejection("/no/such/dir/scenario.json");
  CHECK(e.file() == "/no/such/dir/scenario.json");
  CHECK(e.problem() == "cannot open file (no such file)");
  CHECK(std::string(e.what()) == "/no/such/dir/scenario.json: cannot open file (no such file)");
  e = file_rejection(kSource + "/tests/sandbox/fixtures");
  CHECK(e.problem() == "cannot open file (it is a directory)");
}

TEST_CASE("apply_override sets values by key path and rejects unknown keys", "[sandbox]") {
  json doc = minimal_doc();
  apply_override(doc, "herding.assignment=milp", "case.json");
  apply_override(doc, "attackers.u_max=8", "case.json");
  apply_override(doc, "herding.gather_margin=10.5", "case.json");  // absent, but a field: created
  apply_override(doc, "render.fps=25", "case.json");               // absent section: created
  apply_override(doc, "safe_areas[0].radius=99", "case.json");
  apply_override(doc, "attackers.positions[1]=[9, 400]", "case.json");
  apply_override(doc, "name=my run", "case.json");  // not JSON: a plain string
  apply_override(doc, "seed=42", "case.json");
  apply_override(doc, "strings.strict_attach=true", "case.json");
  const Scenario s = scenario_from_json(doc, "case.json");
  CHECK(s.herding.assignment == "milp");
  CHECK(s.attackers.u_max == 8.0);
  CHECK(s.herding.gather_margin == 10.5);
  CHECK(s.render.fps == 25.0);
  CHECK(s.safe_areas[0].radius == 99.0);
  CHECK(s.attackers.positions[1] == Vec2{9, 400});
  CHECK(s.name == "my run");
  CHECK(s.seed == 42);
  CHECK(s.strings.strict_attach);

  // The value is validated with the document.
  json bad = minimal_doc();
  apply_override(bad, "time.dt=fast", "case.json");
  check_rejected(bad, "time.dt", "must be a number, got string \"fast\"");

  const auto rejected = [&](const std::string& assignment, const std::string& field) {
    json d = minimal_doc();
    try {
      apply_override(d, assignment, "case.json");
      FAIL("accepted " << assignment);
    } catch (const InputError& e) {
      CHECK(e.file() == "case.json");
      CHECK(e.field() == field);
    }
  };
  rejected("herding.gather_marginn=1", "herding.gather_marginn");
  rejected("hearding.assignment=milp", "hearding.assignment");
  rejected("safe_areas[5].radius=1", "safe_areas[5].radius");
  rejected("safe_areas[0].colour=1", "safe_areas[0].colour");
  rejected("seed.x=1", "seed.x");
  rejected("render..fps=1", "render..fps");
  rejected("safe_areas[x].radius=1", "safe_areas[x].radius");
  rejected("=1", "");
  rejected("herding.assignment", "herding.assignment");

  // As in a file: the nearest key is suggested, annotations are allowed anywhere.
  const auto problem = [&](const std::string& assignment) {
    json d = minimal_doc();
    try {
      apply_override(d, assignment, "case.json");
    } catch (const InputError& e) {
      return e.problem();
    }
    return std::string("accepted");
  };
  CHECK(problem("herding.gather_marginn=1") == "unknown key (did you mean \"gather_margin\"?)");
  CHECK(problem("hearding.assignment=milp") == "unknown key (did you mean \"herding\"?)");
  CHECK(problem("attackers.spawn.cnt=3") == "unknown key (did you mean \"count\"?)");
  json annotated = minimal_doc();
  apply_override(annotated, "_note=a sweep of the drag", "case.json");
  apply_override(annotated, "attackers._source=ours", "case.json");
  CHECK(annotated["_note"] == "a sweep of the drag");
  CHECK(annotated["attackers"]["_source"] == "ours");
  CHECK_NOTHROW(scenario_from_json(annotated, "case.json"));
}

TEST_CASE("seeds are exact 64-bit integers", "[sandbox]") {
  const json doc = minimal_doc();
  // 2^53 + 1 is not a double: it must not pass through one.
  CHECK(scenario_from_json(with(doc, "/seed", 9007199254740993ULL), "case.json").seed ==
        9007199254740993ULL);
  CHECK(
      scenario_from_json(with(doc, "/seed", std::int64_t{9223372036854775807}), "case.json").seed ==
      9223372036854775807ULL);
  CHECK(scenario_from_json(with(doc, "/seed", 18446744073709551615ULL), "case.json").seed ==
        18446744073709551615ULL);
  check_rejected(with(doc, "/seed", -1), "seed", "must be an integer in 0..18446744073709551615");
  check_rejected(with(doc, "/seed", 1e19), "seed", "written without exponent");
  check_rejected(with(doc, "/seed", 2.5), "seed", "must be an integer");
  check_rejected(with(doc, "/seed", "7"), "seed", "got string");
  json text = json::parse(R"({"seed": 18446744073709551616})");  // beyond: a float in JSON
  check_rejected(with(doc, "/seed", text["seed"]), "seed", "written without exponent");
}

TEST_CASE("limits: what validation accepts, the physics can represent", "[sandbox]") {
  const json doc = minimal_doc();
  const std::vector<Case> cases = {
      // Every number within ±1e12.
      {"/herding/k0", 1e200, "herding.k0", "must be within ±1e12, got 1e+200"},
      // Ranges of the physical parameters (float, Box2D tuning).
      {"/world/drag", 1e300, "world.drag", "must be within ±1e12"},
      {"/world/drag", 1e4, "world.drag", "must be in [1e-06, 1000] (C_D, float range), got 10000"},
      {"/attackers/mass", 1e9, "attackers.mass", "must be in [1e-06, 1000000]"},
      {"/defenders/radius", 1000, "defenders.radius", "must be in [0.05, 50]"},
      {"/attackers/radius", 0.001, "attackers.radius", "must be in [0.05, 50]"},
      {"/strings/thickness", 1e-4, "strings.thickness", "must be in [0.01, 50]"},
      {"/strings/rope_links", 100000, "strings.rope_links", "must be in [1, 1000]"},
      {"/world/velocity_iterations", 1000000, "world.velocity_iterations", "must be in [1, 1000]"},
      {"/world/substeps", 10000, "world.substeps", "must be in [1, 100]"},
      {"/defenders/u_max", 1e7, "defenders.u_max", "must be in [0, 1000000]"},
      // Positions inside the world bound |x|, |y| <= 32768 m.
      {"/attackers/positions/1/0", 40000.0, "attackers.positions[1]",
       "reaches beyond the world bound |x|, |y| <= 32768 m"},
      {"/defenders/positions/0/1", -1e6, "defenders.positions[0]",
       "reaches beyond the world bound"},
      {"/protected_area/center/0", 1e5, "protected_area.center[0]",
       "must be in [-32768, 32768] (the world bound"},
      {"/safe_areas/0/center/1", -5e4, "safe_areas[0].center[1]", "the world bound"},
      {"/safe_areas/0/radius", 1e5, "safe_areas[0].radius", "must be in [0, 65536]"},
      // A step longer than the run.
      {"/time/dt", 100.0, "time.dt", "must be <= time.t_max (60), got 100"},
      // Frames.
      {"/render/width", 10000, "render.width", "must be in [2, 8192]"},
      {"/render/fps", 1e5, "render.fps", "must be in [0, 1000]"},
  };
  check_cases(doc, cases);
  check_rejected(with(with(doc, "/render/width", 8192), "/render/height", 8192),
                 "render.width/render.height", "more than the limit 33177600 (8K UHD)");
  // Jitter counts: a position inside the bound whose jitter reaches out.
  check_rejected(
      with(with(doc, "/attackers/positions/0", {32760.0, 0.0}), "/attackers/position_jitter", 10.0),
      "attackers.positions[0]", "with position_jitter 10 reaches beyond the world bound");
  CHECK_NOTHROW(scenario_from_json(with(doc, "/attackers/positions/0", {32760.0, 400.0}), "c"));
}

TEST_CASE("limits: the step against speeds, radii and drag", "[sandbox]") {
  const json doc = minimal_doc();  // dt 0.02 s, C_D 0.2, ū_d 22.14: v̄_d = 10.52 m/s, ρ 0.5 m
  // v_max h <= b2_maxTranslation (2 m): an initial speed of 150 m/s moves 3 m per 0.02 s step.
  check_rejected(with(doc, "/attackers/velocities/0", {150.0, 0.0}), "time.dt",
                 "moves the fastest agent (v_max = 150 m/s, an attacker's initial speed) 3 m, "
                 "more than Box2D's b2_maxTranslation");
  // 2 v_max h <= ρ_min: 20 m/s closes 0.8 m per step, more than the radius 0.5 m...
  check_rejected(with(doc, "/attackers/velocities/0", {0.0, -20.0}), "time.dt",
                 "lets two discs close by 2 v_max h = 0.8 m");
  // ... and with 2 substeps it closes 0.4 m: accepted.
  CHECK_NOTHROW(scenario_from_json(
      with(with(doc, "/attackers/velocities/0", {0.0, -20.0}), "/world/substeps", 2), "c"));
  // Large v̄ = √(ū/C_D): ū_d = 1e4 at C_D = 0.2 gives v̄_d = 223.6 m/s.
  check_rejected(with(doc, "/defenders/u_max", 1e4), "time.dt",
                 "v_max = 223.606797749979 m/s, the defenders' v̄ = √(ū_d/C_D)");
  // 2 C_D v_max h <= 1: C_D = 500 with ū = 1e6 (v̄ = 44.7 m/s) at h = 1e-4 s: 4.47.
  const json stiff = with(with(with(with(with(doc, "/world/drag", 500.0), "/defenders/u_max", 1e6),
                                    "/attackers/u_max", 1e6),
                               "/time/dt", 1e-3),
                          "/world/substeps", 10);
  check_rejected(stiff, "time.dt", "integrates the drag with 2 C_D v_max h = 4.47");
  // The fixture and the shipped scenarios are well inside the bounds.
  CHECK_NOTHROW(scenario_from_json(doc, "c"));
}

TEST_CASE("limits: agent counts", "[sandbox]") {
  json many = minimal_doc();
  many["attackers"]["positions"] = json::array();
  for (int i = 0; i < 10001; ++i) many["attackers"]["positions"].push_back({i * 2.0, 1000.0});
  many["attackers"].erase("velocities");
  many["attackers"].erase("split_plan");
  check_rejected(many, "attackers.positions", "has 10001 attackers, more than the limit 10000");
  json spawned = minimal_doc();
  spawned["attackers"].erase("positions");
  spawned["attackers"].erase("velocities");
  spawned["attackers"].erase("split_plan");
  spawned["attackers"]["spawn"] = {{"center", {0.0, 1000.0}}, {"count", 10000}, {"spacing", 3.0}};
  CHECK(scenario_from_json(spawned, "c").num_attackers() == 10000);
  spawned["attackers"]["spawn"]["count"] = 10001;
  check_rejected(spawned, "attackers.spawn.count",
                 "must be <= 10000 (the limit of attackers), got 10001");
  json ropes = minimal_doc();
  ropes["defenders"].erase("positions");
  ropes["defenders"]["spawn"] = {{"center", {0.0, -500.0}}, {"count", 500}, {"spacing", 3.0}};
  ropes["strings"]["model"] = "rope";
  ropes["strings"]["rope_links"] = 1000;
  CHECK(scenario_from_json(ropes, "c").num_defenders() == 500);
  ropes["defenders"]["spawn"]["count"] = 501;
  check_rejected(ropes, "defenders.spawn.count",
                 "must be <= 500 (the limit of defenders), got 501");
}

TEST_CASE("no input crashes the loader: every value replaced by every kind of bad value",
          "[sandbox]") {
  const json doc = minimal_doc();
  std::vector<std::string> pointers;
  const std::function<void(const json&, const std::string&)> walk = [&](const json& v,
                                                                        const std::string& at) {
    if (!at.empty()) pointers.push_back(at);
    if (v.is_object())
      for (const auto& [k, child] : v.items()) walk(child, std::string(at).append("/").append(k));
    if (v.is_array())
      for (std::size_t i = 0; i < v.size(); ++i) walk(v[i], at + "/" + std::to_string(i));
  };
  walk(doc, "");
  const std::vector<json> bad = {"x",
                                 nullptr,
                                 json::array(),
                                 json::object(),
                                 -1,
                                 0,
                                 2.5,
                                 1e308,
                                 std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::quiet_NaN(),
                                 true,
                                 4294967296.0,
                                 -2147483649.0,
                                 {1, 2},
                                 {{1, 2}}};
  int rejected = 0, accepted = 0;
  for (const std::string& pointer : pointers) {
    for (const json& value : bad) {
      try {
        (void)scenario_from_json(with(doc, pointer, value), "case.json");
        ++accepted;
      } catch (const InputError&) {
        ++rejected;
      }
    }
    try {
      (void)scenario_from_json(without(doc, pointer), "case.json");
    } catch (const InputError&) {
    }
  }
  CHECK(rejected > 10 * static_cast<int>(pointers.size()));
  CHECK(accepted > 0);
}

namespace {

/// The fields of the model structs, read from scenario.hpp: (struct, field).
std::vector<std::pair<std::string, std::string>> model_fields() {
  std::vector<std::pair<std::string, std::string>> fields;
  std::istringstream in(slurp(kSource + "/sandbox/model/stringnet/model/scenario.hpp"));
  const std::regex open(R"(^struct (\w+) \{)"),
      member(R"(^\s+[\w:]+(<.*>)?\s+(\w+)\s*(=[^;]*)?;\s*$)");
  std::string current;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, open)) current = m[1];
    if (line.rfind("};", 0) == 0) current.clear();
    const std::string code = line.substr(0, line.find("//"));
    if (!current.empty() && code.find('(') == std::string::npos &&
        std::regex_match(code, m, member))
      fields.emplace_back(current, m[2]);
  }
  return fields;
}

}  // namespace

TEST_CASE("every field of the scenario model is a key of the format and is documented",
          "[sandbox]") {
  const std::map<std::string, std::string> sections = {
      {"AttackerParams", "attackers"},
      {"DefenderParams", "defenders"},
      {"StringParams", "strings"},
      {"HerdingParams", "herding"},
      {"RenderParams", "render"},
      {"ControllerNames", "controllers"},
      {"CaptureParams", "capture"},
      {"DiscArea", "protected_area"},
      {"SplitPlanEntry", "attackers.split_plan[0]"}};
  const std::map<std::string, std::string> scenario_keys = {
      {"name", "name"},
      {"seed", "seed"},
      {"dt", "time.dt"},
      {"t_max", "time.t_max"},
      {"log_every", "time.log_every"},
      {"stop_on_breach", "time.stop_on_breach"},
      {"drag", "world.drag"},
      {"velocity_iterations", "world.velocity_iterations"},
      {"position_iterations", "world.position_iterations"},
      {"substeps", "world.substeps"},
      {"protected_area", "protected_area"},
      {"safe_areas", "safe_areas"},
      {"attackers", "attackers"},
      {"defenders", "defenders"},
      {"strings", "strings"},
      {"herding", "herding"},
      {"capture", "capture"},
      {"render", "render"},
      {"controllers", "controllers"}};
  const std::string docs = slurp(kSource + "/docs/scenario-format.md");
  const auto fields = model_fields();
  REQUIRE(fields.size() > 80);
  for (const auto& [type, field] : fields) {
    INFO(type << "::" << field);
    std::string key;
    if (type == "Scenario") {
      if (field == "source_path") continue;  // set by the loader, not a key
      const auto it = scenario_keys.find(field);
      if (it == scenario_keys.end())
        FAIL("new Scenario field: give it a key in scenario_file.cpp and here");
      key = it->second;
    } else if (type == "SplitTrigger") {
      continue;  // kind and value are written as {time: t} | {nearest_defender_within: d}
    } else {
      const auto it = sections.find(type);
      if (it == sections.end()) FAIL("new struct in scenario.hpp: map it to a section here");
      key = it->second + "." + field;
    }
    json doc = minimal_doc();
    CHECK_NOTHROW(apply_override(doc, key + "=0", "case.json"));  // a key of the format
    const std::string documented = std::regex_replace(key, std::regex(R"(\[0\])"), "[]");
    CHECK_THAT(docs, Catch::Contains("`" + documented + "`"));
  }
}

TEST_CASE("the complete example of docs/scenario-format.md is valid", "[sandbox]") {
  const std::string docs = slurp(kSource + "/docs/scenario-format.md");
  const std::size_t heading = docs.find("## Complete example");
  REQUIRE(heading != std::string::npos);
  const std::size_t begin = docs.find("```json\n", heading);
  REQUIRE(begin != std::string::npos);
  const std::size_t end = docs.find("\n```", begin + 8);
  REQUIRE(end != std::string::npos);
  const std::string text = docs.substr(begin + 8, end - begin - 8);
  const Scenario s = scenario_from_json(json::parse(text), "docs/scenario-format.md");
  CHECK(s.num_attackers() == 12);
  CHECK(s.num_defenders() == 6);
  CHECK(s.attackers.split_plan.size() == 2);
}
