// Screen layout of the VESVISION heads-up display and the pure geometry of its panels, in window
// pixels with the origin at the bottom left (OpenGL window coordinates). No GL here: the renderer
// draws what these functions compute and the tests check them.
//
// Layout (seed section 3, Figures 1-2):
//   top band      left: solar wind time + rotation period; middle: info string + message;
//                 right: delta-v, gun voltage and the radial potdrop bar chart
//   upper panel   thrust (red) and electron gun voltage (violet) history
//   3-D view      the rig (or the Lua model)
//   bottom panel  solar wind speed (blue, linear) and density (beige, log), gaps grey
//   Both panels roll right to left with "now" as a yellow vertical line in the middle.
#pragma once

#include <vector>

namespace ves::viewer {

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [px], x0 <= x1, y0 <= y1
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  double x_mid() const { return 0.5 * (x0 + x1); }
  double y_mid() const { return 0.5 * (y0 + y1); }
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct HudLayout {
  Rect top_left_text;
  Rect top_middle_text;
  Rect top_right_text;
  Rect potdrop_chart;  // square
  Rect upper_panel;    // thrust + gun voltage
  Rect view3d;         // the 3-D viewport
  Rect bottom_panel;   // solar wind
  Rect status_box;     // link / bad-input message, top of the 3-D view
  Rect help_box;       // the help overlay's text box
};

// Layout for a window of width x height pixels (any size >= 1; tiny windows degrade gracefully).
HudLayout compute_layout(int width, int height);

// x of time t_s on a rolling panel: "now" at the middle, +-half_span_s at the edges [px].
double time_to_x(const Rect& panel, double t_s, double now_s, double half_span_s);

// A value axis of a panel.
struct AxisRange {
  double min = 0;
  double max = 1;
  bool log = false;  // log10 scale (min, max > 0)
};
// Linear axis [0, nice ceiling of the largest finite value], at least [0, floor_max].
AxisRange linear_axis(const std::vector<double>& values, double floor_max);
// Log axis over whole decades covering the finite positive values, at least [lo, hi].
AxisRange log_axis(const std::vector<double>& values, double lo, double hi);
// y of value v on the panel (clamped to the panel) [px]; NaN for a non-finite or (log) <= 0 v.
double value_to_y(const Rect& panel, const AxisRange& axis, double v);

// One spoke of the radial potdrop bar chart.
struct Spoke {
  double angle_rad;  // tether w at 2 pi w / Nw, counter-clockwise from +x on the screen
  double r_inner_px;
  double r_outer_px;  // r_inner + (|potdrop| / scale) * (R - r_inner); == r_inner for NaN
  bool negative;      // potdrop < 0 (drawn in another colour)
};
// Spokes for each potdrop (seed section 3: "potential drops over each tether potentiometer as a
// graphical radial bar chart"); the largest |potdrop| reaches the rim, scale_V returns it.
std::vector<Spoke> potdrop_spokes(const Rect& chart, const std::vector<double>& potdrops_V,
                                  double* scale_V = nullptr);

}  // namespace ves::viewer
