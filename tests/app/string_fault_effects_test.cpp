// The faults of the catalogue on the string engine, end to end: scripted in an event script,
// applied by StringSimulation at tick boundaries, seen by the flight algorithm only through its
// sensors and Table 2 codes, logged when they start and clear; a checkpoint written mid-fault
// restores to bitwise the uninterrupted run; the bodies engine refuses faults.
#include "string_fault_effects.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "app_test_util.hpp"
#include "bodies_simulation.hpp"
#include "vesflight.h"

namespace ves::app {
namespace {

struct FaultRun {
  std::filesystem::path dir;
  std::string base;
  std::map<double, TetherSensorData> tether1;  // what the algorithm saw of tether 1, per tick
  std::map<double, double> truth1;             // true outlet length of tether 1 [m], per tick
};

std::vector<std::string> small_rig(const std::string& script, const std::string& base) {
  return {"Nw=4",        "Np=6",           "L0init=2000",        "threads=1", "output_format=csv",
          "dt_output=5", "output=" + base, "eventfile=" + script};
}

// Runs `script` on a 4-tether rig to t_end_s, recording tether 1 at every tick.
FaultRun run_script(
    const std::string& name, const std::string& script_text, double t_end_s,
    const std::function<void(StringSimulation&, const SensorsData&)>& at_tick = nullptr,
    const std::vector<std::string>& more_options = {}) {
  FaultRun r;
  r.dir = test::temp_dir(name);
  const std::string script = (r.dir / "faults.ves").string();
  test::write_file(script, script_text);
  r.base = (r.dir / "run").string();
  std::vector<std::string> options = small_rig(script, r.base);
  options.insert(options.end(), more_options.begin(), more_options.end());
  StringSimulation sim(test::make_options(options));
  test::run_free(sim, "", t_end_s, [&](const SensorsData& s) {
    r.tether1[s.time_s] = s.tethers[1];
    r.truth1[s.time_s] = sim.rig().get_tether_outlet_length(1);
    if (at_tick) at_tick(sim, s);
  });
  sim.finish();
  return r;
}

std::string events_of(const FaultRun& r) {
  return test::read_file(r.base + ".events.csv");
}

TEST(StringFaults, ReelJamHoldsTheOutletAndTheReelMovesAgainAfterTheClear) {
  int jam_answer = 99;
  const FaultRun r = run_script("jam",
                                "t=0 reel_speed 1 0.05 0\n"
                                "t=100 fault reel_jam 1 for 200\n"
                                "t=400 reel_speed 1 0.05 0\n",
                                601.0, [&](StringSimulation& sim, const SensorsData& s) {
                                  // The flight algorithm commands the jammed reel: accepted.
                                  if (s.time_s != 150.0) return;
                                  ActuatorsData a;
                                  CommandRecord c;
                                  c.kind = CommandKind::kReelSpeed;
                                  c.tether = 1;
                                  c.arg0 = 0.05;
                                  a.commands.push_back(c);
                                  jam_answer = sim.apply(a);
                                });
  EXPECT_EQ(jam_answer, 0);  // nothing clamped or rejected: VES_OK
  const double held = r.truth1.at(100.0);
  EXPECT_GT(held, r.truth1.at(50.0));  // it was moving before
  for (double t = 105.0; t <= 300.0; t += 5.0) {
    SCOPED_TRACE(t);
    EXPECT_EQ(r.truth1.at(t), held);
    EXPECT_EQ(r.tether1.at(t).outlet_length_m, held);
    EXPECT_EQ(r.tether1.at(t).reel_mode, 1);
  }
  EXPECT_EQ(r.truth1.at(395.0), held);  // cleared at 300, steady until commanded
  EXPECT_NEAR(r.truth1.at(600.0), held + 0.05 * 200.0, 0.1);
  const std::string events = events_of(r);
  EXPECT_NE(events.find("100,fault_start,reel_jam W=1 for 200 s,"), std::string::npos) << events;
  EXPECT_NE(events.find("300,fault_clear,\"reel_jam W=1 for 200 s, active since t=100 s\","),
            std::string::npos)
      << events;
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, ReelStuckRunsAtItsSpeedWhateverIsCommanded) {
  const FaultRun r = run_script("stuck",
                                "t=100 fault reel_stuck 1 -0.02 for 100\n"
                                "t=120 reel_speed 1 0.1 0\n",
                                301.0);
  const double at_start = r.truth1.at(100.0);
  EXPECT_EQ(r.truth1.at(95.0), at_start);
  EXPECT_NEAR(r.truth1.at(200.0), at_start - 0.02 * 100.0, 1e-9);
  EXPECT_EQ(r.tether1.at(150.0).reel_mode, 2);
  // After the clear it keeps running at the stuck speed until commanded.
  EXPECT_NEAR(r.truth1.at(300.0), at_start - 0.02 * 200.0, 1e-9);
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, ReelStuckFasterThanTheMotorIsAScriptError) {
  const auto dir = test::temp_dir("stuck_fast");
  const std::string script = (dir / "f.ves").string();
  test::write_file(script, "t=1 key a\nt=10 fault reel_stuck 0 0.5\n");
  try {
    StringSimulation sim(test::make_options(small_rig(script, (dir / "run").string())));
    FAIL() << "accepted";
  } catch (const io::EventScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(script + ":2: fault reel_stuck 0 0.5: SPEED 0.5 m/s is "
                                                  "outside what the motor can run"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(StringFaults, ReelSlipDriftsTheReadingNotTheTruth) {
  const FaultRun r = run_script("slip", "t=100 fault reel_slip 1 0.01 for 200\n", 500.0);
  for (double t : {50.0, 100.0, 200.0, 300.0, 450.0}) {
    SCOPED_TRACE(t);
    const double expected_offset = 0.01 * std::min(std::max(t - 100.0, 0.0), 200.0);
    EXPECT_EQ(r.truth1.at(t), 2000.0);  // the reel did not move
    EXPECT_NEAR(r.tether1.at(t).outlet_length_m - 2000.0, expected_offset, 1e-9);
    EXPECT_NEAR(r.tether1.at(t).remaining_length_m + r.tether1.at(t).outlet_length_m,
                r.tether1.at(0.0).remaining_length_m + 2000.0, 1e-9);
  }
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, ReelDegradedClampsCommandsToTheLowerLimits) {
  const FaultRun r = run_script("degraded",
                                "t=0 reel_speed 1 0.1 0\n"
                                "t=100 fault reel_degraded 1 0.5 0.5 for 200\n"
                                "t=150 reel_speed 1 0.08 0\n"
                                "t=350 reel_speed 1 0.08 0\n",
                                501.0);
  // 0.1 m/s before, 0.05 m/s (clamped) during, 0.08 m/s after the clear.
  EXPECT_NEAR(r.truth1.at(95.0) - r.truth1.at(50.0), 0.1 * 45.0, 1e-6);
  EXPECT_NEAR(r.truth1.at(295.0) - r.truth1.at(200.0), 0.05 * 95.0, 1e-6);
  EXPECT_NEAR(r.truth1.at(500.0) - r.truth1.at(400.0), 0.08 * 100.0, 1e-6);
  const std::string events = events_of(r);
  EXPECT_NE(events.find("150,clamped,reel_speed 1 0.08 0"), std::string::npos) << events;
  EXPECT_EQ(events.find("350,clamped"), std::string::npos) << events;
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, FaultOnACutTetherIsRejectedAndLogged) {
  const FaultRun r = run_script("cut", "t=10 cut_tether 1\nt=20 fault reel_jam 1\n", 30.0);
  EXPECT_NE(
      events_of(r).find("20,fault_rejected,reel_jam W=1 (permanent): tether 1 is already cut"),
      std::string::npos)
      << events_of(r);
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, GunOffStuckAndDegraded) {
  std::map<double, double> current_A, scpot_V;
  const FaultRun r = run_script("gun",
                                "t=0 gun 0.01 20000\n"
                                "t=100 fault gun_off for 100\n"
                                "t=300 fault gun_stuck for 100\n"
                                "t=320 gun 0.02 10000\n"
                                "t=500 fault gun_degraded 0.5 0.5 1\n"
                                "t=520 gun 0.04 30000\n",
                                601.0, [&](StringSimulation& sim, const SensorsData& s) {
                                  current_A[s.time_s] = sim.rig().observables().gun_current_A;
                                  scpot_V[s.time_s] = s.scpot_V;
                                });
  EXPECT_EQ(current_A.at(95.0), 0.01);
  EXPECT_EQ(current_A.at(150.0), 0.0);                   // off: no beam
  EXPECT_LT(scpot_V.at(195.0), 0.5 * scpot_V.at(95.0));  // the potential collapses
  EXPECT_EQ(current_A.at(250.0), 0.01);                  // back after the clear
  EXPECT_EQ(current_A.at(350.0), 0.01);                  // stuck at the setting of t = 300
  EXPECT_EQ(current_A.at(450.0), 0.02);        // the command of t = 320 acts after the clear
  EXPECT_LE(current_A.at(600.0), 0.5 * 0.05);  // degraded: at most half gun_maxcurrent
  const std::string events = events_of(r);
  EXPECT_NE(events.find("520,clamped,gun 0.04 30000"), std::string::npos) << events;
  EXPECT_EQ(events.find("320,clamped"), std::string::npos) << events;  // accepted while stuck
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, PotentiometerOpenShortAndStuck) {
  std::map<double, std::vector<double>> potdrop_V, current_A;
  std::map<double, double> scpot_V;
  const FaultRun r = run_script("pot",
                                "t=0 gun 0.01 20000\n"
                                "t=0 resistance 0 1e5\nt=0 resistance 1 1e5\nt=0 resistance 2 1e5\n"
                                "t=100 fault potentiometer_open 0 for 100\n"
                                "t=100 fault potentiometer_short 1\n"
                                "t=100 fault potentiometer_stuck 2 3e5\n",
                                301.0, [&](StringSimulation& sim, const SensorsData& s) {
                                  std::vector<double> d, c;
                                  for (int w = 0; w < 3; ++w) {
                                    d.push_back(s.tethers[size_t(w)].potdrop_V);
                                    c.push_back(sim.rig().get_tether_current(w));
                                  }
                                  potdrop_V[s.time_s] = d;
                                  current_A[s.time_s] = c;
                                  scpot_V[s.time_s] = s.scpot_V;
                                });
  EXPECT_GT(potdrop_V.at(95.0)[0], 0.0);
  // Open: no current, the drop is the whole spacecraft potential.
  EXPECT_EQ(current_A.at(150.0)[0], 0.0);
  EXPECT_EQ(potdrop_V.at(150.0)[0], scpot_V.at(150.0));
  EXPECT_GT(current_A.at(250.0)[0], 0.0);  // closed again after the clear
  // Short: no drop. Stuck: I R with R = 3e5 Ohm.
  EXPECT_EQ(potdrop_V.at(150.0)[1], 0.0);
  EXPECT_NEAR(potdrop_V.at(150.0)[2], current_A.at(150.0)[2] * 3e5, 1e-6 * potdrop_V.at(150.0)[2]);
  const std::string csv = test::read_file(r.base + ".csv");
  EXPECT_NE(csv.find("inf"), std::string::npos);  // the open potentiometer in the outputs
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, ThrusterOffStuckOnAndDegraded) {
  std::map<double, double> thrust_N;
  // (Almost) no solar wind: the thrust is that of the thrusters alone.
  const FaultRun r = run_script("thruster",
                                "t=0 thrust_scalar 1 0.001\n"
                                "t=100 fault thruster_off 1 for 100\n"
                                "t=300 fault thruster_degraded 1 0.25 for 100\n"
                                "t=500 fault thruster_stuck_on 2 0.002\n",
                                601.0,
                                [&](StringSimulation& sim, const SensorsData& s) {
                                  thrust_N[s.time_s] = sim.rig().state().thrust_N.norm();
                                },
                                {"nSW=1e-30"});
  EXPECT_NEAR(thrust_N.at(95.0), 1e-3, 1e-12);
  EXPECT_LT(thrust_N.at(150.0), 1e-12);             // off
  EXPECT_NEAR(thrust_N.at(350.0), 0.25e-3, 1e-12);  // degraded
  EXPECT_NEAR(thrust_N.at(450.0), 1e-3, 1e-12);     // cleared
  // Stuck on: 2 mN at Remote Unit 2 besides the commanded 1 mN at Remote Unit 1.
  EXPECT_GT(thrust_N.at(600.0), 1e-3 - 1e-12);
  EXPECT_LT(thrust_N.at(600.0), 3e-3 + 1e-12);
  EXPECT_GT(thrust_N.at(600.0), thrust_N.at(450.0) + 1e-4);
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, TetherCutAtSRemoteUnitLostAndStrandBreakOverload) {
  const FaultRun r = run_script("tether",
                                "t=100 fault tether_cut 1 800\n"
                                "t=100 fault remote_unit_lost 2\n"
                                "t=100 fault tether_strand_break 3 0.5 1e-6\n"
                                "t=150 reel_speed 1 0.05 0\n",
                                201.0);
  // The remaining length: the grid node nearest to 800 m (Np = 6: nodes every 400 m).
  EXPECT_EQ(r.tether1.at(150.0).outlet_length_m, 800.0);
  const std::string events = events_of(r);
  EXPECT_NE(events.find("100,tether_cut,tether 1 cut 800 m from its root"), std::string::npos)
      << events;
  EXPECT_NE(events.find("100,tether_cut,tether 2 lost its Remote Unit"), std::string::npos);
  // The weakened tether 3 is loaded beyond 1 uN at once: cut at the next tick.
  EXPECT_NE(events.find("105,overload,tether 3: tension"), std::string::npos) << events;
  EXPECT_NE(events.find("105,tether_cut,tether 3 cut"), std::string::npos);
  EXPECT_NE(events.find("150,clamped,reel_speed 1 0.05 0"), std::string::npos);  // unavailable
  std::filesystem::remove_all(r.dir);
}

TEST(StringFaults, CutTetherEventIsTheRootCutFault) {
  const FaultRun r =
      run_script("cut_event", "t=10 cut_tether 0\nt=20 fault tether_cut 0 0\n", 31.0);
  EXPECT_TRUE(r.tether1.at(30.0).outlet_length_m > 0);
  const std::string events = events_of(r);
  EXPECT_NE(events.find("10,tether_cut,tether 0 cut at its root"), std::string::npos) << events;
  EXPECT_NE(events.find("10,fault_start,tether_cut W=0 S=0 m (permanent)"), std::string::npos);
  EXPECT_NE(
      events.find("20,fault_rejected,tether_cut W=0 S=0 m (permanent): tether 0 is already cut"),
      std::string::npos);
  std::filesystem::remove_all(r.dir);
}

// A checkpoint written while faults are active (and after one has cleared, leaving a slip)
// restores to bitwise the outputs of the uninterrupted run.
TEST(StringFaults, CheckpointMidFaultRestoresBitwise) {
  const auto dir = test::temp_dir("fault_checkpoint");
  const std::string script = (dir / "f.ves").string();
  test::write_file(script,
                   "t=0 reel_speed 0 0.1 0\n"
                   "t=0 reel_speed 2 0.1 0\n"
                   "t=20 fault reel_slip 3 0.01 for 40\n"
                   "t=50 fault reel_degraded 0 0.5 0.1 for 300\n"
                   "t=80 fault reel_jam 2 for 200\n"
                   "t=90 fault reel_stuck 1 0.03\n"
                   "t=300 reel_speed 2 -0.05 0\n");
  const double t_end = 400.0, t_cut = 100.0;
  const auto options = [&](const std::string& base) {
    return test::make_options(small_rig(script, (dir / base).string()));
  };
  std::vector<double> slip_full, slip_restored;
  const auto run = [](StringSimulation& sim, double from, double to, std::vector<double>& slip) {
    const double dt = sim.options().dt_flightalgo;
    for (std::uint64_t k = static_cast<std::uint64_t>(std::llround(from / dt));; ++k) {
      const double t_k = static_cast<double>(k) * dt;
      if (t_k >= to) break;
      ASSERT_TRUE(sim.handle_due_events(t_k));
      slip.push_back(sim.sensors(k).tethers[3].outlet_length_m);
      sim.take_events();
      sim.advance_to(std::min(to, t_k + dt));
    }
  };
  {
    StringSimulation full(options("full"));
    run(full, 0.0, t_end, slip_full);
    full.finish();
  }
  const std::string cp = (dir / "part.checkpoint.nc").string();
  {
    StringSimulation part(options("part"));
    run(part, 0.0, t_cut, slip_restored);
    ASSERT_EQ(part.faults().active().size(), 3u);  // the slip has cleared, three are active
    io::StateFileWriter w(cp);
    part.save_checkpoint(w);
    w.commit();
  }
  {
    io::StateFileReader r(cp);
    StringSimulation restored(options("part"), true, &r);
    EXPECT_EQ(restored.faults().active().size(), 3u);
    run(restored, t_cut, t_end, slip_restored);
    restored.finish();
  }
  EXPECT_EQ(slip_restored, slip_full);
  EXPECT_EQ(test::read_file(dir / "part.csv"), test::read_file(dir / "full.csv"));
  EXPECT_EQ(test::read_file(dir / "part.events.csv"), test::read_file(dir / "full.events.csv"));
  EXPECT_NE(test::read_file(dir / "full.events.csv").find("fault_clear,\"reel_jam W=2"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(StringFaults, TheBodiesEngineRefusesFaultsNamingTheLine) {
  const auto dir = test::temp_dir("bodies_fault");
  const std::string script = (dir / "f.ves").string();
  test::write_file(script, "t=1 key a\nt=2 fault reel_jam 0\n");
  const std::string model = std::string(VES_SOURCE_DIR) + "/lua/examples/esail12.lua";
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);  // the model writes its log file here
  try {
    BodiesSimulation sim(
        test::options_from_command_line({"--model=" + model, "--eventfile=" + script}), nullptr);
    FAIL() << "accepted";
  } catch (const io::EventScriptError& e) {
    EXPECT_NE(std::string(e.what()).find(script + ":2: 'fault' acts on the string engine"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::current_path(cwd);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ves::app
