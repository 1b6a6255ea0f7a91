// The camera: fixed or following the action (camera.hpp).
#include "stringnet/render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace stringnet::render {

void Box::add(Vec2 p) {
  lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
  hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
}

void Box::add(const DiscArea& d) {
  add(d.center - Vec2{d.radius, d.radius});
  add(d.center + Vec2{d.radius, d.radius});
}

namespace {

/// The safe area closest to `p` (index), -1 when there is none.
int closest_safe_area(const Scenario& scenario, Vec2 p) {
  int best = -1;
  double best_d = 0.0;
  for (int m = 0; m < static_cast<int>(scenario.safe_areas.size()); ++m) {
    const double d = distance(p, scenario.safe_areas[static_cast<std::size_t>(m)].center);
    if (best < 0 || d < best_d) {
      best = m;
      best_d = d;
    }
  }
  return best;
}

/// Does the view contain the box?
bool contains(const View& v, const Box& b) {
  const Vec2 half{0.5 * v.width_m, 0.5 * v.height_m()};
  return b.lo.x >= v.center.x - half.x && b.hi.x <= v.center.x + half.x &&
         b.lo.y >= v.center.y - half.y && b.hi.y <= v.center.y + half.y;
}

}  // namespace

Box framing_box(const Scenario& scenario, const Snapshot& snapshot) {
  Box box;
  for (const AgentSnapshot& a : snapshot.agents) box.add(a.r);
  // Each identified swarm's dashed circle is part of the picture too.
  for (const SwarmSnapshot& w : snapshot.swarms) box.add(DiscArea{w.center, w.radius});
  box.add(scenario.protected_area);
  for (const GroupSnapshot& g : snapshot.groups) {
    if (g.phase != Phase::herding && g.phase != Phase::done) continue;
    const int m = closest_safe_area(scenario, g.formation_center);
    if (m >= 0) box.add(scenario.safe_areas[static_cast<std::size_t>(m)]);
  }
  return box;
}

Box groups_box(const Scenario& scenario, const Snapshot& snapshot) {
  Box box;
  for (const AgentSnapshot& a : snapshot.agents)
    if (a.team == Team::defender && a.group) box.add(a.r);
  for (const SwarmSnapshot& w : snapshot.swarms) box.add(DiscArea{w.center, w.radius});
  return box.empty() ? framing_box(scenario, snapshot) : box;
}

Camera::Camera(int width_px, int height_px, CameraParams params, ViewMode mode)
    : params_(params), mode_(mode) {
  view_.width_px = width_px;
  view_.height_px = height_px;
  view_.width_m = params_.min_width_m;
}

Camera Camera::fixed(int width_px, int height_px, Vec2 center, double width_m) {
  Camera c(width_px, height_px, {}, ViewMode::fixed);
  c.has_view_ = true;
  c.view_.center = center;
  c.view_.width_m = width_m;
  return c;
}

Camera Camera::from_render_params(const RenderParams& render, int width_px, int height_px,
                                  CameraParams params) {
  if (render.view == ViewMode::fixed)
    return fixed(width_px, height_px, render.view_center, render.view_width);
  return Camera(width_px, height_px, params, render.view);
}

View Camera::target_view(const Box& box) const {
  View v = view_;
  // The groups view fits the box below the insets' band and centres it there.
  const double band = mode_ == ViewMode::groups ? params_.inset_band : 0.0;
  const double aspect = static_cast<double>(view_.width_px) / (view_.height_px * (1.0 - band));
  const Vec2 size = box.size();
  const double w = std::max(size.x, size.y * aspect) * (1.0 + 2.0 * params_.margin);
  v.width_m = std::max(w, params_.min_width_m);
  v.center = box.center() + Vec2{0.0, 0.5 * band * v.height_m()};
  return v;
}

void Camera::update(const Scenario& scenario, const Snapshot& snapshot) {
  if (mode_ == ViewMode::fixed) return;
  const bool groups = mode_ == ViewMode::groups;
  const Box box = groups ? groups_box(scenario, snapshot) : framing_box(scenario, snapshot);
  if (box.empty()) return;
  const View target = target_view(box);
  if (!has_view_ || snapshot.t < last_t_) {
    view_ = target;
  } else {
    // Exponential smoothing over simulated time: a first-order lag of time constant τ on the
    // centre and on log(width) (zooming is multiplicative).
    const double k = 1.0 - std::exp(-(snapshot.t - last_t_) / params_.smoothing_time_s);
    view_.center += (target.center - view_.center) * k;
    view_.width_m *= std::exp(k * std::log(target.width_m / view_.width_m));
    // The lag must never hide an agent (in the groups view: the groups' box): when the smoothed
    // view misses one (with a quarter of the margin), it grows at once to the union of view and
    // agents. Areas (a safe area that becomes relevant when herding starts) come in smoothly.
    Box agents = groups ? box : Box{};
    if (!groups)
      for (const AgentSnapshot& a : snapshot.agents) agents.add(a.r);
    Box need = agents;
    const Vec2 pad = box.size() * (0.25 * params_.margin);
    need.add(agents.lo - pad);
    need.add(agents.hi + pad);
    if (!agents.empty() && !contains(view_, need)) {
      Box u = need;
      const Vec2 half{0.5 * view_.width_m, 0.5 * view_.height_m()};
      u.add(view_.center - half);
      u.add(view_.center + half);
      const double aspect = static_cast<double>(view_.width_px) / view_.height_px;
      view_.center = u.center();
      view_.width_m = std::max(u.size().x, u.size().y * aspect);
    }
  }
  has_view_ = true;
  last_t_ = snapshot.t;
}

}  // namespace stringnet::render
