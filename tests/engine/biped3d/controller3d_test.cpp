// The 3D controller inputs, networks and masks (paper §2.4, §2.5.3; SPEC §4), and their file form.
#include <gtest/gtest.h>

#include "control/biped3d_inputs.hpp"
#include "core/random.hpp"
#include "io/controller_json.hpp"

namespace walklab::control {
namespace {

namespace in = biped3d_inputs;
using biped3d::kLeft;
using biped3d::kRight;

biped3d::Sensors random_sensors(std::uint64_t seed) {
  Rng rng(seed);
  biped3d::Sensors s;
  for (int i = 0; i < biped3d::kCoordinates; ++i) {
    s.q[i] = rng.uniform(-0.5, 0.5);
    s.qd[i] = rng.uniform(-2.0, 2.0);
  }
  for (int leg = 0; leg < 2; ++leg) {
    s.heel_contact[leg] = rng.chance(0.5);
    s.toe_contact[leg] = rng.chance(0.5);
    s.ankle[leg] = biped3d::Vec3(rng.uniform(-0.3, 0.3), biped3d::leg_side(leg) * 0.1, 0.02);
  }
  return s;
}

// The same walker seen in a left-right mirror: y and every rotation about x or z change sign, the
// legs swap. The hip adduction angle is mirror-symmetric already (state.hpp).
biped3d::Sensors mirrored(const biped3d::Sensors& s) {
  using namespace biped3d;
  Sensors m = s;
  for (int k : {kHipY, kTorsoRoll, kTorsoYaw}) {
    m.q[k] = -s.q[k];
    m.qd[k] = -s.qd[k];
  }
  for (int leg = 0; leg < 2; ++leg) {
    const int other = 1 - leg;
    m.q[hip_coordinate(leg)] = s.q[hip_coordinate(other)];
    m.q[knee_coordinate(leg)] = s.q[knee_coordinate(other)];
    m.q[ankle_coordinate(leg)] = s.q[ankle_coordinate(other)];
    m.q[ankle_roll_coordinate(leg)] = -s.q[ankle_roll_coordinate(other)];
    m.qd[hip_coordinate(leg)] = s.qd[hip_coordinate(other)];
    m.qd[knee_coordinate(leg)] = s.qd[knee_coordinate(other)];
    m.qd[ankle_coordinate(leg)] = s.qd[ankle_coordinate(other)];
    m.qd[ankle_roll_coordinate(leg)] = -s.qd[ankle_roll_coordinate(other)];
    m.heel_contact[leg] = s.heel_contact[other];
    m.toe_contact[leg] = s.toe_contact[other];
    m.ankle[leg] = Vec3(s.ankle[other].x(), -s.ankle[other].y(), s.ankle[other].z());
  }
  return m;
}

// Paper §2.4: roll, yaw and their rates are multiplied by -1 when the left foot is stance.
TEST(Inputs3D, RollAndYawChangeSignWithTheStanceFoot) {
  const biped3d::Sensors s = random_sensors(1);
  const auto right = in::read_inputs(s, kRight), left = in::read_inputs(s, kLeft);
  for (int i : {in::kBodyRollAngle, in::kBodyYawAngle, in::kBodyRollRate, in::kBodyYawRate}) {
    EXPECT_NE(right[i], 0.0);
    EXPECT_DOUBLE_EQ(left[i], -right[i]) << in::kInputNames[i];
  }
  EXPECT_DOUBLE_EQ(right[in::kBodyRollAngle], s.q[biped3d::kTorsoRoll]);
  EXPECT_DOUBLE_EQ(right[in::kBodyYawRate], s.qd[biped3d::kTorsoYaw]);
  // The sagittal states are the 2D walker's, by stance and swing leg.
  EXPECT_DOUBLE_EQ(right[in::kInterLegAngle], s.q[biped3d::kLeftHip] - s.q[biped3d::kRightHip]);
  EXPECT_DOUBLE_EQ(left[in::kInterLegAngle], s.q[biped3d::kRightHip] - s.q[biped3d::kLeftHip]);
  EXPECT_DOUBLE_EQ(right[in::kStanceThighAngle],
                   s.q[biped3d::kRightHip] - s.q[biped3d::kTorsoPitch]);
  EXPECT_DOUBLE_EQ(right[in::kBias], 1.0);
}

// With the paper's flip extended to the ankle rolls, a state and its mirror image with the other
// stance foot give the same 26 inputs: one set of weights serves both sides.
TEST(Inputs3D, MirrorImageWithTheOtherStanceFootGivesTheSameInputs) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const biped3d::Sensors s = random_sensors(seed);
    const auto a = in::read_inputs(s, kRight), b = in::read_inputs(mirrored(s), kLeft);
    for (int i = 0; i < in::kInputCount; ++i) EXPECT_NEAR(a[i], b[i], 1e-15) << in::kInputNames[i];
  }
}

