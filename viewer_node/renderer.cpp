// OpenGL drawing of the viewer (see renderer.hpp). Immediate mode keeps the code short; the
// 70 x 30-point rig is a few thousand vertices per frame, far below what even software GL
// (Mesa llvmpipe) draws at interactive rates.
#include "renderer.hpp"

#include <GL/freeglut.h>
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <utility>

#include "viewer_colours.hpp"

namespace ves::viewer {

namespace {

using colours::Rgb;
constexpr double kPi = 3.14159265358979323846;
constexpr double kFovY_deg = 40.0;
void* const kFont = GLUT_BITMAP_HELVETICA_12;
void* const kTitleFont = GLUT_BITMAP_HELVETICA_18;
constexpr double kLine_px = 15;  // text line height

void colour(const Rgb& c, float alpha = 1.0f) {
  glColor4f(c.r, c.g, c.b, alpha);
}

bool finite3(const Vec3d& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// A polyline as GL_LINE_STRIP pieces, broken at non-finite points (bad input is skipped).
void line_strip(const Polyline& line) {
  bool open = false;
  for (const auto& p : line) {
    if (!finite3(p)) {
      if (open) glEnd();
      open = false;
      continue;
    }
    if (!open) glBegin(GL_LINE_STRIP);
    open = true;
    glVertex3d(p[0], p[1], p[2]);
  }
  if (open) glEnd();
}

int text_width(void* font, const std::string& s) {
  return glutBitmapLength(font, reinterpret_cast<const unsigned char*>(s.c_str()));
}

// Splits one line into lines no wider than max_px, at spaces where possible.
std::vector<std::string> wrap(const std::string& line, double max_px, void* font = kFont) {
  std::vector<std::string> out;
  std::string cur;
  std::size_t i = 0;
  while (i <= line.size()) {
    const std::size_t space = line.find(' ', i);
    const std::size_t end = space == std::string::npos ? line.size() : space;
    std::string word = line.substr(i, end - i);
    const std::string candidate = cur.empty() ? word : cur + " " + word;
    if (cur.empty() || text_width(font, candidate) <= max_px) {
      cur = candidate;
    } else {
      out.push_back(cur);
      cur = word;
    }
    // A single word wider than the column is cut by characters.
    while (text_width(font, cur) > max_px && cur.size() > 1) {
      std::size_t n = cur.size();
      while (n > 1 && text_width(font, cur.substr(0, n)) > max_px) --n;
      out.push_back(cur.substr(0, n));
      cur = cur.substr(n);
    }
    i = end + 1;
  }
  if (!cur.empty() || out.empty()) out.push_back(cur);
  return out;
}

void text(double x, double y, const std::string& s, void* font = kFont) {
  glRasterPos2d(x, y);
  glutBitmapString(font, reinterpret_cast<const unsigned char*>(s.c_str()));
}

void text_right(double x_right, double y, const std::string& s, void* font = kFont) {
  text(x_right - text_width(font, s), y, s, font);
}

void text_centred(double x_mid, double y, const std::string& s, void* font = kFont) {
  text(x_mid - 0.5 * text_width(font, s), y, s, font);
}

void fill_rect(const Rect& r) {
  glBegin(GL_QUADS);
  glVertex2d(r.x0, r.y0);
  glVertex2d(r.x1, r.y0);
  glVertex2d(r.x1, r.y1);
  glVertex2d(r.x0, r.y1);
  glEnd();
}

void outline_rect(const Rect& r) {
  glBegin(GL_LINE_LOOP);
  glVertex2d(r.x0 + 0.5, r.y0 + 0.5);
  glVertex2d(r.x1 - 0.5, r.y0 + 0.5);
  glVertex2d(r.x1 - 0.5, r.y1 - 0.5);
  glVertex2d(r.x0 + 0.5, r.y1 - 0.5);
  glEnd();
}

void scissor(const Rect& r) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<GLint>(r.x0), static_cast<GLint>(r.y0),
            static_cast<GLsizei>(std::max(r.width(), 0.0)),
            static_cast<GLsizei>(std::max(r.height(), 0.0)));
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : s) {
    if (c == '\n') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty() || out.empty()) out.push_back(cur);
  return out;
}

