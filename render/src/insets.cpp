// Insets for the nets too small to see (insets.hpp).
#include "insets.hpp"

#include <algorithm>
#include <cmath>

namespace stringnet::render {

namespace {

const SwarmSnapshot* find_swarm(const Snapshot& snapshot, std::optional<int> id) {
  if (!id) return nullptr;
  for (const SwarmSnapshot& w : snapshot.swarms)
    if (w.id == id) return &w;
  return nullptr;
}

std::string inset_title(const Snapshot& snapshot, const GroupSnapshot& g) {
  // Appended piece by piece (operator+ on literals raises a false -Wrestrict in GCC 12).
  std::string t("D");
  t += std::to_string(g.id + 1);
  t += ' ';
  t += phase_name(g.phase);
  if (const SwarmSnapshot* w = find_swarm(snapshot, g.swarm)) {
    t += " \u00b7 A";
    t += std::to_string(w->id + 1);
    t += " (";
    t += std::to_string(w->size);
    t += ')';
  }
  return t;
}

}  // namespace

double swarm_circle_radius(const Scenario& scenario, const SwarmSnapshot& swarm,
                           const Style& style) {
  return swarm.radius + scenario.attackers.radius + style.swarm_margin_m;
}

Box net_box(const Scenario& scenario, const Snapshot& snapshot, const GroupSnapshot& group,
            const Style& style) {
  Box box;
  for (const AgentSnapshot& a : snapshot.agents)
    if (a.team == Team::defender && a.group == group.id)
      box.add(DiscArea{a.r, scenario.defenders.radius});
  if (const SwarmSnapshot* w = find_swarm(snapshot, group.swarm))
    box.add(DiscArea{w->center, swarm_circle_radius(scenario, *w, style)});
  return box;
}

std::vector<Inset> plan_insets(const Scenario& scenario, const Snapshot& snapshot, const View& view,
                               const Style& style, double s, double band, double left_px) {
  std::vector<Inset> out;
  if (!style.insets) return out;
  struct Candidate {
    const GroupSnapshot* group;
    Box net;
    double width_m;  // shown across the inset [m]
  };
  std::vector<Candidate> small;
  for (const GroupSnapshot& g : snapshot.groups) {
    const Box b = net_box(scenario, snapshot, g, style);
    if (b.empty()) continue;
    const double across = std::max(b.size().x, b.size().y);
    if (across / view.meters_per_pixel() < style.inset_min_net_px * s)
      small.push_back(
          {&g, b, std::max(across * (1.0 + 2.0 * style.inset_margin), style.inset_min_width_m)});
  }
  std::sort(small.begin(), small.end(),
            [](const Candidate& a, const Candidate& b) { return a.group->id < b.group->id; });

  // Square pictures under a title strip, as tall as the band allows, narrower when the row
  // would not fit between the HUD and the right edge.
  const double margin = 8.0 * s, gap = style.inset_gap_px * s;
  const double title_h = 1.6 * style.inset_title_px * s;
  const double left = left_px + gap, right = view.width_px - margin;
  auto side_for = [&](std::size_t count) {
    const auto n = static_cast<double>(count);
    return std::min(band * view.height_px - 1.5 * margin - title_h,
                    (right - left - (n - 1.0) * gap) / n);
  };
  // An inset must enlarge its net at least style.inset_min_zoom times; fewer insets get larger
  // pictures, so the survivors of this filter still qualify.
  const double side0 = side_for(small.size());
  std::erase_if(small, [&](const Candidate& c) {
    return side0 / c.width_m < style.inset_min_zoom / view.meters_per_pixel();
  });
  if (small.empty()) return out;
  const double side = side_for(small.size());
  const double total = static_cast<double>(small.size()) * (side + gap) - gap;
  double x = std::max(left, 0.5 * (view.width_px - total));
  for (const Candidate& c : small) {
    Inset in;
    in.group = c.group->id;
    in.phase = c.group->phase;
    in.title = inset_title(snapshot, *c.group);
    in.lo = {std::round(x), std::round(margin)};
    in.view.width_px = static_cast<int>(std::round(side));
    in.view.height_px = in.view.width_px;
    in.view.origin = {in.lo.x, std::round(margin + title_h)};
    in.hi = {in.lo.x + in.view.width_px, in.view.origin.y + in.view.height_px};
    in.view.center = c.net.center();
    in.view.width_m = c.width_m;
    out.push_back(in);
    x += side + gap;
  }
  return out;
}

}  // namespace stringnet::render
