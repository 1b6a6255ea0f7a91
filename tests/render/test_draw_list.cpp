// The draw list of known states, the camera, trails and tessellation: no OpenGL involved.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "insets.hpp"
#include "mesh.hpp"
#include "scenes.hpp"
#include "stringnet/render/frame_sink.hpp"
#include "stringnet/render/scene.hpp"

using namespace stringnet;
using namespace stringnet::render;

namespace {

template <class T>
std::vector<const T*> with_color(const DrawList& dl, Rgba c) {
  std::vector<const T*> out;
  for (const T* p : dl.template all<T>()) {
    if constexpr (std::is_same_v<T, Disc> || std::is_same_v<T, Polygon>) {
      if (p->fill == c) out.push_back(p);
    } else {
      if (p->color == c) out.push_back(p);
    }
  }
  return out;
}

int z_of(const DrawList& dl, const void* shape) {
  for (const Primitive& p : dl.items)
    if (std::visit([&](const auto& s) { return static_cast<const void*>(&s) == shape; }, p.shape))
      return p.z;
  return -1;
}

bool has_text(const DrawList& dl, const std::string& s) {
  for (const Text* t : dl.all<Text>())
    if (t->text == s) return true;
  return false;
}

}  // namespace

TEST_CASE("draw list of an open line facing a swarm has the paper's primitives",
          "[render][draw_list]") {
  const scenes::Scene sc = scenes::open_line();
  const Style style = paper_style();
  const Camera cam = Camera::fixed(1280, 720, {0.0, 200.0}, 800.0);
  const Trails trails = scenes::trails_of(sc);
  const DrawList dl = build_draw_list(sc.scenario, sc.snapshot, style, cam, trails);
  const double s = ui_scale(720);
  REQUIRE(s == 1.0);

  CHECK(dl.background == style.background);
  CHECK(dl.view.center == Vec2{0.0, 200.0});

  // Agents: 10 blue defenders and 10 red attackers, world-space discs at the snapshot positions.
  const auto defenders = with_color<Disc>(dl, style.defender);
  const auto attackers = with_color<Disc>(dl, style.attacker);
  // + one legend symbol each (pixel space)
  REQUIRE(defenders.size() == 11);
  REQUIRE(attackers.size() == 11);
  int world_defenders = 0;
  for (const Disc* d : defenders) {
    if (d->space != Space::world) continue;
    ++world_defenders;
    CHECK(d->radius == sc.scenario.defenders.radius);
    CHECK(d->min_radius_px == style.agent_min_radius_px);
    CHECK(d->outline == style.defender_outline);
    const bool found = std::any_of(
        sc.snapshot.agents.begin(), sc.snapshot.agents.end(),
        [&](const AgentSnapshot& a) { return a.team == Team::defender && a.r == d->center; });
    CHECK(found);
  }
  CHECK(world_defenders == 10);

  // Areas: P periwinkle with a dark outline, two light-green safe areas, labelled.
  const auto p = with_color<Disc>(dl, style.protected_fill);
  REQUIRE(p.size() == 1);
  CHECK(p[0]->center == sc.scenario.protected_area.center);
  CHECK(p[0]->radius == sc.scenario.protected_area.radius);
  CHECK(p[0]->outline == style.protected_outline);
  CHECK(p[0]->outline_px > 0.0);
  CHECK(with_color<Disc>(dl, style.safe_fill).size() == 2);
  CHECK(has_text(dl, "P"));
  CHECK(has_text(dl, "S1"));
  CHECK(has_text(dl, "S2"));

  // Strings: 9 links, each a wide blue solid stroke with a thinner white dashed stroke on top.
  std::vector<const Segment*> bodies, dashes;
  for (const Segment* g : dl.all<Segment>()) {
    if (g->space != Space::world) continue;
    if (g->color == style.string_body) bodies.push_back(g);
    if (g->color == style.string_dash) dashes.push_back(g);
  }
  REQUIRE(bodies.size() == 9);
  REQUIRE(dashes.size() == 9);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    CHECK_FALSE(bodies[i]->dash.dashed());
    CHECK(dashes[i]->dash.dashed());
    CHECK(bodies[i]->width_px > dashes[i]->width_px);
    CHECK(dashes[i]->a == bodies[i]->a);
    CHECK(z_of(dl, dashes[i]) > z_of(dl, bodies[i]));
  }

  // The swarm's red dashed circle encloses its attackers.
  std::vector<const Circle*> swarm;
  for (const Circle* c : dl.all<Circle>())
    if (c->space == Space::world) swarm.push_back(c);
  REQUIRE(swarm.size() == 1);
  CHECK(swarm[0]->color == style.swarm_circle);
  CHECK(swarm[0]->dash.dashed());
  CHECK(swarm[0]->center == sc.snapshot.swarms[0].center);
  CHECK(swarm[0]->radius > sc.snapshot.swarms[0].radius);
  CHECK(has_text(dl, "A1"));

  // Trails: fading segments under the agents, older ones fainter.
  std::vector<const Segment*> trail;
  for (const Segment* g : dl.all<Segment>())
    if (g->space == Space::world && g->color.r == style.trail_attacker.r &&
        g->color.g == style.trail_attacker.g && g->color.a < 255)
      trail.push_back(g);
  // 10 attackers × 24 samples one second apart (the last sample is the current position).
  REQUIRE(trail.size() == std::size_t{10} * 24);
  for (std::size_t i = 1; i < 24; ++i) CHECK(trail[i]->color.a >= trail[i - 1]->color.a);
  CHECK(trail[0]->color.a < trail[23]->color.a);
  CHECK(trail[23]->b == sc.snapshot.agents[0].r);

  // Overlay: time, group phase, scale bar and legend.
  CHECK(has_text(dl, "t = 74.5 s"));
  CHECK(has_text(dl, "D1 (10)  seeking"));
  CHECK(has_text(dl, "defender"));
  CHECK(has_text(dl, "attacker"));
  CHECK(has_text(dl, "string"));
  CHECK(has_text(dl, "swarm"));
  CHECK(has_text(dl, "100 m"));  // 0.2 × 800 m = 160 m -> 100 m

  // Z-order: areas < trails < swarm circles < strings < agents < overlay.
  CHECK(z_of(dl, p[0]) < z_of(dl, trail[0]));
  CHECK(z_of(dl, trail[0]) < z_of(dl, swarm[0]));
  CHECK(z_of(dl, swarm[0]) < z_of(dl, bodies[0]));
  CHECK(z_of(dl, bodies[0]) < z_of(dl, attackers[0]));
  for (const Text* t : dl.all<Text>())
    if (t->text == "defender") CHECK(z_of(dl, t) > z_of(dl, attackers[0]));
}

