#pragma once
// One toleranced actuator: the nominal [cvca] and materials with a set of deviations applied
// as the parts would be built (docs/theory.md T7.2).
#include <map>
#include <string>
#include <vector>

#include <vca/mesh/cvca.hpp>
#include <vca/mesh/material_spec.hpp>
#include <vca/uncertainty/tolerance_spec.hpp>

namespace vca::uncertainty {

struct PerturbedDesign {
  mesh::CvcaParams cvca;                              ///< the built geometry; cvca.validate() may refuse it
  std::map<std::string, mesh::MaterialSpec> materials;  ///< the materials with Br / B-H scaled
};

/// Apply deviations @p d (d[k] belongs to @p tolerances[k]; fractions or [m]) to @p nominal
/// (T7.2). The parts are independent, as on the bench:
///  - the current per turn stays the nominal one (the amplifier's), I = nominal.current();
///  - the coil is rigid: its inner and outer radii r + c_in, r + g - c_out stay, moved together
///    by a coil_position deviation; c_in, c_out (and c) follow from the stator around it;
///  - r moves the core's surface, g the shell's bore (the gap grows by d_g - d_r);
///  - a magnet flush with the core (nominal r_m = r) stays flush (r_m = r'), otherwise
///    r_m' = min(r_m + d_r_m, r') (the geometry cannot hold an overhanging magnet);
///  - Br multiplies the magnet material's B_r by (1 + d); bh_scale multiplies the core
///    material's B-H table B values and its knee (a linear core: mu_r) by (1 + d).
/// Throws InputError if a material is missing from @p materials.
PerturbedDesign perturb(const mesh::CvcaParams& nominal, const std::map<std::string, mesh::MaterialSpec>& materials,
                        const std::vector<Tolerance>& tolerances, const std::vector<double>& d);

/// The checks of a study before any work (InputError naming @p file and the key
/// tolerance.<name>): each parameter at most once, t > 0 and small enough to leave every
/// length positive at -t (normal: at -t too, a larger deviation fails its sample only), no r_m
/// tolerance on a flush magnet, the materials present, 1 <= samples <= max_samples.
void check_tolerances(const ToleranceSpec& spec, const mesh::CvcaParams& nominal,
                      const std::map<std::string, mesh::MaterialSpec>& materials, const std::string& file);

}  // namespace vca::uncertainty
