// The seed's Table 5 and Table 6 scripts and the 12-tether E-sail example, run unchanged from
// lua/examples/, with what they compute checked against physics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "lua/lua_test_util.hpp"

namespace ves::lua {
namespace {

namespace fs = std::filesystem;

std::string example(const std::string& name) {
  return std::string(VES_SOURCE_DIR) + "/lua/examples/" + name;
}

// Runs in a fresh temporary working directory (the scripts write files there).
class LuaExamples : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("ves_lua_examples_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
    old = fs::current_path();
    fs::current_path(dir);
  }
  void TearDown() override {
    fs::current_path(old);
    fs::remove_all(dir);
  }
  fs::path dir, old;
};

// Seed Table 5: box (1 g) and point mass (1 g), k = 1e-4 N/m, D = 3e-6 N s/m, r0 = 0: a damped
// oscillator of the separation with reduced mass mu = 5e-4 kg:
// omega_d = sqrt(k/mu - (D/(2 mu))^2), amplitude factor exp(-D/(2 mu) t).
TEST_F(LuaExamples, TwoBodySpringPeriodAndDamping) {
  std::ostringstream log;
  ModelRunner r(log);
  r.load_file(example("twobody.lua"));
  r.load_string("vesSetParams({dt=0.01})", "dt.lua");
  const double mu = 0.5e-3, k = 1e-4, D = 0.03e-4, gamma = D / (2 * mu);
  const double omega_d = std::sqrt(k / mu - gamma * gamma);
  std::vector<double> crossings;
  double prev_t = 0.0, prev_x = 0.1, max_after = 0.0;
  const double T = 2 * M_PI / omega_d;
  while (r.engine().time() < 5.2 * T) {
    r.step();
    const double t = r.engine().time();
    const double x =
        r.engine().body_data(BodyHandle{2}).r_m.x() - r.engine().body_data(BodyHandle{1}).r_m.x();
    if ((prev_x > 0) != (x > 0)) crossings.push_back(prev_t + (t - prev_t) * prev_x / (prev_x - x));
    if (t > 4.5 * T) max_after = std::max(max_after, x);
    prev_t = t;
    prev_x = x;
  }
  ASSERT_GE(crossings.size(), 10u);
  const double period = 2 * (crossings[9] - crossings[1]) / 8;
  EXPECT_NEAR(period / T, 1.0, 1e-6);
  // The amplitude near t = 5 T decays by exp(-gamma 5 T) (the maximum is at ~5T, to within
  // the phase shift of the damped oscillator: compare loosely).
  EXPECT_NEAR(max_after / (0.1 * std::exp(-gamma * 5 * T)), 1.0, 2e-3);
}

// Seed Table 6: the LEO tether.
TEST_F(LuaExamples, LeoTetherTensionFileAndOrbit) {
  std::ostringstream log;
  testing::internal::CaptureStdout();
  {
    ModelRunner r(log);
    r.load_file(example("leotether.lua"));
    r.run_until(12000.0);  // about two orbits
  }                        // closing the Lua state flushes leotether.dat
  const std::string printed = testing::internal::GetCapturedStdout();
  // m1 L1 omega^2 with m1 = 3 kg, L1 = 250 m, omega = 2 pi / 7200 s, printed in cN.
  const double tension = 3.0 * 250.0 * std::pow(2 * M_PI / 7200.0, 2);
  char expected[64];
  std::snprintf(expected, sizeof expected, "Tether tension = %g cN\n", 100 * tension);
  EXPECT_EQ(printed, expected);

  std::ifstream in("leotether.dat");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "# t x y z tension");
  const double r_orbit = 6371.2e3 + 700e3;
  std::vector<double> radius;
  int n = 0;
  while (std::getline(in, line)) {
    double t, x, y, z, T;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf", &t, &x, &y, &z, &T), 5) << line;
    EXPECT_EQ(t, 10.0 * n);
    EXPECT_GE(T, 0.0);
    const double rr = std::sqrt(x * x + y * y + z * z);
    EXPECT_NEAR(rr / r_orbit, 1.0, 2e-4) << "t = " << t;  // %g: 6 significant digits
    radius.push_back(rr);
    ++n;
  }
  EXPECT_EQ(n, 1200);
  // The orbit decays slowly: the mean radius of the second orbit is below that of the first.
  const std::size_t half = radius.size() / 2;
  double first = 0, second = 0;
  for (std::size_t i = 0; i < half; ++i) first += radius[i];
  for (std::size_t i = half; i < radius.size(); ++i) second += radius[i];
  first /= half;
  second /= radius.size() - half;
  EXPECT_LT(second, first);
  EXPECT_GT(second, first - 1000.0);  // by much less than a kilometre per orbit
}

// The 12-tether E-sail: spin period near the set 300 s, tensions positive and near the
// centrifugal estimate (the auxiliary tethers pull the tips inward and lower it a little).
TEST_F(LuaExamples, Esail12SpinPeriodAndTensions) {
  std::ostringstream log;
  {
    ModelRunner r(log);
    r.load_file(example("esail12.lua"));
    EXPECT_EQ(r.engine().model().body_count(), 1u + 12u * 8u);
    EXPECT_EQ(r.engine().model().force_count(), 12u * 8u + 12u);
    r.run_until(150.0);
    EXPECT_NE(r.context().info_string.find("spin period"), std::string::npos);
  }
  std::ifstream in("esail12_log.dat");
  std::string line;
  std::getline(in, line);
  int n = 0;
  double mean_root = 0, estimate = 0;
  while (std::getline(in, line)) {
    double t, period, root, tip, aux;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf %lf %lf %lf %lf %lf", &t, &period, &root, &tip, &aux,
                          &estimate),
              6);
    if (t == 0) continue;
    EXPECT_NEAR(period / 300.0, 1.0, 0.01) << "t = " << t;
    EXPECT_GT(root, 0.0);
    EXPECT_GT(tip, 0.0);
    EXPECT_GT(aux, 0.0);
    EXPECT_GT(root, tip);  // the tension grows toward the root
    mean_root += root;
    ++n;
  }
  ASSERT_GE(n, 10);
  mean_root /= n;
  EXPECT_NEAR(mean_root / estimate, 1.0, 0.1);
}

}  // namespace
}  // namespace ves::lua
