// End-to-end tests of viewer_node under Xvfb with software GL (Mesa llvmpipe): each test starts
// its own X server (Xvfb -displayfd picks a free display), fake_scene_pub on its own DDS domain
// and partition, and viewer_node with --screenshot, then checks the picture by pixel analysis:
// the colours of the rig, the panels and the help overlay in the regions where hud_layout.hpp
// puts them, the messages for a lost sim and for bad (NaN) input.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hud_layout.hpp"
#include "image_file.hpp"
#include "viewer_colours.hpp"
#include "viewer_options.hpp"

namespace ves::viewer {
namespace {

using colours::Rgb;
constexpr int kWidth = 1024, kHeight = 768;

// This process's scratch directory; removed at exit if the tests left it empty.
std::string temp_dir() {
  struct Dir {
    std::string path;
    Dir() {
      char tmpl[] = "/tmp/ves_viewer_xvfb_XXXXXX";
      const char* d = mkdtemp(tmpl);
      path = d ? d : "/tmp";
    }
    ~Dir() {
      std::error_code ignored;
      if (path != "/tmp") std::filesystem::remove(path, ignored);  // only if empty
    }
  };
  static const Dir dir;
  return dir.path;
}

// A child process with stdout+stderr to a file.
struct Child {
  pid_t pid = -1;
  std::string log;
  int status = -1;
  bool exited = false;

