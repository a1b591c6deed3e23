#pragma once
// The live simulation of the desktop application (DESIGN.md § Threads). One std::thread owns the
// Trial2D. Widgets never touch it: they post Command values onto a queue and read the newest
// Snapshot (latest wins, a mutex-swapped shared pointer). The loop (LiveLoop, live_loop.hpp, as
// for the 3D walker) applies pending commands, steps as many times as wall-clock time times the
// speed factor asks and publishes a snapshot about 120 times a second; this thread adds what is
// the 2D walker's: a History for scrubbing, plots and branching, the mouse spring, pushes and
// video recording.
//
// No Qt here: the thread is plain C++, so it is testable without an event loop and the GUI reads
// it by polling from its 60 Hz timer.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "analysis/transitions.hpp"
#include "app/gui/live_loop.hpp"
#include "app/gui/push_schedule.hpp"
#include "app/gui/sample_history.hpp"
#include "biped2d/params.hpp"
#include "control/biped2d_inputs.hpp"
#include "control/controller.hpp"
#include "render/draw2d.hpp"
#include "render/scene2d.hpp"
#include "render/video_writer.hpp"
#include "terrain/terrain2d.hpp"
#include "trial/trial2d.hpp"
#include "widgets/sim_sample.hpp"

namespace walklab::gui {

/// A point fixed on a segment of the walker: the segment's angle coordinate (biped2d::Coordinate:
/// kBodyAngle, a thigh, shank or foot) and a fraction along the drawn segment (body: hip to
/// 0.6 m up the trunk; thigh: hip to knee; shank: knee to ankle; foot: heel to toe).
struct BodyPoint {
  int segment = biped2d::kBodyAngle;
  double fraction = 0.5;
  bool operator==(const BodyPoint&) const = default;
};

/// World position of a BodyPoint for coordinates `q`.
biped2d::Vec2 body_point_position(const biped2d::Params& params, const biped2d::Vec9& q,
                                  const BodyPoint& point);

// The 2D walker's commands besides those every walker takes (live_loop.hpp).
namespace cmd {
struct SetPd {
  int network = 0;
  control::biped2d_inputs::PdGains gains;
};
/// A mouse spring (MuJoCo-viewer style): pulls `point` towards `target` [m, world] with
/// stiffness [N/m] and damping [N s/m], force capped at max_force [N]. Active until cmd::ClearDrag.
struct SetDrag {
  BodyPoint point;
  biped2d::Vec2 target = biped2d::Vec2::Zero();
  double stiffness = 3000.0;
  double damping = 150.0;
  double max_force = 2000.0;
};
/// A push: `force` [N, world] at `point` for `duration` [s]. With trigger_leg >= 0 it waits for
/// that leg's next touchdown, then `delay` [s] (a gait phase); with every_trial it acts at trial
/// time `delay` in every trial until cmd::CancelPushes (PushSchedule); otherwise it starts after
/// `delay`.
struct Push {
  BodyPoint point;
  biped2d::Vec2 force = biped2d::Vec2::Zero();
  double duration = 0.1;
  double delay = 0.0;
  int trigger_leg = -1;
  bool every_trial = false;
  bool operator==(const Push&) const = default;
};
/// Records the live trial to a video (render::VideoWriter: .mp4 H.264, MJPG .avi fallback): a
/// frame every slow_motion / fps seconds of simulated time, so 0.25 plays four times slower.
/// The camera follows the walker with `metres_across` of world across and `pan` [m] offset, or,
/// with `fixed_centre`, stays there (the scene view's Follow unticked).
struct StartRecording : VideoSpec {
  double metres_across = 4.0;
  biped2d::Vec2 pan = biped2d::Vec2::Zero();
  std::optional<biped2d::Vec2> fixed_centre;
};
}  // namespace cmd

namespace cmd {
/// The live 2D trial's rules (Simulation → Trial rules…) from the next trial on. Resets it.
struct SetTrialRules {
  trial::TrialRules rules;
};
}  // namespace cmd

using Command =
    std::variant<cmd::Pause, cmd::Step, cmd::SetSpeed, cmd::Reset, cmd::NewTerrain, cmd::SetTrialRules,
                 cmd::SetController, cmd::SetWeight, cmd::SetLink, cmd::SetPd, cmd::SetGhost, cmd::SetDrag,
                 cmd::ClearDrag, cmd::Push, cmd::CancelPushes, cmd::SetAutoRestart, cmd::SetLabel, cmd::Seek, cmd::Live, cmd::Branch,
                 cmd::StartRecording, cmd::StopRecording>;

/// What the GUI reads: a consistent picture of the live trial at one moment (with LiveStatus:
/// controller, pause, speed, the commands applied, steps, the newest message).
struct Snapshot : LiveStatus {
  render::Scene2D scene;
  biped2d::State state;
  biped2d::StepInfo last_step;
  trial::TrialResult result;  ///< of the whole trial (a branch continues its totals)
  /// The step-to-step transitions since the trial (or the branch) began; live trial only.
  analysis::TransitionSummary transitions;
  /// The newest of those steps, at most kRecentSteps, the first of them whole step number
  /// recent_steps_first (from 1) since the trial or branch began; steps with a flight are not
  /// among them. The desktop's per-step chart. Empty while replaying the history.
  static constexpr std::size_t kRecentSteps = 30;
  std::vector<analysis::Transition> recent_steps;
  int recent_steps_first = 1;
  std::uint64_t terrain_seed = 1;
  double roughness = 1.0;
  std::size_t history_size = 0;
  std::uint64_t history_epoch = 0;
  bool dragging = false;
  biped2d::Vec2 drag_point = biped2d::Vec2::Zero();   ///< [m] world point being pulled
  biped2d::Vec2 drag_target = biped2d::Vec2::Zero();  ///< [m] where the spring pulls it
  int pending_pushes = 0;
  bool pushing = false;
  int every_trial_pushes = 0;  ///< pushes given for every trial (cmd::Push::every_trial)
  /// The ghost (cmd::SetGhost) at the moment shown, a recorded one too, and its trial's result
  /// (a branch's earlier part included); empty without a ghost.
  std::optional<render::Scene2D> ghost;
  std::optional<trial::TrialResult> ghost_result;
};

/// The 2D walker's recorded trajectory (sample_history.hpp).
using History = SampleHistory<widgets::SimSample>;

/// The ghost's moment at a history sample: where it was and what its trial had spent and done.
struct GhostSample {
  biped2d::State state;
  double torque_cost = 0.0;    ///< [N m s], or [J] with a work budget
  double positive_work = 0.0;  ///< [J]
  double distance = 0.0;       ///< [m]
  trial::TrialEnd end = trial::TrialEnd::kRunning;
  trial::FallReason fall_reason = trial::FallReason::kNone;
};

class SimulationThread : public LiveLoop<SimulationThread, Command, Snapshot> {
 public:
  /// With LiveSetup's controller, start_paused, speed and auto_restart.
  struct Setup : LiveSetup {
    biped2d::Params params;
    std::uint64_t terrain_seed = 1;
    double roughness = 1.0;
    /// The torque budget and time cap of the live trial. Default: the controller's paper budget.
    std::optional<trial::TrialConfig> config;
  };

