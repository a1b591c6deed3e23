#pragma once
// `walklab calibrate`: the normalisation from one trial that did not fall (paper Appendix B).
#include <optional>

#include "trial/trial2d.hpp"

namespace walklab::trial {

/// The min and max of every raw input over a trial (inputs that never change keep the
/// controller's range). Empty if the trial fell.
std::optional<control::Normalisation> measure_input_ranges(const biped2d::Params& params,
                                                           const terrain::Terrain2D& terrain,
                                                           const control::Controller& controller,
                                                           const TrialConfig& config);

}  // namespace walklab::trial
