#pragma once
// The live simulation of the desktop application (DESIGN.md § Threads). One std::thread owns the
// Trial2D. Widgets never touch it: they post Command values onto a queue and read the newest
// Snapshot (latest wins, a mutex-swapped shared pointer). The loop applies pending commands,
// steps as many times as wall-clock time times the speed factor asks, records a History for
// scrubbing, plots and branching, and publishes a snapshot about 120 times a second.
//
// No Qt here: the thread is plain C++, so it is testable without an event loop and the GUI reads
// it by polling from its 60 Hz timer.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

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

// ---- The mechanics every live simulation shares (this 2D one, SimulationThread3D) -------------

/// The command queue of a live simulation: any thread posts, the simulation thread takes every
/// pending command at once, in posting order, and sleeps on it between rounds.
template <class Command>
class CommandQueue {
 public:
  using Batch = std::deque<std::pair<std::uint64_t, Command>>;

  /// Any thread. Returns the command's sequence number: 1, 2, 3, ... in posting order.
  std::uint64_t post(Command command) {
    std::uint64_t seq;
    {
      std::lock_guard lock(mutex_);
      seq = next_seq_++;
      queue_.emplace_back(seq, std::move(command));
    }
    cv_.notify_all();
    return seq;
  }
  /// The simulation thread: swaps the pending commands into `batch` (empty before); false, taking
  /// nothing, once stop() was called.
  bool take(Batch& batch) {
    std::lock_guard lock(mutex_);
    if (stop_) return false;
    batch.swap(queue_);
    return true;
  }
  /// Sleeps until a command is pending, stop() is called, or `timeout` passes.
  void wait(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return stop_ || !queue_.empty(); });
  }
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    cv_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  Batch queue_;
  std::uint64_t next_seq_ = 1;
  bool stop_ = false;
};

/// The newest snapshot of a live simulation (latest wins, a mutex-swapped shared pointer): the
/// simulation thread publishes, any thread reads or waits for one that satisfies a predicate.
template <class Snapshot>
class LatestSnapshot {
 public:
  std::shared_ptr<const Snapshot> get() const {
    std::lock_guard lock(mutex_);
    return snapshot_;
  }
  void publish(std::shared_ptr<const Snapshot> snapshot) {
    {
      std::lock_guard lock(mutex_);
      snapshot_ = std::move(snapshot);
    }
    cv_.notify_all();
  }
  /// Blocks until `pred(snapshot)` holds for a published snapshot, or `timeout` passes (false).
  /// Precondition: one was published.
  template <class Pred>
  bool wait(Pred pred, std::chrono::milliseconds timeout) const {
    std::unique_lock lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return pred(*snapshot_); });
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  std::shared_ptr<const Snapshot> snapshot_;
};

/// The clock of a live simulation's loop: how many steps a round takes (a requested Step, a slice
/// as fast as possible, or what wall-clock time times the speed factor asks) and the speed
/// achieved. The simulation thread only.
class StepPacer {
 public:
  /// How often the loop publishes while running, and how long it sleeps between rounds.
  static constexpr auto kPublishInterval = std::chrono::milliseconds(8);
  static constexpr auto kTick = std::chrono::milliseconds(4);
  static constexpr auto kIdleTick = std::chrono::milliseconds(25);
  /// As fast as possible: wall time spent stepping before the loop looks at its queue again.
  static constexpr auto kMaxSpeedSlice = std::chrono::milliseconds(8);

