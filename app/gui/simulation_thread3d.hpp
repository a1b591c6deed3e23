#pragma once
// The live simulation of the 3D walker (DESIGN.md § Threads), the counterpart of
// SimulationThread for a controller with model "3d". One std::thread owns the trial::Trial3D
// (ODE, 1 ms steps); widgets post Command3D values and read the newest Snapshot3D (latest wins).
// The loop, the queue, the snapshot and the pacing are every walker's (LiveLoop, live_loop.hpp),
// and so are the commands a 3D user has: pause, step, speed, reset, new terrain, controller,
// weight, link, auto-restart, pushes on the torso, and video recording through the scene view's
// orbit camera, and the mouse spring on any body; it records a History3D for the telemetry
// plots, scrubbing (Seek, Live) and branching. (The PD tuner edits the controller's own gains.)
//
// No Qt here: plain C++, tested without an event loop (tests/app/simulation_thread3d_test.cpp).
#include <cstdint>
#include <memory>
#include <optional>
#include <variant>
#include <vector>

#include "app/gui/live_loop.hpp"
#include "app/gui/push_schedule.hpp"
#include "app/gui/sample_history.hpp"
#include "biped3d/params.hpp"
#include "biped3d/scene3d.hpp"
#include "control/controller.hpp"
#include "render/draw3d.hpp"
#include "terrain/terrain3d.hpp"
#include "trial/trial3d.hpp"
#include "widgets/sim_sample.hpp"

