#pragma once
// Analog servo amplifier (transconductance stage), paper section 3.2 and 5.1, eq. (18)-(21).
// docs/theory.md (T6.2)-(T6.5). The circuit that reproduces (18) exactly:
//   stage 1 (TL072, inverting low-pass):   V1 = -(Z1/R1) V,      Z1 = R3 || C2          (19)
//   stage 2 (TL072, inverting PI error amp): V2 = -Z2 (V1/R5 + V_A/R7),  Z2 = R6 + 1/(s C7)  (20)
//   power stage (OPA548, non-inverting):   V_o = G V2,  G = 1 + R10/R9
//   coil Z_c = R + L s (21) from V_o to the sense node A; R8 (sense, 1 ohm) from A to ground;
//   R7 from A to stage 2's virtual ground, so the coil sees R7 || R8.
// Eliminating V1, V2, V_A with ideal op-amp laws gives (18):
//   I/V = (Z1/(R1 R5)) * Z2 (R7+R8) G / (Z2 R8 G + Z_c (R7+R8) + R7 R8).
// In the time domain the states are V1 (across C2) and v_C7; the coil current I is the coil's
// state (electrical model (22)). Op-amp output limits: stage 2 clamps at +-opamp_rail (its
// inverting node then leaves virtual ground and is solved from KCL), the power stage at
// +-power_rail. Stage 1 never reaches its rail for |V| <= 1.1 V (|V1| <= 1.9 V).
#include <complex>

namespace vca::dynamics {

enum class AmplifierModel {
  Circuit,  ///< the circuit above, states V1, v_C7 (default)
  Ideal,    ///< I = gain * V instantly (no electrical dynamics; G(s) of (17) exactly)
};

/// Component values. The paper gives none: these are chosen (docs/theory.md section 6.2) for
/// DC gain 1.7 A/V exactly and a closed-loop current bandwidth above 10 kHz for
/// 1 mH <= L <= 50 mH with the paper's 1 ohm sense resistor.
struct AmplifierParams {
  AmplifierModel model = AmplifierModel::Circuit;
  double R1 = 10e3;       ///< stage 1 input [ohm]
  double R3 = 1.7 * 10e3 * 1e3 * 1.0 / 1001.0;  ///< stage 1 feedback [ohm] = 1.7 R1 R5 R8/(R7+R8)
                                                ///< = 16983.017 ohm: DC gain exactly 1.7 A/V
  double C2 = 150e-12;    ///< stage 1 feedback capacitor [F]: pole 1/(2 pi R3 C2) = 62.5 kHz
  double R5 = 1e3;        ///< stage 2 command input [ohm]
  double R6 = 330e3;      ///< stage 2 PI proportional part [ohm]
  double C7 = 3.3e-9;     ///< stage 2 PI capacitor [F]: zero 1/(2 pi R6 C7) = 146 Hz
  double R7 = 1e3;        ///< stage 2 current-feedback input from the sense node [ohm]
  double R8 = 1.0;        ///< sense resistor [ohm] (paper: 1 ohm, 10 W)
  double R9 = 1e3;        ///< power stage gain-setting resistor to ground [ohm]
  double R10 = 20e3;      ///< power stage feedback resistor [ohm]: G = 21
  double opamp_rail = 13.5;   ///< TL072 output limit [V] (+-15 V supply)
  double power_rail = 27.0;   ///< OPA548 output limit [V] (+-30 V supply, 3 V headroom)
  double ideal_gain = 1.7;    ///< [A/V], AmplifierModel::Ideal only

  double G() const { return 1.0 + R10 / R9; }
  /// DC transconductance I/V at s -> 0 of (18) [A/V]: (R3/(R1 R5)) (R7+R8)/R8.
  double dc_gain() const { return R3 / (R1 * R5) * (R7 + R8) / R8; }
  /// Throws InputError (file, key "dynamics.amplifier") if a value is not positive.
  void validate(const std::string& file) const;
};

/// Eq. (18) evaluated at complex frequency @p s for coil resistance @p R [ohm] and inductance
/// @p L [H] [A/V]. Independent of the time-domain code (it is the paper's formula).
std::complex<double> amplifier_transfer(const AmplifierParams& a, std::complex<double> s, double R,
                                        double L);

/// -3 dB bandwidth [Hz] of (18) for given R, L: bisection on |H(j 2 pi f)| = |H(0)|/sqrt(2)
/// after scanning upward from 1 Hz (the response is low-pass).
double amplifier_bandwidth_Hz(const AmplifierParams& a, double R, double L);

/// The circuit's algebraic variables for given states and input.
struct AmplifierNodes {
  double V_A;   ///< sense node voltage [V]
  double V2;    ///< stage 2 output [V]
  double V_o;   ///< power stage output [V]
  double i_f;   ///< current through Z2 into stage 2's inverting node [A] (= C7 dv_C7/dt)
  bool stage2_saturated;
  bool power_saturated;
};
/// Solve KCL at stage 2's inverting node and at the sense node (ideal op-amps) for states
/// V1 [V], v_C7 [V], coil current I [A].
AmplifierNodes solve_amplifier(const AmplifierParams& a, double V1, double vC7, double I);

/// dV1/dt of stage 1 [V/s] for command @p V [V]: C2 dV1/dt = -V/R1 - V1/R3.
inline double stage1_rate(const AmplifierParams& a, double V, double V1) {
  return (-V / a.R1 - V1 / a.R3) / a.C2;
}

}  // namespace vca::dynamics
