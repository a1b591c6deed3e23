#pragma once
// The linear reactive controller (paper §2.4, §2.5, Appendix B; SPEC §4).
//
// Each network n computes a weighted sum of normalised sensor states, τ_n = Σ_i W(n,i) x(i)
// (eq. 5), over the inputs its connection mask keeps. The output is a torque (Fig. 3a) or a
// desired angle tracked by PD control (Fig. 3b). During gait initiation the weights blend from
// W_init to W_walk (eq. 3). Sizes are fixed (the 3D walker's 26 inputs and 7 networks at most),
// so evaluating a controller allocates nothing.
#include <array>
#include <cstdint>
#include <string>

namespace walklab::control {

inline constexpr int kMaxInputs = 26;
inline constexpr int kMaxNetworks = 7;

enum class Topology { kLPD, kFIL, kSIL, kRSIL };
enum class OutputMode { kTorque, kAngle };

std::string to_string(Topology t);
std::string to_string(OutputMode m);
/// Throws std::invalid_argument for an unknown name.
Topology topology_from_string(const std::string& s);
OutputMode output_mode_from_string(const std::string& s);

/// x = scale · s + shift (eq. 7), mapping each input's [min, max] to [-1, 1]. Inputs without a
/// range (bias, double stance) pass through: scale 1, shift 0.
struct Normalisation {
  std::array<double, kMaxInputs> scale{};
  std::array<double, kMaxInputs> shift{};
  std::array<double, kMaxInputs> min{};
  std::array<double, kMaxInputs> max{};
  std::array<bool, kMaxInputs> scaled{};

  void set_range(int i, double lo, double hi) {
    min[i] = lo;
    max[i] = hi;
    scaled[i] = true;
    scale[i] = 2.0 / (hi - lo);
    shift[i] = -(hi + lo) / (hi - lo);
  }
  void set_pass_through(int i) {
    scaled[i] = false;
    scale[i] = 1.0;
    shift[i] = 0.0;
    min[i] = max[i] = 0.0;
  }
};

using Weights = std::array<double, kMaxInputs>;
using Mask = std::array<bool, kMaxInputs>;

struct Network {
  Weights walk{};   ///< W_walk(n, ·)
  Weights init{};   ///< W_init(n, ·), used while t < t_init (eq. 3)
  Mask mask{};      ///< connected inputs
  double kp = 0.0;  ///< [N m/rad] PD gain in angle mode
  double kd = 0.0;  ///< [N m s/rad] PD gain in angle mode
  int local_angle = -1;  ///< input index of the network's own angle
  int local_rate = -1;   ///< input index of the network's own rate
};

/// Where a controller came from: the command, seed and generation that made it (DESIGN.md).
struct Provenance {
  std::string command;
  std::uint64_t seed = 0;
  long long generation = -1;
  double fitness = 0.0;
  std::string note;
};

/// One network's output split so the walker can treat its own-rate damping implicitly:
/// motor torque = torque - damping · rate, with rate the network's local rate.
struct NetworkOutput {
  double torque = 0.0;   ///< [N m] everything but the own-rate term
  double damping = 0.0;  ///< [N m s/rad] -∂τ/∂(local rate)
  double rate = 0.0;     ///< the local rate, raw
};

struct Controller {
  std::string model = "2d";
  std::string name;
  Topology topology = Topology::kLPD;
  OutputMode output = OutputMode::kTorque;
  int input_count = 0;
  int network_count = 0;
  std::array<std::string, kMaxInputs> input_names;
  std::array<std::string, kMaxNetworks> network_names;
  std::array<Network, kMaxNetworks> networks;
  Normalisation normalisation;
  double t_init = 0.0;  ///< [s] gait initiation time (eq. 3), in [0, 2]
  /// Evolution strategy parameters carried with the genome (paper §2.7.1; SPEC §6).
  std::array<double, kMaxNetworks> learning_rate{};    ///< α_n, > 0
  std::array<double, kMaxNetworks> mutation_scale{};   ///< g_n: network n's initial kp
  Provenance provenance;

  /// The input index of the bias.
  int bias_input() const { return input_count - 1; }
  /// Links that pruning may remove: all but the local angle, local rate and bias (§2.7.5).
  bool prunable(int network, int input) const {
    const Network& n = networks[network];
    return input != n.local_angle && input != n.local_rate && input != bias_input();
  }
  int connection_count() const;
  /// Evolved parameters (paper §2.7.1: 43 for LPD, 199 for FIL).
  int parameter_count() const;

