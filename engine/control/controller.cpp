#include "control/controller.hpp"

#include <cstdio>
#include <stdexcept>

#include "control/biped2d_inputs.hpp"
#include "control/biped3d_inputs.hpp"

namespace walklab::control {

std::string to_string(Topology t) {
  switch (t) {
    case Topology::kLPD:
      return "LPD";
    case Topology::kFIL:
      return "FIL";
    case Topology::kSIL:
      return "SIL";
    case Topology::kRSIL:
      return "RSIL";
  }
  return "?";
}

std::string to_string(OutputMode m) {
  return m == OutputMode::kTorque ? "torque" : "angle";
}

Topology topology_from_string(const std::string& s) {
  for (Topology t : {Topology::kLPD, Topology::kFIL, Topology::kSIL, Topology::kRSIL})
    if (s == to_string(t)) return t;
  throw std::invalid_argument("unknown topology \"" + s + "\" (expected LPD, FIL, SIL or RSIL)");
}

OutputMode output_mode_from_string(const std::string& s) {
  if (s == "torque") return OutputMode::kTorque;
  if (s == "angle") return OutputMode::kAngle;
  throw std::invalid_argument("unknown output mode \"" + s + "\" (expected torque or angle)");
}

int Controller::connection_count() const {
  int count = 0;
  for (int n = 0; n < network_count; ++n)
    for (int i = 0; i < input_count; ++i) count += networks[n].mask[i];
  return count;
}

int Controller::parameter_count() const {
  // W_init and W_walk per connection, a learning rate per network, t_init (§2.7.1), and the PD
  // gains per network in angle mode.
  return 2 * connection_count() + network_count + 1 +
         (output == OutputMode::kAngle ? 2 * network_count : 0);
}

void Controller::evaluate(const std::array<double, kMaxInputs>& raw, double time,
                          std::array<NetworkOutput, kMaxNetworks>& out) const {
  std::array<double, kMaxInputs> x;
  for (int i = 0; i < input_count; ++i)
    x[i] = normalisation.scale[i] * raw[i] + normalisation.shift[i];

  for (int n = 0; n < network_count; ++n) {
    const Network& net = networks[n];
    // eq. (5), leaving out the own-rate term's rate-proportional part, which becomes damping.
    double sum = 0.0;
    for (int i = 0; i < input_count; ++i)
      if (net.mask[i] && i != net.local_rate) sum += weight(n, i, time) * x[i];
    double rate_weight = 0.0;
    if (net.local_rate >= 0 && net.mask[net.local_rate]) {
      rate_weight = weight(n, net.local_rate, time) * normalisation.scale[net.local_rate];
      sum += weight(n, net.local_rate, time) * normalisation.shift[net.local_rate];
    }
    NetworkOutput& o = out[n];
    o.rate = net.local_rate >= 0 ? raw[net.local_rate] : 0.0;
    if (output == OutputMode::kTorque) {
      o.torque = sum;
      o.damping = -rate_weight;
    } else {
      // Fig. 3b: the sum is a desired angle, tracked with zero reference velocity.
      o.torque = net.kp * (sum - raw[net.local_angle]);
      o.damping = net.kd - net.kp * rate_weight;
    }
  }
}

void Controller::set_topology(Topology t) {
  topology = t;
  for (int n = 0; n < network_count; ++n) networks[n].mask = topology_mask_2d(t, n);
}

Mask topology_mask_2d(Topology t, int network) {
  using namespace biped2d_inputs;
  Mask mask{};
  if (t == Topology::kSIL)
    throw std::invalid_argument("SIL has no fixed mask: it is what pruning left");
  if (t == Topology::kFIL) {
    for (int i = 0; i < kInputCount; ++i) mask[i] = true;
    return mask;
  }
  mask[kLocalAngle[network]] = mask[kLocalRate[network]] = mask[kBias] = true;
  if (t == Topology::kRSIL) {
    // Table 3 entries >= 0.80 (SPEC §4): 4 + 4 + 7 = 15 non-local links.
    auto add = [&mask](std::initializer_list<int> inputs) {
      for (int i : inputs) mask[i] = true;
    };
    if (network == kUpperBodyNetwork)
      add({kStanceAnkleAngle, kStanceKneeRate, kSwingKneeRate, kStanceAnkleRate});
    if (network == kInterLegNetwork)
      add({kStanceThighAngle, kStanceKneeAngle, kSwingKneeAngle, kStanceAnkleAngle});
    if (network == kStanceAnkleNetwork)
      add({kBodyAngle, kStanceKneeAngle, kSwingAnkleAngle, kStanceThighRate, kInterLegRate,
           kStanceKneeRate, kSwingAnkleRate});
  }
  return mask;
}

bool links_match_topology(const Controller& c) {
  if (c.topology != Topology::kLPD && c.topology != Topology::kFIL) return true;
  for (int n = 0; n < c.network_count; ++n)
    if (c.networks[n].mask != (c.model == "3d" ? biped3d_inputs::topology_mask(c.topology, n)
                                               : topology_mask_2d(c.topology, n)))
      return false;
  return true;
}

Topology topology_of_links(const Controller& c) {
  return links_match_topology(c) ? c.topology : Topology::kSIL;
}

std::string describe_edits(const Controller& before, const Controller& after, int max_named) {
  // Each kind of change: how many, and the links by name (NETWORK.INPUT).
  struct Changes {
    int count = 0;
    std::string names;
    void add(const Controller& c, int network, int input) {
      names += (count++ == 0 ? "" : ", ") + c.network_names[network] + "." + c.input_names[input];
    }
  };
  Changes weights, pruned, added;
  int gains = 0;
  for (int n = 0; n < after.network_count; ++n) {
    const Network &was = before.networks[n], &is = after.networks[n];
    for (int i = 0; i < after.input_count; ++i) {
      if (was.mask[i] && !is.mask[i]) pruned.add(after, n, i);
      if (!was.mask[i] && is.mask[i]) added.add(after, n, i);
      if (was.mask[i] && is.mask[i] && (was.walk[i] != is.walk[i] || was.init[i] != is.init[i]))
        weights.add(after, n, i);
    }
    if (after.output == OutputMode::kAngle && (was.kp != is.kp || was.kd != is.kd)) ++gains;
  }
  std::string words;
  const auto say = [&words, max_named](const Changes& changes, const char* one, const char* many, const char* what) {
    if (changes.count == 0) return;
    words += (words.empty() ? "" : ", ") + std::to_string(changes.count) + " " + (changes.count == 1 ? one : many) +
             what;
    if (changes.count <= max_named && !changes.names.empty()) words += " (" + changes.names + ")";
  };
  say(weights, "weight", "weights", " changed");
  say(pruned, "link", "links", " pruned");
  say(added, "link", "links", " added");
  say({gains, {}}, "network's", "networks'", " PD gains changed");
  if (before.t_init != after.t_init)
    words += (words.empty() ? "" : ", ") + std::string("t_init changed");
  return words;
}

namespace {
// The seed's links that `run`'s mask does not have (`switched_on` false), or the mask's links
// the seed does not have (true), when its bootstrap sets the links to the mask.
int links_changed_by_bootstrap(const Controller& seed, Topology run, bool switched_on) {
  if (seed.model != "2d" || bootstrap_keeps_links(topology_of_links(seed), run)) return 0;
  int changed = 0;
  for (int n = 0; n < seed.network_count; ++n) {
    const Mask allowed = topology_mask_2d(run, n);
    for (int i = 0; i < seed.input_count; ++i)
      changed += switched_on ? allowed[i] && !seed.networks[n].mask[i] : seed.networks[n].mask[i] && !allowed[i];
  }
  return changed;
}
}  // namespace

int links_dropped_by_bootstrap(const Controller& seed, Topology run) {
  return links_changed_by_bootstrap(seed, run, false);
}

int links_added_by_bootstrap(const Controller& seed, Topology run) {
  return links_changed_by_bootstrap(seed, run, true);
}

std::string why_not_comparable(const Controller& here, const Controller& there) {
  if (here.model != there.model) return "one is a " + here.model + " walker, the other a " + there.model + " walker";
  if (here.network_count != there.network_count || here.input_count != there.input_count)
    return "their networks differ: " + std::to_string(here.network_count) + " × " + std::to_string(here.input_count) +
           " against " + std::to_string(there.network_count) + " × " + std::to_string(there.input_count) + " links";
  for (int n = 0; n < here.network_count; ++n)
    if (here.network_names[n] != there.network_names[n])
      return "network " + std::to_string(n + 1) + " is " + here.network_names[n] + " in one and " +
             there.network_names[n] + " in the other";
  for (int i = 0; i < here.input_count; ++i)
    if (here.input_names[i] != there.input_names[i])
      return "input " + std::to_string(i + 1) + " is " + here.input_names[i] + " in one and " + there.input_names[i] +
             " in the other";
  return {};
}

LinkComparison compare_links(const Controller& here, const Controller& there) {
  LinkComparison c;
  for (int n = 0; n < here.network_count; ++n)
    for (int i = 0; i < here.input_count; ++i) {
      if (!here.prunable(n, i)) continue;
      const bool a = here.networks[n].mask[i], b = there.networks[n].mask[i];
      c.in_both += a && b;
      c.only_here += a && !b;
      c.only_there += b && !a;
    }
  return c;
}

Provenance edited_provenance(const Provenance& source, const std::string& command,
                             const std::string& change, bool weights_changed) {
  Provenance p = source;
  p.command = command;
  p.note = change;
  if (!source.command.empty()) p.note += " (made by: " + source.command + ")";
  if (weights_changed && source.fitness != 0.0) {
    char fitness[32];
    std::snprintf(fitness, sizeof fitness, "%.2f", source.fitness);
    p.note += std::string("; its fitness there ") + fitness + " m, before the edits";
    p.fitness = 0.0;
  }
  if (!source.note.empty()) p.note += "; " + source.note;
  return p;
}

}  // namespace walklab::control
