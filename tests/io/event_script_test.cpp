// Tests of the event script format (sim_node/io/event_script.hpp, docs/event_scripts.md) and the
// key bindings table (sim_node/io/key_bindings.hpp).
#include "io/event_script.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/key_bindings.hpp"

namespace ves::io {
namespace {

namespace fs = std::filesystem;

// The message of the EventScriptError that parsing `text` throws ("" when it parses).
std::string parse_error(const std::string& text, const EventParseOptions& options = {}) {
  try {
    parse_event_script_string(text, "test.ves", options);
  } catch (const EventScriptError& e) {
    return e.what();
  }
  return "";
}

// A scratch directory of its own for this test binary.
fs::path scratch_dir() {
  const fs::path dir = fs::temp_directory_path() /
                       ("ves_event_script_test_" +
                        std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  return dir;
}

void write_file(const fs::path& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

// ---- the example of the brief, every event kind -------------------------------------------------

const char* const kAllKinds = R"(# every kind of event
t=600      cut_tether 0            # fault: tether 0 severed at its root
t=1200     key d                   # a key press, as from the viewer
t=1800     request damping on
t=1800     request turning +1
t=2400     request inclined_thrust on
t=3000     message "switching to full thrust"
t=3600     reel_speed 3 0.05 10
t=3600     change_length 3 100 600
t=3610     aux_reel_speed 2 -0.01 0
t=3620     extra_reel_speed 1 0.02 5
t=3630     change_extra_length 4 -50 300
t=4000     gun 0.01 20000
t=4000     resistance 2 1e6
t=5000     thrust_scalar 1 0.001
t=5000     thrust_vector 5 1e-3 -2e-3 0
t=5000     additional_force 1e-7
t=6000     stop
)";

TEST(EventScript, ParsesEveryKindWithItsArguments) {
  const EventScript s = parse_event_script_string(kAllKinds, "all.ves");
  ASSERT_EQ(s.size(), 17u);
  const std::vector<Event>& e = s.events();

  EXPECT_EQ(e[0].kind, EventKind::kCutTether);
  EXPECT_EQ(e[0].time_s, 600.0);
  EXPECT_EQ(e[0].tether, 0);
  EXPECT_EQ(e[0].where(), "all.ves:2");

  EXPECT_EQ(e[1].kind, EventKind::kKey);
  EXPECT_EQ(e[1].text, "d");
  EXPECT_EQ(e[1].tether, -1);

  EXPECT_EQ(e[2].kind, EventKind::kRequestDamping);
  EXPECT_TRUE(e[2].on());
  EXPECT_EQ(e[3].kind, EventKind::kRequestTurning);
  EXPECT_EQ(e[3].turning_mode(), 1);
  EXPECT_EQ(e[4].kind, EventKind::kRequestInclinedThrust);
  EXPECT_TRUE(e[4].on());

  EXPECT_EQ(e[5].kind, EventKind::kMessage);
  EXPECT_EQ(e[5].text, "switching to full thrust");

  EXPECT_EQ(e[6].kind, EventKind::kReelSpeed);
  EXPECT_EQ(e[6].tether, 3);
  EXPECT_EQ(e[6].value[0], 0.05);
  EXPECT_EQ(e[6].value[1], 10.0);
  EXPECT_EQ(e[7].kind, EventKind::kChangeLength);
  EXPECT_EQ(e[7].value[0], 100.0);
  EXPECT_EQ(e[7].value[1], 600.0);
  EXPECT_EQ(e[8].kind, EventKind::kAuxReelSpeed);
  EXPECT_EQ(e[8].value[0], -0.01);
  EXPECT_EQ(e[9].kind, EventKind::kExtraReelSpeed);
  EXPECT_EQ(e[10].kind, EventKind::kChangeExtraLength);
  EXPECT_EQ(e[10].value[0], -50.0);

  EXPECT_EQ(e[11].kind, EventKind::kGun);
  EXPECT_EQ(e[11].tether, -1);
  EXPECT_EQ(e[11].value[0], 0.01);
  EXPECT_EQ(e[11].value[1], 20000.0);
  EXPECT_EQ(e[12].kind, EventKind::kResistance);
  EXPECT_EQ(e[12].tether, 2);
  EXPECT_EQ(e[12].value[0], 1e6);
  EXPECT_EQ(e[13].kind, EventKind::kThrustScalar);
  EXPECT_EQ(e[13].value[0], 0.001);
  EXPECT_EQ(e[14].kind, EventKind::kThrustVector);
  EXPECT_EQ(e[14].tether, 5);
  EXPECT_EQ(e[14].value[1], -2e-3);
  EXPECT_EQ(e[15].kind, EventKind::kAdditionalForce);
  EXPECT_EQ(e[15].value[0], 1e-7);
  EXPECT_EQ(e[16].kind, EventKind::kStop);
  EXPECT_EQ(e[16].time_s, 6000.0);
  EXPECT_EQ(e[16].line, 18);
}

// command_text() is canonical: parsing "t=T " + command_text() gives the same event back.
TEST(EventScript, CommandTextRoundTrips) {
  const EventScript s = parse_event_script_string(
      std::string(kAllKinds) +
          "t=7000 key \"#\"\nt=7000 key space\nt=7000 key \"\\\"\"\n"
          "t=7000 message \"a \\\"quoted\\\" \\\\ word\"\nt=7000 request turning -2\n"
          "t=7000 request damping off\nt=7000 reel_speed 1 0.1 0.30000000000000004\n",
      "all.ves");
  ASSERT_EQ(s.size(), 24u);
  std::string again;
  for (const Event& e : s.events())
    again += "t=" + std::to_string(e.time_s) + " " + e.command_text() + "\n";
  const EventScript t = parse_event_script_string(again, "again.ves");
  ASSERT_EQ(t.size(), s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    SCOPED_TRACE(s.events()[k].command_text());
    EXPECT_EQ(t.events()[k].kind, s.events()[k].kind);
    EXPECT_EQ(t.events()[k].tether, s.events()[k].tether);
    EXPECT_EQ(t.events()[k].value, s.events()[k].value);  // bitwise: shortest round-trip text
    EXPECT_EQ(t.events()[k].text, s.events()[k].text);
  }
  EXPECT_EQ(t.fingerprint(), s.fingerprint());
  EXPECT_EQ(s.events()[17].text, "#");
  EXPECT_EQ(s.events()[18].text, " ");
  EXPECT_EQ(s.events()[19].text, "\"");
  EXPECT_EQ(s.events()[20].text, "a \"quoted\" \\ word");
  EXPECT_EQ(s.events()[21].command_text(), "request turning -2");
  EXPECT_EQ(s.events()[3].command_text(), "request turning +1");
  EXPECT_EQ(s.events()[0].describe(), "t=600 s cut_tether 0 (all.ves:2)");
}

// ---- times --------------------------------------------------------------------------------------

TEST(EventScript, RelativeAndClockTimes) {
  const EventScript s = parse_event_script_string(
      "t=+30 key a\n"         // relative to 0 on the first line
      "t=+60 key b\n"         // 90
      "t=1:00:00 key c\n"     // 3600
      "t=+0:01:30.5 key d\n"  // 3690.5
      "t=+0 key e\n"          // same time, later in the file
      "t=3.6e3 key f\n"       // scientific notation, 3600 (sorted before 3690.5)
      "t=25:00:00 key g\n",   // hours above 24 are fine
      "times.ves");
  std::vector<double> times;
  std::string keys;
  for (const Event& e : s.events()) {
    times.push_back(e.time_s);
    keys += e.text;
  }
  EXPECT_EQ(times, (std::vector<double>{30, 90, 3600, 3600, 3690.5, 3690.5, 90000}));
  EXPECT_EQ(keys, "abcfdeg");  // stable: c before f (file order at equal times)
}

TEST(EventScript, SortsStablyByTime) {
  const EventScript s = parse_event_script_string(
      "t=50 key a\nt=10 key b\nt=50 key c\nt=10 key d\nt=0 key e\nt=50 key f\n", "order.ves");
  std::string keys;
  std::vector<int> lines;
  for (const Event& e : s.events()) {
    keys += e.text;
    lines.push_back(e.line);
  }
  EXPECT_EQ(keys, "ebdacf");
  EXPECT_EQ(lines, (std::vector<int>{5, 2, 4, 1, 3, 6}));  // each event keeps its own line
}

TEST(EventScript, UnorderedTimesAreAnErrorWhenDisallowed) {
  EventParseOptions strict;
  strict.allow_unordered_times = false;
  EXPECT_EQ(parse_error("t=10 key a\nt=10 key b\nt=+5 key c\nt=20 key d\n", strict), "");
  EXPECT_EQ(parse_error("t=100 key a\n\nt=99.5 key b\n", strict),
            "test.ves:3: time 99.5 s is before the previous event's time 100 s (line 1); times "
            "must not decrease in this script");
  EXPECT_EQ(parse_error("t=100 key a\nt=99.5 key b\n"), "");  // allowed by default
}

TEST(EventScript, BadTimes) {
  EXPECT_EQ(parse_error("600 key d\n"),
            "test.ves:1: a line must start with a time such as t=600, t=+60 or t=1:30:00; got "
            "'600'");
  EXPECT_EQ(parse_error("t= key d\n"), "test.ves:1: no time after 't='");
  EXPECT_EQ(parse_error("t=-5 key d\n"), "test.ves:1: time 't=-5' is negative");
  EXPECT_EQ(parse_error("t=+-5 key d\n"), "test.ves:1: 't=+-5' is not a time");
  EXPECT_EQ(parse_error("t=abc key d\n"), "test.ves:1: 't=abc' is not a time");
  EXPECT_EQ(parse_error("t=nan key d\n"), "test.ves:1: time 't=nan' is not finite");
  EXPECT_EQ(parse_error("t=inf key d\n"), "test.ves:1: time 't=inf' is not finite");
  EXPECT_EQ(parse_error("t=1e999 key d\n"), "test.ves:1: 't=1e999' is not a time");
  EXPECT_EQ(parse_error("t=10:00 key d\n"),
            "test.ves:1: 't=10:00' is not a time: use seconds or H:MM:SS");
  EXPECT_EQ(parse_error("t=1:5:00 key d\n"),
            "test.ves:1: 't=1:5:00' is not a time: use seconds or H:MM:SS");
  EXPECT_EQ(parse_error("t=1:60:00 key d\n"),
            "test.ves:1: 't=1:60:00': minutes and seconds must be below 60");
  EXPECT_EQ(parse_error("t=1:00:60 key d\n"),
            "test.ves:1: 't=1:00:60': minutes and seconds must be below 60");
  EXPECT_EQ(parse_error("t=1:00:-1 key d\n"),
            "test.ves:1: 't=1:00:-1' is not a time: use seconds or H:MM:SS");
}

// ---- lexical details ----------------------------------------------------------------------------

TEST(EventScript, CommentsBlankLinesCrLfTabsAndBom) {
  const EventScript s = parse_event_script_string(
      "\xEF\xBB\xBF# header\r\n\r\n   \t\r\n\tt=1\tkey\td # tab separated\r\nt=2 key x#no space\r\n"
      "t=3 message \"a # is text inside quotes\"# comment\r\nt=4 stop",  // no final newline
      "crlf.ves");
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.events()[0].text, "d");
  EXPECT_EQ(s.events()[0].line, 4);
  EXPECT_EQ(s.events()[1].text, "x");
  EXPECT_EQ(s.events()[2].text, "a # is text inside quotes");
  EXPECT_EQ(s.events()[3].kind, EventKind::kStop);
  EXPECT_EQ(s.events()[3].line, 7);
  EXPECT_TRUE(parse_event_script_string("", "empty.ves").empty());
  EXPECT_TRUE(parse_event_script_string("# only comments\n\n# here\n", "c.ves").empty());
}

TEST(EventScript, MalformedStrings) {
  EXPECT_EQ(parse_error("t=1 message \"no end\n"),
            "test.ves:1: unterminated string (a '\"' is missing)");
  EXPECT_EQ(parse_error("t=1 message \"trailing backslash\\"),
            "test.ves:1: unterminated string (a '\"' is missing)");
  EXPECT_EQ(parse_error("t=1 message \"a\"b\n"), "test.ves:1: no space after the closing '\"'");
  EXPECT_EQ(parse_error("t=1 message ab\"c\"\n"),
            "test.ves:1: '\"' inside the word 'ab...' (quote the whole word)");
}

// ---- names
// ---------------------------------------------------------------------------------------

TEST(EventScript, UnknownNamesSuggestTheNearest) {
  const std::string e1 = parse_error("t=1 cut_teter 0\n");
  EXPECT_NE(e1.find("test.ves:1: unknown event 'cut_teter'; did you mean 'cut_tether'?"),
            std::string::npos)
      << e1;
  EXPECT_NE(e1.find("(events: key, cut_tether, request, message, reel_speed"), std::string::npos)
      << e1;
  const std::string e2 = parse_error("t=1 reelspeed 0 1 1\n");
  EXPECT_NE(e2.find("did you mean 'reel_speed'?"), std::string::npos) << e2;
  const std::string e3 = parse_error("t=1 request dampnig on\n");
  EXPECT_NE(e3.find("test.ves:1: unknown request 'dampnig'; did you mean 'damping'? (requests: "
                    "damping, turning, inclined_thrust)"),
            std::string::npos)
      << e3;
  EXPECT_EQ(parse_error("t=1 request\n"),
            "test.ves:1: request needs a name: damping, turning, inclined_thrust");
  EXPECT_EQ(parse_error("t=1\n"), "test.ves:1: an event name must follow the time");
  // C API names point to their event.
  EXPECT_EQ(parse_error("t=1 set_reel_speed 0 0.1 5\n"),
            "test.ves:1: unknown event 'set_reel_speed'; the event for set_reel_speed() is "
            "'reel_speed'");
  EXPECT_EQ(parse_error("t=1 tether0_cut\n"),
            "test.ves:1: unknown event 'tether0_cut'; the event for tether0_cut() is "
            "'cut_tether'");
  EXPECT_EQ(parse_error("t=1 KEY d\n").find("did you mean 'key'?") != std::string::npos, true);
}

TEST(EventScript, EventNamesAreUniqueAndListed) {
  std::set<std::string> names;
  const EventKind kinds[] = {EventKind::kKey,
                             EventKind::kCutTether,
                             EventKind::kRequestDamping,
                             EventKind::kRequestTurning,
                             EventKind::kRequestInclinedThrust,
                             EventKind::kMessage,
                             EventKind::kReelSpeed,
                             EventKind::kAuxReelSpeed,
                             EventKind::kExtraReelSpeed,
                             EventKind::kChangeLength,
                             EventKind::kChangeExtraLength,
                             EventKind::kGun,
                             EventKind::kResistance,
                             EventKind::kThrustScalar,
                             EventKind::kThrustVector,
                             EventKind::kAdditionalForce,
                             EventKind::kFault,
                             EventKind::kStop};
  for (EventKind k : kinds) EXPECT_TRUE(names.insert(event_name(k)).second) << event_name(k);
  EXPECT_EQ(names.size(), 18u);
  EXPECT_STREQ(event_name(EventKind::kRequestInclinedThrust), "request inclined_thrust");
}

// ---- arguments ----------------------------------------------------------------------------------

TEST(EventScript, WrongArgumentCounts) {
  EXPECT_EQ(parse_error("t=1 reel_speed 3 0.05\n"),
            "test.ves:1: reel_speed takes 3 arguments (W SPEED[m/s] TRANSITION_TIME[s]), got 2");
  EXPECT_EQ(parse_error("t=1 cut_tether\n"), "test.ves:1: cut_tether takes 1 argument (W), got 0");
  EXPECT_EQ(parse_error("t=1 stop now\n"), "test.ves:1: stop takes 0 arguments, got 1");
  EXPECT_EQ(parse_error("t=1 gun 0.01\n"),
            "test.ves:1: gun takes 2 arguments (CURRENT[A] VOLTAGE[V]), got 1");
  EXPECT_EQ(parse_error("t=1 message hello world\n"),
            "test.ves:1: message takes 1 argument (\"TEXT\"), got 2 (put the text in double "
            "quotes)");
  EXPECT_EQ(parse_error("t=1 request turning\n"),
            "test.ves:1: request turning takes 1 argument (-2|-1|0|+1|+2), got 0");
  EXPECT_EQ(parse_error("t=1 thrust_vector 0 1 2\n"),
            "test.ves:1: thrust_vector takes 4 arguments (W FX[N] FY[N] FZ[N]), got 3");
}

TEST(EventScript, BadNumbers) {
  EXPECT_EQ(parse_error("t=1 reel_speed 3 fast 10\n"),
            "test.ves:1: reel_speed SPEED[m/s]: 'fast' is not a number");
  EXPECT_EQ(parse_error("t=1 reel_speed 3 0.05 nan\n"),
            "test.ves:1: reel_speed TRANSITION_TIME[s]: 'nan' is not finite");
  EXPECT_EQ(parse_error("t=1 gun inf 2e4\n"), "test.ves:1: gun CURRENT[A]: 'inf' is not finite");
  EXPECT_EQ(parse_error("t=1 gun -nan 2e4\n"), "test.ves:1: gun CURRENT[A]: '-nan' is not finite");
  EXPECT_EQ(parse_error("t=1 additional_force 1e-7x\n"),
            "test.ves:1: additional_force DFDS[N/m]: '1e-7x' is not a number");
  EXPECT_EQ(parse_error("t=1 resistance 2 1,5e6\n"),
            "test.ves:1: resistance R[Ohm]: '1,5e6' is not a number");
  // Out-of-range hardware values are allowed: the sim clamps them (and reports the status).
  EXPECT_EQ(parse_error("t=1 gun -5 1e9\nt=2 reel_speed 0 +7 -1\n"), "");
}

TEST(EventScript, BadTetherIndices) {
  EXPECT_EQ(parse_error("t=1 cut_tether -1\n"),
            "test.ves:1: tether index -1 is negative (tethers are numbered from 0)");
  EXPECT_EQ(parse_error("t=1 resistance 1.5 1e6\n"),
            "test.ves:1: tether index '1.5' is not a whole number");
  EXPECT_EQ(parse_error("t=1 resistance one 1e6\n"),
            "test.ves:1: tether index 'one' is not a number");
  EXPECT_EQ(parse_error("t=1 cut_tether nan\n"),
            "test.ves:1: tether index 'nan' is not a whole number");
  EXPECT_EQ(parse_error("t=1 cut_tether 99999999999\n"),
            "test.ves:1: tether index 99999999999 is too large");
  EXPECT_EQ(parse_error("t=1 cut_tether +2\n"), "");
}

TEST(EventScript, CheckTetherIndicesAgainstTheRig) {
  const EventScript s = parse_event_script_string(
      "t=1 cut_tether 3\nt=2 gun 0.01 1e4\nt=5 resistance 69 1e6\n", "rig.ves");
  EXPECT_NO_THROW(s.check_tether_indices(70));
  try {
    s.check_tether_indices(4);
    ADD_FAILURE() << "tether 69 of a 4-tether rig was accepted";
  } catch (const EventScriptError& e) {
    EXPECT_STREQ(e.what(),
                 "rig.ves:3: resistance: tether 69 does not exist (the rig has 4 tethers, "
                 "numbered 0..3)");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.file(), "rig.ves");
  }
  EXPECT_THROW(s.check_tether_indices(3), EventScriptError);  // tether 3 of 0..2
  EXPECT_THROW(s.check_tether_indices(-1), std::invalid_argument);
}

TEST(EventScript, RequestsAndKeysArguments) {
  EXPECT_EQ(parse_error("t=1 request damping yes\n"),
            "test.ves:1: request damping takes on or off, got 'yes'");
  const std::string turning = parse_error("t=1 request turning 3\n");
  EXPECT_EQ(turning.rfind("test.ves:1: request turning takes -2, -1, 0, +1 or +2", 0), 0u)
      << turning;
  EXPECT_NE(parse_error("t=1 request turning 1.0\n"), "");
  EXPECT_EQ(parse_error("t=1 request turning 2\nt=1 request turning -0\n"), "");
  const Event minus_zero = parse_event_script_string("t=1 request turning -0\n").events()[0];
  EXPECT_EQ(minus_zero.turning_mode(), 0);
  EXPECT_FALSE(std::signbit(minus_zero.value[0]));  // so the fingerprint equals that of "0"
  EXPECT_EQ(parse_error("t=1 key dd\n").rfind("test.ves:1: key takes one printable character", 0),
            0u);
  EXPECT_EQ(parse_error("t=1 key Left\n"),
            "test.ves:1: key 'Left' is a viewer-only special key; scripts send one printable "
            "character");
  EXPECT_NE(parse_error("t=1 key \"\"\n"), "");
  EXPECT_NE(parse_error("t=1 key \"\t\"\n"), "");  // a tab is not a printable key
  EXPECT_EQ(parse_error("t=1 key \"space\"\n").rfind("test.ves:1: key takes one", 0), 0u);
  // Any printable character is a key (a Lua vesKeypressHandler may use keys with no default).
  EXPECT_EQ(parse_error("t=1 key z\nt=2 key ~\nt=3 key 7\n"), "");
}

TEST(EventScript, MessageLength) {
  const std::string longest(kMaxEventMessageBytes, 'm');
  EXPECT_EQ(parse_error("t=1 message \"" + longest + "\"\n"), "");
  EXPECT_EQ(parse_error("t=1 message \"" + longest + "m\"\n"),
            "test.ves:1: message is 256 bytes long; at most 255 are shown");
  EXPECT_EQ(parse_error("t=1 message \"\"\n"), "");  // an empty message clears the screen text
  EXPECT_EQ(parse_event_script_string("t=1 message one_word\n").events()[0].text, "one_word");
}

TEST(EventScript, ReportsEveryBadLine) {
  try {
    parse_event_script_string("t=1 key d\nt=2 cut_tether -1\nt=3 key a\nt=x stop\nt=4 gun 1\n",
                              "multi.ves");
    ADD_FAILURE() << "no error";
  } catch (const EventScriptError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), "multi.ves");
    EXPECT_STREQ(e.what(),
                 "multi.ves:2: tether index -1 is negative (tethers are numbered from 0)\n"
                 "multi.ves:4: 't=x' is not a time\n"
                 "multi.ves:5: gun takes 2 arguments (CURRENT[A] VOLTAGE[V]), got 1");
  }
  std::string many;
  for (int k = 0; k < 25; ++k) many += "t=1 nonsense\n";
  const std::string e = parse_error(many);
  EXPECT_NE(e.find("test.ves:20: unknown event"), std::string::npos);
  EXPECT_EQ(e.find("test.ves:21: unknown event"), std::string::npos);
  EXPECT_NE(e.find("test.ves: ... and 5 more bad lines"), std::string::npos) << e;
}

