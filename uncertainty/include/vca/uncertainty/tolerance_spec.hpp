#pragma once
// The tolerances of a design (`[tolerance]` in a case file, docs/case-format.md; docs/theory.md
// 7.1): which built quantities scatter, by how much and how. SI inside: lengths in m, relative
// tolerances as fractions; casefile/ converts mm and per cent once.
#include <cstdint>
#include <string>
#include <vector>

namespace vca::uncertainty {

/// A toleranced quantity of the built actuator (docs/theory.md T7.2 says how each is applied).
enum class Parameter {
  Br,             ///< magnet remanence B_r (relative)
  BHScale,        ///< the core material's B-H curve: B(H) and its knee scaled (relative)
  Gap,            ///< radial air gap g: the shell's inner radius r + g moves, the coil does not [m]
  CoilPosition,   ///< radial position of the (rigid) coil in the gap [m]
  CoreRadius,     ///< core / pole radius r [m]
  MagnetRadius,   ///< magnet radius r_m [m]
  MagnetLength,   ///< magnet length l_m [m]
  PoleThickness,  ///< pole-piece thickness l [m]
  PlateThickness, ///< bottom plate thickness x1 [m]
  ShellThickness, ///< outer shell radial thickness x2 [m]
  YokeHeight,     ///< lower yoke height x3 [m]
};

/// Case-file name of a parameter ("Br", "bh_scale", "g", "coil_position", "r", "r_m", "l_m",
/// "l", "x1", "x2", "x3") and whether it is relative (per cent) or a length (mm).
struct ParameterInfo {
  Parameter parameter;
  const char* name;
  bool relative;  ///< true: plus_minus_pct; false: plus_minus_mm
  const char* what;
};
const std::vector<ParameterInfo>& parameter_table();
const ParameterInfo& info(Parameter p);

enum class Distribution {
  Uniform,  ///< uniform on [-t, +t]
  Normal,   ///< normal, sigma = t / sigmas (t is the +-sigmas band; 3 by default)
};

struct Tolerance {
  Parameter parameter = Parameter::Br;
  Distribution distribution = Distribution::Uniform;
  double plus_minus = 0;  ///< t: a fraction (relative parameters) or [m]; > 0
  double sigmas = 3;      ///< normal only: t = sigmas x sigma

  /// The deviation at probability @p u in (0, 1) (inverse CDF, T7.1): uniform t (2u - 1),
  /// normal (t / sigmas) Phi^-1(u).
  double deviation(double u) const;
  /// The column name of the deviation in tolerance.csv: d_<name>_pct or d_<name>_mm.
  std::string column() const;
  /// The deviation in case units (per cent or mm).
  double to_case_units(double d) const;
};

/// The sampling of a tolerance study.
enum class Sampling {
  LatinHypercube,  ///< seeded LHS (T7.1): one sample in each of n equal-probability strata per parameter
};

struct ToleranceSpec {
  std::vector<Tolerance> tolerances;  ///< each parameter at most once
  std::size_t samples = 64;           ///< Monte-Carlo samples (the nominal design is run besides)
  std::uint64_t seed = 1;
  std::size_t positions = 14;         ///< screening positions per sample (as vca verify)
  Sampling sampling = Sampling::LatinHypercube;
};

/// Most samples accepted (`--samples`, [tolerance] samples): 10^5 screening sweeps are ~40 CPU
/// hours on the paper case; the estimate refuses costlier studies before work starts.
inline constexpr std::size_t max_samples = 100000;

}  // namespace vca::uncertainty
