#include "analysis/strides3d.hpp"

#include "terrain/terrain3d.hpp"

namespace walklab::analysis {

KinematicValues kinematics_3d(const biped3d::Sensors& s, int stance) {
  const int swing = 1 - stance;
  KinematicValues v{};
  v[0] = s.q[biped3d::kTorsoPitch];
  v[1] = s.q[biped3d::kTorsoRoll];
  v[2] = s.q[biped3d::kHipAdduction];
  v[3] = s.hip_angle(stance);
  v[4] = s.hip_angle(swing);
  v[5] = s.knee_angle(stance);
  v[6] = s.knee_angle(swing);
  v[7] = s.ankle_angle(stance);
  v[8] = s.ankle_angle(swing);
  return v;
}

void observe(StrideRecorder& recorder, const trial::Trial3D& trial) {
  const biped3d::Sensors& s = trial.sensors();
  recorder.observe(s.time, {s.foot_touching(biped3d::kRight), s.foot_touching(biped3d::kLeft)},
                   [&](int stance) { return kinematics_3d(s, stance); });
}

StrideCollection collect_strides_3d(const biped3d::Params& params,
                                    const control::Controller& controller,
                                    const trial::TrialConfig& config,
                                    const StrideCollectionOptions& o) {
  return collect_strides_with(o, [&](std::uint64_t seed) {
    const terrain::Terrain3D terrain = trial::make_trial_terrain_3d(seed, o.roughness);
    trial::Trial3D trial(params, terrain, controller, config);
    StrideRecorder recorder(o.sample_interval);
    observe(recorder, trial);
    while (!trial.finished()) {
      trial.step();
      observe(recorder, trial);
    }
    return TrialStrides{recorder.take_strides(), trial.result().fell()};
  });
}

}  // namespace walklab::analysis
