// The small interface of vesvision's time integrators for a first-order ODE system: DOP853
// (the bodies engine's integrator) implements it. The string engine does not use it: it has
// its own velocity-Verlet loop over the tether grid (physics/string/string_rig.cpp).
#pragma once

#include <cstddef>
#include <string>

namespace ves {

// A first-order system y' = f(t, y) of fixed dimension.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t dimension() const = 0;
  // Writes f(t, y) into dydt (both of length dimension()).
  virtual void derivative(double t, const double* y, double* dydt) = 0;
};

// Work counters, with the meaning of Hairer's dop853 (NFCN, NSTEP, NACCPT, NREJCT).
struct StepperCounters {
  long n_function_evals = 0;  // NFCN
  long n_steps = 0;           // NSTEP: all steps computed, accepted or rejected
  long n_accepted = 0;        // NACCPT
  long n_rejected = 0;        // NREJCT (rejections of the very first step not counted)
};

// Advances an OdeSystem in time. Implementations keep whatever they carry between calls (step
// size, first-same-as-last stage) so that successive advance_to() calls continue one
// integration; invalidate_rhs() must be called when the right-hand side changed between calls
// (e.g. a periodic task changed forces), so that no stale stage is reused.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual std::string name() const = 0;
  virtual int order() const = 0;
  // Integrates from t to t_end in place; returns 0 on success, a negative code on failure.
  virtual int advance_to(OdeSystem& system, double& t, double* y, double t_end) = 0;
  virtual void invalidate_rhs() = 0;
  virtual const StepperCounters& counters() const = 0;
};

}  // namespace ves
