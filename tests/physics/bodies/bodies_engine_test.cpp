// Unit tests of ves::BodiesEngine: parameters, periodic task, delta-v, determinism over
// OpenMP thread counts, state copy -> bitwise identical continuation, blow-up handling.
#include "physics/bodies/bodies_engine.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "physics/bodies/bodies_test_util.hpp"
#include "physics/bodies/model_error.hpp"

namespace {

using ves::test::expect_error;
using ves::test::point;

using ves::BodiesEngine;
using ves::BodyHandle;
using ves::BodyProperties;
using ves::Vec3;

// A chain of n point masses plus rigid boxes on every 10th link, with hysteresis and
// damping, in orbit: enough bodies and forces for the parallel path.
void build_chain(BodiesEngine& e, int n) {
  ves::EngineParamsUpdate up;
  up.dt = 0.5;
  up.planetGM = 1e3;
  e.set_params(up);
  std::vector<BodyHandle> b;
  for (int i = 0; i < n; ++i) {
    const Vec3 r(100.0 + i, 0.01 * std::sin(i), 0.0);
    if (i % 10 == 5) {
      BodyProperties p = point(2.0, r, Vec3(0, 0.01 * std::sin(0.3 * i), 0));
      p.boxsize = Vec3(0.3, 0.2, 0.1);
      p.omega = Vec3(0.01, 0.02, 0.03);
      b.push_back(e.create_body("box", p));
    } else {
      b.push_back(e.create_body("pointmass", point(1.0, r, Vec3(0, 0.01 * std::sin(0.3 * i), 0))));
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    ves::InteractionForceProperties fp;
    fp.springconst = 20.0;
    fp.r0 = 0.9;
    fp.dampconst = 0.01;
    if (i % 3 == 0) fp.rel_lossmodulus = 0.02;
    // Off-centre attachments on the boxes only (point masses take none).
    const Vec3 ra = i % 10 == 5 ? Vec3(0.05, 0, 0) : Vec3::Zero();
    const Vec3 rb = (i + 1) % 10 == 5 ? Vec3(-0.05, 0, 0) : Vec3::Zero();
    e.define_interaction_force(b[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i + 1)],
                               ra, rb, fp);
  }
}

TEST(BodiesEngine, ParamsHaveSeedDefaultsAndPartialUpdates) {
  BodiesEngine e;
  EXPECT_EQ(e.params().eps_rel, 1e-7);
  EXPECT_EQ(e.params().eps_abs, 1e-10);
  EXPECT_EQ(e.params().dt_s, 0.5);
  EXPECT_EQ(e.params().tmax_s, -1.0);
  EXPECT_EQ(e.params().planetGM_m3_s2, 0.0);
  ves::EngineParamsUpdate u;
  u.dt = 2.0;
  e.set_params(u);
  ves::EngineParamsUpdate v;
  v.gxx = 1e-6;
  e.set_params(v);
  EXPECT_EQ(e.params().dt_s, 2.0);  // kept by the second call
  EXPECT_EQ(e.params().gxx_s2, 1e-6);
  EXPECT_EQ(e.integrator().options().rtol, 1e-7);
  ves::EngineParamsUpdate bad;
  bad.eps_rel = 1e-9;
  bad.dt = -1.0;
  expect_error([&] { e.set_params(bad); }, {"set_params", "dt = -1"});
  EXPECT_EQ(e.params().eps_rel, 1e-7);  // nothing applied
}

TEST(BodiesEngine, PeriodicTaskRunsEveryDtBeforeTheIntegratorAndDeltaVIntegratesFext) {
  BodiesEngine e;
  const BodyHandle a = e.create_body("pointmass", point(1.0, Vec3::Zero()));
  const BodyHandle b = e.create_body("pointmass", point(3.0, Vec3(1, 0, 0)));
  e.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), {});
  std::vector<double> times;
  e.set_periodic_task([&](double t) {
    times.push_back(t);
    // The force applies from this tick on: 0.4 N on a for t < 1, then 0.
    e.set_external_force(a, Vec3(t < 1.0 ? 0.4 : 0.0, 0, 0));
  });
  ves::EngineParamsUpdate u;
  u.tmax = 2.0;
  e.set_params(u);
  e.run();
  EXPECT_EQ(e.time(), 2.0);
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[0], 0.0);
  EXPECT_EQ(times[3], 1.5);
  // delta-v = 0.4 N / 4 kg * 1 s along x.
  EXPECT_NEAR(e.delta_v().x(), 0.1, 1e-15);
  EXPECT_EQ(e.delta_v().y(), 0.0);
  // The CM velocity agrees (internal forces cancel).
  const double vcm = (1.0 * e.body_data(a).v_m_s.x() + 3.0 * e.body_data(b).v_m_s.x()) / 4.0;
  EXPECT_NEAR(vcm, 0.1, 1e-12);
  ves::EngineParamsUpdate never;
  never.tmax = -1.0;
  e.set_params(never);
  expect_error([&] { e.run(); }, {"run", "tmax"});
}

