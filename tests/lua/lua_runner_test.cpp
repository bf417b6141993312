// The model runner as a separate process (ves_lua_run, the same code as sim_node --model):
// dump in one process and restore in another gives bitwise the same state; bad dump files give
// clear errors; SIGTERM ends cleanly (script files flushed); script errors and blow-ups give a
// message and a non-zero status; the built-in output writes the chosen bodies.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "engine_state_file.hpp"
#include "io/state_file.hpp"
#include "lua/lua_test_util.hpp"

namespace ves::lua {
namespace {

namespace fs = std::filesystem;

class LuaRunner : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("ves_lua_runner_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(path(name));
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Runs ves_lua_run in `dir`; returns the exit status, stderr+stdout in *out.
  int run(const std::string& args, std::string* out = nullptr) const {
    const std::string cmd =
        "cd '" + dir.string() + "' && '" VES_LUA_RUN "' " + args + " > run.log 2>&1";
    const int status = std::system(cmd.c_str());
    if (out) *out = read("run.log");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path dir;
};

// A model with a rigid body, hysteresis (Maxwell states), gravity, external forces changed by
// the periodic task, and a dump at t = 20 s from inside the task.
const char* kModel = R"(
vesSetParams({dt=0.5, planetGM=1e3, gxx=1e-6})
hub = vesCreateBody("box", {mass=2, boxsize={1,2,3}, rCM={100,0,0}, omega={0.01,0.2,0.03}})
tip = vesCreateBody("pointmass", {mass=0.5, rCM={105,0,0}, v={0,3,0.1}})
f = vesDefineInteractionForce(hub, tip, {0.5,0,0}, {0,0,0},
                              {springconst=0.2, r0=4, rel_lossmodulus=0.05, dampconst=0.01})
function vesPeriodicTask(t)
  local d = vesGetBodyData(tip)
  vesSetExternalForce(tip, {-1e-3*d.vx, 1e-3*math.sin(t), 0})
  if t == 20 and DUMP then vesDumpState(DUMP) end
end
)";

std::vector<double> all_doubles(const std::string& file) {
  io::StateFileReader r(file);
  std::vector<double> v;
  for (const char* name : {"time", "delta_v", "body.state", "body.external_force",
                           "force.internal_state", "integrator.k1", "integrator.real"}) {
    const std::vector<double> a = r.get_doubles(name);
    v.insert(v.end(), a.begin(), a.end());
  }
  return v;
}

TEST_F(LuaRunner, DumpThenRestoreInANewProcessIsBitwiseIdentical) {
  write("model.lua", std::string("DUMP = 'mid.nc'\n") + kModel);
  write("model2.lua", std::string("DUMP = nil\n") + kModel);
  std::string out;
  ASSERT_EQ(run("--model model.lua --tmax 40 --dump end1.nc --quiet", &out), 0) << out;
  ASSERT_TRUE(fs::exists(path("mid.nc")));
  ASSERT_EQ(run("--model model2.lua --restore mid.nc --tmax 40 --dump end2.nc --quiet", &out), 0)
      << out;
  const std::vector<double> a = all_doubles(path("end1.nc"));
  const std::vector<double> b = all_doubles(path("end2.nc"));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 30u);
  EXPECT_EQ(a[0], 40.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0) << i << ": " << a[i] << " " << b[i];
  // And the mid dump really is the state at 20 s, not the end state.
  EXPECT_EQ(all_doubles(path("mid.nc"))[0], 20.0);
}

TEST_F(LuaRunner, RestoreInTheSameProcessThroughLua) {
  write("model.lua", std::string("DUMP = 'mid.nc'\n") + kModel);
  ASSERT_EQ(run("--model model.lua --tmax 20.5 --quiet"), 0);
  std::ostringstream log;
  ModelRunner r(log);
  r.load_string(std::string("DUMP = nil\n") + kModel, "model.lua");
  r.load_string("vesRestoreState('" + path("mid.nc") + "')", "restore.lua");
  EXPECT_EQ(r.engine().time(), 20.0);
  EXPECT_EQ(test::eval_number(r, "vesGetBodyData(tip).mass"), 0.5);
}

TEST_F(LuaRunner, BadDumpFilesGiveClearLuaErrors) {
  write("model.lua", std::string("DUMP = 'mid.nc'\n") + kModel);
  ASSERT_EQ(run("--model model.lua --tmax 21 --quiet"), 0);
  std::ostringstream log;
  ModelRunner other(log);
  other.load_string("a = vesCreateBody('pointmass', {mass=1})", "other.lua");
  std::string e = test::error_of(other, "vesRestoreState('" + path("mid.nc") + "')");
  EXPECT_NE(e.find("vesRestoreState"), std::string::npos) << e;
  EXPECT_NE(e.find("1 bodies"), std::string::npos) << e;  // signature of this model vs the file
  EXPECT_NE(e.find("2 bodies"), std::string::npos) << e;
  e = test::error_of(other, "vesRestoreState('" + path("missing.nc") + "')");
  EXPECT_NE(e.find("vesRestoreState"), std::string::npos) << e;
  EXPECT_NE(e.find("missing.nc"), std::string::npos) << e;
  // Truncated copy.
  const std::string data = read("mid.nc");
  std::ofstream(path("cut.nc"), std::ios::binary).write(data.data(), data.size() / 2);
  e = test::error_of(other, "vesRestoreState('" + path("cut.nc") + "')");
  EXPECT_NE(e.find("vesRestoreState"), std::string::npos) << e;
  EXPECT_NE(e.find("cut.nc"), std::string::npos) << e;
  EXPECT_EQ(other.engine().model().body_count(), 1u);  // unchanged
}

TEST_F(LuaRunner, SigtermEndsCleanlyAndFlushesTheScriptsFiles) {
  write("forever.lua", R"(
    a = vesCreateBody("pointmass", {mass=1})
    vesSetParams({dt=0.01})
    fp = io.open("out.txt", "w")
    n = 0
    function vesPeriodicTask(t) n = n + 1; fp:write(string.format("line %d\n", n)) end
  )");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(99);
    ::execl(VES_LUA_RUN, VES_LUA_RUN, "forever.lua", "--quiet", static_cast<char*>(nullptr));
    ::_exit(98);
  }
  // Wait until the script has written more than one stdio buffer, then stop it.
  for (int i = 0;
       i < 200 && (!fs::exists(path("out.txt")) || fs::file_size(path("out.txt")) < 9000); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const std::string text = read("out.txt");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');  // the last line is complete: the file was closed, not cut
  const std::size_t last = text.rfind("line ", text.size() - 2);
  const long n = std::strtol(text.c_str() + last + 5, nullptr, 10);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), n);  // every line up to the last
}