// ---- the cursor -------------------------------------------------------------------------------

TEST(EventScript, PopDueDeliversEachEventOnceInOrder) {
  EventScript s = parse_event_script_string(
      "t=10 key a\nt=20 key b\nt=20 key c\nt=30 key d\nt=0 key z\n", "cursor.ves");
  const auto keys = [](EventScript::Range r) {
    std::string out;
    for (const Event& e : r) out += e.text;
    return out;
  };
  EXPECT_EQ(s.next_time_s(), 0.0);
  EXPECT_EQ(keys(s.pop_due(0.0)), "z");  // time <= t, inclusive
  EXPECT_EQ(keys(s.pop_due(0.0)), "");   // not twice
  EXPECT_EQ(keys(s.pop_due(19.999999)), "a");
  EXPECT_EQ(s.next_time_s(), 20.0);
  EXPECT_EQ(keys(s.pop_due(5.0)), "");  // going back delivers nothing
  EXPECT_EQ(keys(s.pop_due(20.0)), "bc");
  EXPECT_EQ(s.delivered_count(), 4u);
  EXPECT_TRUE(s.has_pending());
  const EventScript::Range last = s.pop_due(1e300);
  EXPECT_EQ(last.size(), 1u);
  EXPECT_EQ(last.begin()->line, 4);
  EXPECT_FALSE(s.has_pending());
  EXPECT_TRUE(std::isinf(s.next_time_s()));
  EXPECT_TRUE(s.pop_due(1e300).empty());

  // Restore a cursor (dump/restore) and rewind.
  s.set_delivered_count(2);
  EXPECT_EQ(keys(s.pop_due(25)), "bc");
  EXPECT_THROW(s.set_delivered_count(6), std::invalid_argument);
  s.rewind();
  EXPECT_EQ(keys(s.pop_due(std::numeric_limits<double>::infinity())), "zabcd");
  EXPECT_THROW(s.pop_due(std::nan("")), std::invalid_argument);
}

