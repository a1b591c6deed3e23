#include "control/biped2d_inputs.hpp"

#include <cmath>

#include "biped2d/joints.hpp"
#include "biped2d/kinematics.hpp"

namespace walklab::control::biped2d_inputs {

using namespace walklab::biped2d;

Normalisation default_normalisation() {
  Normalisation n;
  const Params table2;
  n.set_range(kBodyAngle, -M_PI / 2, M_PI / 2);
  n.set_range(kStanceThighAngle, -M_PI / 2, M_PI / 2);
  n.set_range(kInterLegAngle, -2 * M_PI / 3, 2 * M_PI / 3);
  n.set_range(kStanceKneeAngle, table2.knee_limit.min, table2.knee_limit.max);
  n.set_range(kSwingKneeAngle, table2.knee_limit.min, table2.knee_limit.max);
  n.set_range(kStanceAnkleAngle, table2.ankle_limit.min, table2.ankle_limit.max);
  n.set_range(kSwingAnkleAngle, table2.ankle_limit.min, table2.ankle_limit.max);
  for (int i = kBodyRate; i <= kSwingAnkleRate; ++i) n.set_range(i, -10.0, 10.0);
  n.set_pass_through(kDoubleStance);
  n.set_pass_through(kBias);
  return n;
}

int StanceTracker::update(const Params& params, const State& state) {
  const bool right = state.foot_touching(kRight), left = state.foot_touching(kLeft);
  if (right != left) {
    stance_ = right ? kRight : kLeft;
  } else if (right && left) {
    // Double support: the trailing leg, whose ankle is further back, is stance.
    auto ankle_x = [&](int leg) {
      return params.thigh.length * std::sin(state.q[thigh_coordinate(leg)]) +
             params.shank.length * std::sin(state.q[shank_coordinate(leg)]);
    };
    const double right_ankle = ankle_x(kRight), left_ankle = ankle_x(kLeft);
    if (right_ankle < left_ankle) stance_ = kRight;
    else if (left_ankle < right_ankle) stance_ = kLeft;
  }
  return stance_;
}

std::array<double, kMaxInputs> read_inputs(const State& state, int stance) {
  const int swing = 1 - stance;
  const Vec9& q = state.q;
  const Vec9& qd = state.qd;
  std::array<double, kMaxInputs> s{};
  s[kBodyAngle] = body_lean(q);
  s[kStanceThighAngle] = thigh_angle(q, stance);
  s[kInterLegAngle] = joint_angle(q, kHip, swing) - joint_angle(q, kHip, stance);
  s[kStanceKneeAngle] = joint_angle(q, kKnee, stance);
  s[kSwingKneeAngle] = joint_angle(q, kKnee, swing);
  s[kStanceAnkleAngle] = joint_angle(q, kAnkle, stance);
  s[kSwingAnkleAngle] = joint_angle(q, kAnkle, swing);
  s[kBodyRate] = body_lean_rate(qd);
  s[kStanceThighRate] = qd[thigh_coordinate(stance)];
  s[kInterLegRate] = joint_rate(qd, kHip, swing) - joint_rate(qd, kHip, stance);
  s[kStanceKneeRate] = joint_rate(qd, kKnee, stance);
  s[kSwingKneeRate] = joint_rate(qd, kKnee, swing);
  s[kStanceAnkleRate] = joint_rate(qd, kAnkle, stance);
  s[kSwingAnkleRate] = joint_rate(qd, kAnkle, swing);
  s[kDoubleStance] = state.foot_touching(kRight) && state.foot_touching(kLeft) ? 1.0 : 0.0;
  s[kBias] = 1.0;
  return s;
}

MotorCommand actuate(const std::array<NetworkOutput, kMaxNetworks>& out, int stance) {
  const int swing = 1 - stance;
  // Hip networks act explicitly, damping included: their rates are not one joint's rate.
  const double upper_body = out[kUpperBodyNetwork].torque - out[kUpperBodyNetwork].damping * out[kUpperBodyNetwork].rate;
  const double inter_leg = out[kInterLegNetwork].torque - out[kInterLegNetwork].damping * out[kInterLegNetwork].rate;
  MotorCommand command;
  command.torque.hip[swing] = inter_leg;
  command.torque.hip[stance] = upper_body - inter_leg;  // eq. (6)
  command.torque.knee[stance] = out[kStanceKneeNetwork].torque;
  command.damping.knee[stance] = out[kStanceKneeNetwork].damping;
  command.torque.knee[swing] = out[kSwingKneeNetwork].torque;
  command.damping.knee[swing] = out[kSwingKneeNetwork].damping;
  command.torque.ankle[stance] = out[kStanceAnkleNetwork].torque;
  command.damping.ankle[stance] = out[kStanceAnkleNetwork].damping;
  command.torque.ankle[swing] = out[kSwingAnkleNetwork].torque;
  command.damping.ankle[swing] = out[kSwingAnkleNetwork].damping;
  return command;
}

Controller make_controller(Topology topology, OutputMode output) {
  Controller c;
  c.model = "2d";
  c.output = output;
  c.input_count = kInputCount;
  c.network_count = kNetworkCount;
  for (int i = 0; i < kInputCount; ++i) c.input_names[i] = std::string(kInputNames[i]);
  for (int n = 0; n < kNetworkCount; ++n) {
    c.network_names[n] = std::string(kNetworkNames[n]);
    c.networks[n].local_angle = kLocalAngle[n];
    c.networks[n].local_rate = kLocalRate[n];
    c.learning_rate[n] = 1.0;
    c.mutation_scale[n] = kPaperKp[n];
  }
  c.normalisation = default_normalisation();
  if (topology == Topology::kSIL) {
    c.set_topology(Topology::kFIL);
    c.topology = Topology::kSIL;
  } else {
    c.set_topology(topology);
  }
  return c;
}

void set_pd_weights(Controller& c, int network, const PdGains& g, bool walk) {
  // τ = W_a x_a + W_r x_r + W_b with x = scale s + shift equals kp (set - φ) - kd φ̇ when
  // W_a = -kp / scale_a, W_r = -kd / scale_r, W_b = kp set - W_a shift_a - W_r shift_r.
  Network& n = c.networks[network];
  Weights& w = walk ? n.walk : n.init;
  const Normalisation& norm = c.normalisation;
  w[n.local_angle] = -g.kp / norm.scale[n.local_angle];
  w[n.local_rate] = -g.kd / norm.scale[n.local_rate];
  w[c.bias_input()] = g.kp * g.set_point - w[n.local_angle] * norm.shift[n.local_angle] -
                      w[n.local_rate] * norm.shift[n.local_rate];
}

PdGains pd_gains(const Controller& c, int network, bool walk) {
  const Network& n = c.networks[network];
  const Weights& w = walk ? n.walk : n.init;
  const Normalisation& norm = c.normalisation;
  const double angle_weight = w[n.local_angle] * norm.scale[n.local_angle];
  const double rate_weight = w[n.local_rate] * norm.scale[n.local_rate];
  const double offset = w[c.bias_input()] + w[n.local_angle] * norm.shift[n.local_angle] +
                        w[n.local_rate] * norm.shift[n.local_rate];
  PdGains g;
  if (c.output == OutputMode::kTorque) {
    g.kp = -angle_weight;
    g.kd = -rate_weight;
    g.set_point = g.kp != 0.0 ? offset / g.kp : 0.0;
  } else {
    // Fig. 3b: τ = P (θd - φ) - D φ̇ with θd = angle_weight φ + rate_weight φ̇ + offset.
    g.kp = n.kp * (1.0 - angle_weight);
    g.kd = n.kd - n.kp * rate_weight;
    g.set_point = g.kp != 0.0 ? n.kp * offset / g.kp : 0.0;
  }
  return g;
}

}  // namespace walklab::control::biped2d_inputs
