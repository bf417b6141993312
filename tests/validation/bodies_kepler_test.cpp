// Validation: a Kepler orbit under planetGM (e = 0.6, a = 1, GM = 1, period 2 pi) closes after
// 100 orbits; energy and angular momentum are conserved. Tight tolerance (eps 1e-13).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/bodies/bodies_engine.hpp"

namespace {

TEST(BodiesValidation, KeplerOrbitClosesAfter100Orbits) {
  const double gm = 1.0, a = 1.0, ecc = 0.6;
  const double period = 2.0 * 3.141592653589793 * std::sqrt(a * a * a / gm);
  const double r_peri = a * (1.0 - ecc);
  const double v_peri = std::sqrt(gm / a * (1.0 + ecc) / (1.0 - ecc));
  ves::BodiesEngine e;
  ves::EngineParamsUpdate p;
  p.eps_rel = 1e-13;
  p.eps_abs = 1e-15;
  p.dt = period;  // one periodic tick per orbit
  p.planetGM = gm;
  e.set_params(p);
  ves::BodyProperties s;
  s.mass = 1.0;
  s.rCM = ves::Vec3(r_peri, 0, 0);
  s.v = ves::Vec3(0, v_peri, 0);
  const ves::BodyHandle h = e.create_body("pointmass", s);
  const double e0 = e.model().kinetic_energy_J() + e.model().potential_energy_J(0.0);
  for (int orbit = 0; orbit < 100; ++orbit) e.step();
  const ves::BodyData d = e.body_data(h);
  const double closure = (d.r_m - s.rCM.value()).norm() / r_peri;
  const double e1 = e.model().kinetic_energy_J() + e.model().potential_energy_J(e.time());
  const double h1 = d.r_m.cross(d.v_m_s).z();
  // Measured 1.0e-8 (the along-track phase error accumulates linearly over the orbits).
  EXPECT_LT(closure, 3e-8) << "closure " << closure;
  EXPECT_LT(std::abs(e1 / e0 - 1.0), 1e-10);
  EXPECT_LT(std::abs(h1 / (r_peri * v_peri) - 1.0), 1e-10);
  RecordProperty("closure_relative", std::to_string(closure));
}

}  // namespace