TEST(EventScript, EmptyScriptHasNothingDue) {
  EventScript s;
  EXPECT_TRUE(s.pop_due(1e9).empty());
  EXPECT_FALSE(s.has_pending());
  EXPECT_EQ(s.source_name(), "");
}

TEST(EventScript, FingerprintDependsOnContentNotLocation) {
  const std::string text = "t=1 key d\nt=2 reel_speed 0 0.1 5\n";
  const auto fp = [](const std::string& t, const std::string& name) {
    return parse_event_script_string(t, name).fingerprint();
  };
  EXPECT_EQ(fp(text, "a.ves"), fp("# moved down\n" + text, "b.ves"));
  EXPECT_NE(fp(text, "a.ves"), fp("t=1 key d\nt=2 reel_speed 0 0.1 6\n", "a.ves"));
  EXPECT_NE(fp(text, "a.ves"), fp("t=1 key e\nt=2 reel_speed 0 0.1 5\n", "a.ves"));
  EXPECT_NE(fp(text, "a.ves"), fp("t=1.5 key d\nt=2 reel_speed 0 0.1 5\n", "a.ves"));
  EXPECT_NE(fp(text, "a.ves"), fp("t=1 key d\nt=2 reel_speed 1 0.1 5\n", "a.ves"));
  EXPECT_NE(fp(text, "a.ves"), fp("t=1 key d\n", "a.ves"));
}

