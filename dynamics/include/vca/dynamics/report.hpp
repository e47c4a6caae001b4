#pragma once
// The outputs of `vca simulate`: sim.csv (every output sample, units in the column names),
// sim.json (step figures, peaks, energy account, integrator statistics) and PNG plots of
// position, control effort, current and temperature.
#include <string>

#include <vca/common/output_dir.hpp>
#include <vca/dynamics/metrics.hpp>
#include <vca/dynamics/params.hpp>
#include <vca/dynamics/simulate.hpp>
#include <vca/dynamics/tables.hpp>

namespace vca::dynamics {

/// Step metrics of the position response (closed-loop step input), else all empty.
StepMetrics position_metrics(const DynamicsParams& p, const SimResult& r);

/// sim.json as text (the keys named in the issue plus the energy account and statistics).
std::string summary_json(const DynamicsParams& p, const ActuatorTables& tables, const SimResult& r);

/// Write sim.csv, sim.json, position.png, control_effort.png, current.png, temperature.png into
/// @p out under @p prefix (e.g. "simulate/"; staged, the caller commits).
void write_simulation(common::OutputDir& out, const DynamicsParams& p, const ActuatorTables& tables,
                      const SimResult& r, const std::string& prefix = "");

}  // namespace vca::dynamics
