#pragma once
// The genetic operators of the paper's evolution strategy (§2.7.3, SPEC §6). A genome is a
// Controller: its walking and initiation weights with their connection masks, one learning rate
// per network, t_init, and (angle mode) the PD gains.
#include "control/controller.hpp"
#include "core/random.hpp"

namespace walklab::evolution {

struct MutationSpec {
  double sigma = 0.05;          ///< σ0: 0.05 for LPD, 0.005 for FIL/SIL/RSIL (§2.7.3)
  double learning_rate_tau = 0.1;  ///< log-normal self-adaptation of α_n [A]
  double t_init_sigma = 0.05;   ///< [s] additive on t_init, clamped to [0, 2] [A]
};

/// Discrete crossover: each link (walking weight and mask bit together, and separately its
/// initiation weight), each learning rate, t_init and PD gain comes from either parent.
control::Controller crossover(const control::Controller& a, const control::Controller& b, Rng& rng);

/// Gaussian mutation scaled per network: α_n ← α_n exp(τ N(0,1)), then every connected weight
/// of network n gains N(0, σ0 α_n g_n), with g_n the network's initial kp (SPEC §6: raw weights
/// are of order 100 to 500, so unscaled N(0, 0.05) would do nothing).
void mutate(control::Controller& c, const MutationSpec& spec, Rng& rng);

/// Removes one random present non-local (prunable) link from the controller; false if none is left.
bool prune_random_link(control::Controller& c, Rng& rng);

/// The paper's initial LPD individual (§2.7.3): W_walk the PD controllers of kPaperKp/kPaperKd
/// with set points uniform in [-1, 1] rad, W_init uniform in [-1, 1], t_init uniform in [0, 2] s,
/// learning rates around 1.
control::Controller random_lpd_individual(Rng& rng);

/// A bootstrapped individual (§2.7.4): `seed` with its topology's links switched on (non-local
/// ones start at 0) and N(0, sigma · g_n) on every connected weight. A seed that already has the
/// topology keeps its own links: SIL (whatever pruning left) and an RSIL seed whose mask came
/// from a survival analysis (`evolve --mask`, analysis::apply_mask).
control::Controller bootstrap_individual(const control::Controller& seed, control::Topology topology,
                                         double sigma, Rng& rng);

}  // namespace walklab::evolution