  // `cwd`: the child's working directory ("" = this process's).
  void start(const std::vector<std::string>& argv, const std::string& log_path,
             const std::vector<std::string>& env = {}, const std::string& cwd = "") {
    log = log_path;
    exited = false;  // a Child may be started again after stop(): the new process is live
    status = 0;
    pid = fork();
    if (pid == 0) {
      if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
      const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        dup2(fd, 1);
        dup2(fd, 2);
      }
      for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
      setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      execv(args[0], args.data());
      _exit(127);
    }
  }
  // Waits up to timeout; kills (SIGKILL) and returns false if it did not end.
  bool wait(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      if (waitpid(pid, &status, WNOHANG) == pid) {
        exited = true;
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    exited = true;
    return false;
  }
  int exit_code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
  void stop(int sig = SIGTERM) {
    if (pid > 0 && !exited) {
      kill(pid, sig);
      wait(10);
    }
  }
  std::string output() const {
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  ~Child() { stop(SIGKILL); }
};

// An X server of its own (no clash with parallel tests).
struct Xvfb {
  pid_t pid = -1;
  std::string display;
  Xvfb() {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid = fork();
    if (pid == 0) {
      close(fds[0]);
      const int devnull = open("/dev/null", O_WRONLY);
      dup2(devnull, 1);
      dup2(devnull, 2);
      const std::string fd = std::to_string(fds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24", "-nolisten",
             "tcp", "-noreset", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(fds[1]);
    char buf[32] = {0};
    std::size_t n = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    fcntl(fds[0], F_SETFL, O_NONBLOCK);
    while (std::chrono::steady_clock::now() < end && n < sizeof buf - 1) {
      const ssize_t r = read(fds[0], buf + n, sizeof buf - 1 - n);
      if (r > 0) {
        n += static_cast<std::size_t>(r);
        if (std::memchr(buf, '\n', n)) break;
      } else if (r == 0) {
        break;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    close(fds[0]);
    const int number = std::atoi(buf);
    if (n > 0) display = ":" + std::to_string(number);
  }
  ~Xvfb() {
    if (pid > 0) {
      kill(pid, SIGTERM);
      waitpid(pid, nullptr, 0);
    }
  }
};

// Is pixel p a shade k * c of colour c with k >= k_min (fog and dimming scale colours)?
bool is_shade_of(const std::uint8_t* p, const Rgb& c, double k_min, double tol = 26) {
  const double cr = 255 * c.r, cg = 255 * c.g, cb = 255 * c.b;
  const double k = (p[0] * cr + p[1] * cg + p[2] * cb) / (cr * cr + cg * cg + cb * cb);
  if (k < k_min || k > 1.08) return false;
  return std::abs(p[0] - k * cr) < tol && std::abs(p[1] - k * cg) < tol &&
         std::abs(p[2] - k * cb) < tol;
}

// Pixels of colour c (shade >= k_min) inside r (window coordinates, origin bottom-left).
int count(const Image& img, const Rect& r, const Rgb& c, double k_min = 0.85) {
  int n = 0;
  for (int y = static_cast<int>(r.y0); y < static_cast<int>(r.y1); ++y)
    for (int x = static_cast<int>(r.x0); x < static_cast<int>(r.x1); ++x)
      if (is_shade_of(img.pixel(x, img.height - 1 - y), c, k_min)) ++n;
  return n;
}

double mean_brightness(const Image& img, const Rect& r) {
  double sum = 0;
  long n = 0;
  for (int y = static_cast<int>(r.y0); y < static_cast<int>(r.y1); ++y)
    for (int x = static_cast<int>(r.x0); x < static_cast<int>(r.x1); ++x) {
      const auto* p = img.pixel(x, img.height - 1 - y);
      sum += p[0] + p[1] + p[2];
      ++n;
    }
  return n ? sum / (3.0 * static_cast<double>(n)) : 0;
}

class ViewerXvfb : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_FALSE(xvfb_.display.empty()) << "Xvfb did not start (Debian package xvfb)";
  }
  // Files of a passing test are removed; a failing test keeps them for a look.
  void TearDown() override {
    pub_.stop();
    if (HasFailure()) {
      std::printf("test files kept in %s\n", temp_dir().c_str());
      return;
    }
    for (const auto& p : created_) std::filesystem::remove_all(p);
  }
  std::string path(const std::string& name) const {
    created_.push_back(temp_dir() + "/" + std::to_string(::getpid()) + "_" + name);
    return created_.back();
  }
  // Starts fake_scene_pub on `domain` with extra arguments.
  void start_publisher(int domain, const std::vector<std::string>& extra) {
    std::vector<std::string> argv = {FAKE_SCENE_PUB, "--domain", std::to_string(domain),
                                     "--partition", partition()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    pub_.start(argv, path("pub_" + std::to_string(domain) + ".log"));
  }
  // Runs viewer_node to completion (in working directory `cwd`, "" = ours); returns its exit
  // code, output in `out`.
  int run_viewer(int domain, const std::vector<std::string>& extra, std::string* out,
                 double timeout_s = 60, const std::string& cwd = "") {
    std::vector<std::string> argv = {VIEWER_NODE,   "--domain",  std::to_string(domain),
                                     "--partition", partition(), "--timeout",
                                     "40",          "--stats"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    Child viewer;
    viewer.start(argv, path("viewer_" + std::to_string(++runs_) + ".log"),
                 {"DISPLAY=" + xvfb_.display}, cwd);
    const bool ended = viewer.wait(timeout_s);
    if (out) *out = viewer.output();
    return ended ? viewer.exit_code() : -9;
  }
  std::string partition() const { return "viewer_test_" + std::to_string(::getpid()); }

  Xvfb xvfb_;
  Child pub_;
  int runs_ = 0;
  mutable std::vector<std::string> created_;
  const HudLayout layout_ = compute_layout(kWidth, kHeight);
};

TEST_F(ViewerXvfb, RigPanelsAndHudAreDrawnWhereTheyBelong) {
  start_publisher(211, {"--scene", "rig"});
  const std::string shot = path("rig.ppm");
  std::string out;
  ASSERT_EQ(run_viewer(211, {"--no-fog", "--screenshot", shot, "--exit-after", "5"}, &out), 0)
      << out;
  EXPECT_NE(out.find("title \"Virtual Electric Sail\""), std::string::npos) << out;
  const Image img = read_image(shot);
  ASSERT_EQ(img.width, kWidth);
  ASSERT_EQ(img.height, kHeight);
  const Rect& view = layout_.view3d;
  // The rig: tethers, Remote Units, aux and extra tethers, the blue wind arrow in the 3-D view.
  EXPECT_GT(count(img, view, colours::kTether), 3000);
  EXPECT_GT(count(img, view, colours::kRemoteUnit), 300);
  EXPECT_GT(count(img, view, colours::kAuxTether), 300);
  EXPECT_GT(count(img, view, colours::kExtraTether), 300);
  const Rect centre{view.x_mid() - 150, view.y_mid() - 120, view.x_mid() + 150, view.y_mid() + 120};
  EXPECT_GT(count(img, centre, colours::kWindArrow), 300);
  // ... and nothing of it leaks into the panels' colours outside the panels.
  EXPECT_EQ(count(img, view, colours::kThrust), 0);
  EXPECT_EQ(count(img, view, colours::kNow), 0);

  // Upper panel: thrust red and gun voltage violet, only in the past (left) half; "now" yellow.
  const Rect& up = layout_.upper_panel;
  const Rect up_left{up.x0, up.y0, up.x_mid() - 3, up.y1};
  const Rect up_right{up.x_mid() + 3, up.y0, up.x1, up.y1};
  EXPECT_GT(count(img, up_left, colours::kThrust), 200);
  EXPECT_GT(count(img, up_left, colours::kGunVoltage), 200);
  EXPECT_EQ(count(img, up_right, colours::kThrust), 0);
  EXPECT_EQ(count(img, up_right, colours::kGunVoltage), 0);
  const Rect up_now{up.x_mid() - 2, up.y0, up.x_mid() + 2, up.y1};
  EXPECT_GT(count(img, up_now, colours::kNow), static_cast<int>(0.9 * up.height()));

  // Bottom panel: speed blue and density beige on both sides of "now" (the wind is known in
  // advance), a grey gap area, the yellow "now" line in the middle.
  const Rect& bp = layout_.bottom_panel;
  const Rect bp_left{bp.x0, bp.y0, bp.x_mid() - 3, bp.y1};
  const Rect bp_right{bp.x_mid() + 3, bp.y0, bp.x1, bp.y1};
  for (const Rect* half : {&bp_left, &bp_right}) {
    EXPECT_GT(count(img, *half, colours::kSpeed), 200);
    EXPECT_GT(count(img, *half, colours::kDensity), 200);
  }
  EXPECT_GT(count(img, bp, colours::kGap), 3000);  // a 40-minute gap is ~110 px x 100 px
  const Rect bp_now{bp.x_mid() - 2, bp.y0, bp.x_mid() + 2, bp.y1};
  EXPECT_GT(count(img, bp_now, colours::kNow), static_cast<int>(0.9 * bp.height()));

  // Top right: the radial potdrop bar chart; top left and middle: text.
  EXPECT_GT(count(img, layout_.potdrop_chart, colours::kPotdrop), 300);
  EXPECT_GT(count(img, layout_.top_left_text, colours::kText), 150);
  EXPECT_GT(count(img, layout_.top_middle_text, colours::kInfoText), 100);
  EXPECT_GT(count(img, layout_.top_middle_text, colours::kMessageText), 100);
  // Link fine: no status box.
  EXPECT_EQ(count(img, layout_.status_box, colours::kStatusLost), 0);
  EXPECT_EQ(count(img, layout_.status_box, colours::kStatusWarn), 0);
}

// A long info string (a real-wind description wraps to 5 lines) never pushes the flight
// software's message out of the top band: the message keeps its lines, the info gets the rest.
TEST_F(ViewerXvfb, MessageStaysVisibleUnderALongInfoString) {
  std::string info;
  for (int i = 0; i < 12; ++i)
    info += "a long info line that fills the whole column of the top band ";
  start_publisher(165, {"--scene", "rig", "--info", info});
  const std::string shot = path("long_info.ppm");
  std::string out;
  ASSERT_EQ(run_viewer(165, {"--no-fog", "--screenshot", shot, "--exit-after", "5"}, &out), 0)
      << out;
  const Image img = read_image(shot);
  EXPECT_GT(count(img, layout_.top_middle_text, colours::kInfoText), 100);
  EXPECT_GT(count(img, layout_.top_middle_text, colours::kMessageText), 100);
}

TEST_F(ViewerXvfb, KeyHTogglesHelpOverlayAndDimsTheRest) {
  start_publisher(212, {"--scene", "rig"});
  const std::string plain = path("plain.ppm"), help = path("help.ppm");
  std::string out;
  ASSERT_EQ(run_viewer(212, {"--screenshot", plain, "--exit-after", "4"}, &out), 0) << out;
  ASSERT_EQ(run_viewer(212, {"--screenshot", help, "--exit-after", "4", "--press-keys", "H"}, &out),
            0)
      << out;
  EXPECT_NE(out.find("help on"), std::string::npos) << out;
  const Image a = read_image(plain), b = read_image(help);
  const Rect& box = layout_.help_box;
  // The help box: its blue background and many text pixels.
  EXPECT_GT(count(b, box, colours::kHelpBox, 0.9), 50000);
  EXPECT_GT(count(b, box, colours::kText), 1500);
  EXPECT_EQ(count(a, box, colours::kHelpBox, 0.9), 0);
  // Outside the box everything is dimmed to 1 - alpha = 40 % of its brightness.
  for (const Rect* r : {&layout_.bottom_panel, &layout_.top_left_text, &layout_.potdrop_chart}) {
    const double ratio = mean_brightness(b, *r) / mean_brightness(a, *r);
    EXPECT_GT(ratio, 0.3);
    EXPECT_LT(ratio, 0.5);
  }
  // Dimmed colours are shades of the same colours, no longer full brightness.
  EXPECT_EQ(count(b, layout_.bottom_panel, colours::kNow, 0.85), 0);
  EXPECT_GT(count(b, layout_.bottom_panel, colours::kNow, 0.3), 80);
}

TEST_F(ViewerXvfb, LuaModelBodiesScaleBoxTitleAndScriptKeys) {
  start_publisher(213, {"--scene", "lua", "--handle-keys", "fk"});
  const std::string shot = path("lua.ppm");
  std::string out;
  // The "script" uses 'f' (so the fog stays on, even after the 1 s answer timeout has passed)
  // and not '+' (so its default meaning, zoom in, applies once the answer arrived).
  ASSERT_EQ(run_viewer(213,
                       {"--screenshot", shot, "--redraw", "always", "--exit-after", "75",
                        "--press-keys", "f+"},
                       &out),
            0)
      << out;
  EXPECT_NE(out.find("title \"12-tether E-sail (Lua model demo)\""), std::string::npos) << out;
  EXPECT_NE(out.find("fog on"), std::string::npos) << out;
  EXPECT_NE(out.find("deferred keys applied \"+\""), std::string::npos) << out;
  pub_.stop();
  const std::string pub_out = pub_.output();
  EXPECT_NE(pub_out.find("request f"), std::string::npos) << pub_out;
  EXPECT_NE(pub_out.find("request +"), std::string::npos) << pub_out;

  const Image img = read_image(shot);
  const Rect& view = layout_.view3d;
  // Fog on: far parts are dimmer shades, hence k_min 0.5.
  EXPECT_GT(count(img, view, colours::kScaleBox, 0.5), 400);  // the violet +-1 km box
  // Bodies in their colours: green Remote Unit cylinders, light blue chain masses (markers of
  // 6 x 6 px at this distance).
  EXPECT_GT(count(img, view, Rgb{0.2f, 0.9f, 0.3f}, 0.5), 12 * 15);
  EXPECT_GT(count(img, view, Rgb{0.55f, 0.75f, 1.0f}, 0.5), 120 * 15);
  EXPECT_GT(count(img, view, colours::kAuxTether), 300);
  EXPECT_EQ(count(img, view, colours::kRemoteUnit), 0);  // RUs are bodies here
}

TEST_F(ViewerXvfb, RigKeysBecomeUserRequestsLocalKeysDoNot) {
  start_publisher(214, {"--scene", "rig"});
  std::string out;
  ASSERT_EQ(run_viewer(214, {"--exit-after", "25", "--press-keys", "dXf"}, &out), 0) << out;
  EXPECT_NE(out.find("fog off"), std::string::npos) << out;  // f: local, at once
  pub_.stop();
  const std::string pub_out = pub_.output();
  EXPECT_NE(pub_out.find("request d"), std::string::npos) << pub_out;
  EXPECT_NE(pub_out.find("request X"), std::string::npos) << pub_out;
  EXPECT_EQ(pub_out.find("request f"), std::string::npos) << pub_out;
}

TEST_F(ViewerXvfb, NaNSceneIsDrawnWithoutTheBadPointsAndAWarning) {
  start_publisher(215, {"--scene", "nan"});
  const std::string shot = path("nan.ppm");
  std::string out;
  ASSERT_EQ(run_viewer(215, {"--no-fog", "--screenshot", shot, "--exit-after", "5"}, &out), 0)
      << out;
  EXPECT_EQ(out.find("invalid values 0"), std::string::npos) << out;
  const Image img = read_image(shot);
  EXPECT_GT(count(img, layout_.view3d, colours::kTether), 3000);  // the valid tethers
  EXPECT_GT(count(img, layout_.status_box, colours::kStatusWarn, 0.8), 15000);
  EXPECT_GT(count(img, layout_.bottom_panel, colours::kSpeed), 300);
}

TEST_F(ViewerXvfb, SimThatExitsShowsLostMessageAndKeepsThePicture) {
  start_publisher(216, {"--scene", "rig", "--duration", "4"});
  const std::string shot = path("lost.ppm");
  std::string out;
  ASSERT_EQ(run_viewer(
                216, {"--no-fog", "--screenshot", shot, "--exit-when", "lost", "--exit-after", "3"},
                &out),
            0)
      << out;
  EXPECT_NE(out.find("link lost"), std::string::npos) << out;
  const Image img = read_image(shot);
  EXPECT_GT(count(img, layout_.status_box, colours::kStatusLost, 0.8), 15000);
  EXPECT_GT(count(img, layout_.view3d, colours::kTether), 3000);  // the last picture
  EXPECT_GT(count(img, layout_.bottom_panel, colours::kSpeed), 300);
}

TEST_F(ViewerXvfb, SimKilledIsNoticedByTheSceneTimeout) {
  start_publisher(217, {"--scene", "rig"});
  std::thread killer([this] {
    std::this_thread::sleep_for(std::chrono::seconds(4));
    pub_.stop(SIGKILL);
  });
  const std::string shot = path("killed.ppm");
  std::string out;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = run_viewer(
      217, {"--screenshot", shot, "--exit-when", "lost", "--exit-after", "2", "--lost-after", "2"},
      &out);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  killer.join();
  ASSERT_EQ(rc, 0) << out;
  EXPECT_LT(took, 15.0);  // 4 s + 2 s timeout + start-up
  const Image img = read_image(shot);
  EXPECT_GT(count(img, layout_.status_box, colours::kStatusLost, 0.8), 15000);
  EXPECT_GT(count(img, layout_.view3d, colours::kTether, 0.4), 2000);
}

TEST_F(ViewerXvfb, LateJoinerGetsTheWholeScreenFromItsFirstScene) {
  // The sim has been running for a while when the viewer attaches.
  start_publisher(218, {"--scene", "rig"});
  std::this_thread::sleep_for(std::chrono::seconds(3));
  std::string out;
  const std::string shot = path("late.ppm");
  ASSERT_EQ(run_viewer(218, {"--no-fog", "--screenshot", shot, "--exit-after", "1"}, &out), 0)
      << out;
  // First frame after the first Scene: the whole +-3 h solar wind window is there.
  const Image img = read_image(shot);
  const Rect& bp = layout_.bottom_panel;
  const Rect far_left{bp.x0, bp.y0, bp.x0 + 0.1 * bp.width(), bp.y1};
  const Rect far_right{bp.x1 - 0.1 * bp.width(), bp.y0, bp.x1, bp.y1};
  EXPECT_GT(count(img, far_left, colours::kSpeed), 40);
  EXPECT_GT(count(img, far_right, colours::kSpeed), 40);
  EXPECT_GT(count(img, layout_.view3d, colours::kTether), 3000);
  const auto at = out.find("first scene after ");
  ASSERT_NE(at, std::string::npos) << out;
  const double first_scene_s = std::atof(out.c_str() + at + 18);
  EXPECT_LT(first_scene_s, 3.0) << out;  // discovery + one decimation period
  std::printf("late joiner: first Scene %.3f s after start\n", first_scene_s);
}

TEST_F(ViewerXvfb, RealSimNodeRunIsDrawn) {
  // sim_node itself (not the stand-in): a 12-tether rig in real time at speed 500 with Scene.
  // clang-format off
  pub_.start({SIM_NODE, "--realsw=false", "--Nw", "12", "--Np", "10", "--pacing", "realtime",
              "--speed", "500", "--tmax", "1e6", "--publish_scene", "true", "--scene_rate", "5",
              "--domain_id", "219", "--partition", partition(), "--output", path("simrun"),
              "--eventfile=", "--progress", "0"},
             path("sim_node.log"));
  // clang-format on
  const std::string shot = path("real_sim.ppm");
  std::string out;
  ASSERT_EQ(run_viewer(219, {"--no-fog", "--screenshot", shot, "--exit-after", "5"}, &out), 0)
      << out;
  EXPECT_NE(out.find("title \"Virtual Electric Sail\""), std::string::npos) << out;
  const Image img = read_image(shot);
  const Rect& view = layout_.view3d;
  EXPECT_GT(count(img, view, colours::kTether), 500);     // 12 tethers of 20 km
  EXPECT_GT(count(img, view, colours::kRemoteUnit), 50);  // their Remote Units
  const Rect centre{view.x_mid() - 150, view.y_mid() - 120, view.x_mid() + 150, view.y_mid() + 120};
  EXPECT_GT(count(img, centre, colours::kWindArrow), 100);  // the wind along +x
  // The panels fill from the sim's own history: thrust left of now, solar wind on both sides.
  const Rect& up = layout_.upper_panel;
  EXPECT_GT(count(img, Rect{up.x0, up.y0, up.x_mid() - 3, up.y1}, colours::kThrust), 20);
  EXPECT_GT(count(img, layout_.bottom_panel, colours::kSpeed), 200);
  EXPECT_GT(count(img, layout_.top_left_text, colours::kText), 150);
  EXPECT_EQ(count(img, layout_.status_box, colours::kStatusLost), 0);
}

TEST_F(ViewerXvfb, RecordFramesWritesNumberedImages) {
  const std::string dir = path("frames");
  std::string out;
  ASSERT_EQ(run_viewer(0,
                       {"--demo", "rig", "--record-frames", dir, "--record-format", "ppm",
                        "--exit-when", "start", "--exit-after", "4"},
                       &out),
            0)
      << out;
  for (int i = 1; i <= 4; ++i) {
    const Image img = read_image(frame_file_name(dir, static_cast<std::uint64_t>(i), "ppm"));
    EXPECT_EQ(img.width, kWidth);
    EXPECT_GT(count(img, layout_.view3d, colours::kTether, 0.3), 1000) << i;
  }
  struct stat st {};
  EXPECT_NE(stat(frame_file_name(dir, 5, "ppm").c_str(), &st), 0);  // exactly 4
  const std::string dir_png = path("frames_png");
  ASSERT_EQ(run_viewer(0,
                       {"--demo", "lua", "--record-frames", dir_png, "--exit-when", "start",
                        "--exit-after", "2"},
                       &out),
            0)
      << out;
  const Image png = read_image(frame_file_name(dir_png, 2, "png"));
  EXPECT_GT(count(png, layout_.view3d, colours::kScaleBox, 0.5), 400);
}

// The sim's record_frames reaches a viewer through the Scene: a viewer without recording flags
// writes numbered frames to frames/ in its working directory; --no-record-frames wins.
TEST_F(ViewerXvfb, SceneRecordFramesMakesAViewerWithoutFlagsRecord) {
  start_publisher(220, {"--scene", "rig", "--record-frames", "on"});
  const std::string cwd = path("record_cwd");
  std::filesystem::create_directories(cwd);
  std::string out;
  ASSERT_EQ(run_viewer(220, {"--record-format", "ppm", "--exit-after", "3"}, &out, 60, cwd), 0)
      << out;
  EXPECT_NE(out.find("record_frames on, frames recorded 3"), std::string::npos) << out;
  const std::string dir = cwd + "/" + kDefaultRecordDir;
  for (int i = 1; i <= 3; ++i) {
    const Image img = read_image(frame_file_name(dir, static_cast<std::uint64_t>(i), "ppm"));
    EXPECT_EQ(img.width, kWidth);
    EXPECT_GT(count(img, layout_.view3d, colours::kTether, 0.3), 1000) << i;
  }
  struct stat st {};
  EXPECT_NE(stat(frame_file_name(dir, 4, "ppm").c_str(), &st), 0);  // only frames with a Scene

  // The viewer's own flag says no: nothing is written, not even the directory.
  const std::string cwd_off = path("record_off_cwd");
  std::filesystem::create_directories(cwd_off);
  ASSERT_EQ(run_viewer(220, {"--no-record-frames", "--exit-after", "3"}, &out, 60, cwd_off), 0)
      << out;
  EXPECT_NE(out.find("record_frames off, frames recorded 0"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(cwd_off + "/" + kDefaultRecordDir));
}

// The sim's fog reaches a viewer through the Scene: without --fog/--no-fog the Scene decides
// (the picture changes with it), with --fog the flag wins.
TEST_F(ViewerXvfb, SceneFogDecidesUnlessTheViewerFlagIsGiven) {
  const std::string off = path("scene_fog_off.ppm"), forced = path("flag_fog_on.ppm"),
                    on = path("scene_fog_on.ppm");
  std::string out;
  start_publisher(221, {"--scene", "rig", "--fog", "off"});
  ASSERT_EQ(run_viewer(221, {"--screenshot", off, "--exit-after", "3"}, &out), 0) << out;
  EXPECT_NE(out.find("fog off"), std::string::npos) << out;
  ASSERT_EQ(run_viewer(221, {"--fog", "--screenshot", forced, "--exit-after", "3"}, &out), 0)
      << out;
  EXPECT_NE(out.find("fog on"), std::string::npos) << out;
  pub_.stop();
  start_publisher(221, {"--scene", "rig", "--fog", "on"});
  ASSERT_EQ(run_viewer(221, {"--screenshot", on, "--exit-after", "3"}, &out), 0) << out;
  EXPECT_NE(out.find("fog on"), std::string::npos) << out;

  // Fog fades the far side of the rig: fewer tether pixels at full brightness.
  const Rect& view = layout_.view3d;
  const int bright_off = count(read_image(off), view, colours::kTether, 0.9);
  const int bright_forced = count(read_image(forced), view, colours::kTether, 0.9);
  const int bright_on = count(read_image(on), view, colours::kTether, 0.9);
  std::printf("full-brightness tether pixels: scene fog off %d, --fog %d, scene fog on %d\n",
              bright_off, bright_forced, bright_on);
  EXPECT_GT(bright_off, 3000);
  EXPECT_LT(bright_on, 0.7 * bright_off);
  EXPECT_LT(bright_forced, 0.7 * bright_off);
}

TEST_F(ViewerXvfb, CommandLineErrorsAndHelp) {
  std::string out;
  EXPECT_EQ(run_viewer(0, {"--domain", "999"}, &out), 2);
  EXPECT_NE(out.find("--domain: '999'"), std::string::npos) << out;
  EXPECT_EQ(run_viewer(0, {"--help"}, &out), 0);
  EXPECT_NE(out.find("--record-frames DIR"), std::string::npos) << out;
  // No display: a clear message, not a crash.
  Child viewer;
  viewer.start({VIEWER_NODE, "--demo", "rig"}, path("nodisplay.log"), {"DISPLAY="});
  ASSERT_TRUE(viewer.wait(20));
  EXPECT_EQ(viewer.exit_code(), 4);
  EXPECT_NE(viewer.output().find("no X display"), std::string::npos) << viewer.output();
}

}  // namespace
}  // namespace ves::viewer
