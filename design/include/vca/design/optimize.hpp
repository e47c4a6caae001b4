#pragma once
// `vca optimize`: the paper's section 2.2 end to end. Run NSGA-II on the CVCA problem, turn the
// final non-dominated set into designs (family rule, stator sizing), select one, round it for
// manufacture, convert it to a [cvca] geometry and write pareto.csv, optimize.json, pareto.png.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <vca/common/output_dir.hpp>
#include <vca/design/candidate.hpp>
#include <vca/design/candidate_geometry.hpp>
#include <vca/design/front_polish.hpp>
#include <vca/design/nsga2.hpp>
#include <vca/design/paper_check.hpp>
#include <vca/design/settings.hpp>
#include <vca/mesh/cvca.hpp>

namespace vca::design {

struct ParetoRow {
  CircuitDesign design;  ///< inverse model at the (family-ruled) variables
  StatorSizing stator;   ///< exact thicknesses (not rounded)
};

struct OptimizeResult {
  DesignSettings settings;
  Nsga2Result nsga;
  std::optional<FrontPolishResult> polish;  ///< when settings.polish (T5.39)
  double hv_front = 0;                   ///< HV of the front written (polished or NSGA-II's) [m^3]
  double polish_wall_s = 0;              ///< polishing wall time [s]
  std::vector<ParetoRow> front;          ///< feasible non-dominated designs, sorted by g, no duplicates
  double hv_analytic = 0;                ///< HV of the exact front (T5.29) [m^3]
  std::size_t generations_to_999 = 0;    ///< first generation with HV >= 99.9 % of the final HV
  std::size_t evaluations_to_999 = 0;
  std::size_t selected = 0;              ///< index into front
  RoundedDesign rounded;                 ///< the selected design after rounding (T5.33)
  StatorSizing cvca_stator;              ///< stator of the [cvca] geometry
  mesh::CvcaParams cvca;                 ///< the selected design as a [cvca] geometry (candidate_geometry)
  std::vector<std::string> cvca_warnings; ///< the candidate mapping's warnings for it
  Table3Check table3;
  double wall_s = 0;                     ///< optimiser wall time [s] (NSGA-II and polishing)
};

/// Run the optimisation. Throws SolverError if no feasible design is found.
OptimizeResult run_optimize(const DesignSettings& s, const Nsga2Observer& observer = {});

std::string pareto_csv_text(const OptimizeResult& res);
std::string optimize_json_text(const OptimizeResult& res);
/// The Pareto picture (two projections: r over g, r_m over r) as PNG bytes.
std::vector<unsigned char> pareto_png(const OptimizeResult& res);

/// Stage pareto.csv, optimize.json and pareto.png in @p out under @p prefix (the caller commits).
void write_optimize_outputs(const OptimizeResult& res, common::OutputDir& out, const std::string& prefix = "");

// cvca_toml_text(p), the [cvca] section text of a geometry: candidate_geometry.hpp.

}  // namespace vca::design