TEST_CASE("closed nets, two groups and the phase text", "[render][draw_list]") {
  const scenes::Scene sc = scenes::two_groups();
  const Camera cam = Camera::fixed(640, 360, {0.0, 200.0}, 900.0);
  const DrawList dl = build_draw_list(sc.scenario, sc.snapshot, paper_style(), cam, Trails());
  // 5 strings of the closed pentagon + 6 of the open line of 7.
  int bodies = 0;
  for (const Segment* g : dl.all<Segment>())
    if (g->space == Space::world && g->color == paper_style().string_body) ++bodies;
  CHECK(bodies == 11);
  CHECK(has_text(dl, "D1 (5)  herding"));
  CHECK(has_text(dl, "D2 (7)  seeking"));
  CHECK(has_text(dl, "A1"));
  CHECK(has_text(dl, "A2"));
  // The phase chips use T21 Fig. 7's colours.
  CHECK(with_color<Polygon>(dl, paper_style().phase_color(Phase::herding)).size() == 1);
  CHECK(with_color<Polygon>(dl, paper_style().phase_color(Phase::seeking)).size() == 1);
}

TEST_CASE("strings coloured by tension, with a colour bar", "[render][draw_list]") {
  scenes::Scene sc = scenes::open_line();  // 9 strings
  const Style style = paper_style();
  const Camera cam = Camera::fixed(1280, 720, {0.0, 200.0}, 800.0);
  // Tensions 0, 25, 50, ... 200 N against a bar topped at 100 N: blue, mixed, amber, ..., red.
  for (std::size_t k = 0; k < sc.snapshot.strings.size(); ++k)
    sc.snapshot.string_loads.push_back({30.0, 25.0 * static_cast<double>(k)});
  auto bodies = [&](const DrawList& dl) {
    std::vector<Rgba> out;  // the world-space solid strokes, in draw order
    for (const Segment* g : dl.all<Segment>())
      if (g->space == Space::world && g->dash.on_px == 0.0) out.push_back(g->color);
    return out;
  };
  SECTION("by default the strings keep the paper's blue and there is no bar") {
    const DrawList dl = build_draw_list(sc.scenario, sc.snapshot, style, cam, Trails());
    const auto b = bodies(dl);
    CHECK(b == std::vector<Rgba>(9, style.string_body));
    CHECK_FALSE(has_text(dl, "tension"));
  }
  SECTION("render.string_color tension") {
    sc.scenario.render.string_color = StringColor::tension;
    sc.scenario.render.tension_max = 100.0;
    const DrawList dl = build_draw_list(sc.scenario, sc.snapshot, style, cam, Trails());
    const auto b = bodies(dl);
    REQUIRE(b.size() == 9);
    CHECK(b[0] == style.tension_colors[0]);  // 0 N
    CHECK(b[2] == style.tension_colors[1]);  // 50 N: half the bar
    CHECK(b[4] == style.tension_colors[2]);  // 100 N
    CHECK(b[8] == style.tension_colors[2]);  // 200 N: clamped at the top
    CHECK(b[1] == mixed(style.tension_colors[0], style.tension_colors[1], 0.5));
    CHECK(has_text(dl, "tension"));
    CHECK(has_text(dl, "100 N"));
    CHECK(has_text(dl, "0 N"));
    // 24 bands from blue at the bottom to red at the top.
    std::vector<const Polygon*> bands;
    for (const Polygon* p : dl.all<Polygon>())
      if (p->points.size() == 4 && p->fill.a == 255 &&
          (p->fill == style.tension_color(0.5 / 24) || p->fill == style.tension_color(23.5 / 24)))
        bands.push_back(p);
    REQUIRE(bands.size() == 2);
    CHECK(bands[0]->points[0].y > bands[1]->points[0].y);  // low tension below
  }
  SECTION("a snapshot without loads (e.g. a custom loop) draws plain strings") {
    sc.scenario.render.string_color = StringColor::tension;
    sc.snapshot.string_loads.clear();
    const DrawList dl = build_draw_list(sc.scenario, sc.snapshot, style, cam, Trails());
    CHECK(bodies(dl) == std::vector<Rgba>(9, style.string_body));
  }
}

