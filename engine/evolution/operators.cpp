#include "evolution/operators.hpp"

#include <algorithm>
#include <cmath>

#include "control/biped2d_inputs.hpp"

namespace walklab::evolution {

using control::Controller;

Controller crossover(const Controller& a, const Controller& b, Rng& rng) {
  Controller child = a;
  for (int n = 0; n < a.network_count; ++n) {
    control::Network& net = child.networks[n];
    const control::Network& other = b.networks[n];
    for (int i = 0; i < a.input_count; ++i) {
      if (rng.chance(0.5)) {
        net.walk[i] = other.walk[i];
        net.mask[i] = other.mask[i];
      }
      if (rng.chance(0.5)) net.init[i] = other.init[i];
    }
    if (rng.chance(0.5)) child.learning_rate[n] = b.learning_rate[n];
    if (rng.chance(0.5)) net.kp = other.kp;
    if (rng.chance(0.5)) net.kd = other.kd;
  }
  if (rng.chance(0.5)) child.t_init = b.t_init;
  return child;
}

void mutate(Controller& c, const MutationSpec& spec, Rng& rng) {
  for (int n = 0; n < c.network_count; ++n) {
    c.learning_rate[n] *= std::exp(spec.learning_rate_tau * rng.normal());
    c.learning_rate[n] = std::clamp(c.learning_rate[n], 1e-3, 1e3);
    const double sd = spec.sigma * c.learning_rate[n] * c.mutation_scale[n];
    control::Network& net = c.networks[n];
    for (int i = 0; i < c.input_count; ++i) {
      if (!net.mask[i]) continue;
      net.walk[i] += sd * rng.normal();
      net.init[i] += sd * rng.normal();
    }
    if (c.output == control::OutputMode::kAngle) {
      // PD gains of angle-mode networks mutate relative to their size [A].
      net.kp = std::max(0.0, net.kp * (1.0 + spec.sigma * c.learning_rate[n] * rng.normal()));
      net.kd = std::max(0.0, net.kd * (1.0 + spec.sigma * c.learning_rate[n] * rng.normal()));
    }
  }
  c.t_init = std::clamp(c.t_init + spec.t_init_sigma * rng.normal(), 0.0, 2.0);
}

bool prune_random_link(Controller& c, Rng& rng) {
  int present = 0;
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i) present += c.networks[n].mask[i] && c.prunable(n, i);
  if (present == 0) return false;
  int pick = static_cast<int>(rng.below(static_cast<std::uint64_t>(present)));
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i)
      if (c.networks[n].mask[i] && c.prunable(n, i) && pick-- == 0) {
        c.networks[n].mask[i] = false;
        c.networks[n].walk[i] = c.networks[n].init[i] = 0.0;
        c.topology = control::Topology::kSIL;
        return true;
      }
  return false;
}

Controller random_lpd_individual(Rng& rng) {
  namespace inputs = control::biped2d_inputs;
  Controller c = inputs::make_controller(control::Topology::kLPD);
  for (int n = 0; n < inputs::kNetworkCount; ++n) {
    inputs::set_pd_weights(c, n, {inputs::kPaperKp[n], inputs::kPaperKd[n], rng.uniform(-1.0, 1.0)}, true);
    control::Network& net = c.networks[n];
    for (int i = 0; i < c.input_count; ++i)
      if (net.mask[i]) net.init[i] = rng.uniform(-1.0, 1.0);
    c.learning_rate[n] = std::max(0.1, rng.normal(1.0, 0.1));
  }
  c.t_init = rng.uniform(0.0, 2.0);
  return c;
}

Controller bootstrap_individual(const Controller& seed, control::Topology topology, double sigma, Rng& rng) {
  Controller c = seed;
  c.topology = topology;
  for (int n = 0; n < c.network_count; ++n) {
    control::Network& net = c.networks[n];
    const bool keep_links = control::bootstrap_keeps_links(seed.topology, topology);
    if (!keep_links) {
      const control::Mask mask = control::topology_mask_2d(topology, n);
      for (int i = 0; i < c.input_count; ++i) {
        if (mask[i] && !net.mask[i]) net.walk[i] = net.init[i] = 0.0;
        net.mask[i] = mask[i];
      }
    }
    const double sd = sigma * c.mutation_scale[n];
    for (int i = 0; i < c.input_count; ++i) {
      if (!net.mask[i]) continue;
      net.walk[i] += sd * rng.normal();
      net.init[i] += sd * rng.normal();
    }
  }
  return c;
}

}  // namespace walklab::evolution
