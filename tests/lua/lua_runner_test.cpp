// Lua models run by sim_node as a separate process (the run layer of both engines):
// dump in one process and restore in another gives bitwise the same state; bad dump files give
// clear errors; SIGTERM ends cleanly (script files flushed); script errors and blow-ups give a
// message and a non-zero status; the built-in output writes the chosen bodies.
#include <gtest/gtest.h>
#include <netcdf.h>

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
  for (const char* name :
       {"time", "delta_v", "body.state", "body.external_force", "force.internal_state",
        "integrator.k1", "integrator.real", "integrator.y_fsal", "params", "force.params"}) {
    const std::vector<double> a = r.get_doubles(name);
    v.insert(v.end(), a.begin(), a.end());
  }
  // The integer state too (steps, ids, the integrator's counters and stiffness memory), as
  // doubles: they are small enough to be exact.
  for (const char* name : {"steps_done", "next_ids", "integrator.int"}) {
    const std::vector<std::int64_t> a = r.get_int64s(name);
    for (std::int64_t x : a) v.push_back(static_cast<double>(x));
  }
  return v;
}

TEST_F(LuaRunner, DumpThenRestoreInANewProcessIsBitwiseIdentical) {
  write("model.lua", std::string("DUMP = 'mid.nc'\n") + kModel);
  write("model2.lua", std::string("DUMP = nil\n") + kModel);
  std::string out;
  ASSERT_EQ(run("--model model.lua --tmax 40 --dump end1.nc --progress 0", &out), 0) << out;
  ASSERT_TRUE(fs::exists(path("mid.nc")));
  ASSERT_EQ(run("--model model2.lua --restore mid.nc --tmax 40 --dump end2.nc --progress 0", &out), 0)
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
  ASSERT_EQ(run("--model model.lua --tmax 20.5 --progress 0"), 0);
  std::ostringstream log;
  ModelRunner r(log);
  r.load_string(std::string("DUMP = nil\n") + kModel, "model.lua");
  r.load_string("vesRestoreState('" + path("mid.nc") + "')", "restore.lua");
  EXPECT_EQ(r.engine().time(), 20.0);
  EXPECT_EQ(test::eval_number(r, "vesGetBodyData(tip).mass"), 0.5);
}

TEST_F(LuaRunner, BadDumpFilesGiveClearLuaErrors) {
  write("model.lua", std::string("DUMP = 'mid.nc'\n") + kModel);
  ASSERT_EQ(run("--model model.lua --tmax 21 --progress 0"), 0);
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

TEST_F(LuaRunner, SigtermAndSigintEndCleanlyAndFlushTheScriptsFiles) {
  write("forever.lua", R"(
    a = vesCreateBody("pointmass", {mass=1})
    vesSetParams({dt=0.01})
    fp = io.open("out.txt", "w")
    n = 0
    function vesPeriodicTask(t) n = n + 1; fp:write(string.format("line %d\n", n)) end
  )");
  for (const int signo : {SIGTERM, SIGINT}) {
    fs::remove(path("out.txt"));
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (::chdir(dir.c_str()) != 0) ::_exit(99);
      ::execl(VES_LUA_RUN, VES_LUA_RUN, "forever.lua", "--progress", "0", static_cast<char*>(nullptr));
      ::_exit(98);
    }
    // Wait until the script has written more than one stdio buffer, then stop it.
    for (int i = 0;
         i < 200 && (!fs::exists(path("out.txt")) || fs::file_size(path("out.txt")) < 9000); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::kill(pid, signo);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << signo;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signo);
    const std::string text = read("out.txt");
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n');  // the last line is complete: the file was closed, not cut
    const std::size_t last = text.rfind("line ", text.size() - 2);
    const long n = std::strtol(text.c_str() + last + 5, nullptr, 10);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), n);  // every line up to the last
  }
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
  EXPECT_NE(out.find("tmax"), std::string::npos) << out;
}

TEST_F(LuaRunner, BlowUpNamesTimeAndBodyAndDumpsTheLastGoodState) {
  // A body falling radially from rest onto a point planet: it reaches r = 0 at
  // t = pi/2 sqrt(r^3 / (2 GM)) = 1.1107 s.
  write("fall.lua",
        "vesSetParams({dt=0.1, planetGM=1})\n"
        "b = vesCreateBody('pointmass', {mass=1, rCM={1,0,0}})\n");
  std::string out;
  EXPECT_EQ(run("fall.lua --tmax 3 --blowup-dump last.nc", &out), 4) << out;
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
      run("free.lua --tmax 10 --output track.csv --output-bodies a --dt_output 2", &out), 0)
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