TEST_CASE("style switches remove the overlay", "[render][draw_list]") {
  const scenes::Scene sc = scenes::closed_herding();
  Style style = paper_style();
  style.hud = style.legend = style.scale_bar = style.trails = style.swarm_labels = false;
  style.group_labels = style.insets = false;
  const DrawList dl = build_draw_list(sc.scenario, sc.snapshot, style,
                                      Camera::fixed(320, 180, {}, 1000.0), Trails());
  for (const Primitive& p : dl.items) CHECK(p.z < layer::overlay);
  // Texts left: the area labels only.
  CHECK(dl.all<Text>().size() == 3);
}

TEST_CASE("nice lengths for the scale bar", "[render][draw_list]") {
  CHECK(nice_length(128.0) == Approx(100.0));
  CHECK(nice_length(250.0) == Approx(200.0));
  CHECK(nice_length(999.0) == Approx(500.0));
  CHECK(nice_length(5.0) == Approx(5.0));
  CHECK(nice_length(0.3) == Approx(0.2));
  CHECK(format_length(200.0) == "200 m");
  CHECK(format_length(2000.0) == "2 km");
  CHECK(format_length(500.0) == "500 m");
}

TEST_CASE("the following camera frames agents and P at the frame's aspect", "[render][camera]") {
  const scenes::Scene sc = scenes::open_line();
  Camera cam(1280, 720);
  cam.update(sc.scenario, sc.snapshot);
  const View& v = cam.view();
  CHECK(v.width_px == 1280);
  CHECK(v.height_m() == Approx(v.width_m * 720.0 / 1280.0));
  for (const AgentSnapshot& a : sc.snapshot.agents) {
    const Vec2 p = v.to_pixel(a.r);
    CHECK(p.x > 0.0);
    CHECK(p.x < 1280.0);
    CHECK(p.y > 0.0);
    CHECK(p.y < 720.0);
  }
  const Vec2 pc =
      v.to_pixel(sc.scenario.protected_area.center + Vec2{0.0, -sc.scenario.protected_area.radius});
  CHECK(pc.y < 720.0);
  // The framed box (agents + P) with the margin fills the frame in its tighter direction.
  const Box box = framing_box(sc.scenario, sc.snapshot);
  const double need_w =
      std::max(box.size().x, box.size().y * 1280.0 / 720.0) * (1.0 + 2.0 * cam.params().margin);
  CHECK(v.width_m == Approx(need_w));
}

TEST_CASE("herding groups pull their closest safe area into the frame", "[render][camera]") {
  scenes::Scene sc = scenes::closed_herding();
  const Box b = framing_box(sc.scenario, sc.snapshot);
  const DiscArea& s1 = sc.scenario.safe_areas[0];
  CHECK(b.hi.x >= s1.center.x + s1.radius);
  CHECK(b.hi.y >= s1.center.y + s1.radius);
  const DiscArea& s2 = sc.scenario.safe_areas[1];
  CHECK(b.lo.x > s2.center.x);  // the other one is not needed
  sc.snapshot.groups[0].phase = Phase::enclosing;
  CHECK(framing_box(sc.scenario, sc.snapshot).hi.y < s1.center.y + s1.radius);
}