// ---- requests -----------------------------------------------------------------------------------

TEST(EventScript, ApplyRequestEvents) {
  const EventScript s = parse_event_script_string(
      "t=1 request damping on\nt=2 request turning -2\nt=3 request inclined_thrust on\n"
      "t=4 cut_tether 5\nt=5 cut_tether 0\nt=6 request damping off\nt=7 key d\n"
      "t=8 reel_speed 0 0.1 1\n",
      "req.ves");
  UserRequestState state;
  std::vector<UserRequestState> after;
  std::vector<bool> applied;
  for (const Event& e : s.events()) {
    applied.push_back(apply_request_event(e, state));
    after.push_back(state);
  }
  EXPECT_EQ(applied, (std::vector<bool>{true, true, true, true, true, true, false, false}));
  EXPECT_TRUE(after[0].damping_mode);
  EXPECT_EQ(after[1].turning_mode, -2);
  EXPECT_TRUE(after[2].inclined_thrust_maximisation);
  EXPECT_FALSE(after[3].tether0_cut);  // tether 5 is not tether 0
  EXPECT_TRUE(after[4].tether0_cut);
  EXPECT_FALSE(after[5].damping_mode);
  EXPECT_EQ(after[7], after[5]);  // keys and commands are not requests here
}

// ---- files ------------------------------------------------------------------------------------

