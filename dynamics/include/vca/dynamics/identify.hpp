#pragma once
// Identification of the open-loop second-order model (17) from command/position data (paper
// section 4.2):  G(s) = K / (s^2 + a1 s + a0),  a1 = c/m, a0 = k_s/m,  x in mm, V in volts.
// Output-error fit: the model is discretised exactly for the data's ZOH command (matrix
// exponential), simulated from x(0) = x_0 (fitted), v(0) = 0, and the sum of squared position
// errors is minimised with NLopt's BOBYQA over log K, log a1, log a0 (positivity) and x_0,
// started from an equation-error (ARX) estimate. Standard errors from the Gauss-Newton
// covariance s^2 (J^T J)^-1 at the optimum.                       docs/theory.md (T6.24)
#include <filesystem>
#include <vector>

namespace vca::dynamics {

struct IdentData {
  std::vector<double> t;  ///< [s], uniformly spaced
  std::vector<double> V;  ///< command [V], held between samples
  std::vector<double> x;  ///< position [mm]
};

struct IdentResult {
  double K = 0, a1 = 0, a0 = 0, x0 = 0;        ///< [mm/(V s^2)], [1/s], [1/s^2], [mm]
  double se_K = 0, se_a1 = 0, se_a0 = 0;       ///< standard errors, same units
  double rms_residual = 0;                     ///< [mm]
  double fit_percent = 0;                      ///< 100 (1 - |e|/|x - mean x|)
  int evaluations = 0;
  std::vector<double> x_fit;                   ///< model output [mm]
  double omega_n() const;                      ///< sqrt(a0) [rad/s]
  double zeta() const;                         ///< a1 / (2 sqrt(a0))
};

/// Read t_s, V_cmd_V, x_mm from a CSV; InputError if columns are missing or t not uniform.
IdentData read_ident_data(const std::filesystem::path& file);

/// Simulate G(s) with ZOH input exactly at the data's sample instants [mm].
std::vector<double> simulate_second_order(double K, double a1, double a0, double x0,
                                          const std::vector<double>& V, double Ts);

/// Fit; throws SolverError if the optimiser fails.
IdentResult identify_second_order(const IdentData& d);

}  // namespace vca::dynamics