TEST_CASE("the camera smooths exponentially and never loses an agent", "[render][camera]") {
  scenes::Scene sc = scenes::closing_net();
  CameraParams params;
  params.smoothing_time_s = 2.0;
  Camera cam(640, 360, params);
  cam.update(sc.scenario, sc.snapshot);
  const Vec2 c0 = cam.view().center;

  // Move everything 30 m right over 1 s: the centre follows by 1 − e^(−1/2) of the way to the
  // new target (the box stays inside the smoothed view, so no jump).
  Snapshot next = sc.snapshot;
  next.t += 1.0;
  for (AgentSnapshot& a : next.agents) a.r.x += 30.0;
  Camera probe(640, 360, params);
  probe.update(sc.scenario, next);
  const Vec2 target = probe.view().center;
  cam.update(sc.scenario, next);
  const double k = 1.0 - std::exp(-0.5);
  CHECK(cam.view().center.x == Approx(c0.x + (target.x - c0.x) * k));

  // A far jump: the view grows at once to keep every agent in the frame.
  Snapshot far = next;
  far.t += 0.1;
  far.agents[0].r = {3000.0, 2000.0};
  cam.update(sc.scenario, far);
  for (const AgentSnapshot& a : far.agents) {
    const Vec2 p = cam.view().to_pixel(a.r);
    CHECK(p.x >= 0.0);
    CHECK(p.x <= 640.0);
    CHECK(p.y >= 0.0);
    CHECK(p.y <= 360.0);
  }
}

TEST_CASE("a safe area that becomes relevant enters the frame smoothly", "[render][camera]") {
  scenes::Scene sc = scenes::closed_herding();
  sc.snapshot.groups[0].phase = Phase::enclosing;  // S1 not framed yet
  Camera cam(640, 360);
  cam.update(sc.scenario, sc.snapshot);
  const double w0 = cam.view().width_m;
  Snapshot next = sc.snapshot;
  next.t += 0.25;
  next.groups[0].phase = Phase::herding;  // now S1 is the herding goal
  Camera probe(640, 360);
  probe.update(sc.scenario, next);
  const double target = probe.view().width_m;
  REQUIRE(target > 1.2 * w0);
  cam.update(sc.scenario, next);
  // log-width moves by k = 1 − e^(−0.25/τ) of the way: no jump to the target.
  const double k = 1.0 - std::exp(-0.25 / cam.params().smoothing_time_s);
  CHECK(cam.view().width_m == Approx(w0 * std::pow(target / w0, k)));
  CHECK(cam.view().width_m < 0.5 * (w0 + target));
}

TEST_CASE("the fixed camera comes from the scenario's render parameters", "[render][camera]") {
  RenderParams rp;
  rp.view = ViewMode::fixed;
  rp.view_center = {10.0, 20.0};
  rp.view_width = 3400.0;
  Camera cam = Camera::from_render_params(rp, 1280, 720);
  CHECK(cam.is_fixed());
  const scenes::Scene sc = scenes::open_line();
  cam.update(sc.scenario, sc.snapshot);
  CHECK(cam.view().center == Vec2{10.0, 20.0});
  CHECK(cam.view().width_m == 3400.0);
  CHECK(cam.view().to_pixel({10.0, 20.0}) == Vec2{640.0, 360.0});
  CHECK(cam.view().to_world({640.0, 0.0}).y == Approx(20.0 + 0.5 * 3400.0 * 720.0 / 1280.0));
  rp.view = ViewMode::follow;
  CHECK_FALSE(Camera::from_render_params(rp, 1280, 720).is_fixed());
}

TEST_CASE("agents keep a minimum size on screen at any zoom", "[render][mesh]") {
  const scenes::Scene sc = scenes::open_line();
  const Camera cam = Camera::fixed(1280, 720, {0.0, 0.0}, 100000.0);  // 0.5 m is 0.006 px here
  Style style = paper_style();
  style.hud = style.legend = style.scale_bar = style.trails = style.swarm_labels = false;
  DrawList dl = build_draw_list(sc.scenario, sc.snapshot, style, cam, Trails());
  DrawList only;
  only.view = dl.view;
  const Disc* d = with_color<Disc>(dl, style.defender).front();
  Disc plain = *d;
  plain.outline_px = 0.0;
  only.add(0, plain);
  Mesh mesh;
  tessellate(only, nullptr, mesh);
  const Vec2 c = only.view.to_pixel(d->center);
  double rmin = 1e9;
  for (const Vertex& v : mesh.vertices) {
    const double r = std::hypot(v.x - c.x, v.y - c.y);
    if (r > 1e-3) rmin = std::min(rmin, r);
  }
  CHECK(rmin == Approx(style.agent_min_radius_px).margin(1e-3));
}

