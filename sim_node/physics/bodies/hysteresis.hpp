// Rate-independent (hysteretic) damping of an interaction force as a generalised Maxwell model.
//
// A constant loss factor eta over a band of periods [T_min, T_max] is not causal by itself
// (Kramers-Kronig); it is approximated causally by M Maxwell elements (a spring k w_i in series
// with a dashpot of relaxation time tau_i) in parallel with the main spring k. With e the spring
// extension, each element has one internal state s_i [m] (the stretch of its spring):
//     d s_i / dt = d e / dt - s_i / tau_i,     force_i = k w_i s_i.
// For e = e0 exp(i w t) the complex stiffness is
//     K(w) = k [1 + sum_i w_i (i w tau_i) / (1 + i w tau_i)] = K'(w) + i K''(w),
// and a free oscillation loses, per cycle, Delta E = 2 pi (K''/K') E_stored. The weights w_i are
// fitted by (ridge-regularised) least squares so that K''(w) / K'(w) = eta on a log grid of
// frequencies covering the elements' span; tau_i are log-spaced, two per decade, from
// T_min / (2 pi sqrt(10)) to T_max / (2 pi) * sqrt(10) (half a decade beyond the band at each
// end, so the loss factor is flat up to the band edges and falls off outside).
// References: N.W. Tschoegl, "The Phenomenological Theory of Linear Viscoelastic Behavior",
// Springer 1989 (generalised Maxwell model); H.-J. Liu et al. / Emmerich & Korn, Geophysics 52
// (1987) 1252 (constant-Q approximation by relaxation mechanisms).
#pragma once

#include <vector>

namespace ves {

struct MaxwellSpectrum {
  std::vector<double> relaxation_time_s;   // tau_i [s], increasing
  std::vector<double> relative_stiffness;  // w_i = k_i / k [-], all > 0
  std::size_t size() const { return relaxation_time_s.size(); }
};

// The spectrum for loss factor eta (0 < eta <= 1) over periods [shortest_period_s,
// longest_period_s]. Throws ves::ModelError (naming `call`) for bad arguments or if no positive
// weights reproduce eta (eta too large).
MaxwellSpectrum fit_constant_loss_spectrum(double eta, double shortest_period_s,
                                           double longest_period_s, const char* call);

// K'(w)/k and K''(w)/k of the spring plus the spectrum at angular frequency w [rad/s].
void complex_stiffness(const MaxwellSpectrum& spectrum, double angular_frequency_rad_s,
                       double* storage_relative, double* loss_relative);

// K''/K' at angular frequency w: the loss factor a free oscillation at that frequency sees.
double loss_factor(const MaxwellSpectrum& spectrum, double angular_frequency_rad_s);

}  // namespace ves
