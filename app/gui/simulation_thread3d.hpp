#pragma once
// The live simulation of the 3D walker (DESIGN.md § Threads), the counterpart of
// SimulationThread for a controller with model "3d". One std::thread owns the trial::Trial3D
// (ODE, 1 ms steps); widgets post Command3D values and read the newest Snapshot3D (latest wins).
// The queue, the snapshot and the pacing are the 2D thread's (CommandQueue, LatestSnapshot,
// StepPacer), and so are the commands a 3D user has: pause, step, speed, reset, new terrain,
// controller, weight, link, auto-restart. The 2D-only tools (mouse spring, pushes, PD gains,
// history, video) have no 3D command yet.
//
// No Qt here: plain C++, tested without an event loop (tests/app/simulation_thread3d_test.cpp).
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <variant>

#include "app/gui/simulation_thread.hpp"
#include "biped3d/params.hpp"
#include "biped3d/scene3d.hpp"
#include "control/controller.hpp"
#include "terrain/terrain3d.hpp"
#include "trial/trial3d.hpp"

namespace walklab::gui {

/// The commands of the 3D thread, the 2D thread's values: cmd::Step counts 3D steps (the model's
/// time_step, 1 ms); cmd::NewTerrain's roughness is the scale r of the 3D generator (Appendix A:
/// 0.002 slightly rough, 0.01 the tournament terrain, 0.02 the roughest).
using Command3D = std::variant<cmd::Pause, cmd::Step, cmd::SetSpeed, cmd::Reset, cmd::NewTerrain,
                               cmd::SetController, cmd::SetWeight, cmd::SetLink,
                               cmd::SetAutoRestart>;

/// [m] r of the live 3D trial's terrain unless the setup says otherwise: the paper's "slightly
/// rough" terrain (app::kDefaultRoughness3d, the 3D commands' default).
inline constexpr double kLiveRoughness3d = 0.002;

/// What the GUI reads: a consistent picture of the live 3D trial at one moment.
struct Snapshot3D {
  biped3d::Scene3D scene;  ///< terrain patch of terrain_half_width around the hip, overlays set
  biped3d::StepInfo last_step;  ///< the motor torques of the newest step
  trial::TrialResult result;    ///< of the trial so far
  control::Controller controller;
  std::uint64_t controller_revision = 0;  ///< increases whenever the controller changes
  bool paused = false;
  bool finished = false;
  bool diverged = false;
  double speed = 1.0;           ///< requested factor; <= 0 = as fast as possible
  double achieved_speed = 0.0;  ///< simulated seconds per wall second, recently
  std::uint64_t terrain_seed = 1;
  double roughness = kLiveRoughness3d;  ///< r
  std::uint64_t applied_seq = 0;        ///< the last command applied (see SimulationThread3D::post)
  std::uint64_t total_steps = 0;        ///< integration steps since the thread started
  std::uint64_t trial_revision = 0;     ///< increases on reset and new terrain
  std::string message;                  ///< the newest event ("diverged at 3.2 s: paused")
  std::uint64_t message_seq = 0;        ///< increases with every new message
  bool message_is_error = false;        ///< a refused command (e.g. a 2D controller)
};

class SimulationThread3D {
 public:
  struct Setup {
    biped3d::Params params;
    control::Controller controller;  ///< model "3d"
    std::uint64_t terrain_seed = 1;
    double roughness = kLiveRoughness3d;  ///< r
    /// The torque budget and time cap. Default: trial::default_trial_config_3d() (1000 N m s).
    std::optional<trial::TrialConfig> config;
    bool start_paused = false;
    double speed = 1.0;
    bool auto_restart = false;
    double terrain_half_width = 4.0;  ///< [m] terrain drawn around the hip in each snapshot
  };

  /// Starts the thread. Any thread may construct; the destructor stops and joins it.
  explicit SimulationThread3D(Setup setup);
  ~SimulationThread3D();
  SimulationThread3D(const SimulationThread3D&) = delete;
  SimulationThread3D& operator=(const SimulationThread3D&) = delete;

  /// Queues a command (any thread). Returns its sequence number: once snapshot()->applied_seq
  /// reaches it, the command has been applied and a snapshot published.
  std::uint64_t post(Command3D command);
  /// Blocks until command `seq` is applied (and its snapshot published) or `timeout` passes.
  bool wait_applied(std::uint64_t seq,
                    std::chrono::milliseconds timeout = std::chrono::seconds(5)) const;
  /// Blocks until `steps` more integration steps than in `since` have run (tests), or timeout.
  bool wait_steps(std::uint64_t since, std::uint64_t steps,
                  std::chrono::milliseconds timeout = std::chrono::seconds(5)) const;

  /// The newest snapshot (any thread; never null).
  std::shared_ptr<const Snapshot3D> snapshot() const;
  const biped3d::Params& params() const { return params_; }

 private:
  void run();
  void apply(Command3D& command);
  void reset_trial();
  void publish();
  void say(std::string message, bool error = false);

  const biped3d::Params params_;
  const double terrain_half_width_;

  // Queue and published snapshot: the only state shared with other threads.
  CommandQueue<Command3D> queue_;
  LatestSnapshot<Snapshot3D> snapshot_;

  // Owned by the simulation thread once it runs.
  control::Controller controller_;
  std::uint64_t controller_revision_ = 1;
  trial::TrialConfig config_;
  std::uint64_t terrain_seed_;
  double roughness_;
  std::unique_ptr<const terrain::Terrain3D> terrain_;
  std::unique_ptr<trial::Trial3D> trial_;
  bool paused_;
  int pending_steps_ = 0;
  double speed_;
  bool auto_restart_;
  double restart_countdown_ = -1.0;  ///< [s] wall clock until the automatic restart
  std::uint64_t applied_seq_ = 0;
  std::uint64_t total_steps_ = 0;
  std::uint64_t trial_revision_ = 1;
  double achieved_speed_ = 0.0;
  std::string message_;
  std::uint64_t message_seq_ = 0;
  bool message_is_error_ = false;
  bool end_reported_ = false;

  std::thread thread_;  // last: starts after every member above is ready
};

}  // namespace walklab::gui
