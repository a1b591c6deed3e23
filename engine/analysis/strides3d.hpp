#pragma once
// Strides of the 3D walker for Figure 8 (paper §3.5): the 2D walker's StrideRecorder on the 3D
// trial's sensors, with kKinematicNames3d's angles. A stride runs from a heel strike to the
// other foot's; the stance leg is the leg that struck at its start.
#include "analysis/strides.hpp"
#include "biped3d/params.hpp"
#include "trial/trial3d.hpp"

namespace walklab::analysis {

/// kKinematicNames3d's angles of the 3D walker with `stance_leg` as stance [rad].
KinematicValues kinematics_3d(const biped3d::Sensors& sensors, int stance_leg);

/// Feeds a StrideRecorder from a 3D trial: call after every step (and once before the first).
void observe(StrideRecorder& recorder, const trial::Trial3D& trial);

/// As collect_strides, on the 3D walker: terrains from trial::make_trial_terrain_3d with
/// options.roughness as the scale r. The same strides on any number of threads.
StrideCollection collect_strides_3d(const biped3d::Params& params,
                                    const control::Controller& controller,
                                    const trial::TrialConfig& config,
                                    const StrideCollectionOptions& options);

}  // namespace walklab::analysis
