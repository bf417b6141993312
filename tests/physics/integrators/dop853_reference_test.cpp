// DOP853 against the reference table of tests/validation/REFERENCES.md: work counters and results
// of Hairer's own Fortran dop853.f (driver dr_dop853.f for Van der Pol; Arenstorf orbit with ITOL =
// 0, RTOL = ATOL = tol, HINIT, no dense output). Counts must agree exactly: any difference in
// coefficients, error norm, step-size controller or counting convention shows up here. Also checks
// the order conditions of the coefficient tables directly.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "physics/integrators/dop853.hpp"
#include "physics/integrators/dop853_coefficients.hpp"
#include "physics/integrators/ode_test_problems.hpp"

namespace ves {
namespace {

namespace dc = dop853_coefficients;

// A row of the Butcher tableau as (stage index, coefficient) pairs.
using Row = std::vector<std::pair<int, double>>;

std::map<int, double> nodes() {
  return {{1, 0.0},    {2, dc::c2},   {3, dc::c3},   {4, dc::c4},   {5, dc::c5},   {6, dc::c6},
          {7, dc::c7}, {8, dc::c8},   {9, dc::c9},   {10, dc::c10}, {11, dc::c11}, {12, dc::c12},
          {13, 1.0},   {14, dc::c14}, {15, dc::c15}, {16, dc::c16}};
}

std::map<int, Row> matrix() {
  return {
      {2, {{1, dc::a21}}},
      {3, {{1, dc::a31}, {2, dc::a32}}},
      {4, {{1, dc::a41}, {3, dc::a43}}},
      {5, {{1, dc::a51}, {3, dc::a53}, {4, dc::a54}}},
      {6, {{1, dc::a61}, {4, dc::a64}, {5, dc::a65}}},
      {7, {{1, dc::a71}, {4, dc::a74}, {5, dc::a75}, {6, dc::a76}}},
      {8, {{1, dc::a81}, {4, dc::a84}, {5, dc::a85}, {6, dc::a86}, {7, dc::a87}}},
      {9, {{1, dc::a91}, {4, dc::a94}, {5, dc::a95}, {6, dc::a96}, {7, dc::a97}, {8, dc::a98}}},
      {10,
       {{1, dc::a101},
        {4, dc::a104},
        {5, dc::a105},
        {6, dc::a106},
        {7, dc::a107},
        {8, dc::a108},
        {9, dc::a109}}},
      {11,
       {{1, dc::a111},
        {4, dc::a114},
        {5, dc::a115},
        {6, dc::a116},
        {7, dc::a117},
        {8, dc::a118},
        {9, dc::a119},
        {10, dc::a1110}}},
      {12,
       {{1, dc::a121},
        {4, dc::a124},
        {5, dc::a125},
        {6, dc::a126},
        {7, dc::a127},
        {8, dc::a128},
        {9, dc::a129},
        {10, dc::a1210},
        {11, dc::a1211}}},
      {13,
       {{1, dc::b1},
        {6, dc::b6},
        {7, dc::b7},
        {8, dc::b8},
        {9, dc::b9},
        {10, dc::b10},
        {11, dc::b11},
        {12, dc::b12}}},
      {14,
       {{1, dc::a141},
        {7, dc::a147},
        {8, dc::a148},
        {9, dc::a149},
        {10, dc::a1410},
        {11, dc::a1411},
        {12, dc::a1412},
        {13, dc::a1413}}},
      {15,
       {{1, dc::a151},
        {6, dc::a156},
        {7, dc::a157},
        {8, dc::a158},
        {11, dc::a1511},
        {12, dc::a1512},
        {13, dc::a1513},
        {14, dc::a1514}}},
      {16,
       {{1, dc::a161},
        {6, dc::a166},
        {7, dc::a167},
        {8, dc::a168},
        {9, dc::a169},
        {13, dc::a1613},
        {14, dc::a1614},
        {15, dc::a1615}}},
  };
}

TEST(Dop853Coefficients, RowSumsEqualNodes) {
  const auto c = nodes();
  for (const auto& [stage, row] : matrix()) {
    double sum = 0.0;
    for (const auto& [j, a] : row) sum += a;
    EXPECT_NEAR(sum, c.at(stage), 1e-14) << "stage " << stage;
  }
}

TEST(Dop853Coefficients, WeightsSatisfyQuadratureAndTreeConditions) {
  const auto c = nodes();
  const auto a = matrix();
  const Row& b = a.at(13);
  // Quadrature conditions sum b_i c_i^(k-1) = 1/k for k = 1..8 (order 8).
  for (int k = 1; k <= 8; ++k) {
    double sum = 0.0;
    for (const auto& [i, bi] : b) sum += bi * std::pow(c.at(i), k - 1);
    EXPECT_NEAR(sum, 1.0 / k, 1e-14) << "k = " << k;
  }
  // Trees [[tau^k]]: sum_i b_i sum_j a_ij c_j^k = 1/((k+1)(k+2)), k = 0..6.
  for (int k = 0; k <= 6; ++k) {
    double sum = 0.0;
    for (const auto& [i, bi] : b) {
      if (i == 1) continue;
      for (const auto& [j, aij] : a.at(i)) sum += bi * aij * std::pow(c.at(j), k);
    }
    EXPECT_NEAR(sum, 1.0 / ((k + 1) * (k + 2)), 1e-14) << "k = " << k;
  }
  // The 5th-order error weights integrate polynomials of degree <= 4 to zero, degree 5 not.
  const Row er = {{1, dc::er1}, {6, dc::er6},   {7, dc::er7},   {8, dc::er8},
                  {9, dc::er9}, {10, dc::er10}, {11, dc::er11}, {12, dc::er12}};
  for (int k = 1; k <= 6; ++k) {
    double sum = 0.0;
    for (const auto& [i, e] : er) sum += e * std::pow(c.at(i), k - 1);
    if (k <= 5) {
      EXPECT_NEAR(sum, 0.0, 1e-14) << "k = " << k;
    } else {
      EXPECT_GT(std::abs(sum), 1e-5);
    }
  }
  // The 3rd-order weights on stages 1, 9, 12.
  const Row bhh = {{1, dc::bhh1}, {9, dc::bhh2}, {12, dc::bhh3}};
  for (int k = 1; k <= 3; ++k) {
    double sum = 0.0;
    for (const auto& [i, w] : bhh) sum += w * std::pow(c.at(i), k - 1);
    EXPECT_NEAR(sum, 1.0 / k, 1e-15) << "k = " << k;
  }
}

struct VdpResult {
  StepperCounters counters;
  std::vector<double> y;
  int status;
  int n_outputs;
};

// Hairer's dr_dop853.f: output every 0.1 through SOLOUT; with dense_every_step false the
// dense-output coefficients are computed only for steps containing the next output point
// (IOUT = 3 in dop853.f, XOUT <= X + H).
VdpResult run_van_der_pol(double h_initial, bool dense_every_step) {
  test::VanDerPol vdp(1e-3);
  Dop853Options options;
  options.rtol = 1e-9;
  options.atol = 1e-9;
  options.h_initial = h_initial;
  Dop853 integrator(options);
  double x_out = 0.1;
  int n_outputs = 0;
  integrator.set_step_observer(
      [&](double /*t_old*/, double t, const double* /*y*/) {
        while (t >= x_out) {
          // The dense output is evaluated exactly as the driver prints it.
          const double y0 = integrator.dense_output(0, x_out);
          const double y1 = integrator.dense_output(1, x_out);
          EXPECT_TRUE(std::isfinite(y0) && std::isfinite(y1));
          ++n_outputs;
          x_out += 0.1;
        }
        return true;
      },
      dense_every_step, [&](double /*t_old*/, double t) { return x_out <= t; });
  std::vector<double> y = {2.0, 0.0};
  double t = 0.0;
  const int status = integrator.advance_to(vdp, t, y.data(), 2.0);
  EXPECT_EQ(t, 2.0);
  return {integrator.counters(), y, status, n_outputs};
}

TEST(Dop853Reference, VanDerPolHinitDenseOnOutputSteps) {
  const VdpResult r = run_van_der_pol(0.0, false);
  ASSERT_EQ(r.status, Dop853::kSuccess);
  EXPECT_EQ(r.counters.n_function_evals, 17552);
  EXPECT_EQ(r.counters.n_steps, 1468);
  EXPECT_EQ(r.counters.n_accepted, 1345);
  EXPECT_EQ(r.counters.n_rejected, 122);
  EXPECT_NEAR(r.y[0], 1.7632345401889102, 1e-12 * 1.7632345401889102);
  EXPECT_NEAR(r.y[1], -0.83568868191466206, 1e-12 * 0.83568868191466206);
  EXPECT_EQ(r.n_outputs, 19);  // 0.1 .. 1.9; x_out = 0.1 summed 20 times exceeds 2.0
}

TEST(Dop853Reference, VanDerPolGivenInitialStepDenseEveryStep) {
  const VdpResult r = run_van_der_pol(1e-6, true);
  ASSERT_EQ(r.status, Dop853::kSuccess);
  EXPECT_EQ(r.counters.n_function_evals, 21553);
  EXPECT_EQ(r.counters.n_function_evals,
            2 + 11 * r.counters.n_steps + r.counters.n_accepted + 3 * r.counters.n_accepted);
  EXPECT_EQ(r.counters.n_steps, 1469);
  EXPECT_EQ(r.counters.n_accepted, 1348);
  EXPECT_EQ(r.counters.n_rejected, 121);
  EXPECT_NEAR(r.y[0], 1.7632345401720873, 1e-12 * 1.7632345401720873);
  EXPECT_NEAR(r.y[1], -0.83568868193019097, 1e-12 * 0.83568868193019097);
}

struct ArenstorfCase {
  double tol;
  long nfcn, nstep, naccpt, nrejct;
  double error;  // max |y(T) - y0|
};

class Dop853ArenstorfReference : public ::testing::TestWithParam<ArenstorfCase> {};

TEST_P(Dop853ArenstorfReference, CountsExactAndPeriodicityError) {
  const ArenstorfCase ref = GetParam();
  test::Arenstorf problem;
  Dop853Options options;
  options.rtol = ref.tol;
  options.atol = ref.tol;
  Dop853 integrator(options);
  const std::vector<double> y0 = test::arenstorf_y0();
  std::vector<double> y = y0;
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(problem, t, y.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  const StepperCounters& c = integrator.counters();
  EXPECT_EQ(c.n_function_evals, ref.nfcn);
  EXPECT_EQ(c.n_steps, ref.nstep);
  EXPECT_EQ(c.n_accepted, ref.naccpt);
  EXPECT_EQ(c.n_rejected, ref.nrejct);
  // The counter convention of dop853.f, and the actual number of evaluations.
  EXPECT_EQ(c.n_function_evals, 2 + 11 * c.n_steps + c.n_accepted);
  EXPECT_EQ(problem.evaluations, c.n_function_evals);  // HINIT ran: the +2 are both real
  EXPECT_NEAR(test::max_abs_difference(y, y0), ref.error, 0.01 * ref.error);
  EXPECT_EQ(integrator.stiffness_warnings(), 0);
}

INSTANTIATE_TEST_SUITE_P(Table, Dop853ArenstorfReference,
                         ::testing::Values(ArenstorfCase{1e-7, 1361, 116, 83, 32, 6.714e-4},
                                           ArenstorfCase{1e-10, 2785, 237, 176, 59, 8.554e-7},
                                           ArenstorfCase{1e-12, 4249, 359, 298, 59, 8.503e-10}));

}  // namespace
}  // namespace ves
