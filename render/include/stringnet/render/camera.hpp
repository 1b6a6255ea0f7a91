#pragma once
// The camera: which part of the world a frame shows. Either fixed (Scenario::render's
// fixed_view, view_center, view_width) or following the action: it frames every agent, P and
// the safe areas that herding groups head to, with a margin, at the frame's aspect ratio, and
// moves there smoothly (exponential smoothing in simulated time) while never letting an agent
// leave the frame (areas may enter it smoothly).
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
};

/// The box the camera wants to show: all agents, the identified swarms' circles, P, and for each
/// group in herding (or done) the safe area closest to its formation centre [T21 §III-D: herding
/// goes to the closest S].
Box framing_box(const Scenario& scenario, const Snapshot& snapshot);

class Camera {
 public:
  /// A following camera for a width_px × height_px frame.
  Camera(int width_px, int height_px, CameraParams params = {});
  /// A fixed camera centred on `center` showing `width_m` metres across.
  static Camera fixed(int width_px, int height_px, Vec2 center, double width_m);
  /// Fixed when render.fixed_view, else following.
  static Camera from_render_params(const RenderParams& render, int width_px, int height_px,
                                   CameraParams params = {});

  /// Moves the camera for this snapshot (a no-op for a fixed camera). The first call, or a call
  /// with an earlier time than the previous one, jumps straight to the target.
  void update(const Scenario& scenario, const Snapshot& snapshot);
  /// Forgets the smoothing state (the next update jumps).
  void reset() { has_view_ = false; }

  const View& view() const { return view_; }
  bool is_fixed() const { return fixed_; }
  const CameraParams& params() const { return params_; }

 private:
  View target_view(const Box& box) const;

  CameraParams params_;
  View view_;
  bool fixed_ = false;
  bool has_view_ = false;
  double last_t_ = 0.0;
};

}  // namespace stringnet::render
