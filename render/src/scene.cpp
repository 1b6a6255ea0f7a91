// The paper scene (scene.hpp): the look of Chipade & Panagou, CDC 2020, §V Fig. 3.
#include "stringnet/render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "insets.hpp"

namespace stringnet::render {

double nice_length(double max_length) {
  if (!(max_length > 0.0)) return 0.0;
  const double p = std::pow(10.0, std::floor(std::log10(max_length)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= max_length * (1.0 + 1e-12)) return m * p;
  return p;
}

std::string format_length(double meters) {
  char buf[32];
  if (meters >= 1000.0)
    std::snprintf(buf, sizeof buf, "%g km", meters / 1000.0);
  else
    std::snprintf(buf, sizeof buf, "%g m", meters);
  return buf;
}

namespace {

/// prefix + number (written so that GCC 12 raises no false -Wrestrict on operator+).
std::string numbered(const char* prefix, long n) {
  std::string out(prefix);
  out += std::to_string(n);
  return out;
}

/// Everything the builders below share. In an inset, `view` is the inset's and every primitive
/// goes into it (clipped), `z_offset` above the map's layers.
struct Ctx {
  const Scenario& scenario;
  const Snapshot& snapshot;
  const Style& style;
  const View& view;
  double s;  // ui scale
  DrawList& out;
  std::optional<int> inset = std::nullopt;  // none: the frame's own view
  int z_offset = 0;

  void add(int z, Shape shape) { out.add(z + z_offset, std::move(shape), inset); }
};

/// Width of a text line in pixels, estimated at 0.62 em per character (DejaVu Sans averages
/// below that), for sizing the translucent panels behind text.
double estimated_width(const std::string& text, double size_px) {
  return static_cast<double>(text.size()) * 0.62 * size_px;
}

/// A filled disc area with a dark outline and a label inside (or beside it when it is small).
void add_area(Ctx& c, const DiscArea& area, Rgba fill, Rgba outline, const std::string& label) {
  Disc d;
  d.center = area.center;
  d.radius = area.radius;
  d.min_radius_px = 4.0 * c.s;
  d.fill = fill;
  d.outline = outline;
  d.outline_px = c.style.area_outline_px * c.s;
  c.add(layer::areas, d);

  const double size = c.style.area_label_px * c.s;
  const Vec2 p = c.view.to_pixel(area.center);
  const double r_px = std::max(to_pixels(c.view, area.radius, Space::world), d.min_radius_px);
  Text t;
  t.text = label;
  t.size_px = size;
  t.color = c.style.area_label;
  if (r_px >= 0.9 * size) {
    t.pos = p;
    t.halign = HAlign::center;
    t.valign = VAlign::middle;
  } else {
    t.pos = p + Vec2{0.75 * r_px + 2.0 * c.s, -0.75 * r_px - 2.0 * c.s};
    t.halign = HAlign::left;
    t.valign = VAlign::bottom;
  }
  c.add(layer::area_labels, t);
}

void add_trails(Ctx& c, const Trails& trails) {
  for (const AgentSnapshot& a : c.snapshot.agents) {
    const std::deque<Vec2>& tr = trails.trail(a.team, a.id);
    if (tr.empty()) continue;
    const Rgba base = a.team == Team::attacker ? c.style.trail_attacker : c.style.trail_defender;
    const int n = static_cast<int>(tr.size());  // segments: tr[i] -> tr[i+1], last -> a.r
    for (int i = 0; i < n; ++i) {
      const Vec2 p0 = tr[static_cast<std::size_t>(i)];
      const Vec2 p1 = i + 1 < n ? tr[static_cast<std::size_t>(i) + 1] : a.r;
      if (norm2(p1 - p0) == 0.0) continue;
      Segment seg;
      seg.a = p0;
      seg.b = p1;
      seg.color = faded(base, static_cast<double>(i + 1) / n);  // oldest faintest
      seg.width_px = c.style.trail_width_px * c.s;
      c.add(layer::trails, seg);
    }
  }
}

void add_swarms(Ctx& c) {
  const double mpp = c.view.meters_per_pixel();
  for (const SwarmSnapshot& sw : c.snapshot.swarms) {
    Circle circle;
    circle.center = sw.center;
    const double r = swarm_circle_radius(c.scenario, sw, c.style);
    circle.radius = std::max(r, (c.style.agent_min_radius_px + 4.0) * c.s * mpp);
    circle.color = c.style.swarm_circle;
    circle.width_px = c.style.swarm_width_px * c.s;
    circle.dash = {c.style.swarm_dash_pattern.on_px * c.s, c.style.swarm_dash_pattern.off_px * c.s};
    c.add(layer::swarms, circle);
    if (c.style.swarm_labels) {
      const double r_px = circle.radius / mpp;
      Text t;
      t.text = numbered("A", sw.id + 1);
      t.size_px = c.style.swarm_label_px * c.s;
      t.color = c.style.swarm_label;
      t.pos = c.view.to_pixel(sw.center) + Vec2{0.72 * r_px + 2.0 * c.s, -0.72 * r_px - 1.0 * c.s};
      t.valign = VAlign::bottom;
      c.add(layer::swarms, t);
    }
  }
}

/// A string barrier from a to b, as C20 Fig. 3 draws it: a wide solid stroke (blue, or `body`)
/// with a thinner white dashed stroke on top.
void add_string(Ctx& c, Vec2 a, Vec2 b, Space space, int z_body, int z_dash, Rgba body_color) {
  Segment body;
  body.a = a;
  body.b = b;
  body.space = space;
  body.color = body_color;
  body.width_px = c.style.string_width_px * c.s;
  c.add(z_body, body);
  Segment dash = body;
  dash.color = c.style.string_dash;
  dash.width_px = c.style.string_dash_width_px * c.s;
  dash.dash = {c.style.string_dash_pattern.on_px * c.s, c.style.string_dash_pattern.off_px * c.s};
  c.add(z_dash, dash);
}

void add_strings(Ctx& c) {
  std::map<int, Vec2> defender_at;
  for (const AgentSnapshot& a : c.snapshot.agents)
    if (a.team == Team::defender) defender_at[a.id] = a.r;
  const RenderParams& r = c.scenario.render;
  const bool by_tension = r.string_color == StringColor::tension &&
                          c.snapshot.string_loads.size() == c.snapshot.strings.size();
  for (std::size_t k = 0; k < c.snapshot.strings.size(); ++k) {
    const StringLink& link = c.snapshot.strings[k];
    const auto ia = defender_at.find(link.a);
    const auto ib = defender_at.find(link.b);
    if (ia == defender_at.end() || ib == defender_at.end()) continue;
    const Rgba color =
        by_tension ? c.style.tension_color(c.snapshot.string_loads[k].tension / r.tension_max)
                   : c.style.string_body;
    add_string(c, ia->second, ib->second, Space::world, layer::strings, layer::string_dashes,
               color);
  }
}

void add_agents(Ctx& c) {
  for (Team team : {Team::attacker, Team::defender}) {
    for (const AgentSnapshot& a : c.snapshot.agents) {
      if (a.team != team) continue;
      const bool att = team == Team::attacker;
      Disc d;
      d.center = a.r;
      d.radius = att ? c.scenario.attackers.radius : c.scenario.defenders.radius;
      d.min_radius_px = c.style.agent_min_radius_px * c.s;
      d.fill = att ? c.style.attacker : c.style.defender;
      d.outline = att ? c.style.attacker_outline : c.style.defender_outline;
      d.outline_px = c.style.agent_outline_px * c.s;
      c.add(layer::agents, d);
    }
  }
}

/// A translucent rectangular panel (pixel space) behind overlay text.
void add_panel(Ctx& c, Vec2 lo, Vec2 hi, bool outline) {
  Polygon p;
  p.points = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  p.fill = c.style.panel_fill;
  if (outline) {
    p.outline = c.style.panel_outline;
    p.outline_px = std::max(1.0, c.s);
  }
  c.add(layer::overlay, p);
}

Text label(Vec2 pos, std::string text, Rgba color, double size_px) {
  Text t;
  t.pos = pos;
  t.text = std::move(text);
  t.color = color;
  t.size_px = size_px;
  return t;
}

/// A square chip of side `side` [px] in a phase's colour (T21 Fig. 7), top-left corner at `at`.
void add_phase_chip(Ctx& c, Vec2 at, double side, Phase phase, int z) {
  Polygon sq;
  sq.points = {at, at + Vec2{side, 0.0}, at + Vec2{side, side}, at + Vec2{0.0, side}};
  sq.fill = c.style.phase_color(phase);
  c.add(z, sq);
}

/// Top left: the time, then one line per group: a phase-coloured square, "D<k> (<n>)", phase.
/// Returns the panel's right edge [px].
double add_hud(Ctx& c) {
  const double f = c.style.font_px * c.s;
  const double line = 1.45 * f;
  const double pad = 8.0 * c.s;
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.1f s", c.snapshot.t);
  std::vector<std::pair<std::string, const GroupSnapshot*>> lines;
  lines.emplace_back(buf, nullptr);
  std::vector<const GroupSnapshot*> groups;
  for (const GroupSnapshot& g : c.snapshot.groups) groups.push_back(&g);
  std::sort(groups.begin(), groups.end(), [](auto* a, auto* b) { return a->id < b->id; });
  for (const GroupSnapshot* g : groups) {
    std::string txt = numbered("D", g->id + 1);
    txt += " (";
    txt += std::to_string(g->defenders.size());
    txt += ")  ";
    txt += phase_name(g->phase);
    if (g->phase == Phase::enclosing && g->closed) txt += ", closed";
    lines.emplace_back(txt, g);
  }
  if (groups.empty()) lines.emplace_back(phase_name(Phase::gathering), nullptr);

  const double chip = 0.7 * f;
  double width = 0.0;
  for (const auto& [txt, g] : lines)
    width = std::max(width, estimated_width(txt, f) + (g ? chip + 0.5 * f : 0.0));
  const Vec2 lo{pad * 0.5, pad * 0.5};
  const double right = lo.x + width + pad;
  add_panel(c, lo, {right, lo.y + line * static_cast<double>(lines.size()) + 0.6 * pad}, true);
  double y = lo.y + 0.5 * pad;
  for (const auto& [txt, g] : lines) {
    double x = lo.x + 0.5 * pad;
    const double baseline = y + 0.5 * line + 0.36 * f;
    if (g) {
      const double top = baseline - 0.5 * (0.73 * f) - 0.5 * chip;  // centred on the caps
      add_phase_chip(c, {x, top}, chip, g->phase, layer::overlay_items);
      x += chip + 0.5 * f;
    }
    c.add(layer::overlay_text, label({x, baseline}, txt, c.style.text, f));
    y += line;
  }
  return right;
}

/// "D<k>" below the right of each net's right-most defender on screen (groups past gathering:
/// a net, not a crowd).
void add_group_labels(Ctx& c) {
  for (const GroupSnapshot& g : c.snapshot.groups) {
    if (g.phase == Phase::gathering) continue;
    std::optional<Vec2> right;
    for (const AgentSnapshot& a : c.snapshot.agents) {
      if (a.team != Team::defender || a.group != g.id) continue;
      const Vec2 p = c.view.to_pixel(a.r);
      if (!right || p.x > right->x) right = p;
    }
    if (!right) continue;
    const double r = c.style.agent_min_radius_px * c.s;
    Text t = label(*right + Vec2{r + 1.0 * c.s, r}, numbered("D", g.id + 1), c.style.group_label,
                   c.style.group_label_px * c.s);
    t.valign = VAlign::top;
    c.add(layer::group_labels, t);
  }
}

/// Bottom left of the view's rectangle: a bar of a nice round length with end ticks and its
/// length above, in `font_px` (at 720 p) text.
void add_scale_bar(Ctx& c, double font_px) {
  const double mpp = c.view.meters_per_pixel();
  const double target_px = 0.2 * c.view.width_px;
  const double len_m = nice_length(target_px * mpp);
  if (!(len_m > 0.0)) return;
  const double len_px = len_m / mpp;
  const double f = font_px * c.s;
  const double x0 = c.view.origin.x + 12.0 * c.s;
  const double y = c.view.origin.y + c.view.height_px - 12.0 * c.s;
  const double tick = 6.0 * c.s, w = std::max(1.0, 1.6 * c.s);
  add_panel(c, {x0 - 5.0 * c.s, y - tick - 1.3 * f - 4.0 * c.s},
            {x0 + len_px + 5.0 * c.s, y + 5.0 * c.s}, false);
  auto stroke = [&](Vec2 a, Vec2 b) {
    Segment sgm;
    sgm.a = a;
    sgm.b = b;
    sgm.space = Space::pixel;
    sgm.color = c.style.scale_bar_color;
    sgm.width_px = w;
    c.add(layer::overlay_items, sgm);
  };
  stroke({x0, y}, {x0 + len_px, y});
  stroke({x0 + 0.5 * w, y + 0.5 * w}, {x0 + 0.5 * w, y - tick});
  stroke({x0 + len_px - 0.5 * w, y + 0.5 * w}, {x0 + len_px - 0.5 * w, y - tick});
  Text t =
      label({x0 + 0.5 * len_px, y - 0.5 * tick - 2.0 * c.s}, format_length(len_m), c.style.text, f);
  t.halign = HAlign::center;
  t.valign = VAlign::bottom;
  c.add(layer::overlay_text, t);
}

/// Bottom right: defender, attacker, string, swarm (C20 Fig. 3 has its legend there too).
/// Returns the panel's top edge [px].
double add_legend(Ctx& c) {
  const double f = c.style.font_px * c.s;
  const double row = 1.5 * f;
  const double pad = 7.0 * c.s;
  const double sym = 26.0 * c.s;
  const char* names[4] = {"defender", "attacker", "string", "swarm"};
  double text_w = 0.0;
  for (const char* n : names) text_w = std::max(text_w, estimated_width(n, f));
  const double w = pad + sym + 0.4 * f + text_w + pad;
  const double h = pad + 4 * row + pad * 0.5;
  const Vec2 hi{c.view.width_px - 8.0 * c.s, c.view.height_px - 8.0 * c.s};
  const Vec2 lo = hi - Vec2{w, h};
  add_panel(c, lo, hi, true);
  for (int i = 0; i < 4; ++i) {
    const double cy = lo.y + pad + (i + 0.5) * row;
    const Vec2 sc{lo.x + pad + 0.5 * sym, cy};
    if (i < 2) {
      Disc d;
      d.center = sc;
      d.space = Space::pixel;
      d.radius = c.style.agent_min_radius_px * c.s * 1.4;
      d.fill = i == 0 ? c.style.defender : c.style.attacker;
      d.outline = i == 0 ? c.style.defender_outline : c.style.attacker_outline;
      d.outline_px = c.style.agent_outline_px * c.s;
      c.add(layer::overlay_items, d);
    } else if (i == 2) {
      add_string(c, sc - Vec2{0.5 * sym, 0}, sc + Vec2{0.5 * sym, 0}, Space::pixel,
                 layer::overlay_items, layer::overlay_items, c.style.string_body);
    } else {
      Circle circle;
      circle.space = Space::pixel;
      circle.center = sc;
      circle.radius = 0.42 * row;
      circle.color = c.style.swarm_circle;
      circle.width_px = c.style.swarm_width_px * c.s;
      circle.dash = {0.5 * c.style.swarm_dash_pattern.on_px * c.s,
                     0.5 * c.style.swarm_dash_pattern.off_px * c.s};
      c.add(layer::overlay_items, circle);
    }
    Text t = label({lo.x + pad + sym + 0.4 * f, cy}, names[i], c.style.text, f);
    t.valign = VAlign::middle;
    c.add(layer::overlay_text, t);
  }
  return lo.y;
}

/// Right edge, above the legend (render.string_color "tension"): the colour bar of the strings'
/// tension, 0 N at the bottom to render.tension_max at the top, in 24 bands. below_y [px]: the
/// legend's top edge, or the view's bottom edge without a legend.
void add_tension_bar(Ctx& c, double below_y) {
  const double f = c.style.font_px * c.s;
  const double pad = 7.0 * c.s, bar_w = 12.0 * c.s, bar_h = 160.0 * c.s;
  const double w = pad + bar_w + 0.4 * f + estimated_width("000 N", f) + pad;
  const double h = pad + 2.0 * f + bar_h + 0.5 * f + pad;
  const Vec2 hi{c.view.width_px - 8.0 * c.s, below_y - 8.0 * c.s};
  const Vec2 lo = hi - Vec2{w, h};
  add_panel(c, lo, hi, true);
  Text title = label({lo.x + pad, lo.y + pad}, "tension", c.style.text, f);
  title.valign = VAlign::top;
  c.add(layer::overlay_text, title);
  const double x0 = lo.x + pad, y_top = lo.y + pad + 2.0 * f, y_bottom = y_top + bar_h;
  const int bands = 24;
  for (int k = 0; k < bands; ++k) {
    const double y1 = y_bottom - bar_h * k / bands, y0 = y_bottom - bar_h * (k + 1) / bands;
    Polygon band;
    band.space = Space::pixel;
    band.points = {{x0, y0}, {x0 + bar_w, y0}, {x0 + bar_w, y1}, {x0, y1}};
    band.fill = c.style.tension_color((k + 0.5) / bands);
    c.add(layer::overlay_items, band);
  }
  char top[32];
  std::snprintf(top, sizeof top, "%g N", c.scenario.render.tension_max);
  for (const auto& [y, text] : {std::pair<double, std::string>{y_top, top}, {y_bottom, "0 N"}}) {
    Text t = label({x0 + bar_w + 0.4 * f, y}, text, c.style.text, f);
    t.valign = VAlign::middle;
    c.add(layer::overlay_text, t);
  }
}

/// The map's layers: areas, trails, swarm circles, strings, agents.
void add_scene(Ctx& c, const Trails& trails) {
  for (std::size_t m = 0; m < c.scenario.safe_areas.size(); ++m)
    add_area(c, c.scenario.safe_areas[m], c.style.safe_fill, c.style.safe_outline,
             numbered("S", static_cast<long>(m) + 1));
  add_area(c, c.scenario.protected_area, c.style.protected_fill, c.style.protected_outline, "P");
  if (c.style.trails) add_trails(c, trails);
  add_swarms(c);
  add_strings(c);
  add_agents(c);
}

/// Each inset: an opaque framed panel, a title strip (phase chip, group, phase, swarm size),
/// and the scene through the inset's view, clipped to its picture, with its own scale bar.
void add_insets(Ctx& c, const Trails& trails, const std::vector<Inset>& insets) {
  for (const Inset& in : insets) c.out.insets.push_back(in.view);
  for (std::size_t k = 0; k < insets.size(); ++k) {
    const Inset& in = insets[k];
    Polygon panel;
    panel.points = {in.lo, {in.hi.x, in.lo.y}, in.hi, {in.lo.x, in.hi.y}};
    panel.fill = c.style.inset_fill;
    panel.outline = c.style.panel_outline;
    panel.outline_px = std::max(1.0, c.s);
    c.add(layer::inset_panel, panel);

    const double title_h = in.view.origin.y - in.lo.y, pad = 4.0 * c.s;
    const double chip = 0.45 * title_h;
    const double width = in.hi.x - in.lo.x - 3.0 * pad - chip;
    // The title shrinks to fit a narrow inset (0.62 em per character, as the panels assume).
    const double f = std::min(c.style.inset_title_px * c.s,
                              width / std::max(1.0, estimated_width(in.title, 1.0)));
    add_phase_chip(c, {in.lo.x + pad, in.lo.y + 0.5 * (title_h - chip)}, chip, in.phase,
                   layer::inset_title);
    Text t =
        label({in.lo.x + 2.0 * pad + chip, in.lo.y + 0.5 * title_h}, in.title, c.style.text, f);
    t.valign = VAlign::middle;
    c.add(layer::inset_title, t);

    Ctx scene{c.scenario, c.snapshot,          c.style,           c.out.insets[k], c.s,
              c.out,      static_cast<int>(k), layer::inset_scene};
    add_scene(scene, trails);
    Ctx overlay = scene;
    overlay.z_offset = 0;
    if (c.style.scale_bar && in.view.width_px >= c.style.inset_scale_bar_px)
      add_scale_bar(overlay, c.style.swarm_label_px);
  }
}

}  // namespace

DrawList build_draw_list(const Scenario& scenario, const Snapshot& snapshot, const Style& style,
                         const Camera& camera, const Trails& trails) {
  DrawList out;
  out.view = camera.view();
  out.background = style.background;
  Ctx c{scenario, snapshot, style, out.view, ui_scale(out.view.height_px), out};

  add_scene(c, trails);
  if (style.group_labels) add_group_labels(c);
  const double hud_right = style.hud ? add_hud(c) : 0.0;
  if (style.scale_bar) add_scale_bar(c, style.font_px);
  const double legend_top = style.legend ? add_legend(c) : out.view.height_px;
  if (scenario.render.string_color == StringColor::tension) add_tension_bar(c, legend_top);
  const std::vector<Inset> insets =
      plan_insets(scenario, snapshot, out.view, style, c.s, camera.params().inset_band, hud_right);
  add_insets(c, trails, insets);
  return out;
}

}  // namespace stringnet::render