// A variable of a netCDF file, flattened, with its shape in *shape (empty when missing).
std::vector<double> netcdf_variable(const std::string& file, const char* name,
                                    std::vector<std::size_t>* shape) {
  shape->clear();
  int ncid = 0, varid = 0, ndims = 0;
  if (nc_open(file.c_str(), NC_NOWRITE, &ncid) != NC_NOERR) return {};
  std::vector<double> values;
  if (nc_inq_varid(ncid, name, &varid) == NC_NOERR &&
      nc_inq_varndims(ncid, varid, &ndims) == NC_NOERR) {
    std::vector<int> dims(static_cast<std::size_t>(ndims));
    nc_inq_vardimid(ncid, varid, dims.data());
    std::size_t count = 1;
    for (int d : dims) {
      std::size_t len = 0;
      nc_inq_dimlen(ncid, d, &len);
      shape->push_back(len);
      count *= len;
    }
    values.resize(count);
    if (count > 0 && nc_get_var_double(ncid, varid, values.data()) != NC_NOERR) values.clear();
  }
  nc_close(ncid);
  return values;
}

TEST_F(LuaRunner, BuiltInNetcdfOutputOfBodiesAndForceTensions) {
  // a flies freely at 2 m/s; b and c are so heavy that their spring keeps its tension
  // k (r - r0) = 2 (3 - 1) = 4 N to far better than 1e-6 over 4 s.
  write("net.lua",
        "vesSetParams({dt=0.5})\n"
        "a = vesCreateBody('pointmass', {mass=1, v={2,0,0}})\n"
        "heavy = {b = vesCreateBody('pointmass', {mass=1e9, rCM={0,5,0}}),\n"
        "         c = vesCreateBody('box', {mass=1e9, boxsize={1,1,1}, rCM={0,8,0}})}\n"
        "spring = vesDefineInteractionForce(heavy.b, heavy.c, {0,0,0}, {0,0,0},\n"
        "                                   {springconst=2, r0=1})\n");
  std::string out;
  ASSERT_EQ(run("net.lua --tmax 4 --output track.nc --output-bodies a,heavy.c "
                "--output-forces spring --dt_output 1",
                &out),
            0)
      << out;
  ASSERT_TRUE(fs::exists(path("track.nc"))) << out;
  EXPECT_FALSE(fs::exists(path("track.csv")));  // .nc -> netCDF only
  std::vector<std::size_t> shape;
  const std::vector<double> time = netcdf_variable(path("track.nc"), "time", &shape);
  ASSERT_EQ(time.size(), 5u);  // t = 0, 1, 2, 3, 4
  const std::vector<double> ar = netcdf_variable(path("track.nc"), "a_r", &shape);
  EXPECT_EQ(shape, (std::vector<std::size_t>{5, 3}));
  const std::vector<double> tension = netcdf_variable(path("track.nc"), "spring_tension", &shape);
  EXPECT_EQ(shape, (std::vector<std::size_t>{5}));
  const std::vector<double> cq = netcdf_variable(path("track.nc"), "heavy_c_q", &shape);
  EXPECT_EQ(shape, (std::vector<std::size_t>{5, 4}));  // rigid: the attitude too
  ASSERT_EQ(ar.size(), 15u);
  ASSERT_EQ(tension.size(), 5u);
  ASSERT_EQ(cq.size(), 20u);
  for (std::size_t i = 0; i < time.size(); ++i) {
    EXPECT_EQ(time[i], static_cast<double>(i));
    EXPECT_NEAR(ar[3 * i], 2.0 * time[i], 1e-12);
    EXPECT_EQ(ar[3 * i + 1], 0.0);
    EXPECT_NEAR(tension[i], 4.0, 1e-6);
    EXPECT_NEAR(cq[4 * i], 1.0, 1e-12);  // not rotating
  }
  netcdf_variable(path("track.nc"), "heavy_b_r", &shape);
  EXPECT_TRUE(shape.empty());  // only the chosen bodies
}

// The seed's scripts set no tmax: --tmax on the command line overrides the script's. Keys from
// --key reach vesKeypressHandler, then the key table: 'q'/Esc only close a viewer (the run goes
// on to tmax), 'd' is a sim request.
TEST_F(LuaRunner, TmaxOptionOverridesTheScriptAndKeysFollowTheKeyTable) {
  write("timed.lua",
        "vesSetParams({dt=0.5, tmax=2})\n"
        "a = vesCreateBody('pointmass', {mass=1})\n"
        "fp = io.open('keys.txt', 'w')\n"
        "function vesKeypressHandler(key, t) fp:write(string.format('%q %g\\n', key, t));"
        " return false end\n");
  std::string out;
  ASSERT_EQ(run("timed.lua", &out), 0) << out;
  EXPECT_NE(out.find("summary at t = 2 s after 4 steps"), std::string::npos) << out;
  ASSERT_EQ(run("timed.lua --tmax 3 --key 1:q --key 1.2:Esc --key 2:d", &out), 0) << out;
  EXPECT_NE(out.find("summary at t = 3 s after 6 steps"), std::string::npos) << out;
  EXPECT_NE(out.find("key 'd' at t = 2 s"), std::string::npos) << out;
  EXPECT_EQ(read("keys.txt"), "\"q\" 1\n\"\\27\" 1.5\n\"d\" 2\n");
  EXPECT_EQ(run("timed.lua --key 1:Nokey", &out), 2);
  EXPECT_NE(out.find("option key"), std::string::npos) << out;
}

}  // namespace
}  // namespace ves::lua
