#pragma once
// Re-expressing a controller under a new normalisation (paper Appendix B): the paper set each
// run's scale and shift from the min and max states of one trial that did not fall. Changing
// them changes what a weight means, so the weights are rewritten to keep every network's output
// exactly the same: W' = W s / s', and the constant W h - W' h' moves into the bias weight.
#include "control/controller.hpp"

namespace walklab::control {

Controller renormalise(const Controller& controller, const Normalisation& target);

}  // namespace walklab::control