TEST(EventScript, Files) {
  const fs::path dir = scratch_dir();
  const fs::path good = dir / "good.ves";
  write_file(good, "# scenario\nt=600 cut_tether 0\nt=+60 stop\n");
  const EventScript s = parse_event_script(good.string());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.source_name(), good.string());
  EXPECT_EQ(s.events()[1].where(), good.string() + ":3");
  EXPECT_EQ(s.events()[1].time_s, 660.0);

  const fs::path bad = dir / "bad.ves";
  write_file(bad, "t=1 key d\nt=2 gun 1\n");
  try {
    parse_event_script(bad.string());
    ADD_FAILURE() << "no error";
  } catch (const EventScriptError& e) {
    EXPECT_EQ(std::string(e.what()), bad.string() +
                                         ":2: gun takes 2 arguments (CURRENT[A] "
                                         "VOLTAGE[V]), got 1");
  }

  const fs::path missing = dir / "missing.ves";
  EXPECT_THROW(parse_event_script(missing.string()), EventScriptError);
  try {
    load_event_script(missing.string(), /*required=*/true);
    ADD_FAILURE() << "a missing named file was accepted";
  } catch (const EventScriptError& e) {
    EXPECT_EQ(std::string(e.what()),
              missing.string() + ": cannot open the event script: No such file or directory");
    EXPECT_EQ(e.line(), 0);
  }
  // The default file may be absent: no events.
  const EventScript none = load_event_script(missing.string(), /*required=*/false);
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(none.source_name(), "");
  EXPECT_TRUE(load_event_script("", /*required=*/true).empty());  // "" disables scripts
  // ... but a default file that exists is read, and its errors count.
  EXPECT_EQ(load_event_script(good.string(), /*required=*/false).size(), 2u);
  EXPECT_THROW(load_event_script(bad.string(), /*required=*/false), EventScriptError);
  // A directory is not a script.
  try {
    parse_event_script(dir.string());
    ADD_FAILURE() << "a directory was accepted";
  } catch (const EventScriptError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, not an event script");
  }
  EXPECT_STREQ(kDefaultEventFile, "SDF.ves");
  fs::remove_all(dir);
}

