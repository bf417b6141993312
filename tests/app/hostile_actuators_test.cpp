// Hostile flight commands: whatever an Actuators message holds (NaN, +-inf, +-1e308, tether
// indices -1, Nw, INT_MAX, INT_MIN, unknown kinds, a 10000-byte text, also through the DDS
// conversion), StringSimulation::apply answers each command with a code and never trusts it:
// the rig stays finite and within the hardware limits, apply() counts the clamped and rejected
// commands, and each (command kind, tether, code) change is one event, in OUTPUT.events.csv too.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "app_test_util.hpp"
#include "dds_convert.hpp"
#include "flight_runner.hpp"
#include "vesflight.h"

namespace ves::app {
namespace {

constexpr int kNw = 4;
constexpr double kDt = 5.0;  // dt_flightalgo [s] (the default)
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const std::vector<double> kHostileValues = {kNaN, kInf, -kInf, 1e308, -1e308};
const std::vector<int> kBadTethers = {-1, kNw, INT_MAX, INT_MIN};

std::vector<std::string> rig_settings() {
  return {"Nw=" + std::to_string(kNw), "Np=10", "L0init=2000", "threads=1"};
}

std::string value_name(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

CommandRecord command(CommandKind kind, int tether, double a0, double a1 = 10.0, double a2 = 0.0) {
  CommandRecord c;
  c.kind = kind;
  c.tether = tether;
  c.arg0 = a0;
  c.arg1 = a1;
  c.arg2 = a2;
  return c;
}

ActuatorsData one(const CommandRecord& c) {
  ActuatorsData a;
  a.commands.push_back(c);
  return a;
}

bool finite3(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}
bool finite3(const Vec3d& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
bool all_finite(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

// Everything a viewer, the output file and a flight algorithm see is finite, and every applied
// setting is within the hardware limits (and the sim's sanity bounds on forces).
void expect_sane(StringSimulation& sim, const std::string& tag) {
  const StringRig& rig = sim.rig();
  const RigObservables ob = rig.observables();
  EXPECT_TRUE(std::isfinite(ob.spin_period_s)) << tag;
  EXPECT_TRUE(std::isfinite(ob.spin_rate_rad_per_s)) << tag;
  EXPECT_TRUE(finite3(ob.delta_v_m_per_s) && finite3(ob.thrust_N)) << tag;
  EXPECT_TRUE(finite3(ob.sc_omega_rad_per_s)) << tag;
  EXPECT_TRUE(all_finite(ob.root_tension_N) && all_finite(ob.tip_tension_N)) << tag;
  EXPECT_TRUE(all_finite(ob.reel_outlet_m) && all_finite(ob.reel_speed_m_per_s)) << tag;
  EXPECT_TRUE(all_finite(ob.potdrop_V) && all_finite(ob.tether_current_A)) << tag;
  EXPECT_TRUE(std::isfinite(ob.sc_potential_V)) << tag;
  for (const Vec3& p : ob.tip_position_m) EXPECT_TRUE(finite3(p)) << tag;

  const SceneData scene = sim.scene(0);
  EXPECT_TRUE(std::isfinite(scene.spin_period_s)) << tag;
  for (const Polyline& line : scene.tethers)
    for (const Vec3d& p : line) EXPECT_TRUE(finite3(p)) << tag;
  for (const Vec3d& p : scene.remote_units_m) EXPECT_TRUE(finite3(p)) << tag;
  EXPECT_LE(scene.message.size(), kMaxMessageBytes) << tag;

  const SensorsData s = sim.sensors(0);
  for (const TetherSensorData& t : s.tethers) {
    EXPECT_TRUE(finite3(t.tip_direction) && finite3(t.root_direction)) << tag;
    EXPECT_TRUE(std::isfinite(t.root_tension_N) && std::isfinite(t.outlet_length_m)) << tag;
    EXPECT_TRUE(std::isfinite(t.remaining_length_m)) << tag;
    EXPECT_TRUE(std::isfinite(t.reel_command_timeremain_s)) << tag;
  }
  EXPECT_TRUE(std::isfinite(s.scpot_V)) << tag;

  // Applied settings within the limits.
  const HardwareLimitsData& l = sim.limits();
  EXPECT_GE(ob.gun_voltage_V, 0.0) << tag;
  EXPECT_LE(ob.gun_voltage_V, l.gun_maxvoltage_V) << tag;
  EXPECT_GE(ob.gun_current_A, 0.0) << tag;
  EXPECT_LE(ob.gun_current_A, l.gun_maxcurrent_A) << tag;
  EXPECT_LE(ob.gun_current_A * ob.gun_voltage_V, l.gun_maxpower_W * (1 + 1e-12)) << tag;
  const StringRigState& st = rig.state();
  for (int w = 0; w < kNw; ++w) {
    const double R = rig.get_resistance(w);
    EXPECT_TRUE(R >= 0.0 && R <= l.max_resistance_Ohm) << tag << " R " << R;
    const Reel& reel = st.reels[static_cast<std::size_t>(w)];
    const double outlet = reel.state().outlet_m, speed = reel.state().speed_m_per_s;
    EXPECT_TRUE(outlet >= reel.limits().min_outlet_m && outlet <= reel.limits().capacity_m)
        << tag << " outlet " << outlet;
    EXPECT_TRUE(speed >= l.reel_minspeed_m_s - 1e-12 && speed <= l.reel_maxspeed_m_s + 1e-12)
        << tag << " speed " << speed;
    // No reel moved faster than its speed limits allow since t = 0 (L0init = 2000 m).
    EXPECT_LE(std::fabs(outlet - 2000.0), l.reel_maxspeed_m_s * sim.time() + 1e-9)
        << tag << " outlet " << outlet;
    EXPECT_LE(std::fabs(st.thrust_scalar_N[static_cast<std::size_t>(w)]), 1e3) << tag;
    EXPECT_LE(st.thrust_vector_N[static_cast<std::size_t>(w)].norm(), 1e3) << tag;
  }
  EXPECT_LE(std::fabs(st.additional_force_N_per_m), 1.0) << tag;
}

// Advances a few flight ticks from the current time.
void advance_ticks(StringSimulation& sim, int ticks) {
  for (int k = 0; k < ticks; ++k) sim.advance_to(sim.time() + kDt);
}

// The events of kind clamped/rejected since the last call.
std::vector<EventData> command_events(StringSimulation& sim) {
  std::vector<EventData> out;
  for (const EventData& e : sim.take_events())
    if (e.kind == "clamped" || e.kind == "rejected") out.push_back(e);
  return out;
}

// Applies `a` on three successive ticks: each time apply() counts `expected_count`; the code
// `expected_code` (0: none) is one event, at the first tick only, naming `name` and the code.
void expect_answer(StringSimulation& sim, const ActuatorsData& a, int expected_count,
                   int expected_code, const std::string& name, const std::string& tag) {
  for (int tick = 0; tick < 3; ++tick) {
    if (tick > 0) advance_ticks(sim, 1);
    EXPECT_EQ(sim.apply(a), expected_count) << tag;
    const std::vector<EventData> events = command_events(sim);
    if (expected_code == VES_OK || tick > 0) {
      EXPECT_TRUE(events.empty()) << tag << " tick " << tick << ": " << events[0].text;
      continue;
    }
    EXPECT_EQ(events.size(), 1u) << tag;  // no ASSERT: the state is checked below all the same
    if (events.size() == 1) {
      EXPECT_EQ(events[0].kind, expected_code > 0 ? "clamped" : "rejected") << tag;
      EXPECT_NE(events[0].text.find(name + "("), std::string::npos) << events[0].text;
      EXPECT_NE(events[0].text.find(": code " + std::to_string(expected_code) + " "),
                std::string::npos)
          << tag << ": " << events[0].text;
      EXPECT_NE(events[0].text.find("[flight]"), std::string::npos) << events[0].text;
    }
  }
  advance_ticks(sim, 1);
  expect_sane(sim, tag);
}

// The C API code the sim answers to `kind` for tether 1 with hostile first value v.
int expected_value_code(CommandKind kind, double v) {
  switch (kind) {
    case CommandKind::kReelSpeed:
    case CommandKind::kChangeTetherLength:  // a length: clamped to what the reel holds
      return !std::isfinite(v) ? VES_EINVAL : v > 0 ? VES_CLAMPED : VES_TOO_SMALL;
    case CommandKind::kAuxReelSpeed:  // this rig has no aux or extra tethers
    case CommandKind::kExtraReelSpeed:
    case CommandKind::kChangeExtratetherLength:
      return VES_EUNAVAIL;
    case CommandKind::kResistance:  // +-inf is clamped like 1e308; NaN is no value
      return std::isnan(v) ? VES_EINVAL : v > 0 ? VES_CLAMPED : VES_TOO_SMALL;
    case CommandKind::kThrustScalar:  // beyond the 1e3 N sanity bound
    case CommandKind::kThrustVector:
    case CommandKind::kAdditionalForce:
      return VES_EINVAL;
    case CommandKind::kWriteMessage:  // no value
      return VES_OK;
  }
  return VES_EINVAL;
}

TEST(HostileActuators, EveryKindWithEveryHostileValue) {
  for (std::int32_t k = 0; k < kCommandKindCount; ++k) {
    const auto kind = static_cast<CommandKind>(k);
    for (double v : kHostileValues) {
      StringSimulation sim(test::make_options(rig_settings()), false);
      const std::string tag = "kind " + std::to_string(k) + " value " + value_name(v);
      const int code = expected_value_code(kind, v);
      const CommandRecord c = command(kind, 1, v, 10.0, v);
      const ActuatorsData a = one(c);
      // The name in the event: the C API call (write_message has no event).
      const char* names[] = {
          "set_reel_speed",       "set_auxreel_speed",         "set_extrareel_speed",
          "change_tether_length", "change_extratether_length", "set_resistance",
          "set_thrust_scalar",    "set_thrust_vector",         "set_additional_force",
          "write_message"};
      expect_answer(sim, a, code != VES_OK ? 1 : 0, code, names[k], tag);
    }
  }
}

TEST(HostileActuators, HostileDurationsOfReelCommands) {
  for (CommandKind kind : {CommandKind::kReelSpeed, CommandKind::kChangeTetherLength}) {
    for (double t : kHostileValues) {
      StringSimulation sim(test::make_options(rig_settings()), false);
      const std::string tag =
          "kind " + std::to_string(static_cast<int>(kind)) + " t " + value_name(t);
      // NaN, +-inf: rejected; 1e308 s: clamped to 1e9 s; -1e308: not positive, as fast as the
      // hardware allows (no clamp).
      const int code = !std::isfinite(t) ? VES_EINVAL : t > 0 ? VES_CLAMPED : VES_OK;
      const double value = kind == CommandKind::kReelSpeed ? 0.05 : 10.0;
      const char* name =
          kind == CommandKind::kReelSpeed ? "set_reel_speed" : "change_tether_length";
      expect_answer(sim, one(command(kind, 1, value, t)), code != VES_OK ? 1 : 0, code, name, tag);
    }
  }
}

TEST(HostileActuators, BadTetherIndicesShareOneEvent) {
  for (std::int32_t k = 0; k < kCommandKindCount; ++k) {
    const auto kind = static_cast<CommandKind>(k);
    StringSimulation sim(test::make_options(rig_settings()), false);
    const std::string tag = "kind " + std::to_string(k);
    ActuatorsData a;
    for (int w : kBadTethers) a.commands.push_back(command(kind, w, 1e-9, 10.0, 0.0));
    const bool global = kind == CommandKind::kAdditionalForce || kind == CommandKind::kWriteMessage;
    // Four commands with bad indices, one event: every bad index shares one (kind, tether) slot.
    for (int tick = 0; tick < 3; ++tick) {
      EXPECT_EQ(sim.apply(a), global ? 0 : 4) << tag;
      const std::vector<EventData> events = command_events(sim);
      if (global || tick > 0) {
        EXPECT_TRUE(events.empty()) << tag;
      } else {
        ASSERT_EQ(events.size(), 1u) << tag;
        EXPECT_EQ(events[0].kind, "rejected");
        EXPECT_NE(events[0].text.find("(w=-1, "), std::string::npos) << events[0].text;
        EXPECT_NE(events[0].text.find(": code -2 rejected: no tether -1 (0..3)"), std::string::npos)
            << events[0].text;
      }
      advance_ticks(sim, 1);
    }
    expect_sane(sim, tag);
  }
}

TEST(HostileActuators, GunUnknownKindAndLongMessage) {
  StringSimulation sim(test::make_options(rig_settings()), false);
  const double voltage0_V = sim.rig().observables().gun_voltage_V;
  // Gun: NaN / inf rejected (nothing set), negative and huge values clamped.
  const std::vector<std::pair<double, double>> rejected = {
      {kNaN, 1e4}, {0.01, kNaN}, {kInf, 1e4}, {0.01, -kInf}};
  bool first = true;
  for (const auto& [I, V] : rejected) {
    ActuatorsData a;
    a.gun_set = true;
    a.gun_current_A = I;
    a.gun_voltage_V = V;
    EXPECT_EQ(sim.apply(a), 1) << I << " " << V;
    EXPECT_EQ(command_events(sim).size(), first ? 1u : 0u);  // same code: one event
    first = false;
  }
  EXPECT_EQ(sim.rig().observables().gun_voltage_V, voltage0_V);  // nothing was set
  for (const auto& [I, V] :
       std::vector<std::pair<double, double>>{{-1.0, 1e4}, {1e308, 1e308}, {0.01, -1e308}}) {
    ActuatorsData a;
    a.gun_set = true;
    a.gun_current_A = I;
    a.gun_voltage_V = V;
    EXPECT_EQ(sim.apply(a), 1) << I << " " << V;
    advance_ticks(sim, 1);
    expect_sane(sim, "gun " + std::to_string(I) + " " + std::to_string(V));
  }
  // The first clamp after the rejections is one event; the two next have the same code.
  const std::vector<EventData> gun_events = command_events(sim);
  ASSERT_EQ(gun_events.size(), 1u);
  EXPECT_EQ(gun_events[0].kind, "clamped");
  EXPECT_NE(gun_events[0].text.find("set_gun_CV(I=-1 A, V=10000 V): code 1"), std::string::npos)
      << gun_events[0].text;
  EXPECT_EQ(sim.rig().observables().gun_voltage_V, 0.0);  // the last: V=-1e308 -> 0

  // An unknown kind (a peer that bypasses the C API and from_idl): rejected, nothing done.
  ActuatorsData unknown = one(command(static_cast<CommandKind>(99), 1, 1e308, kNaN, -kInf));
  expect_answer(sim, unknown, 1, VES_EINVAL, "unknown command kind 99", "kind 99");

  // A 10000-byte message: cut to 255 bytes, code 1.
  CommandRecord message = command(CommandKind::kWriteMessage, INT_MAX, kNaN);
  message.text.assign(10000, 'm');
  expect_answer(sim, one(message), 1, VES_CLAMPED, "write_message", "10000-byte message");
  EXPECT_EQ(sim.scene(0).message, std::string(kMaxMessageBytes, 'm'));
}

TEST(HostileActuators, EventsChangeWithTheCodeAndGoToTheEventsFile) {
  const auto dir = test::temp_dir("hostile");
  const std::string base = (dir / "run").string();
  {
    std::vector<std::string> settings = rig_settings();
    settings.push_back("output_format=csv");
    settings.push_back("output=" + base);
    StringSimulation sim(test::make_options(settings));
    // A flight algorithm clamped at every tick: 1e308 m/s for 5 ticks, then NaN for 2 ticks,
    // then clamped again, then a valid speed and the clamp once more: 4 events, not 9.
    const std::vector<double> speeds = {1e308, 1e308, 1e308, 1e308, 1e308,
                                        kNaN,  kNaN,  1e308, 0.05,  1e308};
    for (double v : speeds) {
      ActuatorsData a = one(command(CommandKind::kReelSpeed, 1, v, 10.0));
      a.commands.push_back(command(CommandKind::kReelSpeed, 2, 1e308, 10.0));  // every tick
      sim.apply(a);
      advance_ticks(sim, 1);
    }
    expect_sane(sim, "events file");
    sim.finish();
  }
  const std::string text = test::read_file(base + ".events.csv");
  const auto count = [&text](const std::string& needle) {
    std::size_t n = 0;
    for (std::size_t at = text.find(needle); at != std::string::npos;
         at = text.find(needle, at + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count(",clamped,\"set_reel_speed(w=1, v=1e+308 m/s, t=10 s): code 1 clamped: too "
                  "large, the limit was used\",flight\n"),
            3u)
      << text;
  EXPECT_EQ(count(",rejected,\"set_reel_speed(w=1, v=nan m/s, t=10 s): code -1 rejected: NaN "
                  "or infinite value, nothing was set\",flight\n"),
            1u)
      << text;
  EXPECT_EQ(count("set_reel_speed(w=2, "), 1u) << text;  // clamped at each of 10 ticks
  EXPECT_EQ(count("\n"), 1u + 3u + 1u + 1u) << text;     // header and the 5 events
  std::filesystem::remove_all(dir);
}

TEST(HostileActuators, FromIdlDropsUnknownKindsAndTheSimAnswersTheRest) {
  StringSimulation sim(test::make_options(rig_settings()), false);
  idl::Actuators in;
  in.gun_set(true);
  in.gun_current_A(kNaN);
  in.gun_voltage_V(kInf);
  const auto add = [&in](std::uint32_t kind, std::int32_t w, double a0, double a1,
                         const std::string& text = "") {
    idl::Command c;
    c.kind(static_cast<idl::CommandKind>(kind));
    c.tether(w);
    c.arg0(a0);
    c.arg1(a1);
    c.text(text);
    in.commands().push_back(c);
  };
  add(99, INT_MAX, 1e308, kNaN);                                                // unknown: dropped
  add(0xFFFFFFFFu, 1, 0.05, 10);                                                // kind -1: dropped
  add(static_cast<std::uint32_t>(CommandKind::kReelSpeed), INT_MIN, kNaN, 10);  // bad index
  add(static_cast<std::uint32_t>(CommandKind::kResistance), 1, kInf, 0);        // clamped
  add(static_cast<std::uint32_t>(CommandKind::kThrustScalar), 2, -1e308, 0);    // refused
  add(static_cast<std::uint32_t>(CommandKind::kWriteMessage), -1, 0, 0, std::string(10000, 'x'));
  const ActuatorsData a = dds::from_idl(in);
  ASSERT_EQ(a.commands.size(), 4u);
  EXPECT_EQ(a.commands[3].text.size(), kMaxMessageBytes);  // cut by from_idl already
  EXPECT_EQ(sim.apply(a), 4);  // gun, bad index, resistance, thrust; the message is whole
  const std::vector<EventData> events = command_events(sim);
  ASSERT_EQ(events.size(), 4u);
  EXPECT_NE(events[0].text.find("set_gun_CV(I=nan A, V=inf V): code -1"), std::string::npos)
      << events[0].text;
  EXPECT_NE(events[1].text.find("set_reel_speed(w=-2147483648, v=nan m/s, t=10 s): code -2"),
            std::string::npos)
      << events[1].text;
  EXPECT_NE(events[2].text.find("set_resistance(w=1, R=inf Ohm): code 1"), std::string::npos)
      << events[2].text;
  EXPECT_NE(events[3].text.find("set_thrust_scalar(w=2, F=-1e+308 N): code -1 rejected: |F| "
                                "above 1000 N"),
            std::string::npos)
      << events[3].text;
  EXPECT_EQ(sim.rig().get_resistance(1), sim.limits().max_resistance_Ohm);
  advance_ticks(sim, 3);
  expect_sane(sim, "from_idl");
}

TEST(HostileActuators, CutTetherReelsAreRejectedAndTheFlightApiSaysSo) {
  const auto dir = test::temp_dir("hostile_cut");
  const std::string script = (dir / "cut.ves").string();
  test::write_file(script, "t=0 cut_tether 2\n");
  std::vector<std::string> settings = rig_settings();
  settings.push_back("eventfile=" + script);
  StringSimulation sim(test::make_options(settings), false);
  ASSERT_TRUE(sim.handle_due_events(0.0));
  sim.handle_key("C", "test");  // cuts tether 0
  ASSERT_TRUE(sim.rig().tether_cut(0) && sim.rig().tether_cut(2));
  sim.take_events();

  // The flight side knows: tether0_cut() for tether 0, no root direction for tether 2.
  std::vector<int> api_codes;
  static std::vector<int>* codes = nullptr;
  codes = &api_codes;
  flight::FlightRunner probe({"probe", nullptr, [] {
                                codes->push_back(set_reel_speed(0, 0.05, 10));
                                codes->push_back(change_tether_length(2, -10, 60));
                                codes->push_back(set_reel_speed(1, 0.05, 10));
                              }});
  probe.set_limits(sim.limits());
  EXPECT_TRUE(probe.step(sim.sensors(0)).commands.size() == 1u);  // only tether 1's
  EXPECT_EQ(api_codes, (std::vector<int>{VES_EUNAVAIL, VES_EUNAVAIL, VES_OK}));

  // A peer that sends them anyway gets the same code from the sim, one event per tether.
  ActuatorsData a;
  a.commands = {command(CommandKind::kReelSpeed, 0, 0.05, 10),
                command(CommandKind::kChangeTetherLength, 2, -10, 60),
                command(CommandKind::kReelSpeed, 1, 0.05, 10)};
  EXPECT_EQ(sim.apply(a), 2);
  const std::vector<EventData> events = command_events(sim);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NE(events[0].text.find("code -3 rejected: tether 0 has been cut"), std::string::npos)
      << events[0].text;
  EXPECT_NE(events[1].text.find("change_tether_length(w=2, dL=-10 m, t=60 s): code -3"),
            std::string::npos)
      << events[1].text;
  advance_ticks(sim, 3);
  expect_sane(sim, "cut");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ves::app
