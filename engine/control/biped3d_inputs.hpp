#pragma once
// The 3D walker's side of the linear reactive controller (paper §2.4, §2.5.3, §2.7.3; SPEC §4):
// its 25 states and the bias, its seven networks, the stance/swing assignment, the stance-side
// mirroring of lateral states, and the mapping of network outputs to the seven motors.
//
// Mirroring [P §2.4, extended A]: the paper multiplies torso roll, yaw and their rates by -1
// when the left foot is stance, so that one set of weights serves both stance sides. Those are
// the lateral states that change sign under a left-right mirror image; the hip adduction angle
// does not (the coupling is mirror-symmetric, state.hpp), nor does network 7's output, a desired
// adduction angle. The ankle rolls do change sign, and the paper, whose SIL network never read
// them, is silent: WalkLab flips them too (and their rates), which makes the controller exactly
// mirror-symmetric: a state and its mirror image with the other stance foot give the same inputs.
#include <array>
#include <string_view>

#include "biped3d/params.hpp"
#include "biped3d/state.hpp"
#include "control/controller.hpp"

namespace walklab::control::biped3d_inputs {

/// The inputs: the 2D walker's 14 states and double stance under the same names and indices,
/// then the 10 lateral states, then the bias (SPEC §4: 25 states and the bias).
enum Input : int {
  kBodyAngle = 0,     ///< φb, torso pitch, forward positive
  kStanceThighAngle,  ///< φt,st = φh,st - φb (eq. 1)
  kInterLegAngle,     ///< φil = φh,sw - φh,st (eq. 2)
  kStanceKneeAngle,
  kSwingKneeAngle,
  kStanceAnkleAngle,  ///< ankle pitch
  kSwingAnkleAngle,
  kBodyRate,
  kStanceThighRate,
  kInterLegRate,
  kStanceKneeRate,
  kSwingKneeRate,
  kStanceAnkleRate,
  kSwingAnkleRate,
  kDoubleStance,          ///< 1 while both feet touch the ground
  kBodyRollAngle,         ///< torso roll, × -1 for a left stance
  kBodyYawAngle,          ///< torso yaw, × -1 for a left stance
  kHipAdductionAngle,     ///< the shared hip adduction angle (mirror-symmetric already)
  kStanceAnkleRollAngle,  ///< × -1 for a left stance
  kSwingAnkleRollAngle,   ///< × -1 for a left stance
  kBodyRollRate,
  kBodyYawRate,
  kHipAdductionRate,
  kStanceAnkleRollRate,
  kSwingAnkleRollRate,
  kBias,  ///< 1
  kInputCount
};
static_assert(kInputCount <= kMaxInputs);

inline constexpr std::array<std::string_view, kInputCount> kInputNames = {"body_angle",
                                                                          "stance_thigh_angle",
                                                                          "inter_leg_angle",
                                                                          "stance_knee_angle",
                                                                          "swing_knee_angle",
                                                                          "stance_ankle_angle",
                                                                          "swing_ankle_angle",
                                                                          "body_rate",
                                                                          "stance_thigh_rate",
                                                                          "inter_leg_rate",
                                                                          "stance_knee_rate",
                                                                          "swing_knee_rate",
                                                                          "stance_ankle_rate",
                                                                          "swing_ankle_rate",
                                                                          "double_stance",
                                                                          "body_roll_angle",
                                                                          "body_yaw_angle",
                                                                          "hip_adduction_angle",
                                                                          "stance_ankle_roll_angle",
                                                                          "swing_ankle_roll_angle",
                                                                          "body_roll_rate",
                                                                          "body_yaw_rate",
                                                                          "hip_adduction_rate",
                                                                          "stance_ankle_roll_rate",
                                                                          "swing_ankle_roll_rate",
                                                                          "bias"};

enum NetworkId : int {
  kUpperBodyNetwork = 0,
  kInterLegNetwork,
  kStanceKneeNetwork,
  kSwingKneeNetwork,
  kStanceAnkleNetwork,
  kSwingAnkleNetwork,
  kHipAdductionNetwork,  ///< network 7 (paper §2.5.3)
  kNetworkCount
};
static_assert(kNetworkCount <= kMaxNetworks);

inline constexpr std::array<std::string_view, kNetworkCount> kNetworkNames = {
    "upper_body",   "inter_leg",   "stance_knee",  "swing_knee",
    "stance_ankle", "swing_ankle", "hip_adduction"};

inline constexpr std::array<int, kNetworkCount> kLocalAngle = {
    kBodyAngle,        kInterLegAngle,   kStanceKneeAngle,  kSwingKneeAngle,
    kStanceAnkleAngle, kSwingAnkleAngle, kHipAdductionAngle};
inline constexpr std::array<int, kNetworkCount> kLocalRate = {
    kBodyRate,        kInterLegRate,   kStanceKneeRate,  kSwingKneeRate,
    kStanceAnkleRate, kSwingAnkleRate, kHipAdductionRate};

/// Default normalisation ranges [A] (SPEC §4): the 2D ranges for the 2D states; torso roll ±1 rad
/// (the fall limit, SPEC §5), yaw ±1 rad, hip adduction its ±0.35 rad limit, ankle roll ±π/4, the
/// rates ±10 rad/s. Double stance and bias pass through.
Normalisation default_normalisation(const biped3d::Params& params = {});

/// Which leg is stance (paper §2.4), as in 2D: the foot on the ground in single support; in double
/// support the trailing leg, whose ankle is further back along the torso's heading [A: the
/// heading rather than world x, so a walker that turns keeps a sensible assignment]; otherwise
/// it stays. At the start the right leg is stance (SPEC §4).
class StanceTracker {
 public:
  explicit StanceTracker(int initial_stance = biped3d::kRight) : stance_(initial_stance) {}
  int update(const biped3d::Sensors& sensors);
  int stance() const { return stance_; }
  int swing() const { return 1 - stance_; }