// The shipped examples parse, and each is a real scenario (not empty, ends with stop).
TEST(EventScript, DocumentedExamplesParse) {
  const fs::path examples = fs::path(VES_SOURCE_DIR) / "docs" / "examples";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(examples)) {
    if (entry.path().extension() != ".ves") continue;
    SCOPED_TRACE(entry.path().string());
    EventParseOptions strict;
    strict.allow_unordered_times = false;  // the examples are written in time order
    const EventScript s = parse_event_script(entry.path().string(), strict);
    EXPECT_FALSE(s.empty());
    EXPECT_EQ(s.events().back().kind, EventKind::kStop);
    EXPECT_NO_THROW(s.check_tether_indices(70));  // the default rig, Nw = 70
    ++count;
  }
  EXPECT_GE(count, 2);
}

// ---- key bindings -------------------------------------------------------------------------------

TEST(KeyBindings, KeysAreUniqueAndEveryActionIsBound) {
  std::set<std::string> keys;
  std::set<KeyAction> actions;
  for (const KeyBinding& b : key_bindings()) {
    EXPECT_TRUE(keys.insert(std::string(b.key)).second) << "key bound twice: " << b.key;
    EXPECT_FALSE(b.description.empty()) << b.key;
    actions.insert(b.action);
  }
  EXPECT_EQ(actions.size(), static_cast<std::size_t>(KeyAction::kQuitViewer) + 1);
  // The seed: "H" shows the help texts.
  ASSERT_NE(find_key_binding("H"), nullptr);
  EXPECT_EQ(find_key_binding("H")->action, KeyAction::kToggleHelp);
  EXPECT_EQ(find_key_binding("H")->scope, KeyScope::kViewer);
  EXPECT_EQ(find_key_binding("z"), nullptr);
  // Every sim key is one printable character, so a script can send it (`key CHAR`).
  for (const KeyBinding& b : key_bindings()) {
    if (b.scope == KeyScope::kSim) {
      EXPECT_EQ(b.key.size(), 1u) << b.key;
      EXPECT_EQ(parse_error("t=1 key " + std::string(b.key) + "\n"), "") << b.key;
    }
  }
}