TEST(Inputs3D, StanceTrackerUsesContactsThenTheTrailingAnkle) {
  biped3d::Sensors s;
  in::StanceTracker tracker;
  EXPECT_EQ(tracker.stance(), kRight);
  s.toe_contact[kLeft] = true;
  EXPECT_EQ(tracker.update(s), kLeft);
  s.heel_contact[kRight] = true;  // double support: the right ankle is further back
  s.ankle[kRight] = biped3d::Vec3(-0.1, -0.1, 0.02);
  s.ankle[kLeft] = biped3d::Vec3(0.2, 0.1, 0.02);
  EXPECT_EQ(tracker.update(s), kRight);
  s.heel_contact[kRight] = s.toe_contact[kLeft] = false;  // flight: unchanged
  EXPECT_EQ(tracker.update(s), kRight);
}

// SPEC §4: the 3D SIL is the 2D RSIL set for the six shared networks plus network 7 with torso
// roll, yaw, hip adduction angle, stance ankle pitch, their rates and the bias.
TEST(Controller3D, SilMaskAndSevenNetworks) {
  const Controller c = in::make_controller(Topology::kSIL);
  EXPECT_EQ(c.model, "3d");
  EXPECT_EQ(c.input_count, 26);
  EXPECT_EQ(c.network_count, 7);
  EXPECT_EQ(c.output, OutputMode::kAngle);
  EXPECT_EQ(c.bias_input(), in::kBias);
  EXPECT_EQ(c.connection_count(), 6 * 3 + 15 + 9);
  const Mask& adduction = c.networks[in::kHipAdductionNetwork].mask;
  int links = 0;
  for (int i = 0; i < c.input_count; ++i) links += adduction[i];
  EXPECT_EQ(links, 9);
  for (int i : {in::kBodyRollAngle, in::kBodyYawAngle, in::kHipAdductionAngle,
                in::kStanceAnkleAngle, in::kBodyRollRate, in::kBodyYawRate, in::kHipAdductionRate,
                in::kStanceAnkleRate, in::kBias})
    EXPECT_TRUE(adduction[i]) << in::kInputNames[i];
  EXPECT_EQ(in::make_controller(Topology::kFIL).connection_count(), 7 * 26);
}

// Angle mode (Fig. 3b): torque = P (desired - angle) - D rate on the network's own joint; the
// adduction network drives the adduction actuator, eq. (6) maps the hips as in 2D.
TEST(Controller3D, AnglePdOutputAndActuation) {
  Controller c = in::make_controller(Topology::kSIL);
  for (int n = 0; n < 7; ++n) in::set_pd(c, n, 10.0 * (n + 1), 0.5 * (n + 1), 0.1 * n);
  const biped3d::Sensors s = random_sensors(3);
  for (int stance : {kRight, kLeft}) {
    const auto x = in::read_inputs(s, stance);
    std::array<NetworkOutput, kMaxNetworks> out;
    c.evaluate(x, 1e9, out);
    const biped3d::MotorCommand m = in::actuate(out, stance);
    auto pd = [&](int n) {
      return 10.0 * (n + 1) * (0.1 * n - x[in::kLocalAngle[n]]) -
             0.5 * (n + 1) * x[in::kLocalRate[n]];
    };
    const int swing = 1 - stance;
    EXPECT_NEAR(m.hip[swing], pd(1), 1e-12);
    EXPECT_NEAR(m.hip[stance], pd(0) - pd(1), 1e-12);
    EXPECT_NEAR(m.knee[stance], pd(2), 1e-12);
    EXPECT_NEAR(m.knee[swing], pd(3), 1e-12);
    EXPECT_NEAR(m.ankle[stance], pd(4), 1e-12);
    EXPECT_NEAR(m.ankle[swing], pd(5), 1e-12);
    EXPECT_NEAR(m.hip_adduction, pd(6), 1e-12);
  }
}

TEST(Controller3D, FileRoundTripAndErrorsNameThe3dInputs) {
  Controller c = in::make_controller(Topology::kSIL);
  Rng rng(9);
  for (int n = 0; n < c.network_count; ++n) {
    c.networks[n].kp = rng.uniform(1.0, 50.0);
    c.networks[n].kd = rng.uniform(0.0, 3.0);
    for (int i = 0; i < c.input_count; ++i)
      if (c.networks[n].mask[i]) c.networks[n].walk[i] = rng.uniform(-1.0, 1.0);
  }
  const io::Json j = io::to_json(c);
  EXPECT_EQ(j["model"], "3d");
  EXPECT_TRUE(j["networks"][6]["walk"].contains("body_roll_angle"));
  const Controller back = io::controller_from_json(io::Field(j, "c.json"));
  EXPECT_EQ(back.model, "3d");
  EXPECT_EQ(back.connection_count(), c.connection_count());
  for (int n = 0; n < c.network_count; ++n) {
    EXPECT_EQ(back.networks[n].walk, c.networks[n].walk);
    EXPECT_EQ(back.networks[n].mask, c.networks[n].mask);
    EXPECT_EQ(back.networks[n].kp, c.networks[n].kp);
  }
  io::Json bad = j;
  bad["networks"][6]["walk"]["body_rol_angle"] = 1.0;
  try {
    io::controller_from_json(io::Field(bad, "c.json"));
    FAIL() << "accepted an unknown input";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.json: networks[6].walk.body_rol_angle"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("swing_ankle_roll_rate"), std::string::npos) << e.what();
  }
  io::Json seven = j;
  seven["networks"].erase(6);
  EXPECT_THROW(io::controller_from_json(io::Field(seven, "c.json")), InputError);
}

}  // namespace
}  // namespace walklab::control
