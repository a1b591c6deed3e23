#pragma once
// One recorded moment of the live simulation: what the history, the telemetry plots, the network
// diagram and scrubbing read. Plain engine data, no Qt, so app/gui can record it and widgets/
// can show it without knowing the simulation thread.
#include <cstdint>

#include "biped2d/state.hpp"
#include "biped2d/walker.hpp"

namespace walklab::widgets {

struct SimSample {
  biped2d::State state;          ///< coordinates, rates, contacts, time [s]
  biped2d::JointValues applied;  ///< motor torques of the last step [N m]
  biped2d::JointValues limits;   ///< joint-limit torques of the last step [N m]
  double torque_cost = 0.0;      ///< [N m s] spent since the trial started (eq. 4)
  double positive_work = 0.0;    ///< [J]
  double distance = 0.0;         ///< [m] hip x travelled since the trial started
  int stance = 0;                ///< stance leg (biped2d::Leg)
};

}  // namespace walklab::widgets
