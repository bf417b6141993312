// Tests of the fault catalogue (sim_node/io/fault_catalogue.hpp) and of `fault` lines in event
// scripts: arguments checked against the table, errors with FILE:LINE and the nearest kind,
// durations, canonical texts, and docs/faults.md agreeing with the table.
#include "io/fault_catalogue.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "io/event_script.hpp"

namespace ves::io {
namespace {

std::string parse_error(const std::string& text) {
  try {
    parse_event_script_string(text, "faults.ves");
  } catch (const EventScriptError& e) {
    return e.what();
  }
  return "";
}

TEST(FaultCatalogue, NamesAreUniqueAndEveryRowIsComplete) {
  std::set<std::string> names;
  for (const FaultKindSpec& s : fault_catalogue()) {
    SCOPED_TRACE(s.name);
    EXPECT_TRUE(names.insert(s.name).second);
    EXPECT_EQ(&fault_spec(s.kind), &s);
    EXPECT_EQ(find_fault_spec(s.name), &s);
    EXPECT_GE(std::string(s.meaning).size(), 20u);
    EXPECT_GE(std::string(s.flight_sees).size(), 20u);
    EXPECT_LE(s.target_count, kMaxFaultTargets);
    EXPECT_LE(s.magnitude_count, kMaxFaultMagnitudes);
    for (std::size_t k = 0; k < s.magnitude_count; ++k) {
      EXPECT_NE(std::string(s.magnitudes[k].unit), "");
      EXPECT_LE(s.magnitudes[k].min, s.magnitudes[k].max);
    }
  }
  EXPECT_EQ(find_fault_spec("no_such_fault"), nullptr);
}

TEST(FaultCatalogue, PermanentAndTimedFaultsParse) {
  const EventScript s = parse_event_script_string(
      "t=100 fault reel_jam 3\n"
      "t=200 fault reel_jam 1 for 60\n"
      "t=300 fault reel_degraded 2 0.5 0.25 for 1:00:00\n"
      "t=400 fault reel_stuck 0 -0.05 for 2.5\n",
      "faults.ves");
  ASSERT_EQ(s.size(), 4u);
  const Event& jam = s.events()[0];
  EXPECT_EQ(jam.kind, EventKind::kFault);
  EXPECT_EQ(jam.fault.kind, FaultKind::kReelJam);
  EXPECT_EQ(jam.tether, 3);
  EXPECT_EQ(jam.fault.tether(), 3);
  EXPECT_TRUE(jam.fault.permanent());
  EXPECT_EQ(s.events()[1].fault.duration_s, 60.0);
  const Fault& degraded = s.events()[2].fault;
  EXPECT_EQ(degraded.kind, FaultKind::kReelDegraded);
  EXPECT_EQ(degraded.magnitude[0], 0.5);
  EXPECT_EQ(degraded.magnitude[1], 0.25);
  EXPECT_EQ(degraded.duration_s, 3600.0);
  EXPECT_EQ(s.events()[3].fault.magnitude[0], -0.05);
  EXPECT_EQ(s.events()[3].fault.duration_s, 2.5);
  EXPECT_EQ(s.events()[2].command_text(), "fault reel_degraded 2 0.5 0.25 for 3600");
  EXPECT_EQ(degraded.describe(), "reel_degraded W=2 SPEED_FACTOR=0.5 ACC_FACTOR=0.25 for 3600 s");
  EXPECT_EQ(jam.fault.describe(), "reel_jam W=3 (permanent)");
}

TEST(FaultCatalogue, CommandTextRoundTripsAndFingerprintSeesFaults) {
  const std::string text =
      "t=10 fault reel_stuck 4 0.030000000000000002 for 0.1\nt=20 fault reel_slip 1 -1e-4\n";
  const EventScript s = parse_event_script_string(text, "a.ves");
  std::string again;
  for (const Event& e : s.events())
    again += "t=" + std::to_string(e.time_s) + " " + e.command_text() + "\n";
  const EventScript t = parse_event_script_string(again, "b.ves");
  ASSERT_EQ(t.size(), s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(t.events()[k].fault.kind, s.events()[k].fault.kind);
    EXPECT_EQ(t.events()[k].fault.target, s.events()[k].fault.target);
    EXPECT_EQ(t.events()[k].fault.magnitude, s.events()[k].fault.magnitude);
    EXPECT_EQ(t.events()[k].fault.duration_s, s.events()[k].fault.duration_s);
  }
  EXPECT_EQ(t.fingerprint(), s.fingerprint());
  // Another magnitude or duration is another script.
  EXPECT_NE(parse_event_script_string("t=10 fault reel_slip 1 -2e-4\n").fingerprint(),
            parse_event_script_string("t=10 fault reel_slip 1 -1e-4\n").fingerprint());
  EXPECT_NE(parse_event_script_string("t=10 fault reel_jam 1 for 5\n").fingerprint(),
            parse_event_script_string("t=10 fault reel_jam 1 for 6\n").fingerprint());
}

TEST(FaultCatalogue, ErrorsNameTheLineAndTheProblem) {
  // A misspelt kind: the nearest one is suggested.
  EXPECT_NE(parse_error("t=1 key a\nt=5 fault reel_jan 0\n")
                .find("faults.ves:2: unknown fault kind 'reel_jan'; did you mean 'reel_jam'?"),
            std::string::npos);
  EXPECT_NE(parse_error("t=5 fault\n").find("faults.ves:1: fault needs a kind: reel_jam"),
            std::string::npos);
  // Counts, with the usage.
  EXPECT_NE(parse_error("t=5 fault reel_degraded 0 0.5\n")
                .find("faults.ves:1: fault reel_degraded takes 3 arguments (W SPEED_FACTOR[1] "
                      "ACC_FACTOR[1]) and optionally 'for DURATION', got 2"),
            std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_jam\n").find("takes 1 argument (W)"), std::string::npos);
  // Indices, numbers, ranges.
  EXPECT_NE(parse_error("t=5 fault reel_jam -1\n").find("fault reel_jam W -1 is negative"),
            std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_jam 1.5\n").find("W '1.5' is not a whole number"),
            std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_stuck 0 fast\n")
                .find("fault reel_stuck SPEED[m/s]: 'fast' is not a number"),
            std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_stuck 0 inf\n").find("is not finite"), std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_degraded 0 0 0.5\n")
                .find("SPEED_FACTOR[1] = 0 is out of range: must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_degraded 0 0.5 1.5\n").find("must be in (0, 1]"),
            std::string::npos);
  // Durations.
  EXPECT_NE(parse_error("t=5 fault reel_jam 0 for\n").find("'for' needs a duration"),
            std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_jam 0 for 0\n").find("must be > 0"), std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_jam 0 for -3\n").find("faults.ves:1:"), std::string::npos);
  EXPECT_NE(parse_error("t=5 fault reel_jam 0 for 1:75:00\n").find("below 60"), std::string::npos);
  // A cut cannot clear.
  EXPECT_NE(parse_error("t=5 fault tether_cut 0 100 for 60\n")
                .find("faults.ves:1: fault tether_cut cannot clear (the damage is permanent)"),
            std::string::npos);
  EXPECT_EQ(parse_error("t=5 fault tether_cut 0 100\nt=6 fault gun_off for 0:01:00\n"), "");
  // Every bad line is reported.
  const std::string both = parse_error("t=5 fault reel_jam x\nt=6 fault nope 1\n");
  EXPECT_NE(both.find("faults.ves:1:"), std::string::npos);
  EXPECT_NE(both.find("faults.ves:2:"), std::string::npos);
}

TEST(FaultCatalogue, TetherIndicesAreCheckedAgainstTheRig) {
  const EventScript s = parse_event_script_string("t=5 fault reel_jam 7\n", "rig.ves");
  EXPECT_NO_THROW(s.check_tether_indices(8));
  try {
    s.check_tether_indices(4);
    FAIL() << "tether 7 of 4 accepted";
  } catch (const EventScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("rig.ves:1: fault: tether 7 does not exist"),
              std::string::npos)
        << e.what();
  }
}

