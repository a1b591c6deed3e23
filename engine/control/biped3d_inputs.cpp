#include "control/biped3d_inputs.hpp"

#include <cmath>
#include <initializer_list>

namespace walklab::control::biped3d_inputs {

using namespace walklab::biped3d;

Normalisation default_normalisation(const Params& p) {
  Normalisation n;
  n.set_range(kBodyAngle, -M_PI / 2, M_PI / 2);
  n.set_range(kStanceThighAngle, -M_PI / 2, M_PI / 2);
  n.set_range(kInterLegAngle, -2 * M_PI / 3, 2 * M_PI / 3);
  n.set_range(kStanceKneeAngle, p.limits.knee.min, p.limits.knee.max);
  n.set_range(kSwingKneeAngle, p.limits.knee.min, p.limits.knee.max);
  n.set_range(kStanceAnkleAngle, p.limits.ankle.min, p.limits.ankle.max);
  n.set_range(kSwingAnkleAngle, p.limits.ankle.min, p.limits.ankle.max);
  for (int i = kBodyRate; i <= kSwingAnkleRate; ++i) n.set_range(i, -10.0, 10.0);
  n.set_pass_through(kDoubleStance);
  n.set_range(kBodyRollAngle, -1.0, 1.0);
  n.set_range(kBodyYawAngle, -1.0, 1.0);
  n.set_range(kHipAdductionAngle, p.limits.hip_adduction.min, p.limits.hip_adduction.max);
  n.set_range(kStanceAnkleRollAngle, p.limits.ankle_roll.min, p.limits.ankle_roll.max);
  n.set_range(kSwingAnkleRollAngle, p.limits.ankle_roll.min, p.limits.ankle_roll.max);
  for (int i = kBodyRollRate; i <= kSwingAnkleRollRate; ++i) n.set_range(i, -10.0, 10.0);
  n.set_pass_through(kBias);
  return n;
}

int StanceTracker::update(const Sensors& s) {
  const bool right = s.foot_touching(kRight), left = s.foot_touching(kLeft);
  if (right != left) {
    stance_ = right ? kRight : kLeft;
  } else if (right && left) {
    // Double support: the trailing leg, whose ankle is further back along the heading.
    const double yaw = s.q[kTorsoYaw];
    const double cx = std::cos(yaw), cy = std::sin(yaw);
    const double right_ahead = cx * s.ankle[kRight].x() + cy * s.ankle[kRight].y();
    const double left_ahead = cx * s.ankle[kLeft].x() + cy * s.ankle[kLeft].y();
    if (right_ahead < left_ahead)
      stance_ = kRight;
    else if (left_ahead < right_ahead)
      stance_ = kLeft;
  }
  return stance_;
}

std::array<double, kMaxInputs> read_inputs(const Sensors& s, int stance) {
  const int swing = 1 - stance;
  const double side = lateral_sign(stance);
  std::array<double, kMaxInputs> x{};
  x[kBodyAngle] = s.q[kTorsoPitch];
  x[kStanceThighAngle] = s.hip_angle(stance) - s.q[kTorsoPitch];
  x[kInterLegAngle] = s.hip_angle(swing) - s.hip_angle(stance);
  x[kStanceKneeAngle] = s.knee_angle(stance);
  x[kSwingKneeAngle] = s.knee_angle(swing);
  x[kStanceAnkleAngle] = s.ankle_angle(stance);
  x[kSwingAnkleAngle] = s.ankle_angle(swing);
  x[kBodyRate] = s.qd[kTorsoPitch];
  x[kStanceThighRate] = s.hip_rate(stance) - s.qd[kTorsoPitch];
  x[kInterLegRate] = s.hip_rate(swing) - s.hip_rate(stance);
  x[kStanceKneeRate] = s.knee_rate(stance);
  x[kSwingKneeRate] = s.knee_rate(swing);
  x[kStanceAnkleRate] = s.ankle_rate(stance);
  x[kSwingAnkleRate] = s.ankle_rate(swing);
  x[kDoubleStance] = s.foot_touching(kRight) && s.foot_touching(kLeft) ? 1.0 : 0.0;
  // Lateral states that change sign under a mirror image, on the stance side (paper §2.4 for
  // roll and yaw; see the header).
  x[kBodyRollAngle] = side * s.q[kTorsoRoll];
  x[kBodyYawAngle] = side * s.q[kTorsoYaw];
  x[kHipAdductionAngle] = s.q[kHipAdduction];
  x[kStanceAnkleRollAngle] = side * s.ankle_roll(stance);
  x[kSwingAnkleRollAngle] = side * s.ankle_roll(swing);
  x[kBodyRollRate] = side * s.qd[kTorsoRoll];
  x[kBodyYawRate] = side * s.qd[kTorsoYaw];
  x[kHipAdductionRate] = s.qd[kHipAdduction];
  x[kStanceAnkleRollRate] = side * s.ankle_roll_rate(stance);
  x[kSwingAnkleRollRate] = side * s.ankle_roll_rate(swing);
  x[kBias] = 1.0;
  return x;
}

MotorCommand actuate(const std::array<NetworkOutput, kMaxNetworks>& out, int stance) {
  const int swing = 1 - stance;
  auto torque = [&out](int n) { return out[n].torque - out[n].damping * out[n].rate; };
  const double upper_body = torque(kUpperBodyNetwork), inter_leg = torque(kInterLegNetwork);
  MotorCommand command;
  command.hip[swing] = inter_leg;
  command.hip[stance] = upper_body - inter_leg;  // eq. (6)
  command.knee[stance] = torque(kStanceKneeNetwork);
  command.knee[swing] = torque(kSwingKneeNetwork);
  command.ankle[stance] = torque(kStanceAnkleNetwork);
  command.ankle[swing] = torque(kSwingAnkleNetwork);
  command.hip_adduction = torque(kHipAdductionNetwork);
  return command;
}

Mask topology_mask(Topology t, int network) {
  Mask mask{};
  if (t == Topology::kFIL) {
    for (int i = 0; i < kInputCount; ++i) mask[i] = true;
    return mask;
  }
  mask[kLocalAngle[network]] = mask[kLocalRate[network]] = mask[kBias] = true;
  if (t == Topology::kLPD) return mask;
  auto add = [&mask](std::initializer_list<int> inputs) {
    for (int i : inputs) mask[i] = true;
  };
  // The 2D RSIL links (Table 3 entries >= 0.80, SPEC §4), by name.
  if (network == kUpperBodyNetwork)
    add({kStanceAnkleAngle, kStanceKneeRate, kSwingKneeRate, kStanceAnkleRate});
  if (network == kInterLegNetwork)
    add({kStanceThighAngle, kStanceKneeAngle, kSwingKneeAngle, kStanceAnkleAngle});
  if (network == kStanceAnkleNetwork)
    add({kBodyAngle, kStanceKneeAngle, kSwingAnkleAngle, kStanceThighRate, kInterLegRate,
         kStanceKneeRate, kSwingAnkleRate});
  // Network 7 (paper §2.5.3): torso roll, yaw, hip adduction, stance ankle pitch and their rates.
  if (network == kHipAdductionNetwork && t == Topology::kSIL)
    add({kBodyRollAngle, kBodyYawAngle, kStanceAnkleAngle, kBodyRollRate, kBodyYawRate,
         kStanceAnkleRate});
  return mask;
}

Controller make_controller(Topology topology, OutputMode output) {
  Controller c;
  c.model = "3d";
  c.topology = topology;
  c.output = output;
  c.input_count = kInputCount;
  c.network_count = kNetworkCount;
  for (int i = 0; i < kInputCount; ++i) c.input_names[i] = std::string(kInputNames[i]);
  for (int n = 0; n < kNetworkCount; ++n) {
    c.network_names[n] = std::string(kNetworkNames[n]);
    c.networks[n].local_angle = kLocalAngle[n];
    c.networks[n].local_rate = kLocalRate[n];
    c.networks[n].mask = topology_mask(topology, n);
    c.learning_rate[n] = 1.0;
    c.mutation_scale[n] = output == OutputMode::kAngle ? 1.0 : 100.0;
  }
  c.normalisation = default_normalisation();
  c.t_init = 0.0;
  return c;
}

void set_pd(Controller& c, int network, double kp, double kd, double set_point) {
  Network& n = c.networks[network];
  n.kp = kp;
  n.kd = kd;
  n.walk[n.local_angle] = n.init[n.local_angle] = 0.0;
  n.walk[n.local_rate] = n.init[n.local_rate] = 0.0;
  n.walk[c.bias_input()] = n.init[c.bias_input()] = set_point;
}

}  // namespace walklab::control::biped3d_inputs
