#pragma once
// One fitness trial of the 3D walker (paper §2.7.2, §2.7.3; SPEC §5): the World on a Terrain3D,
// the controller, the torque budget, stepped until the walker falls, spends its budget, or
// reaches the time cap. The same TrialConfig and TrialResult as the 2D trial, so evaluation,
// evolution and tournaments run either model.
//
// Differences from 2D, all from the paper or SPEC: the walker starts from the model's fixed
// mid-swing state (paper §2.6), so there is no gait initiation (the walking weights act from
// t = 0); torso roll or pitch beyond 1 rad is a fall (SPEC §5); ODE steps at 1 ms.
#include <cstdint>
#include <memory>
#include <utility>

#include "biped3d/params.hpp"
#include "biped3d/scene3d.hpp"
#include "biped3d/world.hpp"
#include "control/biped3d_inputs.hpp"
#include "control/controller.hpp"
#include "terrain/terrain3d.hpp"
#include "trial/batch.hpp"
#include "trial/trial2d.hpp"

namespace walklab::trial {

/// [rad] torso roll or pitch beyond this is a fall (SPEC §5).
inline constexpr double kMaxTorsoTilt3d = 1.0;
/// [N m s] the 3D torque budget (paper §2.7.3: every 3D individual had 1000).
inline constexpr double kTorqueBudget3d = 1000.0;

/// The trial configuration of the 3D walker: the paper's 1000 N m s, SPEC §5's other rules.
inline TrialConfig default_trial_config_3d() {
  TrialConfig c;
  c.torque_budget = kTorqueBudget3d;
  return c;
}

class Trial3D {
 public:
  /// `params` and `terrain` must outlive the trial; the controller is copied. Starts from
  /// params.initial_state placed on the terrain.
  Trial3D(const biped3d::Params& params, const terrain::Terrain3D& terrain,
          const control::Controller& controller, const TrialConfig& config);
  /// Starts from `initial` instead, as given (not moved onto the ground).
  Trial3D(const biped3d::Params& params, const terrain::Terrain3D& terrain,
          const control::Controller& controller, const TrialConfig& config,
          const biped3d::State& initial);
  // A temporary model or terrain would dangle: refused at compile time.
  Trial3D(biped3d::Params&&, const terrain::Terrain3D&, const control::Controller&,
          const TrialConfig&) = delete;
  Trial3D(const biped3d::Params&, terrain::Terrain3D&&, const control::Controller&,
          const TrialConfig&) = delete;
  Trial3D(biped3d::Params&&, const terrain::Terrain3D&, const control::Controller&,
          const TrialConfig&, const biped3d::State&) = delete;
  Trial3D(const biped3d::Params&, terrain::Terrain3D&&, const control::Controller&,
          const TrialConfig&, const biped3d::State&) = delete;

  /// One integration step; does nothing once finished.
  void step();
  /// Steps until the trial ends.
  void run();
  bool finished() const { return result_.end != TrialEnd::kRunning; }

  /// The result so far (final once finished()).
  TrialResult result() const;
  const biped3d::World& world() const { return *world_; }
  const biped3d::Sensors& sensors() const { return world_->sensors(); }
  int stance() const { return stance_.stance(); }
  const biped3d::StepInfo& last_step() const { return info_; }
  const control::Controller& controller() const { return controller_; }
  void set_controller(const control::Controller& controller) { controller_ = controller; }
  /// A perturbation for the next step only: `force` [N, world] at a body's centre of mass
  /// (biped3d::World::push; the GUI's pushes).
  void push(int body, const biped3d::Vec3& force) { world_->push(body, force); }
  /// The same at a world point of the body (biped3d::World::push_at; the GUI's mouse spring).
  void push_at(int body, const biped3d::Vec3& force, const biped3d::Vec3& world_point) {
    world_->push_at(body, force, world_point);
  }
  const biped3d::Params& params() const { return params_; }
  const terrain::Terrain3D& terrain() const { return terrain_; }
  const TrialConfig& config() const { return config_; }

