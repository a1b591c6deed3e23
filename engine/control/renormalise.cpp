#include "control/renormalise.hpp"

namespace walklab::control {

Controller renormalise(const Controller& c, const Normalisation& target) {
  Controller out = c;
  out.normalisation = target;
  const int bias = c.bias_input();
  for (int n = 0; n < c.network_count; ++n) {
    for (Weights Network::*which : {&Network::walk, &Network::init}) {
      const Weights& old_w = c.networks[n].*which;
      Weights& new_w = out.networks[n].*which;
      double constant = 0.0;
      for (int i = 0; i < c.input_count; ++i) {
        if (!c.networks[n].mask[i] || i == bias) continue;
        new_w[i] = old_w[i] * c.normalisation.scale[i] / target.scale[i];
        constant += old_w[i] * c.normalisation.shift[i] - new_w[i] * target.shift[i];
      }
      new_w[bias] = old_w[bias] + constant;  // the bias input is 1
    }
  }
  return out;
}

}  // namespace walklab::control
