// Step time of stringnet::physics::World against a bare Box2D 2.4.1 loop over the same discs
// (same shapes, masses, filters, iterations and dt, the quadratic drag applied as a force every
// step in both), at 36, 1,000 and 10,000 sparse agents (3 m grid, random bounded controls).
// Also: the cost of string barriers (ideal, rope) and of substeps. Prints a Markdown table.
//
//   physics_bench [--quick]
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
#include <random>
#include <vector>

#include "stringnet/physics/world.hpp"

using namespace stringnet;
using namespace stringnet::physics;

namespace {

constexpr double c_d = 0.2;               // C_D [1/m]
constexpr double dt = 0.01;               // [s]
constexpr double u_a = 7.2, u_d = 22.14;  // ū_a, ū_d [m/s²]
constexpr double radius = 0.5, mass = 1.0;
constexpr int frames = 16;  // control sets, each held for 100 steps

struct Scene {
  int n = 0;
  std::vector<Vec2> r;
  std::vector<bool> attacker;
  std::vector<std::vector<Vec2>> u;  // [frame][agent], ‖u‖ ≤ ū
};

Scene make_scene(int n) {
  Scene s;
  s.n = n;
  int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  cols += cols % 2;  // even: the teams alternate along rows, each column is one team
  for (int i = 0; i < n; ++i) {
    const int row = i / cols, col = i % cols;
    s.r.push_back({3.0 * col, 3.0 * row});
    s.attacker.push_back(i % 2 == 0);
  }
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> share(0.0, 1.0);
  s.u.assign(frames, std::vector<Vec2>(static_cast<std::size_t>(n)));
  for (auto& frame : s.u)
    for (int i = 0; i < n; ++i)
      frame[static_cast<std::size_t>(i)] =
          (s.attacker[static_cast<std::size_t>(i)] ? u_a : u_d) * share(rng) * heading(angle(rng));
  return s;
}

const std::vector<Vec2>& controls(const Scene& s, int step) {
  return s.u[static_cast<std::size_t>((step / 100) % frames)];
}

// CPU time of this thread [ms]: the machine is shared (2 cores, other builds running), and the
// thread's CPU time does not count the time it waits for a core.
double now_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The bare loop: what World does minus everything of ours.
double bare_ms(const Scene& s, int steps) {
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  std::vector<b2Body*> bodies;
  b2CircleShape circle;
  circle.m_radius = static_cast<float>(radius);
  for (int i = 0; i < s.n; ++i) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position.Set(static_cast<float>(s.r[static_cast<std::size_t>(i)].x),
                    static_cast<float>(s.r[static_cast<std::size_t>(i)].y));
    bd.fixedRotation = true;
    bd.allowSleep = false;
    b2Body* b = world.CreateBody(&bd);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = static_cast<float>(mass / (std::numbers::pi * radius * radius));
    fd.friction = 0.0f;
    const bool att = s.attacker[static_cast<std::size_t>(i)];
    fd.filter.categoryBits = att ? 1 : 2;
    fd.filter.maskBits = att ? 7 : 3;
    b->CreateFixture(&fd);
    bodies.push_back(b);
  }
  auto step = [&](int k) {
    const std::vector<Vec2>& u = controls(s, k);
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const b2Vec2 v = bodies[i]->GetLinearVelocity();
      const double vx = v.x, vy = v.y;
      const double speed = std::sqrt(vx * vx + vy * vy);
      bodies[i]->ApplyForceToCenter(b2Vec2(static_cast<float>(mass * (u[i].x - c_d * speed * vx)),
                                           static_cast<float>(mass * (u[i].y - c_d * speed * vy))),
                                    false);
    }
    world.Step(static_cast<float>(dt), 8, 3);
  };
  for (int k = 0; k < 50; ++k) step(k);  // warm-up: contacts, caches
  const double t0 = now_ms();
  for (int k = 50; k < 50 + steps; ++k) step(k);
  return (now_ms() - t0) / steps;
}

enum class Strings { none, ideal, rope };

// Strings join the defenders (odd columns, the grid has an even number of columns) of rows
// 2k and 2k+1: chords of 3 m (R̄_s = 4 m) with no attacker on them at the start.
std::vector<std::pair<int, int>> string_pairs(const Scene& s) {
  int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(s.n))));
  cols += cols % 2;
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i + cols < s.n; ++i)
    if ((i / cols) % 2 == 0 && !s.attacker[static_cast<std::size_t>(i)])
      pairs.push_back({i, i + cols});
  return pairs;
}

double world_ms(const Scene& s, int steps, Strings strings = Strings::none, int substeps = 1) {
  WorldDef wd;
  wd.dt = dt;
  wd.drag = c_d;
  wd.substeps = substeps;
  World w(wd);
  for (int i = 0; i < s.n; ++i) {
    DiscDef d;
    const bool att = s.attacker[static_cast<std::size_t>(i)];
    d.team = att ? Team::attacker : Team::defender;
    d.position = s.r[static_cast<std::size_t>(i)];
    d.radius = radius;
    d.mass = mass;
    d.u_max = att ? u_a : u_d;
    w.add_disc(d);
  }
  if (strings != Strings::none)
    for (const auto& [a, b] : string_pairs(s)) {
      StringDef sd;
      sd.a = a;
      sd.b = b;
      sd.max_length = 4.0;
      sd.model = strings == Strings::ideal ? BarrierModel::ideal : BarrierModel::rope;
      sd.rope_links = 8;
      w.attach_string(sd);
    }
  auto step = [&](int k) {
    const std::vector<Vec2>& u = controls(s, k);
    for (int i = 0; i < s.n; ++i) w.set_control(i, u[static_cast<std::size_t>(i)]);
    w.step();
  };
  for (int k = 0; k < 50; ++k) step(k);
  const double t0 = now_ms();
  for (int k = 50; k < 50 + steps; ++k) step(k);
  return (now_ms() - t0) / steps;
}