TEST(KeyBindings, ApplyKeyChangesTheRequests) {
  UserRequestState s;
  EXPECT_EQ(apply_key("d", s)->action, KeyAction::kToggleDamping);
  EXPECT_TRUE(s.damping_mode);
  apply_key("d", s);
  EXPECT_FALSE(s.damping_mode);  // a toggle
  const std::pair<const char*, int> turning[] = {
      {"x", 1}, {"X", -1}, {"y", 2}, {"Y", -2}, {"0", 0}};
  for (const auto& [key, mode] : turning) {
    ASSERT_NE(apply_key(key, s), nullptr) << key;
    EXPECT_EQ(s.turning_mode, mode) << key;
  }
  apply_key("i", s);
  EXPECT_TRUE(s.inclined_thrust_maximisation);
  EXPECT_FALSE(s.tether0_cut);
  apply_key("C", s);
  EXPECT_TRUE(s.tether0_cut);
  apply_key("C", s);
  EXPECT_TRUE(s.tether0_cut);  // a cut stays cut

  // Viewer keys and unbound keys leave the requests alone.
  const UserRequestState before = s;
  EXPECT_EQ(apply_key("H", s), nullptr);
  EXPECT_EQ(apply_key("Left", s), nullptr);
  EXPECT_EQ(apply_key("z", s), nullptr);
  EXPECT_EQ(apply_key("", s), nullptr);
  EXPECT_EQ(s, before);
}

TEST(KeyBindings, HelpListsEveryBinding) {
  const std::vector<std::string> lines = key_help_lines();
  EXPECT_EQ(lines.size(), key_bindings().size() + 2);  // + one heading per scope
  EXPECT_EQ(lines.front(), "Requests to the flight algorithm:");
  EXPECT_EQ(lines[1], "  d         toggle the potential damping mode request");
  for (const KeyBinding& b : key_bindings()) {
    const std::string expected = "  " + std::string(b.key);
    bool found = false;
    for (const std::string& line : lines) {
      if (line.rfind(expected + " ", 0) == 0 && line.find(b.description) != std::string::npos)
        found = true;
    }
    EXPECT_TRUE(found) << b.key;
  }
}

}  // namespace
}  // namespace ves::io