  /// One round, `wall` [s] after the previous one: the `pending` requested steps (when `live`;
  /// `pending` is then zeroed), else while `running` a slice flat out (speed <= 0) or the steps
  /// of size `h` the clock owes. `step()` steps once; none once `finished()`. True if it stepped.
  template <class Step, class Finished>
  bool advance(int& pending, bool live, bool running, double speed, double wall, double h,
               Step&& step, Finished&& finished) {
    using Clock = std::chrono::steady_clock;
    if (pending > 0 && live) {
      for (; pending > 0 && !finished(); --pending) step();
      pending = 0;
      return true;
    }
    if (running && speed <= 0.0) {
      const auto slice_end = Clock::now() + kMaxSpeedSlice;
      while (!finished() && Clock::now() < slice_end)
        for (int i = 0; i < 250 && !finished(); ++i) step();
      return true;
    }
    if (running) {
      // Never owe more than 0.1 s of wall time: a slow machine runs slow rather than stalls.
      debt_ = std::min(debt_ + wall * speed, 0.1 * speed + h);
      const auto steps = static_cast<long long>(debt_ / h);
      debt_ -= static_cast<double>(steps) * h;
      for (long long i = 0; i < steps && !finished(); ++i) step();
      return steps > 0;
    }
    debt_ = 0.0;
    return false;
  }
  /// Counts `simulated` [s] stepped in `wall` [s] while running (a pause clears the measure).
  void measure(bool running, double simulated, double wall) {
    if (running) {
      window_sim_ += simulated;
      window_wall_ += wall;
      if (window_wall_ > 0.5) {
        achieved_ = window_sim_ / window_wall_;
        window_sim_ = window_wall_ = 0.0;
      }
    } else {
      achieved_ = 0.0;
      window_sim_ = window_wall_ = 0.0;
    }
  }
  /// Simulated seconds per wall second over the last half second or so.
  double achieved_speed() const { return achieved_; }
  /// How long the loop sleeps after a round.
  static std::chrono::milliseconds sleep_time(bool running, double speed, bool idle) {
    return speed <= 0.0 && running ? std::chrono::milliseconds(0) : idle ? kIdleTick : kTick;
  }

 private:
  double debt_ = 0.0;  // [s] simulated time the wall clock has asked for and not yet stepped
  double window_sim_ = 0.0, window_wall_ = 0.0, achieved_ = 0.0;
};

/// A point fixed on a segment of the walker: the segment's angle coordinate (biped2d::Coordinate:
/// kBodyAngle, a thigh, shank or foot) and a fraction along the drawn segment (body: hip to
/// 0.6 m up the trunk; thigh: hip to knee; shank: knee to ankle; foot: heel to toe).
struct BodyPoint {
  int segment = biped2d::kBodyAngle;
  double fraction = 0.5;
};

/// World position of a BodyPoint for coordinates `q`.
biped2d::Vec2 body_point_position(const biped2d::Params& params, const biped2d::Vec9& q,
                                  const BodyPoint& point);

// Commands: values a widget posts; the simulation thread applies them before its next step.
namespace cmd {
struct Pause {
  bool paused = true;
};
/// Advances `steps` integration steps (0.2 ms each), then stays paused.
struct Step {
  int steps = 1;
};
/// Simulated seconds per wall-clock second; <= 0 means as fast as the machine can.
struct SetSpeed {
  double factor = 1.0;
};
/// The same terrain, the walker standing again, history cleared.
struct Reset {};
struct NewTerrain {
  std::uint64_t seed = 1;
  double roughness = 1.0;
};
/// Replaces the controller (load, adopt best, an edit, undo); the trial goes on.
struct SetController {
  control::Controller controller;
};
struct SetWeight {
  int network = 0;
  int input = 0;
  double value = 0.0;
};
struct SetLink {
  int network = 0;
  int input = 0;
  bool connected = true;
};
struct SetPd {
  int network = 0;
  control::biped2d_inputs::PdGains gains;
};
/// A mouse spring (MuJoCo-viewer style): pulls `point` towards `target` [m, world] with
/// stiffness [N/m] and damping [N s/m], force capped at max_force [N]. Active until ClearDrag.
struct SetDrag {
  BodyPoint point;
  biped2d::Vec2 target = biped2d::Vec2::Zero();
  double stiffness = 3000.0;
  double damping = 150.0;
  double max_force = 2000.0;
};
struct ClearDrag {};
/// A push: `force` [N, world] at `point` for `duration` [s]. With trigger_leg >= 0 it waits for
/// that leg's next touchdown, then `delay` [s] (a gait phase); otherwise it starts after `delay`.
struct Push {
  BodyPoint point;
  biped2d::Vec2 force = biped2d::Vec2::Zero();
  double duration = 0.1;
  double delay = 0.0;
  int trigger_leg = -1;
};
/// Restart on the same terrain one wall-clock second after a fall.
struct SetAutoRestart {
  bool enabled = true;
};
/// Shows history sample `index` (pauses; the live trial stays where it was).
struct Seek {
  std::size_t index = 0;
};
/// Back to the live trial after a Seek.
struct Live {};
/// Continues from history sample `index` with the current controller; later samples go.
struct Branch {
  std::size_t index = 0;
};
/// Records the live trial to a video (render::VideoWriter: .mp4 H.264, MJPG .avi fallback): a
/// frame every slow_motion / fps seconds of simulated time, so 0.25 plays four times slower.
/// The camera follows the walker with `metres_across` of world across and `pan` [m] offset.
struct StartRecording {
  std::string path;
  int width = 1280, height = 720;
  double fps = 30.0;
  double slow_motion = 1.0;
  double metres_across = 4.0;
  biped2d::Vec2 pan = biped2d::Vec2::Zero();
  bool overlays = true;
  bool contact_forces = true;
};
struct StopRecording {};
}  // namespace cmd

