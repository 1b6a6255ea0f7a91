#pragma once
// The camera: which part of the world a frame shows (Scenario::render.view). Fixed
// (render.view_center, view_width); following the action: it frames every agent, P and the safe
// areas that herding groups head to, with a margin, at the frame's aspect ratio, and moves there
// smoothly (exponential smoothing in simulated time) while never letting an agent leave the
// frame (areas may enter it smoothly); or framing the groups: the same smoothing on the box of
// the groups' defenders and the identified swarms, fitted below the band the insets use.
#include "stringnet/model/scenario.hpp"
#include "stringnet/model/snapshot.hpp"
#include "stringnet/render/draw_list.hpp"

namespace stringnet::render {

/// An axis-aligned box in world coordinates [m].
struct Box {
  Vec2 lo{1e300, 1e300};
  Vec2 hi{-1e300, -1e300};
  bool empty() const { return lo.x > hi.x || lo.y > hi.y; }
  void add(Vec2 p);
  void add(const DiscArea& d);
  Vec2 center() const { return (lo + hi) * 0.5; }
  Vec2 size() const { return hi - lo; }
};

struct CameraParams {
  double margin = 0.08;           // share of the framed box added on each side
  double smoothing_time_s = 3.0;  // τ of the exponential smoothing [simulated s]
  double min_width_m = 60.0;      // never zoom in further than this [m across]
  double inset_band = 0.3;        // share of the frame height at the top where the insets go
                                  // (insets.hpp); the groups view frames its box below it
};

/// The box the camera wants to show: all agents, the identified swarms' circles, P, and for each
/// group in herding (or done) the safe area closest to its formation centre [T21 §III-D: herding
/// goes to the closest S].
Box framing_box(const Scenario& scenario, const Snapshot& snapshot);

/// The box the groups view wants to show: the defenders of every group and the identified
/// swarms' circles; framing_box when there are neither.
Box groups_box(const Scenario& scenario, const Snapshot& snapshot);

class Camera {
 public:
  /// A following (or, with ViewMode::groups, group-framing) camera for a width_px × height_px
  /// frame. ViewMode::fixed is Camera::fixed.
  Camera(int width_px, int height_px, CameraParams params = {}, ViewMode mode = ViewMode::follow);
  /// A fixed camera centred on `center` showing `width_m` metres across.
  static Camera fixed(int width_px, int height_px, Vec2 center, double width_m);
  /// The camera of render.view (fixed: render.view_center and view_width).
  static Camera from_render_params(const RenderParams& render, int width_px, int height_px,
                                   CameraParams params = {});

  /// Moves the camera for this snapshot (a no-op for a fixed camera). The first call, or a call
  /// with an earlier time than the previous one, jumps straight to the target.
  void update(const Scenario& scenario, const Snapshot& snapshot);
  /// Forgets the smoothing state (the next update jumps).
  void reset() { has_view_ = false; }

  const View& view() const { return view_; }
  bool is_fixed() const { return mode_ == ViewMode::fixed; }
  ViewMode mode() const { return mode_; }
  const CameraParams& params() const { return params_; }

 private:
  View target_view(const Box& box) const;

  CameraParams params_;
  View view_;
  ViewMode mode_ = ViewMode::follow;
  bool has_view_ = false;
  double last_t_ = 0.0;
};

}  // namespace stringnet::render