std::string format_duration(double t_s) {
  if (!std::isfinite(t_s)) return "n/a";
  char buf[64];
  const double a = std::abs(t_s);
  const long total = static_cast<long>(a);
  const long d = total / 86400, h = (total / 3600) % 24, m = (total / 60) % 60, s = total % 60;
  if (d > 0)
    std::snprintf(buf, sizeof buf, "%s%ld d %02ld:%02ld:%02ld", t_s < 0 ? "-" : "", d, h, m, s);
  else
    std::snprintf(buf, sizeof buf, "%s%02ld:%02ld:%02ld", t_s < 0 ? "-" : "", h, m, s);
  return buf;
}

// Unix time -> "2000-01-01 03:25:00 UTC".
std::string format_utc(double unix_s) {
  if (!std::isfinite(unix_s)) return "n/a";
  const std::time_t t = static_cast<std::time_t>(std::floor(unix_s));
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

std::string format_si(double v, const char* unit) {
  if (!std::isfinite(v)) return std::string("n/a ") + unit;
  char buf[64];
  const double a = std::abs(v);
  if (a >= 1e3 && a < 1e6)
    std::snprintf(buf, sizeof buf, "%.2f k%s", v / 1e3, unit);
  else if (a >= 1e6)
    std::snprintf(buf, sizeof buf, "%.2f M%s", v / 1e6, unit);
  else if (a > 0 && a < 1e-3)
    std::snprintf(buf, sizeof buf, "%.2f u%s", v * 1e6, unit);
  else if (a > 0 && a < 1)
    std::snprintf(buf, sizeof buf, "%.2f m%s", v * 1e3, unit);
  else
    std::snprintf(buf, sizeof buf, "%.2f %s", v, unit);
  return buf;
}

// Body -> world rotation of a unit quaternion (s, x, y, z), column-major for glMultMatrixd.
void quaternion_matrix(const std::array<double, 4>& q_in, double m[16]) {
  double s = q_in[0], x = q_in[1], y = q_in[2], z = q_in[3];
  const double n = std::sqrt(s * s + x * x + y * y + z * z);
  if (!(n > 0) || !std::isfinite(n)) {
    s = 1;
    x = y = z = 0;
  } else {
    s /= n;
    x /= n;
    y /= n;
    z /= n;
  }
  const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y)},
                          {2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x)},
                          {2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y)}};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row)
      m[c * 4 + row] = (c < 3 && row < 3) ? r[row][c] : (c == row ? 1.0 : 0.0);
}

}  // namespace

Renderer::Renderer() = default;

Renderer::~Renderer() {
  if (quadric_) gluDeleteQuadric(static_cast<GLUquadric*>(quadric_));
}