// docs/faults.md has one section per kind, "### NAME", with the usage line, the meaning and
// what the flight algorithm sees exactly as the table says; and no section for a kind the table
// does not have.
TEST(FaultCatalogue, DocsAgreeWithTheTable) {
  std::ifstream in(std::string(VES_SOURCE_DIR) + "/docs/faults.md");
  ASSERT_TRUE(in.good()) << "docs/faults.md missing";
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string doc = buffer.str();
  std::set<std::string> documented;
  for (std::size_t at = doc.find("\n### "); at != std::string::npos;
       at = doc.find("\n### ", at + 1)) {
    const std::size_t end = doc.find('\n', at + 5);
    documented.insert(doc.substr(at + 5, end - at - 5));
  }
  for (const FaultKindSpec& s : fault_catalogue()) {
    SCOPED_TRACE(s.name);
    const std::string usage = fault_usage(s);
    const std::string expected = std::string("### ") + s.name + "\n\n`fault " + s.name +
                                 (usage.empty() ? "" : " " + usage) + " [for DURATION]`\n\n" +
                                 "Meaning: " + s.meaning +
                                 ".\n\nFlight algorithm sees: " + s.flight_sees + ".\n";
    const std::size_t section = doc.find(std::string("\n### ") + s.name + "\n");
    if (section == std::string::npos) {
      ADD_FAILURE() << "no section; it starts with\n" << expected;
      continue;
    }
    const std::size_t next = doc.find("\n### ", section + 1);
    const std::string body =
        doc.substr(section, next == std::string::npos ? std::string::npos : next - section);
    EXPECT_NE(body.find("`fault " + std::string(s.name) + (usage.empty() ? "" : " " + usage) +
                        " [for DURATION]`"),
              std::string::npos)
        << "usage line; the section starts with\n"
        << expected;
    EXPECT_NE(body.find(std::string("Meaning: ") + s.meaning), std::string::npos)
        << "meaning; the section starts with\n"
        << expected;
    EXPECT_NE(body.find(std::string("Flight algorithm sees: ") + s.flight_sees), std::string::npos)
        << "flight view; the section starts with\n"
        << expected;
    documented.erase(s.name);
  }
  EXPECT_TRUE(documented.empty()) << "docs/faults.md documents a kind the table lacks: "
                                  << *documented.begin();
}

}  // namespace
}  // namespace ves::io