TEST(BodiesEngine, ResultsAreBitwiseIdenticalForOneAndTwoThreads) {
  std::uint64_t hash[2] = {0, 0};
  for (int threads = 1; threads <= 2; ++threads) {
    omp_set_num_threads(threads);
    BodiesEngine e;
    build_chain(e, 300);
    for (int s = 0; s < 2; ++s) e.step(0.25);
    hash[threads - 1] = e.state_hash();
  }
  omp_set_num_threads(2);
  EXPECT_EQ(hash[0], hash[1]);
}

TEST(BodiesEngine, CopiedStateContinuesBitwiseIdentically) {
  BodiesEngine a;
  build_chain(a, 40);
  auto task_for = [](BodiesEngine& e) {
    return [&e](double t) {
      const BodyHandle first = e.model().body_handles().front();
      e.set_external_force(first, Vec3(0.01 * std::cos(t), 0, 0));
    };
  };
  a.set_periodic_task(task_for(a));
  for (int s = 0; s < 3; ++s) a.step();
  BodiesEngine b;
  b.restore_state(a.state());
  b.set_periodic_task(task_for(b));
  EXPECT_EQ(a.state_hash(), b.state_hash());
  for (int s = 0; s < 3; ++s) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.model().state(), b.model().state());
  EXPECT_EQ(a.integrator().counters().n_function_evals, b.integrator().counters().n_function_evals);
  // Without the saved integrator state (fresh step-size selection) the run differs: the test
  // above is not trivially true.
  BodiesEngine c;
  ves::EngineState s = a.state();
  for (int i = 0; i < 2; ++i) a.step();
  s.integrator = ves::Dop853::CarriedState{};
  c.restore_state(s);
  c.set_periodic_task(task_for(c));
  for (int i = 0; i < 2; ++i) c.step();
  EXPECT_NE(a.state_hash(), c.state_hash());
}

TEST(BodiesEngine, BlowUpNamesTimeAndBodyAndKeepsTheLastGoodState) {
  BodiesEngine e;
  ves::EngineParamsUpdate u;
  u.planetGM = 1.0;
  e.set_params(u);
  const BodyHandle a = e.create_body("pointmass", point(1.0, Vec3(1, 0, 0), Vec3(0, 1, 0)));
  for (int i = 0; i < 2; ++i) e.step();
  const std::vector<double> good = e.model().state();
  const double t_good = e.time();
  // A second body exactly at the planet's centre: the gravity is 0/0.
  const BodyHandle b = e.create_body("pointmass", point(1.0, Vec3::Zero()));
  const std::vector<double> before = e.model().state();
  expect_error([&] { e.step(); }, {"step", "t = 1", "body 2"});
  EXPECT_EQ(e.model().state(), before);
  EXPECT_EQ(e.time(), t_good);
  // Removing the culprit lets the run go on from the kept state.
  e.destroy_body(b);
  EXPECT_EQ(e.model().state(), good);
  e.step();
  EXPECT_GT(e.time(), t_good);
  EXPECT_TRUE(e.body_data(a).r_m.allFinite());
}

TEST(BodiesEngine, BadHandlesAndTypesAreClearErrors) {
  BodiesEngine e;
  expect_error([&] { e.create_body("sphere", point(1.0, Vec3::Zero())); },
               {"create_body", "unknown body type", "sphere"});
  const BodyHandle a = e.create_body("pointmass", point(1.0, Vec3::Zero()));
  e.destroy_body(a);
  expect_error([&] { e.set_external_force(a, Vec3(1, 0, 0)); },
               {"set_external_force", "destroyed body"});
  expect_error([&] { e.add_external_force(BodyHandle{42}, Vec3(1, 0, 0)); },
               {"add_external_force", "42", "not a known body"});
  expect_error([&] { e.force_value(ves::ForceHandle{3}); }, {"force_value", "not a known"});
  ves::EngineState bad = e.state();
  bad.time_s = NAN;
  expect_error([&] { e.restore_state(bad); }, {"restore_state", "time"});
}

