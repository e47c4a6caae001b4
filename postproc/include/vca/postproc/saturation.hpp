#pragma once
// Saturation of the iron and the operating point of the magnets (docs/theory.md (T3.10)-(T3.13)).
//   pointwise maximum  max |B_h| over the element quadrature points of a region (T3.12): at
//                      re-entrant iron corners the field is singular and this grows without bound
//                      under refinement; reported, never used for the verdict
//   knee fraction      volume fraction (2 pi r weighted) of the region with |B| > B_knee on a
//                      fixed sampling lattice (T3.10)
//   disc average       |B| averaged over discs of diameter D in the r-z plane (region-restricted,
//                      area-weighted) centred on every lattice point, and its maximum (T3.11)
//   verdict            (T3.16) an iron region is saturated when the volume fraction of it whose
//                      disc-averaged |B| exceeds the knee is above PostprocOptions::sat_threshold;
//                      the design is saturated when any iron region is. This is the one saturation
//                      verdict of vca (solve, render, sweep, verify)
//   magnet             minimum of B.d (d the magnetisation direction), disc-averaged the same way,
//                      with its location; H.d there against the material's knee H_knee with a
//                      margin (T3.13)
#include <string>
#include <vector>

#include <Eigen/Core>

#include <vca/postproc/field_sampler.hpp>
#include <vca/postproc/postproc_options.hpp>
#include <vca/solver/magnetostatic_solver.hpp>

namespace vca::postproc {

struct IronRegionReport {
  std::string region, material;
  double B_knee_T = 0;              ///< knee used [T]
  double volume_m3 = 0;             ///< lattice estimate of the region's volume [m^3]
  double fraction_above_knee = 0;   ///< (T3.10) [-]
  double B_max_T = 0;               ///< pointwise maximum over the quadrature points and lattice samples (T3.12)
  mesh::Point B_max_at{0, 0};       ///< [m]
  double B_avg_max_T = 0;           ///< maximum of the disc-averaged |B| (T3.11)
  mesh::Point B_avg_max_at{0, 0};   ///< disc centre [m]
  double B_mean_T = 0;              ///< volume mean of |B| over the region [T]
  /// (T3.16) volume fraction of the region whose disc-averaged |B| exceeds the knee [-]
  double fraction_avg_above_knee = 0;
  bool saturated = false;           ///< (T3.16) fraction_avg_above_knee > threshold
};

struct MagnetReport {
  std::string region, material;
  Eigen::Vector2d direction{0, 1};  ///< d, unit (r, z)
  double Bd_min_T = 0;              ///< pointwise minimum of B.d (quadrature points) [T]
  mesh::Point Bd_min_at{0, 0};
  double Bd_avg_min_T = 0;          ///< minimum of the disc-averaged B.d (T3.13) [T]
  mesh::Point Bd_avg_min_at{0, 0};  ///< disc centre [m]
  double Bd_mean_T = 0;             ///< volume mean of B.d over the magnet [T]
  double Hd_at_min_A_per_m = 0;     ///< H.d at the disc-averaged B of that disc [A/m]
  double H_knee_A_per_m = 0;        ///< material knee (negative; 0 = none given)
  double Hd_limit_A_per_m = 0;      ///< (1 - margin) H_knee [A/m]
  bool has_knee = false;
  bool demag_ok = true;             ///< (T3.13): Hd_at_min >= Hd_limit (always true without a knee)
};

struct SaturationReport {
  std::vector<IronRegionReport> iron;
  std::vector<MagnetReport> magnets;
  double B_max_iron_T = 0;          ///< max over iron regions of the pointwise maximum
  double B_avg_max_iron_T = 0;      ///< max over iron regions of the disc-averaged maximum
  std::string B_avg_max_region;     ///< where
  double sat_fraction = 0;          ///< iron volume above its knee / all iron volume (T3.10)
  /// The saturation verdict (T3.16): any iron region saturated; the worst region (largest
  /// fraction_avg_above_knee) and its fraction; the threshold used.
  bool saturated = false;
  std::string sat_region;
  double sat_region_fraction = 0;
  double sat_threshold = 0;
  double Bm_min_T = 0;              ///< min over magnets of Bd_avg_min_T (NaN without magnets)
  double Hm_min_A_per_m = 0;        ///< H.d at that point (NaN without magnets)
  bool demag_ok = true;
};

/// Everything that depends on the mesh only (lattices, laws, knees) is set up once; analyze()
/// then costs one evaluation of B on the lattice and a few prefix-sum passes per solution. It is
/// const and reads only the solver's mesh, laws and geometry, so several threads may call it at
/// once while other solver objects work (the sweep does).
class SaturationAnalyzer {
 public:
  /// Iron regions: MaterialSpec::is_iron() of the region's material; magnets: the problem's
  /// magnet regions. @p sv provides the mesh, laws, materials and quadrature (it must outlive
  /// the analyzer).
  SaturationAnalyzer(const solver::MagnetostaticSolver& sv, const PostprocOptions& options);

  SaturationReport analyze(const Eigen::VectorXd& A) const;
  /// Volume average of |B_h| over the quadrature points of every element [T] (NaN outside iron):
  /// the per-element saturation map.
  std::vector<double> iron_element_B(const Eigen::VectorXd& A) const;

  const FieldSampler& sampler() const { return sampler_; }
  double disc_diameter() const { return disc_; }

 private:
  const solver::MagnetostaticSolver& sv_;
  double disc_ = 1e-3, margin_ = 0.1, threshold_ = 0.1;
  std::vector<int> iron_regions_, magnet_regions_;
  std::vector<double> knee_;  ///< per iron region (aligned with iron_regions_)
  std::vector<Eigen::Vector2d> direction_;  ///< per magnet region
  std::vector<double> H_knee_;              ///< per magnet region [A/m] (0 = none)
  FieldSampler sampler_;
};

}  // namespace vca::postproc