  /// [J] the ground's work on each contact sphere so far (World::contact_index order), ∫ f·v dt;
  /// zeros unless TrialConfig::measure_contact_work, as is energy_ledger()'s step loss.
  const std::array<double, biped3d::kContactSpheres>& contact_work() const { return contact_work_; }
  /// Where the energy went so far: the walker's mechanical energy at the start and now against
  /// the motors', the limit stops' and the passive elements' net work and the step's own loss;
  /// the rest is the ground's (`ground` is the same measured per sphere; they differ by ODE's
  /// joint error reduction and the rotations' integration).
  EnergyLedger energy_ledger() const;

 private:
  FallReason check_fall() const;
  void account(const biped3d::Sensors& before);

  const biped3d::Params& params_;
  const terrain::Terrain3D& terrain_;
  control::Controller controller_;
  TrialConfig config_;
  std::unique_ptr<biped3d::World> world_;
  control::biped3d_inputs::StanceTracker stance_;
  biped3d::StepInfo info_{};
  double start_x_ = 0.0;
  double start_energy_ = 0.0;
  double passive_work_ = 0.0;  ///< [J] ankle roll springs and hip coupling
  double integrator_loss_ = 0.0;  ///< [J] Σ StepInfo::integrator_loss
  std::array<double, biped3d::kContactSpheres> contact_work_{};
  TrialResult result_;
  // Gait bookkeeping, as in 2D.
  GaitTally gait_;
};

/// The scene of a running trial (shapes, contacts, terrain patch) with its overlays filled in.
biped3d::Scene3D snapshot(const Trial3D& trial, double terrain_half_width = 3.0);

/// The 3D terrain of a trial: the paper's generator (Appendix A) with scale r = `roughness`.
terrain::Terrain3D make_trial_terrain_3d(std::uint64_t terrain_seed, double roughness);

/// Convenience: one trial on a fresh terrain of the paper's generator with scale r = `roughness`
/// (0.002 slightly rough, 0.01 the tournament terrain, 0.02 the roughest; Appendix A).
TrialResult run_trial_3d(const biped3d::Params& params, const control::Controller& controller,
                         const TrialConfig& config, std::uint64_t terrain_seed, double roughness);

/// Runs batches of 3D trials on this process's threads (0 = all cores): the runner that puts the
/// 3D walker behind evaluation, evolution and tournaments (they hand it the same TrialBatch as
/// for 2D; the batch's roughness is r). Task k always walks its own terrain seed, so any thread
/// count gives the same results. The 2D params argument of run() is ignored.
class Trial3DBatchRunner : public BatchRunner {
 public:
  /// `params` must outlive the runner.
  Trial3DBatchRunner(const biped3d::Params& params, int threads)
      : params_(params), threads_(threads) {}
  std::vector<TrialResult> run(const biped2d::Params& unused, const TrialBatch& batch,
                               const BatchProgress& progress = {},
                               const std::atomic<bool>* cancel = nullptr) override;

 private:
  const biped3d::Params& params_;
  int threads_;
};

/// A Trial3DBatchRunner with its own copy of the model, for holders that keep no model of their
/// own (a command, a desktop run walking its checkpoint's model).
class OwningTrial3DBatchRunner : public BatchRunner {
 public:
  OwningTrial3DBatchRunner(biped3d::Params params, int threads) : params_(std::move(params)), runner_(params_, threads) {}
  // The runner points at this object's model: a copy would point at the other's.
  OwningTrial3DBatchRunner(const OwningTrial3DBatchRunner&) = delete;
  OwningTrial3DBatchRunner& operator=(const OwningTrial3DBatchRunner&) = delete;
  std::vector<TrialResult> run(const biped2d::Params& unused, const TrialBatch& batch,
                               const BatchProgress& progress = {},
                               const std::atomic<bool>* cancel = nullptr) override {
    return runner_.run(unused, batch, progress, cancel);
  }

 private:
  biped3d::Params params_;
  Trial3DBatchRunner runner_;
};

}  // namespace walklab::trial