using Command =
    std::variant<cmd::Pause, cmd::Step, cmd::SetSpeed, cmd::Reset, cmd::NewTerrain,
                 cmd::SetController, cmd::SetWeight, cmd::SetLink, cmd::SetPd, cmd::SetDrag,
                 cmd::ClearDrag, cmd::Push, cmd::SetAutoRestart, cmd::Seek, cmd::Live, cmd::Branch,
                 cmd::StartRecording, cmd::StopRecording>;

/// What the GUI reads: a consistent picture of the live trial at one moment.
struct Snapshot {
  render::Scene2D scene;
  biped2d::State state;
  biped2d::StepInfo last_step;
  trial::TrialResult result;  ///< of the whole trial (a branch continues its totals)
  control::Controller controller;
  std::uint64_t controller_revision = 0;  ///< increases whenever the controller changes
  bool paused = false;
  bool finished = false;
  bool diverged = false;
  double speed = 1.0;           ///< requested factor; <= 0 = as fast as possible
  double achieved_speed = 0.0;  ///< simulated seconds per wall second, recently
  std::uint64_t terrain_seed = 1;
  double roughness = 1.0;
  std::uint64_t applied_seq = 0;     ///< the last command applied (see SimulationThread::post)
  std::uint64_t total_steps = 0;     ///< integration steps since the thread started
  std::uint64_t trial_revision = 0;  ///< increases on reset, new terrain, branch
  std::size_t history_size = 0;
  std::uint64_t history_epoch = 0;
  long long viewing = -1;  ///< history index shown, -1 = live
  bool dragging = false;
  biped2d::Vec2 drag_point = biped2d::Vec2::Zero();   ///< [m] world point being pulled
  biped2d::Vec2 drag_target = biped2d::Vec2::Zero();  ///< [m] where the spring pulls it
  int pending_pushes = 0;
  bool pushing = false;
  std::string message;            ///< the newest event ("diverged at 3.2 s: paused")
  std::uint64_t message_seq = 0;  ///< increases with every new message
  bool message_is_error = false;  ///< a failed action (e.g. a video that cannot be written)
  bool recording = false;
  std::string recording_path;  ///< the file being written (after any codec fallback)
  long long recorded_frames = 0;
};

/// The recorded trajectory of the live trial: a sample every `kSampleInterval` of simulated time.
/// Written by the simulation thread, read by the GUI; every call locks briefly.
class History {
 public:
  static constexpr double kSampleInterval = 0.01;    ///< [s] simulated time between samples
  static constexpr std::size_t kMaxSamples = 60000;  ///< 10 min of simulated time

  /// Samples [from, size()) of epoch `epoch`; empty with the current epoch in `epoch_out` when
  /// the history was cleared or cut since (the reader then starts again from 0).
  std::vector<widgets::SimSample> read(std::size_t from, std::uint64_t epoch,
                                       std::uint64_t* epoch_out) const;
  std::optional<widgets::SimSample> at(std::size_t index) const;
  std::size_t size() const;
  std::uint64_t epoch() const;

  // Simulation thread only.
  void append(const widgets::SimSample& sample);
  void clear();
  void truncate(std::size_t size);

 private:
  mutable std::mutex mutex_;
  std::vector<widgets::SimSample> samples_;
  std::uint64_t epoch_ = 0;
};

