// Draws a ViewerModel with OpenGL 1.x immediate mode (freeglut + GLU; text with
// glutBitmapString). Needs a current GL context; holds no scene state of its own.
#pragma once

#include <cstdint>
#include <vector>

#include "hud_layout.hpp"
#include "viewer_model.hpp"

namespace ves::viewer {

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // One full frame into the current (back) buffer of a width x height window.
  void draw(const ViewerModel& model, int width, int height, double wall_s);
  // The drawn frame as packed RGB rows, bottom row first (glReadPixels of the back buffer).
  std::vector<std::uint8_t> read_pixels(int width, int height) const;

 private:
  void draw_3d(const ViewerModel& model, const Rect& view);
  void draw_bodies(const ViewerModel& model, const Rect& view);
  void draw_hud(const ViewerModel& model, const HudLayout& layout, int width, int height,
                double wall_s);
  void draw_top_texts(const ViewerModel& model, const HudLayout& layout);
  void draw_potdrop_chart(const ViewerModel& model, const Rect& chart);
  void draw_thrust_panel(const ViewerModel& model, const Rect& panel);
  void draw_solar_wind_panel(const ViewerModel& model, const Rect& panel);
  void draw_help(const HudLayout& layout, int width, int height);
  void* quadric_ = nullptr;  // GLUquadric (void*: no GLU in this header)
};

}  // namespace ves::viewer
