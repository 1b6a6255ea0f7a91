#pragma once
// The look of a frame: the palette and stroke sizes of the paper's figures (Chipade &
// Panagou, CDC 2020, §V Fig. 3): blue defenders, red attackers, strings as wide blue strokes with
// white dashes, a periwinkle protected area P, light-green safe areas S_m, red dashed swarm
// circles. Sizes are pixels at a 720-pixel-high frame and scale with the frame height (ui_scale).
#include <string>

#include "stringnet/model/phase.hpp"
#include "stringnet/render/color.hpp"
#include "stringnet/render/draw_list.hpp"

namespace stringnet::render {

struct Style {
  Rgba background = rgb(0xFFFFFF);
  Rgba defender = rgb(0x1F4FC4);  // blue
  Rgba defender_outline = rgb(0x0B2466);
  Rgba attacker = rgb(0xD7263D);  // red
  Rgba attacker_outline = rgb(0x6E0B17);
  Rgba string_body = rgb(0x2E63D9);     // wide blue stroke ...
  Rgba string_dash = rgb(0xFFFFFF);     // ... with white dashes on top
  Rgba protected_fill = rgb(0x9AA5F0);  // periwinkle P
  Rgba protected_outline = rgb(0x1C1F3A);
  Rgba safe_fill = rgb(0xBFE8B4);  // light-green S_m
  Rgba safe_outline = rgb(0x1E3320);
  Rgba area_label = rgb(0x111111);
  Rgba swarm_circle = rgb(0xD7263D);  // red dashed connectivity region
  Rgba swarm_label = rgb(0xA31426);
  Rgba trail_defender = rgb(0x1F4FC4, 150);
  Rgba trail_attacker = rgb(0xD7263D, 150);
  Rgba text = rgb(0x1A1A1A);
  Rgba muted_text = rgb(0x555555);
  Rgba group_label = rgb(0x0B2466);      // "D1", "D2", ... by each net
  Rgba panel_fill = rgb(0xFFFFFF, 235);  // behind the HUD, the scale bar and the legend
  Rgba inset_fill = rgb(0xFFFFFF);       // an inset hides the map behind it
  Rgba panel_outline = rgb(0x9A9A9A);
  Rgba scale_bar_color = rgb(0x1A1A1A);
  /// String colours by tension (render.string_color "tension"): the paper's blue at 0 N, amber
  /// at half of render.tension_max, red at it and above.
  Rgba tension_colors[3] = {rgb(0x2E63D9), rgb(0xF2A516), rgb(0xC4122F)};
  /// Phase colours of T21 Fig. 7's phase bar: gathering cyan, seeking black, enclosing
  /// magenta, herding green (done: grey).
  Rgba phase_colors[5] = {rgb(0x17BECF), rgb(0x222222), rgb(0xC2188B), rgb(0x2CA02C),
                          rgb(0x888888)};

  // Sizes in pixels at a 720-pixel-high frame.
  double agent_min_radius_px = 3.0;  // agents never get smaller than this on screen
  double agent_outline_px = 0.9;
  double string_width_px = 4.5;
  double string_dash_width_px = 1.6;
  Dash string_dash_pattern{4.0, 4.0};
  double area_outline_px = 1.6;
  double swarm_width_px = 1.5;
  Dash swarm_dash_pattern{7.0, 5.0};
  double swarm_margin_m = 1.0;  // the circle is drawn this much outside ρ_ac,k [m]
  double trail_width_px = 1.4;
  double font_px = 14.0;
  double area_label_px = 16.0;
  double swarm_label_px = 12.0;
  double group_label_px = 12.0;
  double inset_min_net_px = 40.0;     // a net smaller than this across gets an inset
  double inset_margin = 0.15;         // share of the net's box added on each side in an inset
  double inset_min_zoom = 2.0;        // ... when its inset shows it at least this much larger
  double inset_min_width_m = 20.0;    // an inset never shows less than this across [m]
  double inset_scale_bar_px = 100.0;  // insets smaller than this have no scale bar
  double inset_gap_px = 8.0;
  double inset_title_px = 12.0;

  bool trails = true;
  bool legend = true;
  bool scale_bar = true;
  bool hud = true;           // time and per-group phase, top left
  bool swarm_labels = true;  // "A1", "A2", ... beside each swarm circle
  bool group_labels = true;  // "D1", "D2", ... beside each net (not while gathering)
  bool insets = true;        // zoomed views of the nets too small to see (insets.hpp)

  Rgba phase_color(Phase p) const { return phase_colors[static_cast<int>(p)]; }
  /// The colour of a string carrying `share` of the colour bar's top (clamped to [0, 1]).
  Rgba tension_color(double share) const {
    const double f = share < 0 ? 0 : share > 1 ? 1 : share;
    return f < 0.5 ? mixed(tension_colors[0], tension_colors[1], 2 * f)
                   : mixed(tension_colors[1], tension_colors[2], 2 * f - 1);
  }
};

/// The default, paper-like style.
inline Style paper_style() { return Style{}; }

/// Scale of the style's pixel sizes for a frame `height_px` high (1 at 720 px; never below 0.6
/// so that small frames keep legible text).
inline double ui_scale(int height_px) {
  const double s = height_px / 720.0;
  return s < 0.6 ? 0.6 : s;
}

}  // namespace stringnet::render