class SimulationThread {
 public:
  struct Setup {
    biped2d::Params params;
    control::Controller controller;
    std::uint64_t terrain_seed = 1;
    double roughness = 1.0;
    /// The torque budget and time cap of the live trial. Default: the controller's paper budget.
    std::optional<trial::TrialConfig> config;
    bool start_paused = false;
    double speed = 1.0;
    bool auto_restart = false;
  };

  /// Starts the thread. Any thread may construct; the destructor stops and joins it.
  explicit SimulationThread(Setup setup);
  ~SimulationThread();
  SimulationThread(const SimulationThread&) = delete;
  SimulationThread& operator=(const SimulationThread&) = delete;

  /// Queues a command (any thread). Returns its sequence number: once snapshot()->applied_seq
  /// reaches it, the command has been applied and a snapshot published.
  std::uint64_t post(Command command);
  /// Blocks until command `seq` is applied (and its snapshot published) or `timeout` passes.
  bool wait_applied(std::uint64_t seq,
                    std::chrono::milliseconds timeout = std::chrono::seconds(5)) const;
  /// Blocks until `steps` more integration steps than in `since` have run (tests), or timeout.
  bool wait_steps(std::uint64_t since, std::uint64_t steps,
                  std::chrono::milliseconds timeout = std::chrono::seconds(5)) const;

  /// The newest snapshot (any thread; never null).
  std::shared_ptr<const Snapshot> snapshot() const;
  const History& history() const { return history_; }
  const biped2d::Params& params() const { return params_; }

 private:
  struct ActivePush {
    cmd::Push push;
    double start_time = 0.0;  ///< [s] simulated; < 0 while waiting for the trigger
    bool waiting = true;
  };

  void run();
  void apply(Command& command);
  /// A fresh trial standing on the terrain, or (a branch) one from `from` that has already spent
  /// `spent` [N m s] of its budget.
  void reset_trial(std::optional<biped2d::State> from = std::nullopt, double spent = 0.0);
  void step_once();
  biped2d::Vec9 external_force();
  void record_sample();
  void publish();
  void say(std::string message, bool error = false);
  void record_frame();
  widgets::SimSample current_sample() const;
  trial::TrialResult total_result() const;

  const biped2d::Params params_;
  History history_;

  // Queue and published snapshot: the only state shared with other threads.
  CommandQueue<Command> queue_;
  LatestSnapshot<Snapshot> snapshot_;

  // Owned by the simulation thread once it runs.
  control::Controller controller_;
  std::uint64_t controller_revision_ = 1;
  std::optional<trial::TrialConfig> requested_config_;
  trial::TrialConfig config_;
  std::uint64_t terrain_seed_;
  double roughness_;
  std::shared_ptr<const terrain::Terrain2D> terrain_;
  std::unique_ptr<trial::Trial2D> trial_;
  // A branch starts a new Trial2D; these carry the totals of the trial it continues.
  double distance_offset_ = 0.0, cost_offset_ = 0.0, work_offset_ = 0.0;
  int strikes_offset_ = 0;
  bool paused_;
  int pending_steps_ = 0;
  double speed_;
  bool auto_restart_;
  double restart_countdown_ = -1.0;  ///< [s] wall clock until the automatic restart
  std::uint64_t applied_seq_ = 0;
  std::uint64_t total_steps_ = 0;
  std::uint64_t trial_revision_ = 1;
  long long viewing_ = -1;
  std::optional<cmd::SetDrag> drag_;
  biped2d::Vec2 drag_last_point_ = biped2d::Vec2::Zero();
  bool drag_has_last_ = false;
  std::vector<ActivePush> pushes_;
  bool pushing_now_ = false;
  std::array<bool, 2> foot_down_{};
  double next_sample_time_ = 0.0;
  double achieved_speed_ = 0.0;
  std::string message_;
  std::uint64_t message_seq_ = 0;
  bool message_is_error_ = false;
  struct Recording {
    cmd::StartRecording spec;
    std::unique_ptr<render::VideoWriter> writer;
    double next_frame_time = 0.0;  ///< [s] simulated
    cv::Mat frame;
  };
  std::optional<Recording> recording_;
  bool diverged_reported_ = false;

  std::thread thread_;  // last: starts after every member above is ready
};

}  // namespace walklab::gui
