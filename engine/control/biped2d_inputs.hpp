#pragma once
// The 2D walker's side of the linear reactive controller: its 16 inputs, its six networks, the
// stance/swing assignment, and the mapping of network outputs to joint motors (SPEC §4).
#include <array>
#include <string_view>

#include "biped2d/state.hpp"
#include "biped2d/walker.hpp"
#include "control/controller.hpp"

namespace walklab::control::biped2d_inputs {

enum Input : int {
  kBodyAngle = 0,        ///< φb, upper-body lean, forward positive
  kStanceThighAngle,     ///< φt,st, stance thigh to the vertical (eq. 1)
  kInterLegAngle,        ///< φil = φh,sw - φh,st (eq. 2)
  kStanceKneeAngle,
  kSwingKneeAngle,
  kStanceAnkleAngle,
  kSwingAnkleAngle,
  kBodyRate,
  kStanceThighRate,
  kInterLegRate,
  kStanceKneeRate,
  kSwingKneeRate,
  kStanceAnkleRate,
  kSwingAnkleRate,
  kDoubleStance,         ///< 1 while both feet touch the ground
  kBias,                 ///< 1
  kInputCount
};

inline constexpr std::array<std::string_view, kInputCount> kInputNames = {
    "body_angle",        "stance_thigh_angle", "inter_leg_angle",  "stance_knee_angle",
    "swing_knee_angle",  "stance_ankle_angle", "swing_ankle_angle", "body_rate",
    "stance_thigh_rate", "inter_leg_rate",     "stance_knee_rate", "swing_knee_rate",
    "stance_ankle_rate", "swing_ankle_rate",   "double_stance",    "bias"};

enum NetworkId : int {
  kUpperBodyNetwork = 0,
  kInterLegNetwork,
  kStanceKneeNetwork,
  kSwingKneeNetwork,
  kStanceAnkleNetwork,
  kSwingAnkleNetwork,
  kNetworkCount
};

inline constexpr std::array<std::string_view, kNetworkCount> kNetworkNames = {
    "upper_body", "inter_leg", "stance_knee", "swing_knee", "stance_ankle", "swing_ankle"};

/// Each network's own angle and rate (the LPD links, Table 3's bold entries).
inline constexpr std::array<int, kNetworkCount> kLocalAngle = {
    kBodyAngle, kInterLegAngle, kStanceKneeAngle, kSwingKneeAngle, kStanceAnkleAngle, kSwingAnkleAngle};
inline constexpr std::array<int, kNetworkCount> kLocalRate = {
    kBodyRate, kInterLegRate, kStanceKneeRate, kSwingKneeRate, kStanceAnkleRate, kSwingAnkleRate};

/// Default normalisation ranges [A] (SPEC §4): angles from Table 2, φb and φt,st ±π/2, φil ±2π/3,
/// rates ±10 rad/s. Double stance and bias pass through unscaled.
Normalisation default_normalisation();

/// Which leg is stance (paper §2.4): the foot on the ground in single support, the trailing leg
/// (ankle further back) in double support; in flight, or with both ankles level, it stays.
class StanceTracker {
 public:
  explicit StanceTracker(int initial_stance = biped2d::kRight) : stance_(initial_stance) {}
  /// Updates from the state's contact flags and ankle positions; returns the stance leg.
  int update(const biped2d::Params& params, const biped2d::State& state);
  int stance() const { return stance_; }
  int swing() const { return 1 - stance_; }

 private:
  int stance_;
};

/// The 16 raw inputs for stance leg `stance`.
std::array<double, kMaxInputs> read_inputs(const biped2d::State& state, int stance);

/// Network outputs to the six motors (eq. 6): the swing hip applies τ2, the stance hip τ1 - τ2, so
/// the upper body feels network 1 alone and network 2 sets the inter-leg angle. The knee and
/// ankle networks' own-rate damping is left to the step to apply implicitly.
biped2d::MotorCommand actuate(const std::array<NetworkOutput, kMaxNetworks>& out, int stance);

/// A 2D controller with the given topology and output mode, every weight 0, names and default
/// normalisation filled in.
Controller make_controller(Topology topology, OutputMode output = OutputMode::kTorque);

/// Physical PD gains of one network: τ = kp (set_point - φ) - kd φ̇ on its local angle.
struct PdGains {
  double kp = 0.0;         ///< [N m/rad]
  double kd = 0.0;         ///< [N m s/rad]
  double set_point = 0.0;  ///< [rad]
};

/// The paper's initial PD gains (§2.7.3): kp = [300, 100, 300, 10, 300, 20] N m/rad,
/// kd = [15, 0, 15, 0, 0, 1] N m s/rad, in network order.
inline constexpr std::array<double, kNetworkCount> kPaperKp = {300, 100, 300, 10, 300, 20};
inline constexpr std::array<double, kNetworkCount> kPaperKd = {15, 0, 15, 0, 0, 1};

/// Writes a torque-mode network's local angle, local rate and bias weights (walk and init) so
/// that it is the PD controller `gains`; other weights stay.
void set_pd_weights(Controller& controller, int network, const PdGains& gains, bool walk = true);
/// The PD controller a network's local weights amount to (non-local links ignored); in angle
/// mode, together with the network's own P and D gains.
PdGains pd_gains(const Controller& controller, int network, bool walk = true);

}  // namespace walklab::control::biped2d_inputs
