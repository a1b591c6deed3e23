#include "trial/calibrate.hpp"

#include <limits>

namespace walklab::trial {

std::optional<control::Normalisation> measure_input_ranges(const biped2d::Params& params,
                                                           const terrain::Terrain2D& terrain,
                                                           const control::Controller& controller,
                                                           const TrialConfig& config) {
  namespace inputs = control::biped2d_inputs;
  Trial2D trial(params, terrain, controller, config);
  std::array<double, control::kMaxInputs> lo, hi;
  lo.fill(std::numeric_limits<double>::max());
  hi.fill(std::numeric_limits<double>::lowest());
  while (!trial.finished()) {
    const auto raw = inputs::read_inputs(trial.state(), trial.stance());
    for (int i = 0; i < controller.input_count; ++i) {
      lo[i] = std::min(lo[i], raw[i]);
      hi[i] = std::max(hi[i], raw[i]);
    }
    trial.step();
  }
  if (trial.result().fell()) return std::nullopt;
  control::Normalisation n = controller.normalisation;
  for (int i = 0; i < controller.input_count; ++i)
    if (n.scaled[i] && hi[i] > lo[i] + 1e-9) n.set_range(i, lo[i], hi[i]);
  return n;
}

}  // namespace walklab::trial