TEST_CASE("tessellation: circle accuracy, dashes, z-order", "[render][mesh]") {
  for (double r : {1.0, 3.0, 10.0, 100.0, 1000.0}) {
    const int n = circle_segments(r);
    CHECK(n % 4 == 0);
    CHECK(r * (1.0 - std::cos(std::numbers::pi / n)) <= 0.1 + 1e-12);
  }
  DrawList dl;
  dl.view = View{{0.0, 0.0}, 100.0, 100, 100, {}};
  Segment s;
  s.space = Space::pixel;
  s.a = {10.0, 50.0};
  s.b = {90.0, 50.0};  // 80 px
  s.width_px = 2.0;
  s.dash = {6.0, 4.0};  // floor((80 + 4) / 10) = 8 dashes
  dl.add(5, s);
  Polygon sq;
  sq.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  sq.fill = rgb(0x00FF00);
  dl.add(1, sq);  // drawn first despite being added last
  Mesh mesh;
  tessellate(dl, nullptr, mesh);
  REQUIRE(mesh.triangles() == 2 + 8 * 2);
  CHECK(mesh.vertices[0].rgba[1] == 255);
  // Dashes centred: the first starts at 10 + (80 − 76)/2 = 12 px.
  float xmin = 1e9f, xmax = -1e9f;
  for (std::size_t i = 6; i < mesh.vertices.size(); ++i) {
    xmin = std::min(xmin, mesh.vertices[i].x);
    xmax = std::max(xmax, mesh.vertices[i].x);
  }
  CHECK(xmin == Approx(12.0f));
  CHECK(xmax == Approx(88.0f));
}

TEST_CASE("trails keep the last N samples at a minimum interval", "[render][trails]") {
  Trails trails(3, 1.0);
  Snapshot s;
  AgentSnapshot a;
  a.id = 2;
  a.team = Team::defender;
  s.agents.push_back(a);
  for (int i = 0; i < 10; ++i) {
    s.t = 0.5 * i;
    s.agents[0].r = {static_cast<double>(i), 0.0};
    trails.push(s);
  }
  // Samples at t = 0, 1, 2, 3, 4 (every other push); the last 3 kept.
  const auto& tr = trails.trail(Team::defender, 2);
  REQUIRE(tr.size() == 3);
  CHECK(tr[0].x == 4.0);
  CHECK(tr[2].x == 8.0);
  CHECK(trails.trail(Team::attacker, 2).empty());
  CHECK(trails.trail(Team::defender, 7).empty());
  s.t = 0.0;  // a rewind clears
  trails.push(s);
  CHECK(trails.trail(Team::defender, 2).size() == 1);
}

TEST_CASE("the frame's phase folder is the earliest phase still running", "[render][frames]") {
  Snapshot s;
  CHECK(frame_phase(s) == Phase::gathering);
  CHECK(std::string(frame_folder(s)) == "0-run");  // no StringNet groups: a custom controller
  GroupSnapshot g;
  g.phase = Phase::herding;
  s.groups.push_back(g);
  g.phase = Phase::enclosing;
  s.groups.push_back(g);
  CHECK(frame_phase(s) == Phase::enclosing);
  CHECK(std::string(frame_folder(s)) == "3-enclosing");
  s.groups[1].phase = Phase::done;
  CHECK(frame_phase(s) == Phase::herding);
  s.groups[0].phase = Phase::done;
  CHECK(frame_phase(s) == Phase::done);
  CHECK(std::string(frame_folder(s)) == "4-herding");
}

TEST_CASE("frame sizes must be even", "[render][frames]") {
  CHECK_NOTHROW(check_frame_size(1280, 720));
  CHECK_NOTHROW(check_frame_size(320, 180));
  CHECK_THROWS_WITH(check_frame_size(321, 180), Catch::Contains("must be even"));
  CHECK_THROWS_AS(check_frame_size(320, 181), std::invalid_argument);
  CHECK_THROWS_AS(check_frame_size(0, 180), std::invalid_argument);
}