namespace walklab::gui {

/// The commands of the 3D thread, the values every walker takes (live_loop.hpp): cmd::Step
/// counts 3D steps (the model's time_step, 1 ms); cmd::NewTerrain's roughness is the scale r of
/// the 3D generator (Appendix A: 0.002 slightly rough, 0.01 the tournament terrain, 0.02 the
/// roughest).
namespace cmd {
/// Records the live 3D trial (LiveRecording: a frame every slow_motion / fps seconds of
/// simulated time) as `walklab record --model 3d` draws it. The camera follows the hip: with
/// `camera` the user's orbit (its angles, distance and field of view kept), else the default 3/4
/// view with `metres_across` of world across the frame.
struct StartRecording3D : VideoSpec {
  std::optional<render::OrbitCamera> camera;
  double metres_across = 4.0;
};
/// A push on the torso's centre of mass (the hip links ride on it): `force` [N, world: x
/// forward, y to the walker's left, z up] for `duration` [s]. With trigger_leg >= 0 it waits for
/// that leg's next touchdown, then `delay` [s] (a gait phase); otherwise it starts after `delay`.
struct Push3D {
  biped3d::Vec3 force = biped3d::Vec3::Zero();
  double duration = 0.1;
  double delay = 0.0;
  int trigger_leg = -1;
  bool every_trial = false;  ///< at trial time `delay` of every trial, as cmd::Push's
  bool operator==(const Push3D&) const = default;
};
/// The mouse spring in 3D (MuJoCo-viewer style, as the 2D SetDrag): pulls the point of `body`
/// (biped3d::Body; a hip link pulls the torso it rides on) that was at `grab` [m, world] when
/// the drag began towards `target` [m, world] with stiffness [N/m] and damping [N s/m] on the
/// point's velocity, force capped at max_force [N]. The defaults are the 2D spring's scaled by
/// the walkers' masses (14.7 kg against 70 kg); the cap is twice the walker's weight. Repeated
/// with the same body and grab it moves the target only; active until cmd::ClearDrag.
struct SetDrag3D {
  int body = biped3d::kTorso;
  biped3d::Vec3 grab = biped3d::Vec3::Zero();
  biped3d::Vec3 target = biped3d::Vec3::Zero();
  double stiffness = 630.0;
  double damping = 32.0;
  double max_force = 290.0;
};
}  // namespace cmd

using Command3D = std::variant<cmd::Pause, cmd::Step, cmd::SetSpeed, cmd::Reset, cmd::NewTerrain,
                               cmd::SetController, cmd::SetWeight, cmd::SetLink,
                               cmd::SetAutoRestart, cmd::SetLabel, cmd::StartRecording3D, cmd::StopRecording,
                               cmd::Push3D, cmd::CancelPushes, cmd::Seek, cmd::Live, cmd::Branch,
                               cmd::SetDrag3D, cmd::ClearDrag, cmd::SetGhost>;

/// The 3D walker's recorded trajectory (sample_history.hpp), cleared with every new trial.
using History3D = SampleHistory<widgets::SimSample3D>;

/// [m] r of the live 3D trial's terrain unless the setup says otherwise: the paper's "slightly
/// rough" terrain (app::kDefaultRoughness3d, the 3D commands' default).
inline constexpr double kLiveRoughness3d = 0.002;

/// What the GUI reads: a consistent picture of the live 3D trial at one moment (with LiveStatus:
/// controller, pause, speed, the commands applied, steps, the newest message).
struct Snapshot3D : LiveStatus {
  biped3d::Scene3D scene;  ///< terrain patch of terrain_half_width around the hip, overlays set
  biped3d::StepInfo last_step;  ///< the motor torques of the newest step
  trial::TrialResult result;    ///< of the trial so far
  double time = 0.0;            ///< [s] simulated time of the trial
  /// The controller's raw inputs now (SPEC §4, not normalised), for the network diagram.
  std::array<double, control::kMaxInputs> inputs{};
  std::uint64_t terrain_seed = 1;
  double roughness = kLiveRoughness3d;  ///< r
  int pending_pushes = 0;  ///< pushes waiting or acting
  int every_trial_pushes = 0;  ///< pushes given for every trial
  bool pushing = false;    ///< a push acted in the newest step
  bool dragging = false;   ///< the mouse spring holds a body
  biped3d::Vec3 drag_point = biped3d::Vec3::Zero();   ///< [m] world point being pulled now
  biped3d::Vec3 drag_target = biped3d::Vec3::Zero();  ///< [m] where the spring pulls it
  std::size_t history_size = 0;
  std::uint64_t history_epoch = 0;
  /// The ghost (cmd::SetGhost) at the moment shown, a recorded one too, and its trial's result
  /// (a branch's earlier part included); empty without a ghost.
  std::optional<biped3d::Scene3D> ghost;
  std::optional<trial::TrialResult> ghost_result;
};

/// The 3D ghost's moment at a history sample, as the 2D GhostSample.
struct GhostSample3D {
  biped3d::State state;
  double time = 0.0;  ///< [s] the walk's clock, a branch's earlier part included
  int stance = 0;
  double torque_cost = 0.0;    ///< [N m s]
  double positive_work = 0.0;  ///< [J]
  double distance = 0.0;       ///< [m]
  trial::TrialEnd end = trial::TrialEnd::kRunning;
  trial::FallReason fall_reason = trial::FallReason::kNone;
};

class SimulationThread3D : public LiveLoop<SimulationThread3D, Command3D, Snapshot3D> {
 public:
  /// With LiveSetup's controller (model "3d"), start_paused, speed and auto_restart.
  struct Setup : LiveSetup {
    biped3d::Params params;
    std::uint64_t terrain_seed = 1;
    double roughness = kLiveRoughness3d;  ///< r
    /// The torque budget and time cap. Default: trial::default_trial_config_3d() (1000 N m s).
    std::optional<trial::TrialConfig> config;
    double terrain_half_width = 4.0;  ///< [m] terrain drawn around the hip in each snapshot
  };

  /// Starts the thread. Any thread may construct; the destructor stops and joins it. post(),
  /// wait_applied(), wait_steps() and snapshot() are LiveLoop's.
  explicit SimulationThread3D(Setup setup);
  ~SimulationThread3D();

  const biped3d::Params& params() const { return params_; }
  const History3D& history() const { return history_; }

 private:
  using Loop = LiveLoop<SimulationThread3D, Command3D, Snapshot3D>;
  friend Loop;