void Renderer::draw(const ViewerModel& model, int width, int height, double wall_s) {
  const HudLayout layout = compute_layout(width, height);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(colours::kBackground.r, colours::kBackground.g, colours::kBackground.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (model.has_scene()) draw_3d(model, layout.view3d);
  draw_hud(model, layout, width, height, wall_s);
}

std::vector<std::uint8_t> Renderer::read_pixels(int width, int height) const {
  std::vector<std::uint8_t> rgb(3u * static_cast<std::size_t>(width) *
                                static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  return rgb;
}

void Renderer::draw_3d(const ViewerModel& model, const Rect& view) {
  const SceneData& s = model.scene().data;
  const Camera& cam = model.camera();
  const double R = model.scene_radius_m();
  const double d = cam.distance_m;

  glViewport(static_cast<GLint>(view.x0), static_cast<GLint>(view.y0),
             static_cast<GLsizei>(view.width()), static_cast<GLsizei>(view.height()));
  scissor(view);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double near_m = std::max(d * 1e-3, d - 4 * R) * 0.5;
  gluPerspective(kFovY_deg, view.width() / std::max(view.height(), 1.0), near_m, d + 4 * R);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const Vec3d eye = cam.eye_m();
  gluLookAt(eye[0], eye[1], eye[2], 0, 0, 0, 0, 0, 1);

  glEnable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  if (model.fog()) {
    // Linear depth fog over the rig's depth range (Table 1 "fog"): the far side fades.
    const float fog_colour[4] = {colours::kBackground.r, colours::kBackground.g,
                                 colours::kBackground.b, 1};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glFogf(GL_FOG_START, static_cast<float>(std::max(d - 0.6 * R, 0.0)));
    glFogf(GL_FOG_END, static_cast<float>(d + 2.5 * R));
  } else {
    glDisable(GL_FOG);
  }

  glLineWidth(1.0f);
  colour(colours::kTether);
  for (const auto& line : s.tethers) line_strip(line);
  colour(colours::kAuxTether);
  for (const auto& line : s.auxtethers) line_strip(line);
  colour(colours::kExtraTether);
  for (const auto& line : s.extratethers) line_strip(line);

  glPointSize(5.0f);
  colour(colours::kRemoteUnit);
  glBegin(GL_POINTS);
  for (const auto& p : s.remote_units_m)
    if (finite3(p)) glVertex3d(p[0], p[1], p[2]);
  glEnd();
  if (finite3(s.spacecraft_m)) {
    glPointSize(7.0f);
    colour(colours::kSpacecraft);
    glBegin(GL_POINTS);
    glVertex3d(s.spacecraft_m[0], s.spacecraft_m[1], s.spacecraft_m[2]);
    glEnd();
  }

  if (model.kind() == ModelKind::kBodies) {
    // VESVISION-v3: the violet scale box from (-1 km, -1 km) to (+1 km, +1 km) in z = 0.
    colour(colours::kScaleBox);
    glLineWidth(2.0f);
    glBegin(GL_LINE_LOOP);
    glVertex3d(-1000, -1000, 0);
    glVertex3d(1000, -1000, 0);
    glVertex3d(1000, 1000, 0);
    glVertex3d(-1000, 1000, 0);
    glEnd();
    glLineWidth(1.0f);
    draw_bodies(model, view);
  }

  // The blue arrow of the instantaneous solar wind direction, through the centre of mass.
  const Vec3d& w = s.wind_direction;
  const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (std::isfinite(wn) && wn > 0) {
    const Vec3d u{w[0] / wn, w[1] / wn, w[2] / wn};
    const double half = 0.45 * R;
    glDisable(GL_FOG);
    glDisable(GL_DEPTH_TEST);  // always visible, drawn over the tethers
    colour(colours::kWindArrow);
    glLineWidth(4.0f);
    glBegin(GL_LINES);
    glVertex3d(-half * u[0], -half * u[1], -half * u[2]);
    glVertex3d(half * u[0], half * u[1], half * u[2]);
    glEnd();
    glLineWidth(1.0f);
    // Cone head: rotate +z onto u.
    if (!quadric_) quadric_ = gluNewQuadric();
    glPushMatrix();
    glTranslated(half * u[0], half * u[1], half * u[2]);
    const double angle_deg = std::acos(std::clamp(u[2], -1.0, 1.0)) * 180.0 / kPi;
    if (std::abs(u[2]) < 1 - 1e-12)
      glRotated(angle_deg, -u[1], u[0], 0);
    else if (u[2] < 0)
      glRotated(180, 1, 0, 0);
    gluCylinder(static_cast<GLUquadric*>(quadric_), 0.06 * R, 0, 0.18 * R, 16, 1);
    glPopMatrix();
    glEnable(GL_DEPTH_TEST);
  }
  glDisable(GL_FOG);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
}

void Renderer::draw_bodies(const ViewerModel& model, const Rect& view) {
  const SceneData& s = model.scene().data;
  const Vec3d eye = model.camera().eye_m();
  // Pixels per metre at unit distance: bodies smaller than a few pixels become markers, so
  // every body shows in its colour at any zoom (a 1 m box is invisible at 7 km otherwise).
  const double px_per_m_at_1m = 0.5 * view.height() / std::tan(0.5 * kFovY_deg * kPi / 180.0);
  if (!quadric_) quadric_ = gluNewQuadric();
  auto* quadric = static_cast<GLUquadric*>(quadric_);

  const float light_dir[4] = {static_cast<float>(eye[0]), static_cast<float>(eye[1]),
                              static_cast<float>(eye[2]) + static_cast<float>(0.5 * eye[2]), 0};
  const float ambient[4] = {0.35f, 0.35f, 0.35f, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

  std::vector<const SceneBodyData*> markers;
  for (const auto& b : s.bodies) {
    if (!finite3(b.position_m)) continue;
    const Vec3d& p = b.position_m;
    const double dist =
        std::sqrt((p[0] - eye[0]) * (p[0] - eye[0]) + (p[1] - eye[1]) * (p[1] - eye[1]) +
                  (p[2] - eye[2]) * (p[2] - eye[2]));
    const Vec3d size = finite3(b.size_m) ? b.size_m : Vec3d{0, 0, 0};
    double extent;  // largest half-size [m]
    if (b.type == "box")
      extent = 0.5 * std::max({std::abs(size[0]), std::abs(size[1]), std::abs(size[2])});
    else if (b.type == "cylinder")
      extent = std::max(std::abs(size[0]), 0.5 * std::abs(size[1]));
    else
      extent = 0;
    if (b.type == "pointmass" || extent * px_per_m_at_1m / std::max(dist, 1e-9) < 2.5) {
      markers.push_back(&b);
      continue;
    }
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    glColor3d(b.colour_rgb[0], b.colour_rgb[1], b.colour_rgb[2]);
    double m[16];
    quaternion_matrix(b.attitude_q, m);
    glPushMatrix();
    glTranslated(p[0], p[1], p[2]);
    glMultMatrixd(m);
    if (b.type == "box") {
      glScaled(std::max(std::abs(size[0]), 1e-9), std::max(std::abs(size[1]), 1e-9),
               std::max(std::abs(size[2]), 1e-9));
      glutSolidCube(1.0);
    } else {  // cylinder: radius size[0], height size[1] along body z, centred
      const double r = std::abs(size[0]), h = std::abs(size[1]);
      glTranslated(0, 0, -0.5 * h);
      gluCylinder(quadric, r, r, h, 24, 1);
      gluDisk(quadric, 0, r, 24, 1);
      glTranslated(0, 0, h);
      gluDisk(quadric, 0, r, 24, 1);
    }
    glPopMatrix();
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
  }
  glPointSize(6.0f);
  glDepthFunc(GL_LEQUAL);  // a marker at a tether's end point wins over the line
  glBegin(GL_POINTS);
  for (const auto* b : markers) {
    glColor3d(b->colour_rgb[0], b->colour_rgb[1], b->colour_rgb[2]);
    glVertex3d(b->position_m[0], b->position_m[1], b->position_m[2]);
  }
  glEnd();
  glDepthFunc(GL_LESS);
}

void Renderer::draw_hud(const ViewerModel& model, const HudLayout& layout, int width, int height,
                        double wall_s) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

  draw_top_texts(model, layout);
  draw_potdrop_chart(model, layout.potdrop_chart);
  draw_thrust_panel(model, layout.upper_panel);
  draw_solar_wind_panel(model, layout.bottom_panel);

  const std::string status = model.status_text(wall_s);
  if (!status.empty()) {
    const bool lost = model.link_state(wall_s) == LinkState::kLost;
    colour(lost ? colours::kStatusLost : colours::kStatusWarn, 0.9f);
    fill_rect(layout.status_box);
    colour(colours::kText);
    text_centred(layout.status_box.x_mid(), layout.status_box.y_mid() - 4, status);
  }
  if (model.help_visible()) draw_help(layout, width, height);
  glDisable(GL_BLEND);
}

void Renderer::draw_top_texts(const ViewerModel& model, const HudLayout& layout) {
  const SceneData& s = model.scene().data;
  const bool have = model.has_scene();
  // Top left: the time of the solar wind conditions and the latest rotation period.
  double y = layout.top_left_text.y1 - 14;
  const double x = layout.top_left_text.x0;
  colour(colours::kText);
  if (have && model.scene().solar_wind_epoch_s > 0)
    text(x, y, "Solar wind: " + format_utc(model.scene().solar_wind_epoch_s + s.time_s));
  else
    text(x, y, "Solar wind: synthetic");
  y -= kLine_px;
  text(x, y, "Sim time: " + (have ? format_duration(s.time_s) : std::string("-")));
  y -= kLine_px;
  char buf[128];
  if (have && std::isfinite(s.spin_period_s) && s.spin_period_s > 0)
    std::snprintf(buf, sizeof buf, "Rotation period: %.1f s", s.spin_period_s);
  else
    std::snprintf(buf, sizeof buf, "Rotation period: -");
  text(x, y, buf);

  // Top middle: the info string (vesSetInfoString) and the write_message text.
  // Long lines wrap to the column. The message (what the flight software is doing now) keeps
  // its lines; the info string gets the lines left above it, and what does not fit is left out.
  y = layout.top_middle_text.y1 - 14;
  const double xm = layout.top_middle_text.x_mid();
  const double column_px = layout.top_middle_text.width() - 8;
  const double y_last = layout.top_middle_text.y0 + 4;
  const std::size_t band_lines =
      y < y_last ? 0 : static_cast<std::size_t>((y - y_last) / kLine_px) + 1;
  auto wrapped = [&](const std::string& block) {
    std::vector<std::string> pieces;
    if (!have || block.empty()) return pieces;  // no line at all, not an empty one
    for (const auto& line : split_lines(block))
      for (auto& piece : wrap(line, column_px)) pieces.push_back(std::move(piece));
    return pieces;
  };
  const std::vector<std::string> info = wrapped(s.info), message = wrapped(s.message);
  const std::size_t message_lines = std::min(message.size(), band_lines);
  const std::size_t info_lines = std::min(info.size(), band_lines - message_lines);
  colour(colours::kInfoText);
  for (std::size_t i = 0; i < info_lines; ++i, y -= kLine_px) text_centred(xm, y, info[i]);
  colour(colours::kMessageText);
  for (std::size_t i = 0; i < message_lines; ++i, y -= kLine_px) text_centred(xm, y, message[i]);

  // Top right: delta-v, gun voltage (the chart is drawn next to them).
  y = layout.top_right_text.y1 - 14;
  const double xr = layout.top_right_text.x1;
  colour(colours::kText);
  const auto& dv = s.delta_v_m_s;
  const double dv_abs = std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
  text_right(xr, y, "Delta-v: " + (have ? format_si(dv_abs, "m/s") : std::string("-")));
  y -= kLine_px;
  text_right(xr, y, "Gun voltage: " + (have ? format_si(s.gun_voltage_V, "V") : std::string("-")));
  y -= kLine_px;
  double scale = 0;
  potdrop_spokes(layout.potdrop_chart, s.potdrops_V, &scale);
  colour(colours::kPotdrop);
  if (have && !s.potdrops_V.empty())
    text_right(
        xr, y,
        "Potdrops (" + std::to_string(s.potdrops_V.size()) + "): max " + format_si(scale, "V"));
}

void Renderer::draw_potdrop_chart(const ViewerModel& model, const Rect& chart) {
  const double cx = chart.x_mid(), cy = chart.y_mid();
  const double R = 0.5 * std::min(chart.width(), chart.height());
  colour(colours::kPanelBorder, 0.8f);
  glBegin(GL_LINE_LOOP);
  for (int i = 0; i < 64; ++i)
    glVertex2d(cx + R * std::cos(2 * kPi * i / 64), cy + R * std::sin(2 * kPi * i / 64));
  glEnd();
  if (!model.has_scene()) return;
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  for (const Spoke& sp : potdrop_spokes(chart, model.scene().data.potdrops_V)) {
    colour(sp.negative ? colours::kPotdropNegative : colours::kPotdrop);
    const double c = std::cos(sp.angle_rad), s = std::sin(sp.angle_rad);
    glVertex2d(cx + sp.r_inner_px * c, cy + sp.r_inner_px * s);
    glVertex2d(cx + sp.r_outer_px * c, cy + sp.r_outer_px * s);
  }
  glEnd();
  glLineWidth(1.0f);
}

namespace {

void panel_frame(const Rect& panel) {
  colour(colours::kPanelBackground, 0.85f);
  fill_rect(panel);
  colour(colours::kPanelBorder);
  outline_rect(panel);
}

// Panel labels in the top-left corner over a dark backing box, so curves do not hide them.
void panel_labels(const Rect& panel, const std::vector<std::pair<Rgb, std::string>>& labels) {
  int widest = 0;
  for (const auto& l : labels) widest = std::max(widest, text_width(kFont, l.second));
  colour(colours::kPanelBackground, 0.8f);
  fill_rect({panel.x0 + 2, panel.y1 - 6 - 14.0 * static_cast<double>(labels.size()),
             panel.x0 + 10 + widest, panel.y1 - 2});
  double y = panel.y1 - 14;
  for (const auto& l : labels) {
    colour(l.first);
    text(panel.x0 + 6, y, l.second);
    y -= 14;
  }
}

void now_line(const Rect& panel) {
  colour(colours::kNow);
  glLineWidth(2.0f);
  glBegin(GL_LINES);
  glVertex2d(panel.x_mid(), panel.y0 + 1);
  glVertex2d(panel.x_mid(), panel.y1 - 1);
  glEnd();
  glLineWidth(1.0f);
}

// One history curve: (t, v) pairs -> a line strip broken at non-finite values.
template <class Sample, class Getter>
void history_curve(const Rect& panel, const std::vector<Sample>& samples, Getter value,
                   const AxisRange& axis, double now, double half_span) {
  bool open = false;
  for (const auto& s : samples) {
    const double y = value_to_y(panel, axis, value(s));
    if (!std::isfinite(y)) {
      if (open) glEnd();
      open = false;
      continue;
    }
    if (!open) glBegin(GL_LINE_STRIP);
    open = true;
    glVertex2d(time_to_x(panel, s.time_s, now, half_span), y);
  }
  if (open) glEnd();
}

}  // namespace

void Renderer::draw_thrust_panel(const ViewerModel& model, const Rect& panel) {
  panel_frame(panel);
  const auto& samples = model.thrust().samples();
  const double now = model.scene().data.time_s;
  const double half = model.panel_half_span_s();
  std::vector<double> thrust, voltage;
  for (const auto& s : samples) {
    thrust.push_back(s.thrust_N);
    voltage.push_back(s.gun_voltage_V);
  }
  const Rect plot{panel.x0 + 2, panel.y0 + 4, panel.x1 - 2, panel.y1 - 4};
  const AxisRange thrust_axis = linear_axis(thrust, 1e-3);
  const AxisRange voltage_axis = linear_axis(voltage, 1e3);
  if (model.has_scene() && std::isfinite(now)) {
    scissor(panel);
    glLineWidth(1.5f);
    colour(colours::kGunVoltage);
    history_curve(
        plot, samples, [](const ThrustSampleData& s) { return s.gun_voltage_V; }, voltage_axis, now,
        half);
    colour(colours::kThrust);
    history_curve(
        plot, samples, [](const ThrustSampleData& s) { return s.thrust_N; }, thrust_axis, now,
        half);
    glLineWidth(1.0f);
    glDisable(GL_SCISSOR_TEST);
  }
  now_line(panel);
  panel_labels(panel,
               {{colours::kThrust, "thrust, max " + format_si(thrust_axis.max, "N")},
                {colours::kGunVoltage, "gun voltage, max " + format_si(voltage_axis.max, "V")}});
  colour(colours::kText);
  text_right(panel.x1 - 6, panel.y1 - 14, "+-" + format_duration(half) + " around now");
}

void Renderer::draw_solar_wind_panel(const ViewerModel& model, const Rect& panel) {
  panel_frame(panel);
  const auto& samples = model.solar_wind().samples();
  const double now = model.scene().data.time_s;
  const double half = model.panel_half_span_s();
  std::vector<double> speed, density;
  for (const auto& s : samples) {
    speed.push_back(s.speed_m_s);
    density.push_back(s.density_m3);
  }
  const Rect plot{panel.x0 + 2, panel.y0 + 4, panel.x1 - 2, panel.y1 - 4};
  const AxisRange speed_axis = linear_axis(speed, 500e3);
  const AxisRange density_axis = log_axis(density, 1e6, 1e7);
  if (model.has_scene() && std::isfinite(now)) {
    scissor(panel);
    // Greyed areas where the original data had gaps: each filled sample covers half the way
    // to its neighbours.
    colour(colours::kGap);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!samples[i].filled) continue;
      const double t = samples[i].time_s;
      const double t_prev = i > 0 ? samples[i - 1].time_s : t;
      const double t_next = i + 1 < samples.size() ? samples[i + 1].time_s : t;
      const double x0 = time_to_x(panel, 0.5 * (t_prev + t), now, half);
      const double x1 = time_to_x(panel, 0.5 * (t + t_next), now, half);
      fill_rect({std::floor(x0), plot.y0, std::max(std::ceil(x1), std::floor(x0) + 1), plot.y1});
    }
    glLineWidth(1.5f);
    colour(colours::kDensity);
    history_curve(
        plot, samples, [](const SolarWindSampleData& s) { return s.density_m3; }, density_axis, now,
        half);
    colour(colours::kSpeed);
    history_curve(
        plot, samples, [](const SolarWindSampleData& s) { return s.speed_m_s; }, speed_axis, now,
        half);
    glLineWidth(1.0f);
    glDisable(GL_SCISSOR_TEST);
  }
  now_line(panel);
  char speed_label[128], density_label[128];
  std::snprintf(speed_label, sizeof speed_label, "solar wind speed 0 .. %.0f km/s (linear)",
                speed_axis.max / 1e3);
  std::snprintf(density_label, sizeof density_label, "density %.0e .. %.0e /m3 (log)",
                density_axis.min, density_axis.max);
  panel_labels(panel, {{colours::kSpeed, speed_label},
                       {colours::kDensity, density_label},
                       {colours::kGap, "grey: data gap (filled)"}});
  colour(colours::kText);
  text_right(panel.x1 - 6, panel.y1 - 14, "+-" + format_duration(half) + " around now");
}

void Renderer::draw_help(const HudLayout& layout, int width, int height) {
  // Dim the rest of the screen (seed section 3: "the rest of the graphics ... slightly dimmed").
  glColor4f(0, 0, 0, colours::kHelpDimAlpha);
  fill_rect({0, 0, static_cast<double>(width), static_cast<double>(height)});
  const Rect& box = layout.help_box;
  colour(colours::kHelpBox, 0.92f);
  fill_rect(box);
  colour(colours::kPanelBorder);
  outline_rect(box);
  colour(colours::kText);
  double y = box.y1 - 28;
  text_centred(box.x_mid(), y, "Key bindings (H: hide this help)", kTitleFont);
  y -= 26;
  const double x_keys = box.x0 + 20;
  const double x_desc = box.x0 + 0.36 * box.width();
  for (const auto& b : help_lines()) {
    if (y < box.y0 + 30) break;
    colour(b.sent_to_sim ? colours::kMessageText : colours::kText);
    text(x_keys, y, b.keys);
    colour(colours::kText);
    text(x_desc, y, b.description);
    y -= kLine_px + 2;
  }
  colour(colours::kMessageText);
  text(x_keys, box.y0 + 12, "yellow keys go to the simulation as UserRequests");
}

}  // namespace ves::viewer