  /// Starts the thread. Any thread may construct; the destructor stops and joins it. post(),
  /// wait_applied(), wait_steps() and snapshot() are LiveLoop's.
  explicit SimulationThread(Setup setup);
  ~SimulationThread();

  const History& history() const { return history_; }
  const biped2d::Params& params() const { return params_; }

 private:
  using Loop = LiveLoop<SimulationThread, Command, Snapshot>;
  friend Loop;

  // What LiveLoop asks of its walker.
  trial::Trial2D& live_trial() { return *trial_; }
  const trial::Trial2D& live_trial() const { return *trial_; }
  /// The clock the loop paces: the trial's, or the ghost's while it walks on alone.
  double simulated_time() const { return ghost_walks_alone() ? ghost_trial_->state().time : trial_->state().time; }
  /// The ghost walks on after the walker's trial has ended, until its own ends.
  bool keeps_stepping() const { return !trial_->finished() || ghost_walks_alone(); }
  bool ghost_walking() const {
    return ghost_trial_ && !ghost_trial_->finished() && !ghost_before_.ended();
  }
  bool ghost_walks_alone() const { return trial_->finished() && ghost_walking(); }
  void apply(Command& command);
  /// A fresh trial standing on the terrain, or (a branch) one from `from` that has already spent
  /// `spent` of its budget ([N m s], or [J] for a work budget).
  void reset_trial(std::optional<biped2d::State> from = std::nullopt, double spent = 0.0);
  /// The live trial's rules in words, for the message bar.
  std::string trial_rules_text() const;
  void step_once();
  void describe(Snapshot& s) const;
  /// The pushes acting now and those still to come, into a scene (the screen's and a video's).
  void describe_perturbations(render::Scene2D& scene) const;
  /// The trial's result with the totals of the trials a branch continues.
  trial::TrialResult total_result() const;
  /// The live trial's rules for a walker of `controller`'s topology: the requested config or
  /// the default with that topology's paper budget, then the user's rules.
  trial::TrialConfig config_for(const control::Controller& controller) const;
  /// A fresh ghost trial (a new trial), or one from its recorded moment `from` (a branch).
  void reset_ghost(const GhostSample* from = nullptr);
  trial::TrialResult ghost_total_result() const;
  render::Scene2D ghost_scene(const biped2d::State& state) const;
  bool budget_counts_work() const { return config_.budget_counts_work; }
  bool budget_counts_only_positive_work() const { return config_.budget_counts_only_positive_work; }
  bool budget_pools_motor_power() const { return config_.budget_pools_motor_power; }