  // What LiveLoop asks of its walker.
  trial::Trial3D& live_trial() { return *trial_; }
  const trial::Trial3D& live_trial() const { return *trial_; }
  /// The walker's clock, continued across a branch (a branched trial's own clock starts at 0):
  /// what the scene, the samples and videos show.
  double walker_time() const { return trial_->sensors().time + time_offset_; }
  /// The clock the loop paces: the walker's, or the ghost's while it walks on alone.
  double simulated_time() const {
    return ghost_walks_alone() ? ghost_trial_->sensors().time + ghost_before_.before.time
                               : trial_->sensors().time + time_offset_;
  }
  /// The ghost walks on after the walker's trial has ended, until its own ends.
  bool keeps_stepping() const { return !trial_->finished() || ghost_walks_alone(); }
  bool ghost_walking() const {
    return ghost_trial_ && !ghost_trial_->finished() && !ghost_before_.ended();
  }
  bool ghost_walks_alone() const { return trial_->finished() && ghost_walking(); }
  /// The trial's result with what came before a branch.
  trial::TrialResult total_result() const;
  bool budget_counts_work() const { return false; }  // the 3D trial keeps the paper's torque budget
  bool budget_counts_only_positive_work() const { return false; }
  bool budget_pools_motor_power() const { return false; }
  /// The trial was built on the constructing thread; ODE wants its data on this one too.
  void on_thread_start();
  void apply(Command3D& command);
  void reset_trial();
  void step_once();
  /// The mouse spring's force on its point in the coming step; returns it.
  biped3d::Vec3 pull();
  // [N] the largest sum of the pushes and the drag since the last sample (a push shorter than
  // the sample interval is seen too)
  double external_force_peak_ = 0.0;
  void record_frame();
  /// Draws the live trial into the recording's frame (record_frame then writes it).
  void draw_frame();
  void describe(Snapshot3D& s) const;
  /// The live walker as the screen and a video draw it: the whole walk's clock, distance, cost
  /// and budget (a branch's earlier part included), its pushes, a branch's first contacts.
  biped3d::Scene3D live_scene() const;
  biped3d::Scene3D live_ghost_scene() const;
  void record_sample();
  std::array<bool, 2> feet_down() const;
  /// A fresh ghost trial (a new trial), or one from its recorded moment `from` (a branch).
  void reset_ghost(const GhostSample3D* from = nullptr);
  trial::TrialResult ghost_total_result() const;
  /// The ghost's scene at a recorded moment (a throw-away world in its state).
  biped3d::Scene3D ghost_scene(const GhostSample3D& moment) const;

  const biped3d::Params params_;
  const double terrain_half_width_;

  // Owned by the simulation thread once it runs.
  trial::TrialConfig config_;
  std::uint64_t terrain_seed_;
  double roughness_;
  std::unique_ptr<const terrain::Terrain3D> terrain_;
  std::unique_ptr<trial::Trial3D> trial_;
  std::optional<LiveRecording<cmd::StartRecording3D>> recording_;
  PushSchedule<cmd::Push3D> pushes_;
  /// The mouse spring: its command and the grabbed point in the body's frame.
  struct Drag {
    cmd::SetDrag3D spec;
    biped3d::Vec3 point_in_body = biped3d::Vec3::Zero();
  };
  std::optional<Drag> drag_;
  History3D history_;
  double next_sample_time_ = 0.0;  ///< [s] simulated
  // What the trial before a branch had done: its result continues from there.
  double distance_offset_ = 0.0, cost_offset_ = 0.0, work_offset_ = 0.0, time_offset_ = 0.0;
  // The ghost (cmd::SetGhost, its controller LiveLoop's), as the 2D thread's: its trial and a moment for each
  // history sample, so that a replay shows it and a branch takes it back.
  std::unique_ptr<trial::Trial3D> ghost_trial_;
  std::vector<GhostSample3D> ghost_history_;  ///< ghost_history_[i] with history_ sample i
  GhostSoFar ghost_before_;  ///< the ghost's trial before a branch (its clock starts at 0 there)
  /// The contacts of the moment a branch started from, drawn until the branch's first step.
  std::optional<std::array<widgets::ContactMoment3D, biped3d::kContactSpheres>> branch_contacts_;
};

}  // namespace walklab::gui