// The seed's API allows any rA/rB. A point mass has no attitude, so its offset is ignored (the
// force acts at its centre of mass) and the engine warns once; a rigid body's offset is used.
TEST(BodiesEngine, PointMassOffsetsAreIgnoredWithOneWarning) {
  std::uint64_t hash[2] = {0, 0};
  for (int with_offsets = 0; with_offsets <= 1; ++with_offsets) {
    BodiesEngine e;
    std::vector<std::string> seen;
    e.set_warning_handler([&](const std::string& m) { seen.push_back(m); });
    const BodyHandle a = e.create_body("pointmass", point(1.0, Vec3::Zero(), Vec3(0, 0.2, 0)));
    const BodyHandle b = e.create_body("pointmass", point(2.0, Vec3(1, 0, 0)));
    BodyProperties bp = point(3.0, Vec3(2, 0, 0));
    bp.boxsize = Vec3(0.2, 0.4, 0.6);
    const BodyHandle c = e.create_body("box", bp);
    ves::InteractionForceProperties fp;
    fp.springconst = 5.0;
    fp.r0 = 0.8;
    const Vec3 off = with_offsets ? Vec3(0, 0.3, -0.1) : Vec3::Zero();
    e.define_interaction_force(a, b, off, off, fp);
    // b (point mass) with an offset, c (box) with a real one.
    e.define_interaction_force(b, c, 2.0 * off, Vec3(-0.1, 0.05, 0), fp);
    for (int s = 0; s < 6; ++s) e.step();
    hash[with_offsets] = e.state_hash();
    EXPECT_EQ(e.model().snapshot().forces[0].rA_body_m, Vec3::Zero());  // stored as used
    if (with_offsets) {
      ASSERT_EQ(seen.size(), 1u);  // once, however many offsets were ignored
      EXPECT_EQ(e.warnings(), seen);
      EXPECT_EQ(e.ignored_point_mass_offsets(), 2u);
      for (const char* part :
           {"define_interaction_force", "rA", "point mass 1", "ignored", "centre of mass"})
        EXPECT_NE(seen[0].find(part), std::string::npos) << part << " in: " << seen[0];
    } else {
      EXPECT_TRUE(seen.empty());
      EXPECT_EQ(e.ignored_point_mass_offsets(), 0u);
    }
  }
  EXPECT_EQ(hash[0], hash[1]);  // the ignored offsets changed nothing
}

// DOP853's stiffness detection reaches the user of the engine as a warning, not only as a
// counter: two 1 kg masses held apart by external forces of 10 N against a spring-damper
// (k = 10 N/m, D = 2000 N s/m). The tension stays near 10 N (taut, so the damper is linear):
// the fast mode lambda = -D / mu = -4000 1/s limits the explicit step far below what the slow
// creep (lambda = -k / D) needs.
TEST(BodiesEngine, StiffnessDetectionIsAWarning) {
  BodiesEngine e;
  std::vector<std::string> seen;
  e.set_warning_handler([&](const std::string& m) { seen.push_back(m); });
  ves::EngineParamsUpdate u;
  u.eps_rel = 1e-6;
  u.eps_abs = 1e-6;
  e.set_params(u);
  const BodyHandle a = e.create_body("pointmass", point(1.0, Vec3::Zero()));
  const BodyHandle b = e.create_body("pointmass", point(1.0, Vec3(1.5, 0, 0), Vec3(1e-3, 0, 0)));
  ves::InteractionForceProperties fp;
  fp.springconst = 10.0;
  fp.r0 = 1.0;
  fp.dampconst = 2000.0;
  e.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), fp);
  e.set_external_force(a, Vec3(-10, 0, 0));
  e.set_external_force(b, Vec3(10, 0, 0));
  for (int s = 0; s < 8 && seen.empty(); ++s) e.step();
  EXPECT_GE(e.integrator().stiffness_warnings(), 1)
      << e.integrator().counters().n_accepted << " accepted, "
      << e.integrator().counters().n_rejected << " rejected";
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(e.warnings(), seen);
  EXPECT_NE(seen[0].find("stiff at t = "), std::string::npos) << seen[0];
  EXPECT_NE(seen[0].find("step"), std::string::npos) << seen[0];
  // A non-stiff run gives none.
  BodiesEngine calm;
  calm.create_body("pointmass", point(1.0, Vec3::Zero(), Vec3(1, 0, 0)));
  for (int s = 0; s < 8; ++s) calm.step();
  EXPECT_TRUE(calm.warnings().empty());
}

}  // namespace
