#pragma once
// Frames of a stroke animation (issue 5, `vca sweep --render`): one flux-density image per sweep
// position, all on the same scales (render::SeriesScale), and frames.json.
#include <string>

#include <nlohmann/json.hpp>

#include <vca/common/output_dir.hpp>
#include <vca/casefile/case.hpp>
#include <vca/postproc/sweep.hpp>

#include "render_stage.hpp"

namespace vca::app {

/// Write `<prefix>frames/frame_0000.png, frame_0001.png, ...` and `<prefix>frames/frames.json`
/// for the sweep @p r (run with keep_solutions): frame i is row i of table.csv, i.e. position
/// x_i (ascending) at the first current of the sweep; the rows of further currents get no frames.
/// One Renderer for all frames; window, colour bar [0, B_max] and flux per line are fixed over all
/// frames (the case's [render] values where it sets them, else render::SeriesScale's), the coil
/// window of the fixed band mesh is outlined at its position, the title gives x and I.
/// Throws std::logic_error if the sweep kept no solutions. Returns frames.json.
nlohmann::ordered_json write_sweep_frames(common::OutputDir& out, const std::string& prefix, const casefile::Case& c,
                                          const postproc::SweepResult& r, const RenderSettings& settings);

}  // namespace vca::app