// The rope's largest stretch (chord/R̄_s − 1) over 5 s: a 1 kg defender pulls at full ū_d away
// from an anchor disc of `anchor_mass` (not thrusting), starting taut at R̄_s = 40 m or from
// R̄_s/2 (the rope jerks taut at ≈ v̄_d); 20 links of `link_mass`.
double rope_stretch(int substeps, double anchor_mass, double link_mass, double start) {
  WorldDef wd;
  wd.dt = dt;
  wd.drag = c_d;
  wd.substeps = substeps;
  World w(wd);
  const double r_bar = 40.0;
  DiscDef d;
  d.team = Team::defender;
  d.u_max = u_d;
  d.mass = anchor_mass;
  const int a = w.add_disc(d);
  d.mass = 1.0;
  d.position = {start * r_bar, 0.0};
  const int b = w.add_disc(d);
  StringDef sd;
  sd.a = a;
  sd.b = b;
  sd.max_length = r_bar;
  sd.model = BarrierModel::rope;
  sd.rope_link_mass = link_mass;
  const int s = w.attach_string(sd);
  double stretch = -1.0;
  for (int k = 0; k < 500; ++k) {
    w.set_control(b, {u_d, 0.0});
    w.step();
    stretch = std::max(stretch, w.string_chord(s) / r_bar - 1.0);
  }
  return stretch;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int repeats = quick ? 1 : 5;
  std::printf(
      "Box2D %s, dt = %.3f s, 8/3 iterations, C_D = %.1f; thread CPU time, min of %d runs\n\n",
      box2d_version(), dt, c_d, repeats);
  std::printf("| agents | bare Box2D [ms/step] | World [ms/step] | ratio | World RTF |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  for (const int n : {36, 1000, 10000}) {
    const Scene s = make_scene(n);
    const int steps = std::max(100, (quick ? 200000 : 1000000) / n);
    double bare = 1e30, ours = 1e30;
    for (int r = 0; r < repeats; ++r) {  // interleaved, so drifts of the machine hit both
      bare = std::min(bare, bare_ms(s, steps));
      ours = std::min(ours, world_ms(s, steps));
    }
    std::printf("| %d | %.4f | %.4f | %.3f | %.0f× |\n", n, bare, ours, ours / bare,
                dt / (ours / 1e3));
  }

  std::printf("\nBarriers and substeps (1,000 agents):\n\n");
  std::printf("| world | ms/step | vs no strings |\n|---|---:|---:|\n");
  const Scene s = make_scene(1000);
  const int steps = quick ? 200 : 1000;
  auto best = [&](Strings st, int sub) {
    double t = 1e30;
    for (int r = 0; r < repeats; ++r) t = std::min(t, world_ms(s, steps, st, sub));
    return t;
  };
  const double plain = best(Strings::none, 1);
  const int k = static_cast<int>(string_pairs(s).size());
  struct Row {
    const char* name;
    Strings st;
    int sub;
  };
  const Row rows[] = {{"no strings, 1 substep", Strings::none, 1},
                      {"ideal strings, 1 substep", Strings::ideal, 1},
                      {"rope strings (8 links), 1 substep", Strings::rope, 1},
                      {"no strings, 2 substeps", Strings::none, 2},
                      {"no strings, 4 substeps", Strings::none, 4},
                      {"rope strings (8 links), 4 substeps", Strings::rope, 4}};
  for (const Row& row : rows) {
    const double t = row.st == Strings::none && row.sub == 1 ? plain : best(row.st, row.sub);
    std::printf("| %s%s | %.4f | %.2f× |\n", row.name,
                row.st == Strings::none ? "" : (" (" + std::to_string(k) + ")").c_str(), t,
                t / plain);
  }

  std::printf("\nRope stretch (largest chord/R̄_s − 1 over 5 s, 20 links, 8/3 iterations):\n\n");
  std::printf(
      "| substeps | anchor 100:1, links 0.05 kg, taut | same, jerk | links 0.01 kg "
      "(defender:link 100:1), jerk | anchor 100:1, links 0.01 kg, jerk |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  for (const int sub : {1, 2, 3, 4, 8})
    std::printf("| %d | %.3f%% | %.3f%% | %.3f%% | %.3f%% |\n", sub,
                100 * rope_stretch(sub, 100.0, 0.05, 1.0),
                100 * rope_stretch(sub, 100.0, 0.05, 0.5), 100 * rope_stretch(sub, 1.0, 0.01, 0.5),
                100 * rope_stretch(sub, 100.0, 0.01, 0.5));
  return 0;
}