TEST_CASE("the touched rectangles cover every triangle and nothing far from one",
          "[render][mesh]") {
  const scenes::Scene sc = scenes::paper_run();
  Camera cam(1280, 720);
  cam.update(sc.scenario, sc.snapshot);
  Style style = paper_style();
  style.hud = style.legend = style.scale_bar = false;
  const DrawList dl = build_draw_list(sc.scenario, sc.snapshot, style, cam, scenes::trails_of(sc));
  Mesh mesh;
  tessellate(dl, nullptr, mesh);
  const std::vector<PixelRect> rects = touched_rects(mesh, 1280, 720, 32, 24);
  REQUIRE_FALSE(rects.empty());
  CHECK(rects.size() <= 24);
  long area = 0;
  for (const PixelRect& r : rects) {
    CHECK(r.x0 >= 0);
    CHECK(r.y0 >= 0);
    CHECK(r.x1 <= 1280);
    CHECK(r.y1 <= 720);
    area += r.area();
  }
  CHECK(area < 1280L * 720L / 4);  // three small nets, P, S1, S2 in a wide view
  // Every vertex on screen, and its 1-pixel neighbourhood, lies in a rectangle.
  long misses = 0;
  for (const Vertex& v : mesh.vertices) {
    if (v.x < 0 || v.y < 0 || v.x >= 1280 || v.y >= 720) continue;
    for (double dx : {-1.0, 1.0})
      for (double dy : {-1.0, 1.0}) {
        const double x = std::clamp(v.x + dx, 0.0, 1279.0), y = std::clamp(v.y + dy, 0.0, 719.0);
        const bool inside = std::any_of(rects.begin(), rects.end(), [&](const PixelRect& r) {
          return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
        });
        misses += !inside;
      }
  }
  CHECK(misses == 0);
  // Rectangles do not overlap (each pixel is resolved once).
  int overlaps = 0;
  for (std::size_t i = 0; i < rects.size(); ++i)
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      const PixelRect &a = rects[i], &b = rects[j];
      overlaps += !(a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0);
    }
  CHECK(overlaps == 0);
  // No triangles: nothing to resolve; a frame-filling mesh: one rectangle; too many: whole frame.
  CHECK(touched_rects(Mesh{}, 1280, 720).empty());
  DrawList big;
  big.view = View{{0.0, 0.0}, 10.0, 1280, 720, {}};
  Disc d;
  d.radius = 1000.0;
  big.add(0, d);
  tessellate(big, nullptr, mesh);
  const auto one = touched_rects(mesh, 1280, 720);
  REQUIRE(one.size() == 1);
  CHECK(one[0].area() == 1280L * 720L);
  DrawList dots;
  dots.view = View{{0.0, 0.0}, 1280.0, 1280, 720, {}};
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 6; ++j) {
      Disc p;
      p.space = Space::pixel;
      p.center = {64.0 + 128.0 * i, 60.0 + 120.0 * j};
      p.radius = 2.0;
      dots.add(0, p);
    }
  tessellate(dots, nullptr, mesh);
  const auto full = touched_rects(mesh, 1280, 720, 32, 24);  // 60 separate tiles > 24
  REQUIRE(full.size() <= 24);
  long covered = 0;
  for (const PixelRect& r : full) covered += r.area();
  CHECK(covered >= 60L * 32 * 32);
}

namespace {

/// The primitives drawn into inset k.
std::vector<const Primitive*> in_inset(const DrawList& dl, int k) {
  std::vector<const Primitive*> out;
  for (const Primitive& p : dl.items)
    if (p.inset == k) out.push_back(&p);
  return out;
}

int discs_in_inset(const DrawList& dl, int k, Rgba fill) {
  int n = 0;
  for (const Primitive* p : in_inset(dl, k))
    if (const auto* d = std::get_if<Disc>(&p->shape); d && d->fill == fill) ++n;
  return n;
}

}  // namespace