 private:
  int stance_;
};

/// +1 for a right stance, -1 for a left: the factor of the mirrored inputs (see the file comment).
constexpr double lateral_sign(int stance) {
  return stance == biped3d::kRight ? 1.0 : -1.0;
}

/// The 26 raw inputs for stance leg `stance`. Hot path: no allocation.
std::array<double, kMaxInputs> read_inputs(const biped3d::Sensors& sensors, int stance);

/// Network outputs to the seven motors: eq. (6) for the hips as in 2D (swing hip τ2, stance hip
/// τ1 - τ2), knees and ankle pitch by stance and swing, network 7 to the adduction actuator.
/// Every network's own-rate damping is applied
/// explicitly (τ = torque - damping · rate): ODE's step is 1 ms, where the 3D joints' dampers are
/// well inside Euler's stability limit at the paper's gains.
biped3d::MotorCommand actuate(const std::array<NetworkOutput, kMaxNetworks>& out, int stance);

/// The connection mask of a topology (SPEC §4): LPD the local angle, rate and bias; FIL all 26
/// inputs; SIL the 3D SIL of the paper (§2.5.3, §2.7.3): the 2D RSIL links for the six shared
/// networks [A, SPEC], and network 7 with torso roll, yaw, hip adduction angle, stance ankle pitch,
/// their rates and the bias; RSIL the same six and network 7 LPD [A].
Mask topology_mask(Topology t, int network);

/// A 3D controller (model "3d") with the given topology and output mode, every weight 0, PD gains
/// 0, names and default normalisation filled in, t_init 0 (3D has no gait initiation, paper §2.6).
/// In angle mode each network's mutation scale g_n is 1 rad per unit input [A]: its weights are
/// desired angles, so σ0 = 0.005 (§2.7.3) moves a set point by about 5 mrad.
Controller make_controller(Topology topology, OutputMode output = OutputMode::kAngle);

/// An angle-mode network as a PD controller on its local angle: τ = kp (set_point - φ) - kd φ̇
/// (the bias weight is the set point, the local angle and rate weights are zeroed; other weights
/// stay).
void set_pd(Controller& controller, int network, double kp, double kd, double set_point);

}  // namespace walklab::control::biped3d_inputs
