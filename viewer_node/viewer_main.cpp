// viewer_node: the remote 3-D viewer of vesvision (issue 7, docs/viewer.md).
//
// A freeglut program: each frame it polls the DDS link (SceneLink) into the ViewerModel, draws
// it (Renderer) and, if asked, writes the frame (record_frames, --screenshot). Keys go through
// the model's routing: local ones act at once, the others become UserRequests to the sim.
#include <GL/freeglut.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "dds_security.hpp"
#include "demo_scene.hpp"
#include "image_file.hpp"
#include "renderer.hpp"
#include "scene_link.hpp"
#include "viewer_model.hpp"
#include "viewer_options.hpp"

namespace {

using ves::viewer::ViewerModel;
using SteadyClock = std::chrono::steady_clock;

volatile std::sig_atomic_t g_signal = 0;
void on_signal(int sig) {
  g_signal = sig;
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// Everything the GLUT callbacks share (GLUT has no user pointer).
struct App {
  ves::viewer::ViewerOptions options;
  std::unique_ptr<ViewerModel> model;
  std::unique_ptr<ves::viewer::SceneLink> link;
  std::unique_ptr<ves::viewer::Renderer> renderer;
  SteadyClock::time_point start;
  int width = 0, height = 0;
  std::string title;
  std::uint64_t frames = 0;           // frames drawn
  std::uint64_t frames_recorded = 0;  // record_frames counter (files numbered from 1)
  bool record_dir_ready = false;      // options.record_dir exists (created on first use)
  long frames_since_condition = -1;   // -1: the --exit-when condition has not held yet
  std::size_t keys_pressed = 0;       // --press-keys progress
  double first_scene_wall_s = -1;     // wall time of the first Scene [s]
  double cpu_at_first_scene_s = 0;
  std::uint64_t frames_at_first_scene = 0;
  int exit_code = 0;
  bool leaving = false;
  // Redraw on change: a frame is drawn when something new arrived (Scene, key answer, link
  // state), on input, and at least every kIdleRedraw_s; --redraw always draws at the --fps cap.
  bool dirty = true;
  double last_draw_wall_s = -1e9;
  ves::viewer::LinkState last_link = ves::viewer::LinkState::kWaiting;
  std::size_t deferred_seen = 0;
  double wall() const { return std::chrono::duration<double>(SteadyClock::now() - start).count(); }
};
App* g_app = nullptr;

// Creates options.record_dir if it does not exist; false (and a message) if it cannot.
bool ensure_record_dir(App& app) {
  if (app.record_dir_ready) return true;
  const std::string& dir = app.options.record_dir;
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0 && mkdir(dir.c_str(), 0755) != 0) {
    std::fprintf(stderr, "viewer_node: record_frames: cannot create directory '%s'\n", dir.c_str());
    return false;
  }
  app.record_dir_ready = true;
  return true;
}

void leave(int code) {
  if (g_app->leaving) return;
  g_app->leaving = true;
  g_app->exit_code = code;
  glutLeaveMainLoop();
}

void send_key(unsigned char key) {
  App& app = *g_app;
  const double now = app.wall();
  const std::string text = app.model->press_key(key, now);
  if (!text.empty() && app.link) app.link->send_key(text, app.model->scene().data.time_s);
  if (app.model->quit_requested()) leave(0);
}

constexpr double kIdleRedraw_s = 0.5;  // redraw at least this often (status texts change)

// Pulls everything new from DDS (or the demo generator) into the model; true if the picture
// changed.
bool update_model() {
  App& app = *g_app;
  const double now = app.wall();
  bool changed = false;
  if (!app.options.demo.empty()) {
    changed = true;
    const double sim_t = 3 * 3600.0 + 60.0 * now;  // demo: one sim minute per wall second
    if (app.options.demo == "rig")
      app.model->on_scene(ves::viewer::make_rig_scene({}, sim_t), now);
    else
      app.model->on_scene(ves::viewer::make_lua_scene({}, now), now);
  } else if (app.link) {
    ves::viewer::SceneSnapshot snap;
    app.model->on_writers_matched(app.link->scene_writers_matched(), now);
    if (app.link->poll_scene(snap)) {
      app.model->on_scene(snap, now);
      changed = true;
    }
    for (const auto& answer : app.link->poll_key_answers())
      app.model->on_key_answer(answer.key, answer.handled, now);
  }
  app.model->tick(now);
  if (app.model->deferred_keys_applied().size() != app.deferred_seen) {
    app.deferred_seen = app.model->deferred_keys_applied().size();
    changed = true;
  }
  const auto link = app.model->link_state(now);
  if (link != app.last_link) {
    app.last_link = link;
    changed = true;
  }
  if (app.first_scene_wall_s < 0 && app.model->has_scene()) {
    app.first_scene_wall_s = now;
    app.cpu_at_first_scene_s = cpu_seconds();
    app.frames_at_first_scene = app.frames;
  }
  const std::string title = app.model->window_title();
  if (title != app.title) {
    glutSetWindowTitle(title.c_str());
    app.title = title;
  }
  return changed;
}

bool exit_condition_holds() {
  App& app = *g_app;
  switch (app.options.exit_when) {
    case ves::viewer::ExitWhen::kStart:
      return true;
    case ves::viewer::ExitWhen::kScene:
      return app.model->has_scene();
    case ves::viewer::ExitWhen::kLost:
      return app.model->link_state(app.wall()) == ves::viewer::LinkState::kLost;
  }
  return false;
}

void display() {
  App& app = *g_app;
  if (app.leaving) return;
  app.dirty = false;
  app.last_draw_wall_s = app.wall();
  app.renderer->draw(*app.model, app.width, app.height, app.last_draw_wall_s);
  ++app.frames;
  if (app.frames_since_condition < 0 && exit_condition_holds()) app.frames_since_condition = 0;
  if (app.frames_since_condition >= 0) ++app.frames_since_condition;
  const bool last_frame = app.options.exit_after_frames > 0 &&
                          app.frames_since_condition >= app.options.exit_after_frames;
  // record_frames from the command line or, without a flag there, from the latest Scene.
  const bool record = app.model->record_frames();
  if (record && !ensure_record_dir(app)) {
    leave(4);
    return;
  }
  try {
    if (record || (last_frame && !app.options.screenshot.empty())) {
      const auto image = ves::viewer::image_from_bottom_up(
          app.width, app.height, app.renderer->read_pixels(app.width, app.height));
      if (record)
        ves::viewer::write_image(
            ves::viewer::frame_file_name(app.options.record_dir, ++app.frames_recorded,
                                         app.options.record_format),
            image);
      if (last_frame && !app.options.screenshot.empty())
        ves::viewer::write_image(app.options.screenshot, image);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viewer_node: %s\n", e.what());
    leave(4);
    return;
  }
  glutSwapBuffers();
  if (last_frame) leave(app.exit_code);
}

// Input changes the picture: draw at once.
void touch() {
  g_app->dirty = true;
  glutPostRedisplay();
}

void reshape(int w, int h) {
  g_app->width = w;
  g_app->height = h;
  touch();
}

void keyboard(unsigned char key, int, int) {
  send_key(key);
  touch();
}

void special(int key, int, int) {
  touch();
  using ves::viewer::SpecialKey;
  switch (key) {
    case GLUT_KEY_LEFT:
      g_app->model->press_special_key(SpecialKey::kLeft);
      break;
    case GLUT_KEY_RIGHT:
      g_app->model->press_special_key(SpecialKey::kRight);
      break;
    case GLUT_KEY_UP:
      g_app->model->press_special_key(SpecialKey::kUp);
      break;
    case GLUT_KEY_DOWN:
      g_app->model->press_special_key(SpecialKey::kDown);
      break;
    case GLUT_KEY_PAGE_UP:
      g_app->model->press_special_key(SpecialKey::kPageUp);
      break;
    case GLUT_KEY_PAGE_DOWN:
      g_app->model->press_special_key(SpecialKey::kPageDown);
      break;
    default:
      break;
  }
}

// Mouse: left drag rotates, right drag zooms, the wheel (buttons 3/4) zooms.
int g_drag_button = -1, g_drag_x = 0, g_drag_y = 0;
void mouse(int button, int state, int x, int y) {
  touch();
  if (state == GLUT_DOWN && (button == 3 || button == 4)) {
    g_app->model->camera().zoom(button == 3 ? 1 / 1.1 : 1.1);
    return;
  }
  g_drag_button = state == GLUT_DOWN ? button : -1;
  g_drag_x = x;
  g_drag_y = y;
}
void motion(int x, int y) {
  touch();
  const int dx = x - g_drag_x, dy = y - g_drag_y;
  g_drag_x = x;
  g_drag_y = y;
  if (g_drag_button == GLUT_LEFT_BUTTON)
    g_app->model->camera().rotate(-0.4 * dx, 0.4 * dy);
  else if (g_drag_button == GLUT_RIGHT_BUTTON)
    g_app->model->camera().zoom(std::pow(1.01, dy));
}

void timer(int) {
  App& app = *g_app;
  if (g_signal != 0) return leave(0);
  if (app.options.timeout_s > 0 && app.wall() > app.options.timeout_s) {
    std::fprintf(stderr, "viewer_node: --timeout %.1f s passed (scenes received: %llu)\n",
                 app.options.timeout_s,
                 static_cast<unsigned long long>(app.model->scenes_received()));
    if (!app.options.screenshot.empty()) {
      app.options.exit_after_frames = 1;  // the next frame is written, then we leave
      app.frames_since_condition = 1;
      app.exit_code = 3;
      glutPostRedisplay();
      glutTimerFunc(
          200, [](int) { leave(3); }, 0);
      return;
    }
    return leave(3);
  }
  bool changed = update_model();
  // Scripted key presses (tests): one per timer tick once a Scene is there.
  if (app.model->has_scene() && app.keys_pressed < app.options.press_keys.size()) {
    send_key(static_cast<unsigned char>(app.options.press_keys[app.keys_pressed++]));
    changed = true;
  }
  if (app.leaving) return;
  if (changed || app.dirty || app.options.redraw_always ||
      app.wall() - app.last_draw_wall_s >= kIdleRedraw_s)
    glutPostRedisplay();
  const unsigned period_ms =
      app.options.fps > 0 ? static_cast<unsigned>(1000.0 / app.options.fps) : 0u;
  glutTimerFunc(period_ms, timer, 0);
}

void print_stats(const App& app) {
  const double wall = app.wall();
  const double cpu = cpu_seconds();
  std::printf("viewer_node stats: title \"%s\"\n", app.model->window_title().c_str());
  std::printf("viewer_node stats: frames %llu, scenes %llu, wall %.2f s, cpu %.2f s\n",
              static_cast<unsigned long long>(app.frames),
              static_cast<unsigned long long>(app.model->scenes_received()), wall, cpu);
  if (app.first_scene_wall_s >= 0) {
    const double span = wall - app.first_scene_wall_s;
    const double frames = static_cast<double>(app.frames - app.frames_at_first_scene);
    std::printf(
        "viewer_node stats: first scene after %.3f s; since then %.1f frames/s, "
        "cpu share %.1f %%\n",
        app.first_scene_wall_s, span > 0 ? frames / span : 0.0,
        span > 0 ? 100.0 * (cpu - app.cpu_at_first_scene_s) / span : 0.0);
  }
  std::printf(
      "viewer_node stats: fog %s, help %s, deferred keys applied \"%s\", invalid values "
      "%d, link %s\n",
      app.model->fog() ? "on" : "off", app.model->help_visible() ? "on" : "off",
      app.model->deferred_keys_applied().c_str(), app.model->invalid_values(),
      app.model->link_state(wall) == ves::viewer::LinkState::kLost ? "lost" : "ok");
  std::printf("viewer_node stats: record_frames %s, frames recorded %llu\n",
              app.model->record_frames() ? "on" : "off",
              static_cast<unsigned long long>(app.frames_recorded));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  App app;
  app.start = SteadyClock::now();
  g_app = &app;
  try {
    app.options =
        ves::viewer::parse_viewer_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (app.options.help) {
    std::fputs(ves::viewer::viewer_usage().c_str(), stdout);
    return 0;
  }
  // --record-frames DIR: a directory that cannot be made is a command-line error.
  if (app.options.record_frames.value_or(false) && !ensure_record_dir(app)) return 2;
  // Secure mode: a bad security folder is explained before anything else (no display needed).
  if (!app.options.dds.security_dir.empty()) {
    try {
      ves::dds::check_security(app.options.dds.security_dir, app.options.dds.partition,
                               app.options.dds.domain_id);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "viewer_node: %s\n", e.what());
      return 4;
    }
  }
  const char* display_env = std::getenv("DISPLAY");
  if (display_env == nullptr || *display_env == '\0') {
    std::fprintf(stderr,
                 "viewer_node: no X display (DISPLAY is not set); run it on a desktop or "
                 "under xvfb-run\n");
    return 4;
  }

  ves::viewer::ModelConfig mc;
  mc.fog = app.options.fog;
  mc.record_frames = app.options.record_frames;
  mc.show_help = app.options.show_help;
  mc.lost_after_s = app.options.lost_after_s;
  mc.camera_distance_m = app.options.camera_distance_m;
  mc.fixed_panel_half_span_s = app.options.panel_half_span_s;
  app.model = std::make_unique<ViewerModel>(mc);
  if (app.options.demo.empty()) {
    try {
      app.link = std::make_unique<ves::viewer::SceneLink>(app.options.dds);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "viewer_node: %s\n", e.what());
      return 4;
    }
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  int glut_argc = 1;
  char* glut_argv[] = {argv[0], nullptr};
  glutInit(&glut_argc, glut_argv);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(app.options.width, app.options.height);
  app.width = app.options.width;
  app.height = app.options.height;
  app.title = app.model->window_title();
  glutCreateWindow(app.title.c_str());
  app.renderer = std::make_unique<ves::viewer::Renderer>();
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutSpecialFunc(special);
  glutMouseFunc(mouse);
  glutMotionFunc(motion);
  glutTimerFunc(0, timer, 0);
  glutMainLoop();

  if (app.options.stats) print_stats(app);
  app.renderer.reset();
  app.link.reset();  // leave DDS cleanly: the sim sees the viewer go at once
  return app.exit_code;
}
