#include <vca/dynamics/params.hpp>

namespace vca::dynamics {

DynamicsParams DynamicsParams::paper_defaults() {
  DynamicsParams p;
  p.input.kind = SignalKind::Step;
  p.input.initial = 0.0;
  p.input.amplitude = 50e-3;  // the paper's 50 mm step (section 5.5)
  return p;
}

}  // namespace vca::dynamics