  /// The generalised force of the pushes acting and a mouse drag in the coming step; keeps the
  /// largest size of their sum (as a force at a point) since the last sample for the telemetry,
  /// so that a push shorter than the sample interval is seen too.
  biped2d::Vec9 external_force();
  double external_force_peak_ = 0.0;  // [N] since the last sample
  void record_sample();
  void record_frame();
  /// Draws the live trial into the recording's frame (record_frame then writes it).
  void draw_frame();
  widgets::SimSample current_sample() const;

  const biped2d::Params params_;
  History history_;

  // Owned by the simulation thread once it runs.
  std::optional<trial::TrialConfig> requested_config_;
  std::optional<trial::TrialRules> rules_;  ///< the user's, over requested_config_ once given
  trial::TrialConfig config_;
  std::uint64_t terrain_seed_;
  double roughness_;
  std::shared_ptr<const terrain::Terrain2D> terrain_;
  std::unique_ptr<trial::Trial2D> trial_;
  analysis::TransitionRecorder transitions_;  ///< of trial_, since it began
  // A branch starts a new Trial2D; these carry the totals of the trial it continues.
  double distance_offset_ = 0.0, cost_offset_ = 0.0, work_offset_ = 0.0;
  int strikes_offset_ = 0;
  std::optional<cmd::SetDrag> drag_;
  biped2d::Vec2 drag_last_point_ = biped2d::Vec2::Zero();
  bool drag_has_last_ = false;
  PushSchedule<cmd::Push> pushes_;
  double next_sample_time_ = 0.0;
  // The ghost (cmd::SetGhost, its controller LiveLoop's): its trial and a moment for each history sample, so
  // that scrubbing shows it and a branch takes it back.
  std::unique_ptr<trial::Trial2D> ghost_trial_;
  std::vector<GhostSample> ghost_history_;  ///< ghost_history_[i] with history_ sample i
  GhostSoFar ghost_before_;  ///< the ghost's trial before a branch
  std::optional<LiveRecording<cmd::StartRecording>> recording_;
};

}  // namespace walklab::gui
