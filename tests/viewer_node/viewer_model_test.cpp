// Unit tests of the viewer's pure parts: scene model (history merge, link state, key routing,
// camera), HUD geometry, image files, the command line and the demo scenes. No GL, no DDS.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "demo_scene.hpp"
#include "hud_layout.hpp"
#include "image_file.hpp"
#include "io/options.hpp"
#include "option_override.hpp"
#include "viewer_model.hpp"
#include "viewer_options.hpp"

namespace ves::viewer {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SceneSnapshot rig_at(double t) {
  return make_rig_scene({}, t);
}

// ---- history buffers -------------------------------------------------------------------------

// The message parse_viewer_options gives for a bad command line ("no error" if none).
std::string parse_error(const std::vector<std::string>& args) {
  try {
    parse_viewer_options(args);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(HistoryBuffer, MergesSortsAndReplacesEqualTimes) {
  HistoryBuffer<SolarWindSampleData> h;
  EXPECT_EQ(h.merge({{30, 1, 300, false}, {10, 1, 100, false}, {20, 1, 200, true}}), 0);
  ASSERT_EQ(h.samples().size(), 3u);
  EXPECT_EQ(h.samples()[0].time_s, 10);
  EXPECT_EQ(h.samples()[2].time_s, 30);
  // Overlapping window: t = 20 and 30 again (newer values win), 40 new, NaN time dropped.
  EXPECT_EQ(
      h.merge({{20, 2, 222, false}, {30, 2, 333, false}, {40, 2, 400, false}, {kNaN, 2, 1, false}}),
      1);
  ASSERT_EQ(h.samples().size(), 4u);
  EXPECT_EQ(h.samples()[1].speed_m_s, 222);
  EXPECT_FALSE(h.samples()[1].filled);
  EXPECT_EQ(h.samples()[2].speed_m_s, 333);
  EXPECT_EQ(h.samples()[3].time_s, 40);
  h.trim_before(25);
  ASSERT_EQ(h.samples().size(), 2u);
  EXPECT_EQ(h.samples()[0].time_s, 30);
  EXPECT_DOUBLE_EQ(h.max_distance_from(0), 40);
}

TEST(HistoryBuffer, IncrementalAndFullWindowsGiveTheSameBuffer) {
  // The sim may send the whole window each time or only the new samples: same result.
  ViewerModel full, incremental;
  double last = -1e300;
  for (int k = 0; k < 5; ++k) {
    const double t = 3 * 3600.0 + 600.0 * k;
    SceneSnapshot s = rig_at(t);
    full.on_scene(s, k);
    std::vector<SolarWindSampleData> fresh;
    for (const auto& x : s.data.solar_wind_history)
      if (x.time_s > last) fresh.push_back(x);
    last = s.data.solar_wind_history.back().time_s;
    s.data.solar_wind_history = fresh;
    incremental.on_scene(s, k);
  }
  ASSERT_EQ(full.solar_wind().samples().size(), incremental.solar_wind().samples().size());
  for (std::size_t i = 0; i < full.solar_wind().samples().size(); ++i)
    EXPECT_EQ(full.solar_wind().samples()[i].time_s, incremental.solar_wind().samples()[i].time_s);
  // Demo history: +-3 h around now -> panels of +-3 h.
  EXPECT_EQ(full.panel_half_span_s(), 3 * 3600.0);
}

TEST(NiceHalfSpan, StepsUpAndNeverBelowOneMinute) {
  EXPECT_EQ(nice_half_span_s(0), 60);
  EXPECT_EQ(nice_half_span_s(kNaN), 60);
  EXPECT_EQ(nice_half_span_s(61), 120);
  EXPECT_EQ(nice_half_span_s(10800), 10800);
  EXPECT_EQ(nice_half_span_s(1e12), 2592000);
}

// ---- link state ------------------------------------------------------------------------------

TEST(ViewerModel, LinkStateWaitingLiveLostByTimeoutAndByUnmatch) {
  ModelConfig cfg;
  cfg.lost_after_s = 3;
  ViewerModel m(cfg);
  EXPECT_EQ(m.link_state(0), LinkState::kWaiting);
  EXPECT_NE(m.status_text(0).find("Waiting"), std::string::npos);
  m.on_writers_matched(1, 0.5);
  m.on_scene(rig_at(100), 1.0);
  EXPECT_EQ(m.link_state(3.9), LinkState::kLive);
  EXPECT_EQ(m.status_text(3.9), "");
  EXPECT_EQ(m.link_state(4.1), LinkState::kLost);  // no Scene for > 3 s
  EXPECT_NE(m.status_text(4.1).find("Simulation lost"), std::string::npos);
  m.on_scene(rig_at(101), 5.0);
  EXPECT_EQ(m.link_state(5.1), LinkState::kLive);
  m.on_writers_matched(0, 5.2);  // the sim left cleanly
  EXPECT_EQ(m.link_state(5.2), LinkState::kLost);
  // The last picture is kept.
  EXPECT_TRUE(m.has_scene());
  EXPECT_EQ(m.scene().data.time_s, 101);
}

TEST(ViewerModel, NaNSceneIsKeptAndCountedNotFatal) {
  RigDemoParams p;
  p.nan_points = true;
  ViewerModel m;
  m.on_scene(make_rig_scene(p, 1000), 0);
  EXPECT_GT(m.invalid_values(), 30);          // a whole tether's x, a point, an RU, a potdrop, ...
  EXPECT_EQ(m.dropped_history_samples(), 1);  // the NaN-time solar wind sample
  EXPECT_TRUE(std::isfinite(m.scene_radius_m()));
  EXPECT_GT(m.scene_radius_m(), 20e3);
  EXPECT_NE(m.status_text(0).find("invalid"), std::string::npos);
  // Even an all-NaN scene: radius falls back to 1 m, camera finite.
  SceneSnapshot bad;
  bad.data.tethers = {{{kNaN, kNaN, kNaN}}};
  bad.data.time_s = kNaN;
  bad.rcamera_m = kNaN;
  ViewerModel m2;
  m2.on_scene(bad, 0);
  EXPECT_EQ(m2.scene_radius_m(), 1.0);
  EXPECT_TRUE(std::isfinite(m2.camera().distance_m));
  EXPECT_GT(m2.camera().distance_m, 0);
}

TEST(ViewerModel, CameraFromRcameraThenFitThenOverride) {
  ViewerModel lua;
  lua.on_scene(make_lua_scene({}, 0), 0);
  EXPECT_EQ(lua.kind(), ModelKind::kBodies);
  EXPECT_DOUBLE_EQ(lua.camera().distance_m, 3 * 2400.0);  // rcamera = 3 L
  EXPECT_EQ(lua.window_title(), "12-tether E-sail (Lua model demo)");
  lua.apply(LocalAction::kZoomIn);
  EXPECT_LT(lua.camera().distance_m, 7200.0);
  lua.apply(LocalAction::kResetCamera);
  EXPECT_DOUBLE_EQ(lua.camera().distance_m, 7200.0);

  ViewerModel rig;
  rig.on_scene(rig_at(0), 0);
  EXPECT_EQ(rig.kind(), ModelKind::kStringRig);
  EXPECT_EQ(rig.window_title(), kDefaultWindowTitle);
  // No rcamera: fitted to the rig (tethers 20 km + extra tethers 5 km).
  EXPECT_GT(rig.camera().distance_m, 2 * 25e3);
  EXPECT_LT(rig.camera().distance_m, 5 * 25e3);

  ModelConfig cfg;
  cfg.camera_distance_m = 123;
  ViewerModel fixed(cfg);
  fixed.on_scene(make_lua_scene({}, 0), 0);
  EXPECT_DOUBLE_EQ(fixed.camera().distance_m, 123);
}

TEST(Camera, RotateWrapsAzimuthClampsElevationIgnoresNaN) {
  Camera c;
  c.azimuth_deg = 350;
  c.elevation_deg = 80;
  c.rotate(20, 20);
  EXPECT_NEAR(c.azimuth_deg, 10, 1e-12);
  EXPECT_EQ(c.elevation_deg, 89);
  c.rotate(kNaN, 0);
  c.zoom(kNaN);
  c.zoom(-1);
  EXPECT_NEAR(c.azimuth_deg, 10, 1e-12);
  c.distance_m = 10;
  c.elevation_deg = 0;
  c.azimuth_deg = 90;
  const Vec3d e = c.eye_m();
  EXPECT_NEAR(e[0], 0, 1e-12);
  EXPECT_NEAR(e[1], 10, 1e-12);
  EXPECT_NEAR(e[2], 0, 1e-12);
}

// ---- keys ------------------------------------------------------------------------------------

TEST(KeyRouting, HelpAndEscapeAreAlwaysLocal) {
  for (const ModelKind kind : {ModelKind::kNone, ModelKind::kStringRig, ModelKind::kBodies}) {
    EXPECT_EQ(route_key('H', kind).local, LocalAction::kToggleHelp);
    EXPECT_EQ(route_key('h', kind).local, LocalAction::kToggleHelp);
    EXPECT_FALSE(route_key('H', kind).send_to_sim);
    EXPECT_EQ(route_key(27, kind).local, LocalAction::kQuit);
    EXPECT_FALSE(route_key(27, kind).send_to_sim);
  }
}

TEST(KeyRouting, RigModeKeysGoToTheSimCameraKeysActAtOnce) {
  // The sim-scope keys of sim_node/io/key_bindings.hpp and unbound keys go to the sim.
  for (const char k : std::string("dxXyY0iCk")) {
    const KeyRoute r = route_key(static_cast<unsigned char>(k), ModelKind::kStringRig);
    EXPECT_TRUE(r.send_to_sim) << k;
    EXPECT_EQ(r.local, LocalAction::kNone) << k;
  }
  const KeyRoute f = route_key('f', ModelKind::kStringRig);
  EXPECT_EQ(f.local, LocalAction::kToggleFog);
  EXPECT_FALSE(f.send_to_sim);
  EXPECT_EQ(route_key('+', ModelKind::kStringRig).local, LocalAction::kZoomIn);
  EXPECT_EQ(route_key('-', ModelKind::kStringRig).local, LocalAction::kZoomOut);
  EXPECT_EQ(route_key('r', ModelKind::kStringRig).local, LocalAction::kResetCamera);
  EXPECT_EQ(route_key('q', ModelKind::kStringRig).local, LocalAction::kQuit);  // the viewer
  EXPECT_FALSE(route_key('q', ModelKind::kStringRig).send_to_sim);
  EXPECT_FALSE(route_key(1, ModelKind::kStringRig).send_to_sim);  // control character
  EXPECT_EQ(route_special_key(SpecialKey::kPageUp), LocalAction::kZoomIn);
  EXPECT_EQ(route_special_key(SpecialKey::kDown), LocalAction::kRotateDown);
}

TEST(KeyRouting, LuaModelAsksTheScriptFirst) {
  const KeyRoute f = route_key('f', ModelKind::kBodies);
  EXPECT_TRUE(f.send_to_sim);
  EXPECT_EQ(f.local, LocalAction::kNone);
  EXPECT_EQ(f.deferred, LocalAction::kToggleFog);

  ViewerModel m;
  m.on_writers_matched(1, 0);
  m.on_scene(make_lua_scene({}, 0), 0);
  ASSERT_TRUE(m.fog());
  EXPECT_EQ(m.press_key('f', 0.1), "f");
  EXPECT_TRUE(m.fog());  // waits for the answer
  EXPECT_EQ(m.deferred_keys_pending(), 1);
  m.on_key_answer("f", true, 0.2);  // the script used it: no default meaning
  EXPECT_TRUE(m.fog());
  EXPECT_EQ(m.deferred_keys_pending(), 0);
  m.press_key('f', 0.3);
  m.on_key_answer("f", false, 0.4);  // not used: fog toggles
  EXPECT_FALSE(m.fog());
  m.press_key('f', 0.5);
  m.tick(1.0);
  EXPECT_FALSE(m.fog());  // answer not yet timed out (1 s)
  m.tick(1.6);
  EXPECT_TRUE(m.fog());  // no answer: the default meaning applies
  EXPECT_EQ(m.deferred_keys_applied(), "ff");
  // Answers to keys nobody waits for (old events replayed to a late viewer) are ignored.
  m.on_key_answer("z", false, 2);
  EXPECT_TRUE(m.fog());
  EXPECT_EQ(route_special_key(SpecialKey::kLeft), LocalAction::kRotateLeft);
}

TEST(KeyBindings, HelpListsEveryBindingOfTheSharedTable) {
  std::string all;
  for (const auto& l : help_lines()) all += l.keys + " | ";
  for (const char* k : {"H / h", "Esc", "f", "d", "x", "X", "y", "Y", "0", "i", "C", "+ / PageUp",
                        "- / PageDown", "Left", "r", "mouse"})
    EXPECT_NE(all.find(k), std::string::npos) << k << " in " << all;
  int to_sim = 0;
  for (const auto& l : help_lines()) to_sim += l.sent_to_sim ? 1 : 0;
  EXPECT_EQ(to_sim, 9);  // d x X y Y 0 i C + "other keys"
}

// ---- HUD geometry ----------------------------------------------------------------------------

TEST(HudLayout, RegionsAreOrderedAndInsideTheWindow) {
  for (const auto& [w, h] : {std::pair{1024, 768}, {640, 480}, {1920, 1080}, {64, 64}}) {
    const HudLayout l = compute_layout(w, h);
    for (const Rect* r : {&l.top_left_text, &l.top_middle_text, &l.top_right_text, &l.potdrop_chart,
                          &l.upper_panel, &l.view3d, &l.bottom_panel, &l.status_box, &l.help_box}) {
      EXPECT_GE(r->x0, 0);
      EXPECT_GE(r->y0, 0);
      EXPECT_LE(r->x1, w);
      EXPECT_LE(r->y1, h);
      EXPECT_LE(r->x0, r->x1);
      EXPECT_LE(r->y0, r->y1);
    }
    if (h < 400) continue;  // tiny windows: regions collapse, but stay inside the window
    EXPECT_LE(l.bottom_panel.y1, l.view3d.y0);
    EXPECT_LE(l.view3d.y1, l.upper_panel.y0);
    EXPECT_NEAR(l.potdrop_chart.width(), l.potdrop_chart.height(), 1e-9);
  }
  const HudLayout l = compute_layout(1024, 768);
  EXPECT_GT(l.view3d.height(), 400);  // the rig gets most of the screen
  EXPECT_GT(l.top_right_text.x0, l.top_middle_text.x0);
}

TEST(HudLayout, NowIsInTheMiddleAndTimeRollsRightToLeft) {
  const Rect p{10, 0, 1010, 100};
  EXPECT_DOUBLE_EQ(time_to_x(p, 500, 500, 60), 510);
  EXPECT_DOUBLE_EQ(time_to_x(p, 440, 500, 60), 10);    // past at the left edge
  EXPECT_DOUBLE_EQ(time_to_x(p, 560, 500, 60), 1010);  // future at the right edge
  // As time advances a fixed sample moves left.
  EXPECT_LT(time_to_x(p, 500, 510, 60), time_to_x(p, 500, 500, 60));
}

TEST(HudLayout, AxesLinearAndLog) {
  const AxisRange lin = linear_axis({120e3, 430e3, kNaN}, 100e3);
  EXPECT_EQ(lin.min, 0);
  EXPECT_EQ(lin.max, 500e3);
  const Rect p{0, 0, 100, 100};
  EXPECT_DOUBLE_EQ(value_to_y(p, lin, 250e3), 50);
  EXPECT_TRUE(std::isnan(value_to_y(p, lin, kNaN)));
  const AxisRange lg = log_axis({3e6, 2e7, -1, kNaN}, 1e6, 1e7);
  EXPECT_EQ(lg.min, 1e6);
  EXPECT_EQ(lg.max, 1e8);
  EXPECT_NEAR(value_to_y(p, lg, 1e7), 50, 1e-9);  // one decade of two = half height
  EXPECT_TRUE(std::isnan(value_to_y(p, lg, 0)));
  EXPECT_DOUBLE_EQ(value_to_y(p, lg, 1e12), 100);  // clamped to the panel
}

TEST(HudLayout, PotdropSpokesScaleToTheLargestAndSkipNaN) {
  const Rect chart{0, 0, 100, 100};
  double scale = 0;
  const auto spokes = potdrop_spokes(chart, {100, 400, -200, kNaN}, &scale);
  ASSERT_EQ(spokes.size(), 4u);
  EXPECT_EQ(scale, 400);
  EXPECT_DOUBLE_EQ(spokes[1].r_outer_px, 50);  // the largest reaches the rim
  EXPECT_NEAR(spokes[0].r_outer_px - spokes[0].r_inner_px, 0.25 * (50 - spokes[0].r_inner_px),
              1e-12);
  EXPECT_TRUE(spokes[2].negative);
  EXPECT_EQ(spokes[3].r_outer_px, spokes[3].r_inner_px);
  EXPECT_NEAR(spokes[1].angle_rad, 3.14159265358979 / 2, 1e-12);  // tether w at 2 pi w / Nw
}

// ---- image files -----------------------------------------------------------------------------

Image test_image() {
  Image img;
  img.width = 37;
  img.height = 21;
  img.rgb.resize(3 * 37 * 21);
  for (std::size_t i = 0; i < img.rgb.size(); ++i)
    img.rgb[i] = static_cast<std::uint8_t>((i * 7919u) ^ (i >> 3));
  return img;
}

std::string temp_path(const std::string& name) {
  return "/tmp/ves_viewer_test_" + std::to_string(::getpid()) + "_" + name;
}

TEST(ImageFile, PngAndPpmRoundTripExactly) {
  const Image img = test_image();
  for (const char* ext : {"png", "ppm"}) {
    const std::string path = temp_path(std::string("rt.") + ext);
    write_image(path, img);
    const Image back = read_image(path);
    EXPECT_EQ(back.width, img.width) << ext;
    EXPECT_EQ(back.height, img.height) << ext;
    EXPECT_EQ(back.rgb, img.rgb) << ext;
    std::remove(path.c_str());
  }
}

TEST(ImageFile, BottomUpRowsAreFlipped) {
  const std::vector<std::uint8_t> bottom_up = {1, 1, 1, 2, 2, 2};  // 1x2: bottom row first
  const Image img = image_from_bottom_up(1, 2, bottom_up);
  EXPECT_EQ(img.pixel(0, 0)[0], 2);  // top row
  EXPECT_EQ(img.pixel(0, 1)[0], 1);
}

TEST(ImageFile, BadInputThrowsNamingThePath) {
  Image empty;
  EXPECT_THROW(write_image(temp_path("x.png"), empty), std::invalid_argument);
  EXPECT_THROW(write_image(temp_path("x.jpg"), test_image()), std::invalid_argument);
  EXPECT_THROW(write_image("/nonexistent_dir/x.png", test_image()), std::runtime_error);
  try {
    read_image("/nonexistent_dir/y.ppm");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/y.ppm"), std::string::npos);
  }
  const std::string junk = temp_path("junk.ppm");
  std::FILE* f = std::fopen(junk.c_str(), "wb");
  std::fputs("P6\n10 10\n255\nshort", f);
  std::fclose(f);
  EXPECT_THROW(read_image(junk), std::runtime_error);
  std::remove(junk.c_str());
  EXPECT_EQ(frame_file_name("out", 42, "png"), "out/frame_000042.png");
}

// ---- command line ----------------------------------------------------------------------------

TEST(ViewerOptions, ParsesEveryOption) {
  const ViewerOptions o = parse_viewer_options({"--domain",    "17",
                                                "--partition", "p1",
                                                "--no-fog",    "--record-frames",
                                                "dir",         "--record-format",
                                                "ppm",         "--screenshot",
                                                "a.png",       "--exit-after",
                                                "5",           "--exit-when",
                                                "lost",        "--timeout",
                                                "20",          "--size",
                                                "800x600",     "--fps",
                                                "0",           "--lost-after",
                                                "2",           "--show-help",
                                                "--stats",     "--camera-distance",
                                                "50",          "--panel-span",
                                                "600",         "--press-keys",
                                                "dx",          "--demo",
                                                "lua",         "--redraw",
                                                "always"});
  EXPECT_EQ(o.dds.domain_id, 17);
  EXPECT_EQ(o.dds.partition, "p1");
  EXPECT_EQ(o.fog, std::optional<bool>(false));
  EXPECT_EQ(o.record_frames, std::optional<bool>(true));
  EXPECT_EQ(o.record_dir, "dir");
  EXPECT_EQ(o.record_format, "ppm");
  EXPECT_EQ(o.screenshot, "a.png");
  EXPECT_EQ(o.exit_after_frames, 5);
  EXPECT_EQ(o.exit_when, ExitWhen::kLost);
  EXPECT_EQ(o.width, 800);
  EXPECT_EQ(o.height, 600);
  EXPECT_EQ(o.fps, 0);
  EXPECT_TRUE(o.show_help);
  EXPECT_EQ(o.press_keys, "dx");
  EXPECT_EQ(o.demo, "lua");
  EXPECT_TRUE(o.redraw_always);
  EXPECT_FALSE(parse_viewer_options({}).redraw_always);
  EXPECT_TRUE(parse_viewer_options({"--help"}).help);
}

// --fog/--no-fog and --record-frames/--no-record-frames: given (on or off) or not given, when the
// Scene decides; the last one given wins.
TEST(ViewerOptions, FogAndRecordFramesKnowWhetherTheyWereGiven) {
  const ViewerOptions none = parse_viewer_options({});
  EXPECT_EQ(none.fog, std::nullopt);
  EXPECT_EQ(none.record_frames, std::nullopt);
  EXPECT_EQ(none.record_dir, kDefaultRecordDir);
  EXPECT_EQ(parse_viewer_options({"--fog"}).fog, std::optional<bool>(true));
  EXPECT_EQ(parse_viewer_options({"--no-fog"}).fog, std::optional<bool>(false));
  EXPECT_EQ(parse_viewer_options({"--no-fog", "--fog"}).fog, std::optional<bool>(true));
  const ViewerOptions off = parse_viewer_options({"--no-record-frames"});
  EXPECT_EQ(off.record_frames, std::optional<bool>(false));
  EXPECT_EQ(off.record_dir, kDefaultRecordDir);
  const ViewerOptions on_then_off =
      parse_viewer_options({"--record-frames", "d", "--no-record-frames"});
  EXPECT_EQ(on_then_off.record_frames, std::optional<bool>(false));
  EXPECT_EQ(parse_viewer_options({"--no-record-frames", "--record-frames", "d"}).record_frames,
            std::optional<bool>(true));
  const std::string usage = viewer_usage();
  EXPECT_NE(usage.find("--no-record-frames"), std::string::npos);
  EXPECT_NE(usage.find(std::string("./") + kDefaultRecordDir + "/"), std::string::npos);
}

// The DDS options in sim_node's spelling, and the earlier viewer spellings as aliases.
TEST(ViewerOptions, DdsOptionsInSimNodeSpellingAndAliases) {
  const ViewerOptions o = parse_viewer_options({"--domain_id", "21", "--partition", "p2",
                                                "--dds_profile", "ves_udp", "--qos_file", "q.xml"});
  EXPECT_EQ(o.dds.domain_id, 21);
  EXPECT_EQ(o.dds.partition, "p2");
  EXPECT_EQ(o.dds.profile, "ves_udp");
  EXPECT_EQ(o.dds.qos_file, "q.xml");
  const ViewerOptions a =
      parse_viewer_options({"--domain", "22", "--profile", "ves_shm", "--qos-file", "r.xml"});
  EXPECT_EQ(a.dds.domain_id, 22);
  EXPECT_EQ(a.dds.profile, "ves_shm");
  EXPECT_EQ(a.dds.qos_file, "r.xml");
  const ViewerOptions d = parse_viewer_options({});
  EXPECT_EQ(d.dds.domain_id, 0);
  EXPECT_EQ(d.dds.profile, "ves_local");
  EXPECT_EQ(d.dds.partition, "vesvision");
  // Errors name the spelling given.
  EXPECT_EQ(parse_error({"--domain_id", "x"}),
            "viewer_node: --domain_id: 'x' is not an integer in 0..232");
  EXPECT_EQ(parse_error({"--profile", ""}), "viewer_node: --profile: '' must not be empty");
  EXPECT_EQ(parse_error({"--partition", ""}), "viewer_node: --partition: '' must not be empty");
  const std::string usage = viewer_usage();
  EXPECT_NE(usage.find("--domain_id N"), std::string::npos);
  EXPECT_NE(usage.find("(also --domain)"), std::string::npos);
  EXPECT_NE(usage.find("--dds_profile NAME"), std::string::npos);
  EXPECT_NE(usage.find("--qos_file FILE"), std::string::npos);
}

// The seed's Table 1 options fog and record_frames: the Scene's defaults (what a viewer uses
// before the first Scene) are the option registry's.
TEST(ViewerOptions, Table1DefaultsAreTheOptionRegistrys) {
  const io::Options registry;
  EXPECT_EQ(SceneData{}.fog, registry.get<bool>("fog"));
  EXPECT_EQ(SceneData{}.record_frames, registry.get<bool>("record_frames"));
  const ViewerModel m;
  EXPECT_EQ(m.fog(), registry.get<bool>("fog"));
  EXPECT_EQ(m.record_frames(), registry.get<bool>("record_frames"));
}

// ---- options forwarded by the Scene (option_override.hpp) --------------------------------------

TEST(SceneOptions, AGivenViewerFlagWinsElseTheSceneDecides) {
  for (const bool scene : {false, true}) {
    EXPECT_EQ(effective_option(std::nullopt, scene), scene);
    EXPECT_TRUE(effective_option(true, scene));
    EXPECT_FALSE(effective_option(false, scene));
  }
}

TEST(SceneOptions, ModelFogAndRecordingFollowTheRule) {
  const std::optional<bool> flags[] = {std::nullopt, true, false};
  for (const bool scene_says : {false, true}) {
    for (const auto& flag : flags) {
      const std::string tag = std::string("scene ") + (scene_says ? "on" : "off") + ", flag " +
                              (flag ? (*flag ? "on" : "off") : "unset");
      ModelConfig c;
      c.fog = flag;
      c.record_frames = flag;
      ViewerModel m(c);
      SceneSnapshot s = rig_at(0);
      s.data.fog = scene_says;
      s.data.record_frames = scene_says;
      m.on_scene(s, 0);
      const bool expected = flag ? *flag : scene_says;
      EXPECT_EQ(m.fog(), expected) << tag;
      EXPECT_EQ(m.record_frames(), expected) << tag;
    }
  }
}

TEST(SceneOptions, RecordingBeforeTheFirstSceneOnlyWhenGiven) {
  EXPECT_FALSE(ViewerModel().record_frames());
  ModelConfig on;
  on.record_frames = true;
  EXPECT_TRUE(ViewerModel(on).record_frames());
  // The sim stops asking (a restarted run with other options): recording stops.
  ViewerModel m;
  SceneSnapshot s = rig_at(0);
  s.data.record_frames = true;
  m.on_scene(s, 0);
  EXPECT_TRUE(m.record_frames());
  s.data.record_frames = false;
  m.on_scene(s, 1);
  EXPECT_FALSE(m.record_frames());
}

TEST(SceneOptions, KeyFTogglesUntilTheScenesFogChanges) {
  ViewerModel m;
  m.on_writers_matched(1, 0);
  SceneSnapshot s = rig_at(0);
  s.data.fog = false;
  m.on_scene(s, 0);
  EXPECT_FALSE(m.fog());
  m.press_key('f', 0.1);  // string rig: local at once
  EXPECT_TRUE(m.fog());
  m.on_scene(s, 0.2);  // the same fog again: the key's choice stays
  EXPECT_TRUE(m.fog());
  s.data.fog = true;
  m.on_scene(s, 0.3);
  m.press_key('f', 0.4);
  EXPECT_FALSE(m.fog());
  s.data.fog = false;  // the sim asks for something else: it applies
  m.on_scene(s, 0.5);
  s.data.fog = true;
  m.on_scene(s, 0.6);
  EXPECT_TRUE(m.fog());
  // A given flag: the Scene never changes the fog, the key still does.
  ModelConfig c;
  c.fog = false;
  ViewerModel g(c);
  g.on_writers_matched(1, 0);
  g.on_scene(s, 0);
  EXPECT_FALSE(g.fog());
  g.press_key('f', 0.1);
  EXPECT_TRUE(g.fog());
  s.data.fog = false;
  g.on_scene(s, 0.2);
  EXPECT_TRUE(g.fog());
}

TEST(ViewerOptions, BadValuesNameOptionAndValue) {
  EXPECT_NE(parse_error({"--domain", "999"}).find("--domain: '999'"), std::string::npos);
  EXPECT_NE(parse_error({"--fps", "abc"}).find("not a number"), std::string::npos);
  EXPECT_NE(parse_error({"--size", "800"}).find("WIDTHxHEIGHT"), std::string::npos);
  EXPECT_NE(parse_error({"--screenshot", "a.jpg"}).find(".png or .ppm"), std::string::npos);
  EXPECT_NE(parse_error({"--demo", "x"}).find("rig or lua"), std::string::npos);
  EXPECT_NE(parse_error({"--redraw", "never"}).find("changes or always"), std::string::npos);
  EXPECT_NE(parse_error({"--bogus"}).find("unknown option '--bogus'"), std::string::npos);
  EXPECT_NE(parse_error({"--domain"}).find("needs a value"), std::string::npos);
}

// ---- demo scenes -----------------------------------------------------------------------------

TEST(DemoScene, RigIsTheDefaultSeventyTetherRig) {
  const SceneSnapshot s = rig_at(3600);
  EXPECT_EQ(s.data.tethers.size(), 70u);
  for (const auto& t : s.data.tethers) EXPECT_EQ(t.size(), 30u);
  EXPECT_EQ(s.data.remote_units_m.size(), 70u);
  EXPECT_EQ(s.data.potdrops_V.size(), 70u);
  EXPECT_EQ(s.data.auxtethers.size(), 70u);
  EXPECT_EQ(s.data.extratethers.size(), 70u);
  EXPECT_EQ(count_invalid_values(s.data), 0);
  // Tips at the tether length (plus the small coning), root at the spacecraft.
  const auto& tip = s.data.tethers[0].back();
  EXPECT_NEAR(std::hypot(tip[1], tip[2]), 20e3, 1e-6);
  int gaps = 0, future = 0;
  for (const auto& w : s.data.solar_wind_history) {
    gaps += w.filled ? 1 : 0;
    future += w.time_s > 3600 ? 1 : 0;
  }
  EXPECT_GT(gaps, 0);
  EXPECT_GT(future, 100);  // the solar wind panel shows the future half too
  for (const auto& th : s.data.thrust_history) EXPECT_LE(th.time_s, 3600);
  // Deterministic.
  EXPECT_EQ(rig_at(3600).data.tethers[7][13], s.data.tethers[7][13]);
}

TEST(DemoScene, LuaModelHasBoxCylindersPointMassesInColours) {
  const SceneSnapshot s = make_lua_scene({}, 10);
  int boxes = 0, cylinders = 0, masses = 0;
  for (const auto& b : s.data.bodies) {
    boxes += b.type == "box";
    cylinders += b.type == "cylinder";
    masses += b.type == "pointmass";
  }
  EXPECT_EQ(boxes, 1);
  EXPECT_EQ(cylinders, 12);
  EXPECT_EQ(masses, 120);
  EXPECT_EQ(s.data.tethers.size(), 12u);
  EXPECT_DOUBLE_EQ(s.rcamera_m, 7200);
}

}  // namespace
}  // namespace ves::viewer
