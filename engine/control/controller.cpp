#include "control/controller.hpp"

#include <stdexcept>

#include "control/biped2d_inputs.hpp"

namespace walklab::control {

std::string to_string(Topology t) {
  switch (t) {
    case Topology::kLPD: return "LPD";
    case Topology::kFIL: return "FIL";
    case Topology::kSIL: return "SIL";
    case Topology::kRSIL: return "RSIL";
  }
  return "?";
}

std::string to_string(OutputMode m) { return m == OutputMode::kTorque ? "torque" : "angle"; }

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
  return 2 * connection_count() + network_count + 1 + (output == OutputMode::kAngle ? 2 * network_count : 0);
}

void Controller::evaluate(const std::array<double, kMaxInputs>& raw, double time,
                          std::array<NetworkOutput, kMaxNetworks>& out) const {
  std::array<double, kMaxInputs> x;
  for (int i = 0; i < input_count; ++i) x[i] = normalisation.scale[i] * raw[i] + normalisation.shift[i];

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
  if (t == Topology::kSIL) throw std::invalid_argument("SIL has no fixed mask: it is what pruning left");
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
    if (network == kUpperBodyNetwork) add({kStanceAnkleAngle, kStanceKneeRate, kSwingKneeRate, kStanceAnkleRate});
    if (network == kInterLegNetwork) add({kStanceThighAngle, kStanceKneeAngle, kSwingKneeAngle, kStanceAnkleAngle});
    if (network == kStanceAnkleNetwork)
      add({kBodyAngle, kStanceKneeAngle, kSwingAnkleAngle, kStanceThighRate, kInterLegRate, kStanceKneeRate,
           kSwingAnkleRate});
  }
  return mask;
}

}  // namespace walklab::control
