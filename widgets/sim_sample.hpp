#pragma once
// One recorded moment of the live simulation: what the history, the telemetry plots, the network
// diagram and scrubbing read. Plain engine data, no Qt, so app/gui can record it and widgets/
// can show it without knowing the simulation thread.
#include <cstdint>

#include "biped2d/state.hpp"
#include "biped2d/walker.hpp"
#include "biped3d/state.hpp"

namespace walklab::widgets {

struct SimSample {
  biped2d::State state;          ///< coordinates, rates, contacts, time [s]
  biped2d::JointValues applied;  ///< motor torques of the last step [N m]
  biped2d::JointValues limits;   ///< joint-limit torques of the last step [N m]
  double torque_cost = 0.0;      ///< [N m s] spent since the trial started (eq. 4)
  double positive_work = 0.0;    ///< [J]
  double distance = 0.0;         ///< [m] hip x travelled since the trial started
  int stance = 0;                ///< stance leg (biped2d::Leg)
  /// [N] the largest size of the sum of the external forces (the pushes acting and a mouse drag)
  /// over the steps since the previous sample (0 when nothing perturbed the walker), so that a
  /// plot shows when and how hard, a push shorter than the sample interval too.
  double external_force = 0.0;
};

/// A 3D contact sphere's ground contact at a recorded moment, as the scene draws it. A world
/// rebuilt from a moment's coordinates has no contacts until it steps (ODE makes its contact
/// joints in the step), so a replay and a branch's first frame draw these instead. Single
/// precision, for drawing only: ten minutes of history hold 60000 of them per corner.
struct ContactMoment3D {
  Eigen::Vector3f point = Eigen::Vector3f::Zero();  ///< [m] on the terrain
  Eigen::Vector3f force = Eigen::Vector3f::Zero();  ///< [N] on the foot, from the last step
  bool touching = false;
};

/// The 3D walker's recorded moment: its sensors (coordinates, rates, contacts, joint positions)
/// and what the newest step applied.
struct SimSample3D {
  biped3d::Sensors sensors;   ///< time [s], coordinates, rates, contacts
  biped3d::StepInfo step;     ///< motor and limit torques of the last step [N m]
  double torque_cost = 0.0;   ///< [N m s] spent since the trial started
  double positive_work = 0.0; ///< [J]
  double distance = 0.0;      ///< [m] hip x travelled since the trial started
  int stance = 0;             ///< stance leg, as the controller sees it
  double external_force = 0.0;  ///< [N] as SimSample's: the pushes and a mouse drag since the previous sample
  std::array<ContactMoment3D, biped3d::kContactSpheres> contacts{};  ///< each sole corner's
};

}  // namespace walklab::widgets
