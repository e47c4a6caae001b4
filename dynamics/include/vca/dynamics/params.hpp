#pragma once
// All parameters of the time-domain model, in SI (the case file's [dynamics] section, read by
// vca_casefile; docs/case-format.md, "[dynamics]"). Defaults are the paper's Table 4 and
// section 5.5.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <vca/dynamics/amplifier.hpp>
#include <vca/dynamics/signal.hpp>
#include <vca/dynamics/tables.hpp>
#include <vca/dynamics/thermal.hpp>

namespace vca::dynamics {

/// The coil EMF and force.                                   docs/theory.md (T6.6)-(T6.8)
enum class EmfModel {
  Paper,             ///< E = R I + k_B v + L dI/dt (22), F = K I (24), as printed
  EnergyConsistent,  ///< E = R I + k_B v + d(L I)/dt, F = K I + (1/2) L'(x) I^2
};

struct MechanicalParams {
  double m = 523.8e-3;    ///< moving mass [kg] (Table 4: 523.8 g)
  double c = 9.622;       ///< viscous damping [N s/m] (Table 4)
  double k_s = 62.938;    ///< spring constant [N/m] (Table 4 prints the unit as N s/m)
  double x_min = 0.0;     ///< lower end stop [m] (Table 4: 0 mm)
  double x_max = 65e-3;   ///< upper end stop [m] (Table 4: 65 mm)
  std::optional<double> k_B;  ///< constant back-EMF constant [V s/m]; unset: k_B(x) = K(x)
};

/// Digital lead controller C(z) = gain (z - zero)/(z - pole), paper section 5.5.
struct ControllerParams {
  bool closed_loop = true;  ///< false: the input signal is the command voltage itself
  double gain = 2.5372;     ///< [V/mm]: the input is the position error in millimetres
  double zero = 0.9882;
  double pole = 0.4212;
  double Ts = 1e-3;         ///< sample time [s] (the paper gives none)
  double u_max = 1.1;       ///< command saturation [V] (paper: +-1.1 V)
  int adc_bits = 0;         ///< 0: ideal position sensor; 12 for the STM32's ADC
  double adc_range = 100e-3;  ///< potentiometer full scale [m] (paper: 100 mm)
  int dac_bits = 0;         ///< 0: ideal DAC; 12 for the STM32's DAC over [-dac_fs, +dac_fs]
  double dac_full_scale = 1.1;  ///< [V]
  double noise_sigma = 0.0; ///< sensor noise, Gaussian, standard deviation [m]
  std::uint64_t seed = 1;   ///< noise seed (runs are bit-for-bit reproducible)
};

struct SimOptions {
  double duration = 2.0;    ///< [s]
  double rtol = 1e-6;       ///< relative error tolerance of the integrator
  int output_every = 1;     ///< write every n-th sample instant to sim.csv
};

struct DynamicsParams {
  MechanicalParams mech;
  AmplifierParams amp;
  ThermalParams thermal;
  ControllerParams ctrl;
  SimOptions sim;
  EmfModel emf = EmfModel::Paper;
  InductanceKind L_kind = InductanceKind::Auto;
  Signal input;             ///< reference [m] (closed loop) or command [V] (open loop)
  LoadForce load;           ///< F_E(t) [N]
  double x0 = 0.0;          ///< initial position [m]
  double T0 = 298.15;       ///< initial coil temperature [K]
  std::filesystem::path tables_csv;  ///< absolute path, empty if the case names none

  /// The paper's set-up: Table 4, the 50 mm step, T_inf = T0 = 25 C, F_E = 0.
  static DynamicsParams paper_defaults();
  /// The coil current the amplifier commands at full command [A]: u_max times the DC
  /// transconductance (the circuit's (R3/(R1 R5))(R7+R8)/R8, or the ideal gain): 1.87 A for the
  /// paper's 1.1 V x 1.7 A/V. The circuit's current overshoots it only in transients.
  double current_limit() const {
    return ctrl.u_max * (amp.model == AmplifierModel::Ideal ? amp.ideal_gain : amp.dc_gain());
  }
};

}  // namespace vca::dynamics