  /// Weight W_net(n, i) at time t (eq. 3).
  double weight(int network, int input, double time) const {
    const Network& n = networks[network];
    if (time >= t_init) return n.walk[input];
    const double blend = time / t_init;
    return (1.0 - blend) * n.init[input] + blend * n.walk[input];
  }

  /// Evaluates every network on raw (unnormalised) inputs at `time`. In angle mode the PD acts on
  /// the network's local angle and rate inputs. Hot path: no allocation.
  void evaluate(const std::array<double, kMaxInputs>& raw, double time,
                std::array<NetworkOutput, kMaxNetworks>& out) const;

  /// Sets every network's mask to the 2D mask of topology `t` (not SIL) and records `t`.
  void set_topology(Topology t);
};

/// The connection mask of a topology for the 2D networks (SPEC §4): LPD the local angle, rate
/// and bias; FIL everything; RSIL LPD plus the 15 links of Table 3 that survived ≥ 80 % of runs.
/// SIL has no fixed mask (it is whatever pruning left): asking for it throws.
Mask topology_mask_2d(Topology t, int network);

/// Whether a run of topology `run` bootstrapped from a walker of topology `start` keeps the
/// walker's links (SIL runs, and runs of its own topology), rather than setting them to `run`'s
/// mask, links switched on at weight 0 (§2.7.4: FIL from an LPD winner).
inline bool bootstrap_keeps_links(Topology start, Topology run) {
  return run == Topology::kSIL || start == run;
}

/// The links of a 2D `seed` that a run of `run` switches off, its bootstrap setting the seed's
/// links to the topology's mask (unless bootstrap_keeps_links): an LPD run from a hand-edited
/// SIL keeps the local links alone. The seed is named by its links (topology_of_links), as a
/// file saved from the desktop names it.
int links_dropped_by_bootstrap(const Controller& seed, Topology run);
/// The other side of it: the links of `run`'s mask the seed lacks, which its bootstrap switches
/// on at weight 0 (a FIL run from an LPD walker, §2.7.4, or from a FIL walker pruned by hand).
int links_added_by_bootstrap(const Controller& seed, Topology run);

/// Whether every network's links are what `c.topology` names: LPD and FIL have fixed masks (for
/// the controller's model), SIL and RSIL any (an RSIL's come from a survival analysis, §2.7.5).
bool links_match_topology(const Controller& c);

/// The topology a controller's links make it: its own while they match, SIL once a link of an
/// LPD or FIL walker has been pruned or added by hand (any mask is a SIL's), so that the file
/// saved from it loads.
Topology topology_of_links(const Controller& c);

/// What was changed by hand between two versions of one walker, in words ("3 weights changed,
/// 1 link pruned, t_init changed"): walking and initiation weights of the links both keep,
/// links pruned or added, angle-mode PD gains, t_init. Empty when the walker is the same (a new
/// name or provenance changes no walker). With `max_named` > 0, each kind of change with at most
/// that many links names them as `walklab controller edit` does ("1 link pruned
/// (stance_knee.inter_leg_rate)"), so that a saved file says which; the scene's label keeps counts.
std::string describe_edits(const Controller& before, const Controller& after, int max_named = 0);

/// How two walkers' links compare: a pruned walker against the FIL walker it was pruned from, a
/// SIL against an RSIL. Counts the prunable links only (§2.7.5: every network keeps its local
/// angle, rate and bias).
struct LinkComparison {
  int in_both = 0;     ///< prunable links both keep
  int only_here = 0;   ///< links `here` keeps and `there` has pruned
  int only_there = 0;  ///< links `there` keeps and `here` has pruned
};
/// Empty when two walkers' links can be compared link by link (the same model, networks and
/// inputs, in the same order); otherwise why not, in words.
std::string why_not_comparable(const Controller& here, const Controller& there);
/// The comparison of two comparable walkers' links (why_not_comparable empty).
LinkComparison compare_links(const Controller& here, const Controller& there);

/// The provenance of a walker made by hand from one with provenance `source`: `command` made it
/// and `change` says how and from what ("weights edited from sil.json"). The source's command and
/// note follow in the note. Its seed and generation stay (the other weights came from that run);
/// its fitness, measured on the source's weights, goes into the note and the field is 0 when the
/// weights changed (`weights_changed`), as it no longer describes this walker.
Provenance edited_provenance(const Provenance& source, const std::string& command,
                             const std::string& change, bool weights_changed);

}  // namespace walklab::control