TEST_CASE("a net under 40 px across gets an inset, a bigger one does not", "[render][insets]") {
  const scenes::Scene sc = scenes::closed_herding();  // a closed hexagon around 5 attackers
  const Style style = paper_style();
  const Box net = net_box(sc.scenario, sc.snapshot, sc.snapshot.groups[0], style);
  const double across = std::max(net.size().x, net.size().y);
  // The box holds the defenders' discs and the swarm's dashed circle.
  for (const AgentSnapshot& a : sc.snapshot.agents) {
    if (a.team != Team::defender) continue;
    CHECK(a.r.x - sc.scenario.defenders.radius >= net.lo.x - 1e-9);
    CHECK(a.r.y + sc.scenario.defenders.radius <= net.hi.y + 1e-9);
  }
  const SwarmSnapshot& sw = sc.snapshot.swarms[0];
  CHECK(net.hi.x >= sw.center.x + swarm_circle_radius(sc.scenario, sw, style) - 1e-9);

  // 1280×720 (ui scale 1): the net at 41 px has no inset, at 39 px it has one.
  auto frame = [&](double net_px) {
    const Camera cam = Camera::fixed(1280, 720, {0.0, 0.0}, across * 1280.0 / net_px);
    return build_draw_list(sc.scenario, sc.snapshot, style, cam, scenes::trails_of(sc));
  };
  const DrawList big = frame(41.0);
  CHECK(big.insets.empty());
  CHECK(in_inset(big, 0).empty());
  CHECK(has_text(big, "D1"));  // the group's label on the map
  CHECK_FALSE(has_text(big, "D1 herding \u00b7 A1 (5)"));

  const DrawList small = frame(39.0);
  REQUIRE(small.insets.size() == 1);
  CHECK(has_text(small, "D1"));
  CHECK(has_text(small, "D1 herding \u00b7 A1 (5)"));  // group, phase, swarm and its size
  const View& iv = small.insets[0];
  // The inset's picture: centred on the net, showing it with the margin, square, in the top band
  // right of the HUD, zoomed in by far.
  CHECK(iv.center.x == Approx(net.center().x));
  CHECK(iv.center.y == Approx(net.center().y));
  CHECK(iv.width_m == Approx(across * (1.0 + 2.0 * style.inset_margin)));
  CHECK(iv.width_px == iv.height_px);
  CHECK(iv.origin.y + iv.height_px <= CameraParams{}.inset_band * 720.0);
  CHECK(iv.width_px / iv.width_m > 3.0 / small.view.meters_per_pixel());
  // The whole scene is drawn into it (6 defenders, 5 attackers, 6 strings), clipped to it.
  CHECK(discs_in_inset(small, 0, style.defender) == 6);
  CHECK(discs_in_inset(small, 0, style.attacker) == 5);
  int strings = 0;
  for (const Primitive* p : in_inset(small, 0))
    if (const auto* g = std::get_if<Segment>(&p->shape); g && g->color == style.string_body)
      ++strings;
  CHECK(strings == 6);
  Mesh mesh;
  tessellate(small, nullptr, mesh);
  CHECK(mesh.triangles() > 0);

  // 320×180 (ui scale 0.6: 24 px, pictures of 35 px): a net of 23 px would be enlarged only
  // 35 / (1.3 · 23) = 1.2 times, less than inset_min_zoom, so it gets none; one of 10 px does.
  auto tiny = [&](double net_px) {
    const Camera cam = Camera::fixed(320, 180, {0.0, 0.0}, across * 320.0 / net_px);
    return build_draw_list(sc.scenario, sc.snapshot, style, cam, Trails());
  };
  CHECK(tiny(23.0).insets.empty());
  const DrawList at10 = tiny(10.0);  // kept: its insets are read below
  REQUIRE(at10.insets.size() == 1);
  const View& t10 = at10.insets[0];
  CHECK(t10.width_px / t10.width_m >= style.inset_min_zoom * 10.0 / across);

  Style off = style;
  off.insets = false;
  CHECK(build_draw_list(sc.scenario, sc.snapshot, off,
                        Camera::fixed(1280, 720, {0.0, 0.0}, across * 1280.0 / 39.0), Trails())
            .insets.empty());
}

TEST_CASE("the paper run at 3.4 km: one inset per net, in a row right of the HUD",
          "[render][insets]") {
  const scenes::Scene sc = scenes::paper_run();
  const Style style = paper_style();
  const DrawList dl =
      build_draw_list(sc.scenario, sc.snapshot, style,
                      Camera::fixed(1280, 720, {0.0, 850.0}, 3400.0), scenes::trails_of(sc));
  REQUIRE(dl.insets.size() == 3);
  double hud_right = 0.0;  // the HUD's panel: the first pixel-space polygon of the overlay layer
  for (const Primitive& p : dl.items)
    if (const auto* q = std::get_if<Polygon>(&p.shape); q && p.z == layer::overlay) {
      hud_right = q->points[1].x;
      break;
    }
  REQUIRE(hud_right > 0.0);
  for (int k = 0; k < 3; ++k) {
    const View& v = dl.insets[static_cast<std::size_t>(k)];
    INFO("inset " << k);
    CHECK(v.origin.x > hud_right);
    CHECK(v.origin.x + v.width_px <= 1280.0);
    if (k > 0) CHECK(v.origin.x > dl.insets[k - 1].origin.x + dl.insets[k - 1].width_px);
    // By group id: group k's net is at the centre of inset k.
    const Box net = net_box(sc.scenario, sc.snapshot, sc.snapshot.groups[k], style);
    CHECK(v.center.x == Approx(net.center().x));
    CHECK(discs_in_inset(dl, k, style.defender) >= 5 + k);
  }
  CHECK(has_text(dl, "D1 herding \u00b7 A1 (5)"));
  CHECK(has_text(dl, "D2 herding \u00b7 A2 (6)"));
  CHECK(has_text(dl, "D3 herding \u00b7 A3 (7)"));
  for (const char* label : {"D1", "D2", "D3"}) CHECK(has_text(dl, label));
}

