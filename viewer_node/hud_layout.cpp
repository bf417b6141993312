// Screen layout and panel geometry (see hud_layout.hpp).
#include "hud_layout.hpp"

#include <algorithm>
#include <cmath>

namespace ves::viewer {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMargin_px = 8;
constexpr double kTopBand_px = 100;      // text rows + potdrop chart
constexpr double kUpperPanel_px = 80;    // thrust history
constexpr double kBottomPanel_px = 110;  // solar wind history

// Smallest 1-2-5 x 10^k >= v (v > 0).
double nice_ceiling(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= v * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}
}  // namespace

HudLayout compute_layout(int width, int height) {
  const double w = std::max(width, 1);
  const double h = std::max(height, 1);
  HudLayout l;
  const double top_y0 = std::max(h - kTopBand_px, 0.0);
  const double chart = std::min(kTopBand_px - 2 * kMargin_px, 0.3 * w);
  l.potdrop_chart = {w - kMargin_px - chart, h - kMargin_px - chart, w - kMargin_px,
                     h - kMargin_px};
  l.top_left_text = {kMargin_px, top_y0, 0.3 * w, h - kMargin_px};
  l.top_middle_text = {0.3 * w, top_y0, 0.68 * w, h - kMargin_px};
  l.top_right_text = {0.68 * w, top_y0, std::max(l.potdrop_chart.x0 - kMargin_px, 0.68 * w),
                      h - kMargin_px};
  l.upper_panel = {kMargin_px, std::max(top_y0 - kUpperPanel_px, 0.0), w - kMargin_px,
                   std::max(top_y0 - kMargin_px, 0.0)};
  l.bottom_panel = {kMargin_px, kMargin_px, w - kMargin_px,
                    std::min(kMargin_px + kBottomPanel_px, h)};
  l.view3d = {0, std::min(l.bottom_panel.y1 + kMargin_px, h), w,
              std::max(l.upper_panel.y0 - kMargin_px, std::min(l.bottom_panel.y1 + kMargin_px, h))};
  l.status_box = {0.15 * w, std::max(l.view3d.y1 - 30, l.view3d.y0), 0.85 * w, l.view3d.y1};
  // The help box fits its text (title + one line per binding) and sits over the 3-D view.
  const double help_h = std::min(0.9 * h, 470.0);
  l.help_box = {0.2 * w, 0.5 * (h - help_h), 0.8 * w, 0.5 * (h + help_h)};
  return l;
}

double time_to_x(const Rect& panel, double t_s, double now_s, double half_span_s) {
  if (!(half_span_s > 0)) return panel.x_mid();
  return panel.x_mid() + (t_s - now_s) / half_span_s * 0.5 * panel.width();
}

AxisRange linear_axis(const std::vector<double>& values, double floor_max) {
  double vmax = floor_max;
  for (const double v : values)
    if (std::isfinite(v)) vmax = std::max(vmax, v);
  AxisRange a;
  a.min = 0;
  a.max = vmax > 0 ? nice_ceiling(vmax) : 1.0;
  return a;
}

AxisRange log_axis(const std::vector<double>& values, double lo, double hi) {
  double vmin = lo, vmax = hi;
  for (const double v : values) {
    if (!std::isfinite(v) || v <= 0) continue;
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
  AxisRange a;
  a.log = true;
  a.min = std::pow(10.0, std::floor(std::log10(vmin)));
  a.max = std::pow(10.0, std::ceil(std::log10(vmax)));
  if (a.max <= a.min) a.max = a.min * 10;
  return a;
}

double value_to_y(const Rect& panel, const AxisRange& axis, double v) {
  if (!std::isfinite(v)) return std::nan("");
  double f;
  if (axis.log) {
    if (v <= 0) return std::nan("");
    f = (std::log10(v) - std::log10(axis.min)) / (std::log10(axis.max) - std::log10(axis.min));
  } else {
    f = (v - axis.min) / (axis.max - axis.min);
  }
  return panel.y0 + std::clamp(f, 0.0, 1.0) * panel.height();
}

std::vector<Spoke> potdrop_spokes(const Rect& chart, const std::vector<double>& potdrops_V,
                                  double* scale_V) {
  double scale = 0;
  for (const double v : potdrops_V)
    if (std::isfinite(v)) scale = std::max(scale, std::abs(v));
  if (scale_V) *scale_V = scale;
  const double r_outer = 0.5 * std::min(chart.width(), chart.height());
  const double r_inner = 0.18 * r_outer;
  std::vector<Spoke> spokes;
  spokes.reserve(potdrops_V.size());
  const double n = static_cast<double>(std::max<std::size_t>(potdrops_V.size(), 1));
  for (std::size_t w = 0; w < potdrops_V.size(); ++w) {
    const double v = potdrops_V[w];
    Spoke s;
    s.angle_rad = 2 * kPi * static_cast<double>(w) / n;
    s.r_inner_px = r_inner;
    s.negative = v < 0;
    s.r_outer_px = (std::isfinite(v) && scale > 0)
                       ? r_inner + std::abs(v) / scale * (r_outer - r_inner)
                       : r_inner;
    spokes.push_back(s);
  }
  return spokes;
}

}  // namespace ves::viewer
