#pragma once
// Post-processing settings (the case file's [postproc], read by vca_casefile; docs/case-format.md,
// "## [postproc]"). SI inside; the case-file keys carry their unit (mm, T).
#include <cstddef>
#include <optional>
#include <string>

#include <vca/mesh/material_spec.hpp>


namespace vca::postproc {

struct PostprocOptions {
  /// Saturation knee for every iron region [T]; unset = each material's MaterialSpec::B_knee
  /// (1.5 T for steel 1010).
  std::optional<double> B_knee;
  /// Diameter of the averaging discs in the r-z plane [m]. 1 mm: small against the iron
  /// sections of an actuator (5-6 mm here), so it still sees where the flux crowds, and finite,
  /// so that the average has a limit under refinement where the pointwise field at a corner has
  /// none (docs/theory.md (T3.11); the mesh must be ~D/4 near the corner to resolve it).
  double disc_diameter = 1e-3;
  /// Spacing of the fixed sampling lattice over iron and magnet regions [m]; 0 = disc / 8
  /// (a 1 mm disc then holds ~50 samples; (T3.10)).
  double sample_spacing = 0;
  /// Thickness of the air band around the moving part in which the stress-tensor weight falls
  /// from 1 to 0 [m]; 0 = all the connected air (FEMM's choice). (T3.4)
  double stress_band = 3e-3;
  /// Saturation verdict (T3.16): an iron region is saturated when more than this fraction of its
  /// volume has a disc-averaged |B| above the knee [-]. 0.1: docs/theory.md (T3.16).
  double sat_threshold = 0.1;
  /// Demagnetisation margin: the magnet passes if H.d >= (1 - margin) H_knee everywhere
  /// (disc-averaged) [-]. (T3.13)
  double demag_margin = 0.1;
  /// Name of the driven (moving) coil; empty = the coil whose window moves, else the first coil.
  std::string coil;
  /// Sweep: positions per block. Blocks are the unit of parallel work and of warm-start chains,
  /// fixed independently of the thread count so that results are bit-identical for any number
  /// of threads (docs/theory.md (T3.15)).
  std::size_t block_positions = 8;
  /// Sweep: start each position from the linear extrapolation 2 A_k - A_{k-1} of the two previous
  /// solutions in its block (else from A_k).
  bool extrapolate = true;
  /// Compute L_app (T2.28: a second factorisation per position). Screening sweeps (vca verify)
  /// switch it off: L_app_mH is then NaN.
  bool apparent_inductance = true;
  /// Sweep: worker threads; 0 = vca::default_thread_count() (VCA_THREADS or the cores).
  unsigned threads = 0;

  /// The saturation knee of an iron material [T]: B_knee if set, else the material's own. The one
  /// knee of vca: the verdict, the saturation map and the renderer all use it.
  double knee(const mesh::MaterialSpec& m) const { return B_knee ? *B_knee : m.B_knee; }
  /// The lattice spacing actually used [m].
  double spacing() const { return sample_spacing > 0 ? sample_spacing : disc_diameter / 8; }
};

}  // namespace vca::postproc