TEST_CASE("primitives of an inset are clipped to its rectangle", "[render][insets][mesh]") {
  DrawList dl;
  dl.view = View{{0.0, 0.0}, 100.0, 100, 100, {}};
  const View inset{{0.0, 0.0}, 10.0, 20, 20, {30.0, 40.0}};
  dl.insets.push_back(inset);
  Disc d;
  d.center = {0.0, 0.0};
  d.radius = 4.0;  // 8 px in the inset: it sticks out of the 20 px picture on no side ...
  d.fill = rgb(0xFF0000);
  dl.add(0, d, 0);
  d.radius = 30.0;  // ... this one on every side
  dl.add(0, d, 0);
  d.center = {100.0, 0.0};  // far outside the inset: nothing left
  dl.add(0, d, 0);
  Text t;
  t.text = "x";
  dl.add(0, t, 0);  // no font: skipped, no triangles
  Mesh mesh;
  tessellate(dl, nullptr, mesh);
  REQUIRE(mesh.triangles() > 0);
  double area = 0.0;
  for (std::size_t i = 0; i < mesh.vertices.size(); i += 3) {
    const Vertex* v = &mesh.vertices[i];
    for (int j = 0; j < 3; ++j) {
      CHECK(v[j].x >= 30.0f - 1e-4f);
      CHECK(v[j].x <= 50.0f + 1e-4f);
      CHECK(v[j].y >= 40.0f - 1e-4f);
      CHECK(v[j].y <= 60.0f + 1e-4f);
    }
    area += 0.5 *
            std::abs((v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y));
  }
  // The small disc (π·8² px², as a polygon within 0.1 px) and the clipped big one (the whole
  // 20×20 picture).
  CHECK(area == Approx(std::numbers::pi * 64.0 + 400.0).epsilon(0.01));
  // The inset's view maps world points into its rectangle.
  CHECK(inset.to_pixel({0.0, 0.0}) == Vec2{40.0, 50.0});
  CHECK(inset.to_world({40.0, 50.0}) == Vec2{0.0, 0.0});
}

TEST_CASE("the groups view frames the nets and swarms below the insets' band", "[render][camera]") {
  const scenes::Scene sc = scenes::paper_run();
  RenderParams rp;
  rp.view = ViewMode::groups;
  Camera cam = Camera::from_render_params(rp, 1280, 720);
  CHECK(cam.mode() == ViewMode::groups);
  CHECK_FALSE(cam.is_fixed());
  cam.update(sc.scenario, sc.snapshot);
  const Box b = groups_box(sc.scenario, sc.snapshot);
  // Safe areas and P are not part of it, every net and swarm is.
  CHECK(b.hi.x < sc.scenario.safe_areas[0].center.x);
  for (const AgentSnapshot& a : sc.snapshot.agents) {
    const Vec2 p = cam.view().to_pixel(a.r);
    CHECK(p.x > 0.0);
    CHECK(p.x < 1280.0);
    CHECK(p.y > cam.params().inset_band * 720.0);
    CHECK(p.y < 720.0);
  }
  // The follow view of the same snapshot is wider (it holds P and the safe areas too).
  Camera follow = Camera::from_render_params(RenderParams{}, 1280, 720);
  follow.update(sc.scenario, sc.snapshot);
  CHECK(follow.mode() == ViewMode::follow);
  CHECK(follow.view().width_m > cam.view().width_m);
}

TEST_CASE("group labels name each net past gathering", "[render][draw_list]") {
  scenes::Scene sc = scenes::two_groups();
  const Camera cam = Camera::fixed(640, 360, {0.0, 200.0}, 900.0);
  DrawList dl = build_draw_list(sc.scenario, sc.snapshot, paper_style(), cam, Trails());
  std::vector<const Text*> labels;
  for (const Text* t : dl.all<Text>())
    if (t->color == paper_style().group_label) labels.push_back(t);
  REQUIRE(labels.size() == 2);
  CHECK(labels[0]->text == "D1");
  CHECK(labels[1]->text == "D2");
  // Beside the net: just right of and below its right-most defender on screen.
  Vec2 right{-1e9, 0.0};
  for (const AgentSnapshot& a : sc.snapshot.agents)
    if (a.team == Team::defender && a.group == 0 && cam.view().to_pixel(a.r).x > right.x)
      right = cam.view().to_pixel(a.r);
  CHECK(labels[0]->pos.x > right.x);
  CHECK(labels[0]->pos.x < right.x + 10.0);
  CHECK(labels[0]->pos.y > right.y);
  CHECK(labels[0]->pos.y < right.y + 10.0);
  for (GroupSnapshot& g : sc.snapshot.groups) g.phase = Phase::gathering;
  dl = build_draw_list(sc.scenario, sc.snapshot, paper_style(), cam, Trails());
  CHECK_FALSE(has_text(dl, "D1"));
}
