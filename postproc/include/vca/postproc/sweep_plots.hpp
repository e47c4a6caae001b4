#pragma once
// PNG charts of a sweep (issue 16), drawn through the shared chart code (vca::plot, private to
// postproc): the paper's Figs. 8 and 9 and the saturation/demagnetisation checks over the stroke.
//
//   force.png            F(x) three ways: Lorentz (T3.1), weighted stress tensor (T3.2), virtual
//                        work dW'/dx (T3.5), with the requirement F_required when known
//   force_constant.png   K(x) = F/I against k_B(x) = d psi_magnet / dx (T3.8)
//   inductance.png       L_inc(x) (T2.27) and L_app(x) (T2.28; absent when not computed)
//   iron_saturation.png  per iron region: the disc-averaged maximum |B| (T3.11) against its knee,
//                        and the volume fraction above the knee (T3.16) against the threshold
//   magnet.png           per magnet: the disc-averaged minimum B.d (T3.13), and H.d there against
//                        H_knee and the limit (1 - margin) H_knee (absent without magnets)
// Several currents: one curve per current (the colour names the current). Failed positions
// (status != 0) are gaps in the lines.
#include <optional>
#include <string>
#include <vector>

#include <vca/common/output_dir.hpp>
#include <vca/postproc/sweep.hpp>

namespace vca::postproc {

struct SweepPlotOptions {
  /// The force requirement [N] (the case's design F_N, paper g3), drawn on force.png; unset: none.
  std::optional<double> F_required;
  int width = 1000, height = 600;  ///< one panel [px]; two-panel charts are 1.6 x as wide
};

/// Write the charts above as `<prefix><name>.png`; returns the names written, in the order above
/// (iron_saturation.png needs an iron region, magnet.png a magnet). Throws InputError for a size
/// outside what vca::plot draws.
std::vector<std::string> write_sweep_plots(common::OutputDir& out, const std::string& prefix, const SweepResult& r,
                                           const SweepPlotOptions& options = {});

}  // namespace vca::postproc