TEST_F(LuaRunner, ScriptErrorGivesFileLineTracebackAndNonZeroStatus) {
  write("bad.lua",
        "a = vesCreateBody('pointmass', {mass=1})\nfunction vesPeriodicTask(t)\n"
        "  if t >= 1 then vesGetBodyData(42) end\nend\n");
  std::string out;
  EXPECT_EQ(run("bad.lua --tmax 5", &out), 1);
  EXPECT_NE(out.find("bad.lua:3:"), std::string::npos) << out;
  EXPECT_NE(out.find("bad argument #1 to 'vesGetBodyData'"), std::string::npos) << out;
  EXPECT_NE(out.find("stack traceback"), std::string::npos) << out;
  write("syntax.lua", "x = = 1\n");
  EXPECT_EQ(run("syntax.lua", &out), 1);
  EXPECT_NE(out.find("syntax.lua:1:"), std::string::npos) << out;
  EXPECT_EQ(run("syntax.lua --tmax abc", &out), 2);
  EXPECT_NE(out.find("--tmax"), std::string::npos) << out;
}

TEST_F(LuaRunner, BlowUpNamesTimeAndBodyAndDumpsTheLastGoodState) {
  // A body falling radially from rest onto a point planet: it reaches r = 0 at
  // t = pi/2 sqrt(r^3 / (2 GM)) = 1.1107 s.
  write("fall.lua",
        "vesSetParams({dt=0.1, planetGM=1})\n"
        "b = vesCreateBody('pointmass', {mass=1, rCM={1,0,0}})\n");
  std::string out;
  EXPECT_EQ(run("fall.lua --tmax 3 --blowup-dump last.nc", &out), 3) << out;
  EXPECT_NE(out.find("blew up"), std::string::npos) << out;
  EXPECT_NE(out.find("body"), std::string::npos) << out;
  ASSERT_TRUE(fs::exists(path("last.nc"))) << out;
  const double t = all_doubles(path("last.nc"))[0];
  EXPECT_GE(t, 1.0);
  EXPECT_LE(t, 1.1 + 1e-9);
}

TEST_F(LuaRunner, BuiltInOutputOfChosenBodiesAtAnInterval) {
  write("free.lua",
        "vesSetParams({dt=0.5})\n"
        "a = vesCreateBody('pointmass', {mass=1, v={2,0,0}})\n"
        "b = vesCreateBody('box', {mass=1, boxsize={1,1,1}})\n");
  std::string out;
  ASSERT_EQ(
      run("free.lua --tmax 10 --output track.csv --output-bodies a --output-interval 2", &out), 0)
      << out;
  const std::string csv = read("track.csv");
  std::istringstream lines(csv);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_NE(header.find("a_r"), std::string::npos) << header;
  EXPECT_EQ(header.find("body2"), std::string::npos) << header;  // only the chosen body
  int n = 0;
  while (std::getline(lines, line)) {
    double t = 0, x = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf", &t, &x), 2) << line;
    EXPECT_EQ(t, 2.0 * n);
    EXPECT_NEAR(x, 2.0 * t, 1e-12);  // free flight at 2 m/s
    ++n;
  }
  EXPECT_EQ(n, 6);  // t = 0, 2, ..., 10
  EXPECT_NE(run("free.lua --tmax 1 --output t.csv --output-bodies nothing", &out), 0);
  EXPECT_NE(out.find("nothing"), std::string::npos) << out;
}

}  // namespace
}  // namespace ves::lua
