// FaultSchedule (sim_node/app/fault_schedule.hpp): start, refusal and clear order with their
// events, overlapping faults, and the active list through a checkpoint.
#include "fault_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app_test_util.hpp"
#include "io/event_script.hpp"

namespace ves::app {
namespace {

// Records what the schedule tells it; refuses faults on tether 9.
class RecordingEngine final : public FaultEngine {
 public:
  std::vector<std::string> calls;
  std::string fault_started(ActiveFault& f) override {
    if (f.fault.tether() == 9) return "tether 9 is refused here";
    f.memo = {f.start_s, 42.0};
    calls.push_back("start " + std::to_string(f.id));
    return "";
  }
  void fault_cleared(const ActiveFault& f) override {
    calls.push_back("clear " + std::to_string(f.id));
  }
  void apply_active_faults(const std::vector<ActiveFault>& active) override {
    calls.push_back("apply " + std::to_string(active.size()));
  }
};

io::Fault fault_of(const std::string& line) {
  return io::parse_event_script_string("t=0 fault " + line + "\n").events().at(0).fault;
}

TEST(FaultSchedule, StartsClearsInOrderAndLogsBoth) {
  RecordingEngine engine;
  EventLog log;
  FaultSchedule s;
  s.start(fault_of("reel_jam 1 for 100"), 10.0, "a.ves:1", engine, log);
  s.start(fault_of("reel_jam 2 for 20"), 15.0, "a.ves:2", engine, log);
  s.start(fault_of("reel_slip 3 0.01"), 15.0, "a.ves:3", engine, log);
  s.start(fault_of("reel_jam 9"), 16.0, "a.ves:4", engine, log);  // refused
  ASSERT_EQ(s.active().size(), 3u);
  EXPECT_EQ(s.active()[0].memo, (std::vector<double>{10.0, 42.0}));
  EXPECT_TRUE(s.is_active(io::FaultKind::kReelJam, 2));
  EXPECT_FALSE(s.is_active(io::FaultKind::kReelJam, 3));
  EXPECT_EQ(s.next_clear_s(), 35.0);
  s.clear_due(34.9, engine, log);
  EXPECT_EQ(s.active().size(), 3u);
  s.clear_due(200.0, engine, log);  // both timed faults: the earlier clear first
  ASSERT_EQ(s.active().size(), 1u);
  EXPECT_EQ(s.active()[0].fault.kind, io::FaultKind::kReelSlip);
  EXPECT_TRUE(std::isinf(s.next_clear_s()));
  EXPECT_EQ(engine.calls,
            (std::vector<std::string>{"start 1", "apply 1", "start 2", "apply 2", "start 3",
                                      "apply 3", "clear 2", "apply 2", "clear 1", "apply 1"}));
  const std::vector<EventData> events = log.take();
  ASSERT_EQ(events.size(), 6u);
  EXPECT_EQ(events[0].kind, "fault_start");
  EXPECT_EQ(events[0].text, "reel_jam W=1 for 100 s [a.ves:1]");
  EXPECT_EQ(events[3].kind, "fault_rejected");
  EXPECT_EQ(events[3].text, "reel_jam W=9 (permanent): tether 9 is refused here [a.ves:4]");
  EXPECT_EQ(events[4].kind, "fault_clear");
  EXPECT_EQ(events[4].time_s, 200.0);
  EXPECT_EQ(events[4].text, "reel_jam W=2 for 20 s, active since t=15 s [a.ves:2]");
  EXPECT_EQ(events[5].text, "reel_jam W=1 for 100 s, active since t=10 s [a.ves:1]");
}

TEST(FaultSchedule, ActiveFaultsSurviveACheckpoint) {
  const auto dir = test::temp_dir("fault_schedule");
  RecordingEngine engine;
  EventLog log;
  FaultSchedule s;
  s.start(fault_of("reel_degraded 1 0.5 0.25 for 100"), 10.0, "a.ves:1", engine, log);
  s.start(fault_of("reel_stuck 4 -0.01"), 12.0, "b.ves:7", engine, log);
  const std::string path = (dir / "cp.nc").string();
  {
    io::StateFileWriter w(path);
    s.save_checkpoint(w);
    w.commit();
  }
  io::StateFileReader r(path);
  FaultSchedule back;
  back.restore_checkpoint(r);
  ASSERT_EQ(back.active().size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const ActiveFault& a = s.active()[k];
    const ActiveFault& b = back.active()[k];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.fault.kind, a.fault.kind);
    EXPECT_EQ(b.fault.target, a.fault.target);
    EXPECT_EQ(b.fault.magnitude, a.fault.magnitude);
    EXPECT_EQ(b.fault.duration_s, a.fault.duration_s);
    EXPECT_EQ(b.start_s, a.start_s);
    EXPECT_EQ(b.clear_s, a.clear_s);
    EXPECT_EQ(b.source, a.source);
    EXPECT_EQ(b.memo, a.memo);
  }
  // The next fault gets the next id, as in the uninterrupted run.
  back.start(fault_of("reel_jam 0"), 20.0, "a.ves:3", engine, log);
  EXPECT_EQ(back.active().back().id, 3u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ves::app
