// Every function of seed Tables 3-4 called from Lua, with its effect checked in the engine (or
// read back from Lua), and the errors a user will make.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <sstream>

#include "environment/solar_wind.hpp"
#include "lua/lua_test_util.hpp"
#include "physics/bodies/rigid_body.hpp"

namespace ves::lua {
namespace {

using test::error_of;
using test::eval_number;
using test::eval_string;

class LuaApi : public ::testing::Test {
 protected:
  std::ostringstream log;
  ModelRunner r{log};
  void run(const std::string& code) { r.load_string(code, "test.lua"); }
};

TEST_F(LuaApi, SetParamsDefaultsAndPartialUpdate) {
  const EngineParams& p = r.engine().params();
  EXPECT_EQ(p.eps_rel, 1e-7);
  EXPECT_EQ(p.eps_abs, 1e-10);
  EXPECT_EQ(p.dt_s, 0.5);
  EXPECT_EQ(p.tmax_s, -1.0);
  EXPECT_EQ(p.rcamera_m, 100.0);
  run("vesSetParams({eps_rel=1e-5, dt=2, gxx=1e-6, gyy=2e-6, gzz=-3e-6, planetGM=4e14,"
      " solarwind_startepoch=3600, rcamera=7, tmax=50, eps_abs=1e-6})");
  run("vesSetParams({dt=3})");  // a second call changes only what it names
  EXPECT_EQ(p.dt_s, 3.0);
  EXPECT_EQ(p.eps_rel, 1e-5);
  EXPECT_EQ(p.eps_abs, 1e-6);
  EXPECT_EQ(p.gxx_s2, 1e-6);
  EXPECT_EQ(p.gyy_s2, 2e-6);
  EXPECT_EQ(p.gzz_s2, -3e-6);
  EXPECT_EQ(p.planetGM_m3_s2, 4e14);
  EXPECT_EQ(p.solarwind_startepoch, 3600.0);
  EXPECT_EQ(p.rcamera_m, 7.0);
  EXPECT_EQ(p.tmax_s, 50.0);
  EXPECT_EQ(eval_number(r, "vesGetParams().dt"), 3.0);
}

TEST_F(LuaApi, WindowTitleAndInfoString) {
  EXPECT_EQ(r.context().window_title, "Virtual Electric Sail");
  run("vesSetWindowTitle('my sail'); vesSetInfoString('hello ' .. 42)");
  EXPECT_EQ(r.context().window_title, "my sail");
  EXPECT_EQ(r.context().info_string, "hello 42");
}

TEST_F(LuaApi, CreateBodyPropertiesAndGetBodyData) {
  run(R"(
    p = vesCreateBody("pointmass", {mass=2, rCM={1,2,3}, v={4,5,6}, colour={0,0.5,1}})
    b = vesCreateBody("box", {mass=3, boxsize={1,2,3}, rotateangle=math.pi/2, rotateaxis={0,0,2},
                              omega={0,0,0.5}})
    c = vesCreateBody("cylinder", {mass=4, radius=0.5, height=2})
    dp = vesGetBodyData(p)
    db = vesGetBodyData(b)
  )");
  EXPECT_EQ(eval_string(r, "dp.type"), "pointmass");
  EXPECT_EQ(eval_number(r, "dp.mass"), 2.0);
  EXPECT_EQ(eval_number(r, "dp.x + 10*dp.y + 100*dp.z"), 321.0);
  EXPECT_EQ(eval_number(r, "dp.vx + 10*dp.vy + 100*dp.vz"), 654.0);
  EXPECT_EQ(eval_string(r, "dp.qs"), "nil");  // only rigid bodies have attitude fields
  EXPECT_EQ(eval_string(r, "db.type"), "box");
  EXPECT_NEAR(eval_number(r, "db.qs"), std::cos(M_PI / 4), 1e-15);
  EXPECT_NEAR(eval_number(r, "db.qz"), std::sin(M_PI / 4), 1e-15);
  EXPECT_EQ(eval_number(r, "db.qx"), 0.0);
  // L = I omega about z: Izz = m/12 (a^2 + b^2) = 3/12 * 5 (the z axis is unchanged by the turn)
  EXPECT_NEAR(eval_number(r, "db.Lz"), 3.0 / 12.0 * 5.0 * 0.5, 1e-14);
  EXPECT_EQ(eval_string(r, "vesGetBodyData(c).type"), "cylinder");
  EXPECT_EQ(r.engine().model().body_count(), 3u);
  EXPECT_EQ(r.engine().body_data(BodyHandle{1}).colour, Vec3(0, 0.5, 1));
  EXPECT_EQ(eval_string(r, "p"), "body handle 1");
}

TEST_F(LuaApi, SecondRotationAndTheSeedsMisspelledAxisAlias) {
  run(R"(
    b = vesCreateBody("box", {mass=1, boxsize={1,1,1}, rotateangle=0.3, rotateaxis={1,0,0},
                              rotateangle2=0.7, rotataeaxis2={0,1,0}})
    d = vesGetBodyData(b)
  )");
  const Quat q =
      axis_angle_quaternion(0.7, Vec3(0, 1, 0)) * axis_angle_quaternion(0.3, Vec3(1, 0, 0));
  EXPECT_NEAR(eval_number(r, "d.qs"), q.w(), 1e-15);
  EXPECT_NEAR(eval_number(r, "d.qx"), q.x(), 1e-15);
  EXPECT_NEAR(eval_number(r, "d.qy"), q.y(), 1e-15);
  EXPECT_NEAR(eval_number(r, "d.qz"), q.z(), 1e-15);
  EXPECT_NE(log.str().find("rotataeaxis2"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("warning"), std::string::npos);
}

TEST_F(LuaApi, RedefineBodyDataKeepsMissingAndIgnoresExtraEntries) {
  run(R"(
    p = vesCreateBody("pointmass", {mass=1, rCM={1,2,3}, v={4,5,6}})
    vesRedefineBodyData(p, {x=10, vz=-1, colour="ignored", whatever=5})
    b = vesCreateBody("box", {mass=1, boxsize={1,1,1}})
    vesRedefineBodyData(b, {qs=0, qz=2, Ly=7})   -- renormalised to (0,0,0,1)
    d = vesGetBodyData(b); d.x = 5; vesRedefineBodyData(b, d)  -- a table from vesGetBodyData
  )");
  const BodyData p = r.engine().body_data(BodyHandle{1});
  EXPECT_EQ(p.r_m, Vec3(10, 2, 3));
  EXPECT_EQ(p.v_m_s, Vec3(4, 5, -1));
  const BodyData b = r.engine().body_data(BodyHandle{2});
  EXPECT_EQ(b.qs, 0.0);
  EXPECT_EQ(b.qz, 1.0);
  EXPECT_EQ(b.L_Nms, Vec3(0, 7, 0));
  EXPECT_EQ(b.r_m.x(), 5.0);
}

TEST_F(LuaApi, InteractionForceDefaultsRedefineAndValue) {
  run(R"(
    a = vesCreateBody("pointmass", {mass=1})
    b = vesCreateBody("pointmass", {mass=1, rCM={3,0,0}})
    f = vesDefineInteractionForce(a, b, {0,0,0}, {0,0,0}, {r0=1})
    t1 = vesGetForceValue(f)
    vesRedefineInteractionForce(f, {springconst=2, dampconst=0.5})
    t2 = vesGetForceValue(f)
    g = vesDefineInteractionForce(a, b, {0,0,0}, {0,0,0})
  )");
  const InteractionForceParams p = r.engine().force_params(ForceHandle{1});
  EXPECT_EQ(p.springconst_N_m, 2.0);
  EXPECT_EQ(p.r0_m, 1.0);  // kept by the redefinition
  EXPECT_EQ(p.dampconst_Ns_m, 0.5);
  const InteractionForceParams d = r.engine().force_params(ForceHandle{2});
  EXPECT_EQ(d.springconst_N_m, 1e-3);  // seed defaults
  EXPECT_EQ(d.r0_m, 0.0);
  EXPECT_EQ(d.r0dot_m_s, 0.0);
  EXPECT_EQ(d.rel_lossmodulus, 0.0);
  EXPECT_EQ(d.dampconst_Ns_m, 0.0);
  EXPECT_EQ(d.longest_rateindependent_period_s, 600.0);
  EXPECT_DOUBLE_EQ(eval_number(r, "t1"), 1e-3 * 2.0);  // k (r - r0), attractive positive
  EXPECT_DOUBLE_EQ(eval_number(r, "t2"), 2.0 * 2.0);
  EXPECT_EQ(eval_number(r, "vesGetForceParams(f).springconst"), 2.0);
}

TEST_F(LuaApi, R0dotMovesTheRestLength) {
  run(R"(
    vesSetParams({dt=1})
    a = vesCreateBody("pointmass", {mass=1e9})
    b = vesCreateBody("pointmass", {mass=1e9, rCM={10,0,0}})
    f = vesDefineInteractionForce(a, b, {0,0,0}, {0,0,0}, {springconst=1, r0=5, r0dot=1})
  )");
  r.run_until(2.0);  // heavy bodies: the separation hardly changes, r0(2) = 7
  EXPECT_NEAR(eval_number(r, "vesGetForceValue(f)"), 3.0, 1e-5);
}

TEST_F(LuaApi, ExternalForcesAndDeltav) {
  run(R"(
    vesSetParams({dt=0.5})
    a = vesCreateBody("pointmass", {mass=2})
    b = vesCreateBody("pointmass", {mass=2, rCM={1,0,0}})
    vesSetExternalForce(a, {1,0,0})
    vesAddExternalForce(a, Vector.new(1,2,0))
    vesSetExternalForce(b, {0,0,-4})
  )");
  EXPECT_EQ(r.engine().body_data(BodyHandle{1}).external_force_N, Vec3(2, 2, 0));
  r.run_until(2.0);
  // dv = sum F / M_total * t = (2, 2, -4) / 4 * 2
  EXPECT_NEAR(eval_number(r, "vesGetDeltav()[1]"), 1.0, 1e-15);
  EXPECT_NEAR(eval_number(r, "vesGetDeltav()[2]"), 1.0, 1e-15);
  EXPECT_NEAR(eval_number(r, "vesGetDeltav()[3]"), -2.0, 1e-15);
  // a = F/m: x(2) = 1/2 * (2/2) * 4 = 2 for body a
  EXPECT_NEAR(r.engine().body_data(BodyHandle{1}).r_m.x(), 2.0, 1e-9);
  EXPECT_EQ(eval_number(r, "vesGetTime()"), 2.0);
}

TEST_F(LuaApi, SolarWindConstantFromParameters) {
  run("rho, v = vesGetSolarWind(100)");
  EXPECT_EQ(eval_number(r, "rho"), 7.3e6);
  EXPECT_EQ(eval_number(r, "v[1]"), 400e3);
  EXPECT_EQ(eval_number(r, "v[2]"), 0.0);
  EXPECT_EQ(eval_number(r, "Norm(2*v)"), 800e3);  // a Vector
}

TEST_F(LuaApi, PeriodicTaskCalledEveryDtBeforeTheIntegrator) {
  run(R"(
    vesSetParams({dt=0.25})
    a = vesCreateBody("pointmass", {mass=1})
    times = {}
    function vesPeriodicTask(t)
      times[#times+1] = t
      vesSetExternalForce(a, {t, 0, 0})   -- force held constant during the step
    end
  )");
  r.run_until(1.0);
  EXPECT_EQ(eval_number(r, "#times"), 4.0);
  EXPECT_EQ(eval_number(r, "times[1]"), 0.0);
  EXPECT_EQ(eval_number(r, "times[4]"), 0.75);
  // v = sum F dt = (0 + 0.25 + 0.5 + 0.75) * 0.25
  EXPECT_NEAR(r.engine().body_data(BodyHandle{1}).v_m_s.x(), 0.375, 1e-14);
}

TEST_F(LuaApi, KeypressHandlerTakesPrecedenceOverBuiltInKeys) {
  EXPECT_FALSE(r.keypress('x', 0.0));  // no handler
  run(R"(
    keys = ""
    function vesKeypressHandler(key, t)
      keys = keys .. key .. t
      return key == "q"   -- takes 'q' itself
    end
  )");
  EXPECT_TRUE(r.keypress('q', 1.5));
  EXPECT_FALSE(r.keypress('a', 2.0));
  EXPECT_EQ(eval_string(r, "keys"), "q1.5a2.0");
  EXPECT_TRUE(r.handle_key('q'));
  // Without the script using them, keys take their meaning from io/key_bindings: 'd' (scope
  // kSim) toggles the damping-mode request; q/Esc (scope kViewer) only close a viewer, so the
  // simulation neither stops nor changes.
  run(R"(
    got = {}
    function vesKeypressHandler(key, t) got[#got+1] = key; return key == "d" and USE_D == true end
  )");
  EXPECT_TRUE(r.handle_key('d'));
  EXPECT_TRUE(r.user_requests().damping_mode);
  EXPECT_NE(log.str().find("key 'd'"), std::string::npos) << log.str();
  EXPECT_FALSE(r.handle_key('q'));
  EXPECT_FALSE(r.handle_key("Esc"));
  EXPECT_FALSE(r.handle_key('\x1b'));
  EXPECT_EQ(eval_number(r, "#got"), 4.0);
  EXPECT_EQ(eval_string(r, "got[3] == '\\27' and got[4] == '\\27'"), "true");  // one-length
  run("USE_D = true");
  EXPECT_TRUE(r.handle_key('d'));  // the script took it: the request is unchanged
  EXPECT_TRUE(r.user_requests().damping_mode);
  EXPECT_FALSE(r.handle_key('Z'));  // unbound
  run("function vesKeypressHandler(key, t) return 1 end");
  try {
    r.keypress('z', 0.0);
    FAIL() << "a non-boolean result must be an error";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("must return a boolean"), std::string::npos);
  }
}

TEST_F(LuaApi, VectorUtility) {
  run(R"(
    a = Vector.new({1,2,3}); b = Vector.new(4,5,6)
    s = a + b; d = b - a; m1 = 2*a; m2 = a*2; q = b/2; n = -a
    c = CrossProduct(a, b); u = Normalise({3,0,4})
  )");
  EXPECT_EQ(eval_number(r, "s[1] + 10*s[2] + 100*s[3]"), 975.0);
  EXPECT_EQ(eval_number(r, "d[1] + d[2] + d[3]"), 9.0);
  EXPECT_EQ(eval_number(r, "m1[3] + m2[3]"), 12.0);
  EXPECT_EQ(eval_number(r, "q[2]"), 2.5);
  EXPECT_EQ(eval_number(r, "n[1]"), -1.0);
  EXPECT_EQ(eval_number(r, "DotProduct(a, b)"), 32.0);
  EXPECT_EQ(eval_number(r, "c[1]*100 + c[2]*10 + c[3]"), -300 + 60 - 3);
  EXPECT_EQ(eval_number(r, "u[1]"), 0.6);
  EXPECT_EQ(eval_string(r, "a == Vector.new(1,2,3)"), "true");
  EXPECT_NE(error_of(r, "x = Vector.new({1,2}) "), "");
  EXPECT_NE(error_of(r, "x = Vector.new(1,2,3) + 1").find("Vector +"), std::string::npos);
  EXPECT_NE(error_of(r, "x = Normalise({0,0,0})").find("Normalise"), std::string::npos);
  EXPECT_EQ(eval_string(r, "require('vector') == Vector"), "true");
}

// --- the errors a user will make ------------------------------------------------------------

void expect_error(ModelRunner& r, const std::string& code,
                  std::initializer_list<const char*> parts) {
  const std::string e = error_of(r, code);
  ASSERT_NE(e, "") << code;
  for (const char* p : parts) EXPECT_NE(e.find(p), std::string::npos) << "'" << p << "' in: " << e;
}

TEST_F(LuaApi, UserErrorsNameTheFunctionAndArgument) {
  run("a = vesCreateBody('pointmass', {mass=1}); f = vesDefineInteractionForce(a, "
      "vesCreateBody('pointmass', {mass=1, rCM={1,0,0}}), {0,0,0}, {0,0,0})");
  expect_error(r, "vesCreateBody('pointmass', {mass='heavy'})",
               {"test.lua:1:", "vesCreateBody", "'mass'", "must be a number", "heavy"});
  expect_error(r, "vesCreateBody('pointmass', {mass=1, rCM={1,2}})",
               {"vesCreateBody", "'rCM'", "3-vector", "length 2"});
  expect_error(r, "vesCreateBody('pointmas', {mass=1})",
               {"vesCreateBody", "unknown body type 'pointmas'", "did you mean 'pointmass'"});
  expect_error(r, "vesCreateBody('box', {mass=1, boxsise={1,1,1}})",
               {"unknown property 'boxsise'", "did you mean 'boxsize'"});
  expect_error(r, "vesSetParams({eps_rell=1})", {"vesSetParams", "did you mean 'eps_rel'"});
  expect_error(r, "vesDefineInteractionForce(a, a, {0,0,0}, {0,0,0}, {sprinconst=1})",
               {"vesDefineInteractionForce", "did you mean 'springconst'"});
  expect_error(r, "vesGetBodyData(f)",
               {"bad argument #1 to 'vesGetBodyData'", "body handle expected, got force handle"});
  expect_error(r, "vesGetForceValue(a)",
               {"bad argument #1 to 'vesGetForceValue'", "force handle expected"});
  expect_error(r, "vesSetExternalForce({}, {1,2,3})",
               {"bad argument #1 to 'vesSetExternalForce'", "body handle expected, got table"});
  expect_error(r, "vesSetExternalForce(a, {1,2,'x'})",
               {"vesSetExternalForce", "F)[3] must be a number"});
  expect_error(r, "vesDefineInteractionForce(a, 5, {0,0,0}, {0,0,0})",
               {"bad argument #2 to 'vesDefineInteractionForce'", "body handle expected"});
  expect_error(r, "vesCreateBody('box', {mass=1})", {"vesCreateBody", "boxsize is required"});
  expect_error(r, "vesCreateBody('pointmass', {mass=-1})", {"vesCreateBody", "mass", "positive"});
  expect_error(r, "vesSetParams({dt=0})", {"vesSetParams", "dt"});
  expect_error(r, "vesRedefineBodyData(a, {x='far'})", {"vesRedefineBodyData", "'x'"});
  expect_error(r, "vesSetParams(3)", {"bad argument #1 to 'vesSetParams'", "table expected"});
  expect_error(r, "vesCreateBody('pointmass', {5})", {"named entries"});
  expect_error(r, "local x = = 1", {"test.lua:1:"});  // a syntax error
  expect_error(r, "function f() error('boom') end\nf()",
               {"test.lua:1: boom", "stack traceback", "test.lua:2"});
  // Nothing of the failed calls changed the model.
  EXPECT_EQ(r.engine().model().body_count(), 2u);
}

TEST_F(LuaApi, ErrorInThePeriodicTaskStopsTheStepWithATraceback) {
  run("a = vesCreateBody('pointmass', {mass=1})\nfunction vesPeriodicTask(t)\n"
      "  vesSetExternalForce(a, {1,2})\nend");
  try {
    r.step();
    FAIL();
  } catch (const ScriptError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.lua:3:"), std::string::npos) << m;
    EXPECT_NE(m.find("length 2"), std::string::npos) << m;
    EXPECT_NE(m.find("stack traceback"), std::string::npos) << m;
  }
  EXPECT_EQ(r.engine().time(), 0.0);
}

// The engine's warnings reach the user of the Lua layer (printed), not only a counter.
TEST_F(LuaApi, EngineWarningsArePrinted) {
  run(R"(
    vesSetParams({eps_rel=1e-6, eps_abs=1e-6})
    a = vesCreateBody("pointmass", {mass=1})
    b = vesCreateBody("pointmass", {mass=1, rCM={1.5,0,0}, v={1e-3,0,0}})
    -- an offset on a point mass (the seed's API allows it): accepted, attached at the CM
    f = vesDefineInteractionForce(a, b, {0,0.2,0}, {0,0,0},
                                  {springconst=10, r0=1, dampconst=2000})
    vesSetExternalForce(a, {-10,0,0}); vesSetExternalForce(b, {10,0,0})  -- keeps it taut
  )");
  EXPECT_NE(log.str().find("warning: vesDefineInteractionForce: rA"), std::string::npos)
      << log.str();
  EXPECT_NE(log.str().find("ignored"), std::string::npos) << log.str();
  EXPECT_EQ(r.engine().model().force_count(), 1u);
  // A stiff damper (fast mode -4000 1/s): DOP853's stiffness detection fires; it is printed.
  for (int s = 0; s < 8 && log.str().find("stiff") == std::string::npos; ++s) r.step();
  EXPECT_NE(log.str().find("vesvision: warning: step: Dop853: the problem seems to become stiff"),
            std::string::npos)
      << log.str();
}

// A Lua model big enough for the parallel right-hand side (>= 256 bodies + forces): bitwise the
// same state for 1 and 2 OpenMP threads.
TEST(LuaThreads, ChainModelIsBitwiseIdenticalForOneAndTwoThreads) {
  const char* model = R"(
    vesSetParams({dt=0.2, planetGM=1e3})
    prev = vesCreateBody("box", {mass=5, boxsize={1,1,1}, rCM={100,0,0}, omega={0,0,0.05}})
    for i = 1, 200 do
      local b = vesCreateBody("pointmass", {mass=1, rCM={100 + i, 0.01*math.sin(i), 0},
                                           v={0, 0.05*i, 0}})
      vesDefineInteractionForce(prev, b, i == 1 and {0.5,0,0} or {0,0,0}, {0,0,0},
                                {springconst=5, r0=0.95, dampconst=0.01,
                                 rel_lossmodulus = (i % 4 == 0) and 0.02 or 0})
      prev = b
    end
    function vesPeriodicTask(t) vesSetExternalForce(prev, {1e-3*math.cos(t), 0, 0}) end
  )";
  std::uint64_t hash[2] = {0, 0};
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    std::ostringstream log;
    ModelRunner r(log);
    r.load_string(model, "chain.lua");
    r.run_until(0.6);
    EXPECT_EQ(r.engine().time(), 0.6000000000000001);  // three ticks of 0.2 s
    EXPECT_GT(r.engine().integrator().counters().n_accepted, 3);
    hash[threads - 1] = r.engine().state_hash();
  }
  omp_set_num_threads(2);
  EXPECT_EQ(hash[0], hash[1]);
}

// vesGetSolarWind(t) samples the configured wind at solarwind_startepoch + t seconds.
TEST_F(LuaApi, SolarWindIsSampledAtStartEpochPlusT) {
  class RampWind : public SolarWind {
   public:
    SolarWindSample sample(double t_s) const override {
      SolarWindSample s;
      s.density_m3 = 1e6 + t_s;
      s.velocity_m_s = Vec3(4e5, t_s, 0);
      return s;
    }
    std::string description() const override { return "ramp"; }
  };
  r.context().solar_wind = std::make_shared<RampWind>();
  run("vesSetParams({solarwind_startepoch=100}); rho, v = vesGetSolarWind(5)");
  EXPECT_EQ(eval_number(r, "rho"), 1e6 + 105);
  EXPECT_EQ(eval_number(r, "v[2]"), 105.0);
  EXPECT_NE(error_of(r, "vesGetSolarWind(0/0)").find("vesGetSolarWind"), std::string::npos);
}

}  // namespace
}  // namespace ves::lua
