#pragma once
// What every live simulation of the desktop application shares (DESIGN.md § Threads), whatever
// its walker: the command queue, the newest snapshot, the clock of the loop, the commands every
// walker takes, and LiveLoop, the loop itself. SimulationThread (2D) and SimulationThread3D stand
// on it and keep only what is their walker's.
//
// No Qt here: plain C++, testable without an event loop (tests/app/simulation_thread*_test.cpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <string>
#include <thread>
#include <utility>
#include <variant>

#include "control/controller.hpp"
#include "render/video_writer.hpp"
#include "trial/trial2d.hpp"

namespace walklab::gui {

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

/// What is done before a branch, added to the branch's own trial: the 2D and 3D threads' totals.
struct TrialSoFar {
  double time = 0.0;      ///< [s] (the 2D branch's clock goes on, so 0 there; a 3D one starts at 0)
  double distance = 0.0;  ///< [m]
  double cost = 0.0;      ///< the budget's unit
  double work = 0.0;      ///< [J] positive work
};

/// A branch's trial result with the totals of the trial it continues, speed and Cmt over the
/// whole. pooled_positive_work and cmt_pooled (evaluate's diagnostic, not shown live) stay the
/// branch's own trial's.
inline trial::TrialResult continued(trial::TrialResult r, const TrialSoFar& before, double total_mass,
                                    double gravity) {
  r.time += before.time;
  r.distance += before.distance;
  r.fitness = r.fall_reason == trial::FallReason::kDiverged ? std::min(0.0, r.distance) : r.distance;
  r.torque_cost += before.cost;
  r.positive_work += before.work;
  r.speed = r.time > 0.0 ? r.distance / r.time : 0.0;
  r.cmt = trial::cost_of_transport(r.positive_work, total_mass, gravity, r.distance);
  return r;
}

/// A ghost's trial after a branch: what it had done before (its result continues from there)
/// and how it had ended, if it had (a ghost that fell before the branch's moment stays fallen).
struct GhostSoFar {
  TrialSoFar before;
  trial::TrialEnd end = trial::TrialEnd::kRunning;
  trial::FallReason fall_reason = trial::FallReason::kNone;

  bool ended() const { return end != trial::TrialEnd::kRunning; }
  trial::TrialResult continued(const trial::TrialResult& own, double total_mass, double gravity) const {
    trial::TrialResult r = gui::continued(own, before, total_mass, gravity);
    if (ended()) {
      r.end = end;
      r.fall_reason = fall_reason;
    }
    return r;
  }
};

/// A ghost's result at a recorded moment at `time` [s], from what its sample (GhostSample,
/// GhostSample3D) keeps: distance, torque_cost, positive_work, end and fall_reason.
template <class GhostMoment>
trial::TrialResult recorded_result(const GhostMoment& g, double time) {
  trial::TrialResult r;
  r.time = time;
  r.distance = r.fitness = g.distance;
  r.torque_cost = g.torque_cost;
  r.positive_work = g.positive_work;
  r.end = g.end;
  r.fall_reason = g.fall_reason;
  return r;
}

// The commands every walker takes: values a widget posts; the simulation thread applies them
// before its next step. The 2D walker has more (simulation_thread.hpp).
namespace cmd {
/// A ghost: `controller` walks the live walker (2D or 3D, of its model)'s terrain under the same rules (its own
/// topology's paper budget unless the rules or the launch's config give one), in step with it,
/// from the start of a new trial, which this begins; it walks on after the walker's trial ends,
/// to where its own ends (a restart waits for it; the history and a video stop with the
/// walker). Pushes, the mouse spring and weight edits act on the live walker only, so a
/// ghost of the walker itself is its unperturbed, unedited reference; a ghost from another file
/// compares two walkers on one terrain (as `walklab record --ghost`). A branch takes the ghost
/// back to where it was at that moment. `controller` empty: the ghost goes, the walk goes on.
struct SetGhost {
  std::optional<control::Controller> controller;
  std::string name;  ///< drawn over its head; empty: the controller's name, else "ghost"
};
struct Pause {
  bool paused = true;
};
/// Advances `steps` integration steps of the walker (2D: 0.2 ms each, 3D: 1 ms), then stays
/// paused.
struct Step {
  int steps = 1;
};
/// Simulated seconds per wall-clock second; <= 0 means as fast as the machine can.
struct SetSpeed {
  double factor = 1.0;
};
/// The same terrain, the walker standing again (2D: its history cleared).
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
/// The walker's name as the scene's corner and a video show it: the controller's, and what was
/// edited by hand since it came in ("sil (1 weight changed)"); empty: the controller's name.
struct SetLabel {
  std::string label;
};
/// Restart on the same terrain one wall-clock second after a trial ends (a fall, a spent budget, the time cap).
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
/// What every walker's video takes (each walker's StartRecording adds its camera): the file
/// (.mp4 H.264, MJPG .avi fallback), frame size and rate, slow motion (0.25 plays four times
/// slower) and what is drawn.
struct VideoSpec {
  std::string path;
  int width = 1280, height = 720;
  double fps = 30.0;
  double slow_motion = 1.0;
  bool overlays = true;
  bool contact_forces = true;
};
/// Closes the video being recorded.
struct StopRecording {};
/// Lets go of the body the mouse spring pulls (each walker's SetDrag starts one).
struct ClearDrag {};
/// Cancels every push given: those waiting or acting and those of every trial.
struct CancelPushes {};
}  // namespace cmd

/// The mouse spring's force on a grabbed point at `point` moving at `velocity` (each walker's
/// SetDrag): stiffness [N/m] towards `target`, damping [N s/m] on the velocity, capped at
/// max_force [N]. Vec is the walker's vector (2D or 3D).
template <class Vec>
Vec mouse_spring_force(const Vec& target, const Vec& point, const Vec& velocity, double stiffness,
                       double damping, double max_force) {
  Vec force = stiffness * (target - point) - damping * velocity;
  if (const double n = force.norm(); n > max_force) force *= max_force / n;
  return force;
}

/// How every live simulation starts, whatever its walker (each thread's Setup adds its own).
struct LiveSetup {
  control::Controller controller;
  bool start_paused = false;
  double speed = 1.0;
  bool auto_restart = false;
};

/// What every snapshot of a live simulation says, whatever its walker (each thread's Snapshot
/// adds the scene and the rest of its own).
struct LiveStatus {
  control::Controller controller;
  std::uint64_t controller_revision = 0;  ///< increases whenever the controller changes
  bool paused = false;
  bool finished = false;
  /// Finished and no restart on its way (none asked for when it ended): it waits for a reset.
  bool waiting = false;
  bool diverged = false;
  double speed = 1.0;                ///< requested factor; <= 0 = as fast as possible
  double achieved_speed = 0.0;       ///< simulated seconds per wall second, recently
  std::uint64_t applied_seq = 0;     ///< the last command applied (see LiveLoop::post)
  std::uint64_t total_steps = 0;     ///< integration steps since the thread started
  std::uint64_t trial_revision = 0;  ///< increases whenever a trial starts (reset, terrain, branch)
  std::string message;               ///< the newest event ("diverged at 3.2 s: paused")
  std::uint64_t message_seq = 0;     ///< increases with every new message
  /// A failed or refused action (a video that cannot be written, a 2D controller in 3D).
  bool message_is_error = false;
  long long viewing = -1;  ///< the history sample shown (cmd::Seek), -1 = live
  bool recording = false;
  std::string recording_path;  ///< the file being written (after any codec fallback)
  long long recorded_frames = 0;
};

/// A video of a live trial being written (render::VideoWriter: .mp4 H.264, MJPG .avi fallback):
/// a frame every spec.slow_motion / spec.fps seconds of simulated time from the start, so 0.25
/// plays four times slower, to a whole number of simulation steps (render::frame_interval_in_steps:
/// evenly spaced frames, the slow motion as close as whole steps allow). `Spec` is the walker's
/// StartRecording (path, width, height, fps, slow_motion and how to draw). The simulation thread only.
template <class Spec>
struct LiveRecording {
  Spec spec;
  std::unique_ptr<render::VideoWriter> writer;
  double next_frame_time = 0.0;  ///< [s] simulated
  double interval = 0.0;         ///< [s] simulated between frames, whole steps
  cv::Mat frame;                 ///< drawn into by the walker's thread, then write()

  /// Opens the file for frames from simulated time `now` of a trial that steps `h` [s]; throws
  /// what VideoWriter throws.
  LiveRecording(Spec s, double now, double h)
      : spec(std::move(s)),
        writer(std::make_unique<render::VideoWriter>(spec.path, spec.fps,
                                                     cv::Size(spec.width, spec.height))),
        next_frame_time(now),
        interval(render::frame_interval_in_steps(spec.slow_motion / spec.fps, h)),
        frame(cv::Size(spec.width, spec.height), CV_8UC3) {}
  /// True when the trial at `time` has reached the next frame (steps of `h` [s]).
  bool due(double time, double h) const { return time >= next_frame_time - 0.5 * h; }
  /// Appends `frame` and schedules the next one.
  void write() {
    writer->write(frame);
    next_frame_time += interval;
  }
  /// Appends `frame` again for `seconds` of video: the end of a trial stays on screen a moment,
  /// as `walklab record` holds it, before the next trial (or the end of the file).
  void hold(double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds * spec.fps)); ++i) writer->write(frame);
  }
  void describe(LiveStatus& s) const {
    s.recording = true;
    s.recording_path = writer->path().string();
    s.recorded_frames = writer->frames();
  }
};

/// The thread of a live simulation and its loop, the same for every walker: take the pending
/// commands and apply them, restart a second after a fall when asked, step as the StepPacer says,
/// report the end of a trial once, publish at most every kPublishInterval while running, sleep.
///
/// `Derived` (CRTP) is the walker's thread. It makes LiveLoop a friend and provides
///   live_trial()       the trial, const and not (finished, result, set_controller)
///   simulated_time()   [s] the trial's clock
///   params()           the walker's, with time_step [s]
///   apply(Command&)    one command; apply_shared() takes the ones every walker has
///   step_once()        one integration step and the walker's bookkeeping
///   recording_         its std::optional<LiveRecording<Spec>>, and draw_frame(), which draws
///                      the live trial into recording_->frame (the end of a trial: end_video())
///   reset_trial()      a fresh trial on the same terrain; calls trial_started()
///   describe(Snapshot&) const   the walker's part of a snapshot (publish() fills LiveStatus)
///   history()          its SampleHistory (Seek shows one of its samples; describe draws it)
/// and may hide these defaults (the 2D thread does, for its replays and branches):
///   live()             false while a recorded moment is shown: no steps then
///   keeps_stepping()   whether there is more to step: by default while the live trial runs (a
///                      ghost walks on after its walker's trial ends)
/// A walker with a ghost (cmd::SetGhost, apply_shared's) provides reset_ghost(): the ghost's trial
/// anew for ghost_controller_, or none without one.
///   total_result()     what the end-of-trial message reports
///   on_thread_start()  first thing on the simulation thread
/// Derived's constructor calls start() last and its destructor stop() first, so that the thread
/// runs only while every member of Derived exists. `Snapshot` derives from LiveStatus.
template <class Derived, class Command, class Snapshot>
class LiveLoop {
 public:
  LiveLoop(const LiveLoop&) = delete;
  LiveLoop& operator=(const LiveLoop&) = delete;

  /// Queues a command (any thread). Returns its sequence number: once snapshot()->applied_seq
  /// reaches it, the command has been applied and a snapshot published.
  std::uint64_t post(Command command) { return queue_.post(std::move(command)); }
  /// Blocks until command `seq` is applied (and its snapshot published) or `timeout` passes.
  bool wait_applied(std::uint64_t seq,
                    std::chrono::milliseconds timeout = std::chrono::seconds(5)) const {
    return snapshot_.wait([&](const Snapshot& s) { return s.applied_seq >= seq; }, timeout);
  }
  /// Blocks until `steps` more integration steps than in `since` have run (tests), or timeout.
  bool wait_steps(std::uint64_t since, std::uint64_t steps,
                  std::chrono::milliseconds timeout = std::chrono::seconds(5)) const {
    return snapshot_.wait([&](const Snapshot& s) { return s.total_steps >= since + steps; },
                          timeout);
  }
  /// The newest snapshot (any thread; never null once started).
  std::shared_ptr<const Snapshot> snapshot() const { return snapshot_.get(); }

 protected:
  explicit LiveLoop(LiveSetup& setup)
      : controller_(std::move(setup.controller)),
        paused_(setup.start_paused),
        speed_(setup.speed),
        auto_restart_(setup.auto_restart) {}
  ~LiveLoop() = default;

  /// Publishes the first snapshot and starts the thread: the last thing Derived's constructor does.
  void start() {
    publish();
    thread_ = std::thread([this] { run(); });
  }
  /// Stops and joins the thread: the first thing Derived's destructor does.
  void stop() {
    queue_.stop();
    if (thread_.joinable()) thread_.join();
  }

  // The commands every walker takes alike; Derived::apply hands them here.
  // Running or stepping shows the live trial again.
  void apply_shared(cmd::Pause& c) {
    paused_ = c.paused;
    run_after_seek_ = false;  // the user's choice stands
    if (!paused_) viewing_ = -1;
  }
  void apply_shared(cmd::Step& c) {
    paused_ = true;
    run_after_seek_ = false;
    pending_steps_ += std::max(0, c.steps);
    viewing_ = -1;
  }
  /// A recorded moment of Derived's history() (it pauses; the live trial waits).
  void apply_shared(cmd::Seek& c) {
    if (const std::size_t n = self().history().size(); n > 0) {
      if (viewing_ < 0) run_after_seek_ = !paused_;
      paused_ = true;
      viewing_ = static_cast<long long>(std::min(c.index, n - 1));
    }
  }
  void apply_shared(cmd::Live&) { end_seek(); }
  /// Back from the history (Live, or a Branch from the moment shown): the trial runs on if it
  /// ran before the first Seek paused it (Live and Branch here left it paused).
  void end_seek() {
    viewing_ = -1;
    if (run_after_seek_) paused_ = false;
    run_after_seek_ = false;
  }
  void apply_shared(cmd::SetSpeed& c) { speed_ = c.factor; }
  /// A new trial leaves the history as Live does: it runs if the trial ran before a scrub.
  void apply_shared(cmd::Reset&) {
    self().reset_trial();
    end_seek();
  }
  void apply_shared(cmd::SetWeight& c) {
    controller_.networks[c.network].walk[c.input] = c.value;
    controller_changed();
  }
  void apply_shared(cmd::SetLink& c) {
    controller_.networks[c.network].mask[c.input] = c.connected;
    controller_changed();
  }
  void apply_shared(cmd::SetLabel& c) { label_ = std::move(c.label); }
  /// A ghost of the live walker's model from a new trial, or none (the walk goes on).
  void apply_shared(cmd::SetGhost& c) {
    if (!c.controller) {
      if (!ghost_controller_) return;
      ghost_controller_.reset();
      self().reset_ghost();
      say("the ghost is gone");
      return;
    }
    if (c.controller->model != controller_.model) {
      say("a ghost walks beside a walker of its own model: " + c.controller->model + " beside " + controller_.model +
              ", ignored",
          true);
      return;
    }
    ghost_controller_ = std::move(c.controller);
    ghost_name_ = c.name.empty() ? (ghost_controller_->name.empty() ? "ghost" : ghost_controller_->name)
                                 : std::move(c.name);
    self().reset_trial();  // both walkers from the start, so that they walk the same terrain in step
    say("a new trial with the ghost " + ghost_name_ + " beside the walker");
  }
  bool keeps_stepping() const { return !self().live_trial().finished(); }
  void apply_shared(cmd::SetAutoRestart& c) {
    auto_restart_ = c.enabled;
    // Switched on while a trial that ended waits: it restarts a second later, as if it had been
    // on (a divergence stays paused for the user to see).
    if (auto_restart_ && end_reported_ && restart_countdown_ < 0.0 && self().live_trial().finished() &&
        self().live_trial().result().fall_reason != trial::FallReason::kDiverged) {
      restart_countdown_ = 1.0;
      restart_message_ = "restarted";
      return;
    }
    if (auto_restart_ || restart_countdown_ < 0.0) return;
    // The restart that was coming will not: the video ends with the trial it showed.
    restart_countdown_ = -1.0;
    if (const std::string video = stop_recording(self().recording_); !video.empty())
      say("the video ends with the trial: " + video, message_is_error_);
  }

  /// The walker's name in the scene's corner and in videos.
  const std::string& shown_name() const { return label_.empty() ? controller_.name : label_; }

  /// controller_ was edited: the trial takes it from its next step.
  void controller_changed() {
    self().live_trial().set_controller(controller_);
    ++controller_revision_;
  }
  /// Derived's reset_trial started a trial: a new revision, no restart pending, its end unreported.
  void trial_started() {
    ++trial_revision_;
    restart_countdown_ = -1.0;
    end_reported_ = false;
  }
  /// The newest event for the message bar.
  void say(std::string message, bool error = false) {
    message_ = std::move(message);
    message_is_error_ = error;
    ++message_seq_;
  }
  /// Starts a video at simulated time `now` (a running one ends first); a file that cannot be
  /// written is said as an error and records nothing.
  template <class Spec>
  void start_recording(std::optional<LiveRecording<Spec>>& recording, Spec spec, double now, double h) {
    recording.reset();
    try {
      recording.emplace(std::move(spec), now, h);
      // A trial that has ended and waits draws no frames until it starts again.
      const bool waiting = self().live_trial().finished() && restart_countdown_ < 0.0;
      // Frames fall on whole steps: where that changes the slow motion by more than 0.5 % (as
      // `walklab record` says it), say what the video plays at.
      const double asked = recording->spec.slow_motion, got = recording->interval * recording->spec.fps;
      char rounded[128] = "";
      if (std::abs(got - asked) > 0.005 * asked)
        std::snprintf(rounded, sizeof rounded, " (frames on whole %.2g ms steps: %.3g s of the trial a second, %.3g times slower)",
                      1e3 * h, got, 1.0 / got);
      say("recording to " + recording->writer->path().string() + rounded +
          (waiting ? ": the trial has ended, the video starts when it is restarted" : ""));
    } catch (const std::exception& e) {
      recording.reset();
      say(std::string("could not record: ") + e.what(), true);
    }
  }
  /// The end of a trial on a video being recorded: its last state (drawn, not yet written: the
  /// last step may have written its frame already), then a second of it, and with `last` (no
  /// trial follows) the end of the file. Returns what stop_recording() said, or nothing.
  std::string end_video(bool last) {
    auto& recording = self().recording_;
    if (!recording) return {};
    self().draw_frame();
    recording->hold(1.0);
    return last ? stop_recording(recording) : std::string();
  }
  /// Finishes the video (the file takes its name) and says so; returns what it said.
  template <class Spec>
  std::string stop_recording(std::optional<LiveRecording<Spec>>& recording) {
    if (!recording) return {};
    const std::string path = recording->writer->path().string();
    const long long frames = recording->writer->frames();
    if (frames == 0) {
      // A file without frames does not play: leave none behind, and an earlier take of the
      // name as it was.
      recording.reset();  // abandons the partial file
      say("recorded nothing (no frame was due before it stopped), so no video was written");
      return message_;
    }
    std::string error;
    const bool named = recording->writer->close(&error);
    recording.reset();
    if (!named) {
      say("recorded " + std::to_string(frames) + " frames, but " + error, true);
      return message_;
    }
    say("recorded " + std::to_string(frames) + " frames to " + path);
    return message_;
  }

  /// "1.23 m": two decimals and the unit.
  static std::string format_number(double v, const char* unit) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.2f %s", v, unit);
    return buffer;
  }
  static std::string format_seconds(double t) { return format_number(t, "s"); }

  // The defaults Derived may hide.
  bool live() const { return viewing_ < 0; }
  trial::TrialResult total_result() const { return self().live_trial().result(); }
  void on_thread_start() {}

  // Owned by the simulation thread once it runs.
  control::Controller controller_;
  std::optional<control::Controller> ghost_controller_;  ///< cmd::SetGhost's, if any
  std::string ghost_name_;                               ///< drawn over its head
  bool paused_;
  long long viewing_ = -1;  ///< history sample shown (Seek), or -1: the live trial
  bool run_after_seek_ = false;  ///< the trial ran when a Seek paused it (end_seek runs it again)

 private:
  using Clock = std::chrono::steady_clock;

  Derived& self() { return static_cast<Derived&>(*this); }
  const Derived& self() const { return static_cast<const Derived&>(*this); }

  void run() {
    self().on_thread_start();
    auto last = Clock::now();
    auto last_publish = last;
    StepPacer pacer;
    bool dirty = false;  // stepped since the last publish
    typename CommandQueue<Command>::Batch batch;
    for (;;) {
      if (!queue_.take(batch)) return;
      const bool had_commands = !batch.empty();
      for (auto& [seq, command] : batch) {
        self().apply(command);
        applied_seq_ = seq;
      }
      batch.clear();

      const auto now = Clock::now();
      const double wall = std::chrono::duration<double>(now - last).count();
      last = now;
      // A restart waits for what still walks (a ghost) to end too.
      if (restart_countdown_ >= 0.0 && !self().keeps_stepping()) {
        restart_countdown_ -= wall;
        if (restart_countdown_ < 0.0) {
          self().reset_trial();
          say(restart_message_);
          dirty = true;
        }
      }

      // How many steps this round: a requested single step, or what the clock asks for.
      const auto finished = [&] { return !self().keeps_stepping(); };
      const bool live = self().live();
      const bool running = !paused_ && live && !finished();
      const double sim_before = self().simulated_time();
      const bool stepped = pacer.advance(
          pending_steps_, live, running, speed_, wall, self().params().time_step,
          [&] {
            self().step_once();
            ++total_steps_;
          },
          finished);
      pacer.measure(running, self().simulated_time() - sim_before, wall);
      achieved_speed_ = pacer.achieved_speed();

      if (stepped && self().live_trial().finished() && restart_countdown_ < 0.0 && !end_reported_) report_end();

      // Publish what changed: at most every kPublishInterval while running, at once when the
      // trial stops (a fall, a pause) so the last state is never left unpublished.
      dirty = dirty || stepped;
      const bool still_running = !paused_ && self().live() && !finished();
      const bool publish_due = Clock::now() - last_publish >= StepPacer::kPublishInterval;
      if (had_commands || (dirty && (!still_running || publish_due))) {
        publish();
        last_publish = Clock::now();
        dirty = false;
      }

      const bool idle = !running && restart_countdown_ < 0.0;
      queue_.wait(StepPacer::sleep_time(running, speed_, idle));
    }
  }

  /// The end of a trial, said once: a divergence pauses; a fall or a spent budget may restart.
  void report_end() {
    const trial::TrialResult r = self().total_result();
    end_reported_ = true;
    const bool diverged = r.fall_reason == trial::FallReason::kDiverged;
    // Without a restart to come the video ends with the trial, as `walklab record`'s does.
    std::string video = end_video(/*last=*/diverged || !auto_restart_);
    const bool video_failed = !video.empty() && message_is_error_;  // its file was not named
    if (!video.empty()) video = "; the video ends with it: " + video;
    if (diverged) {
      paused_ = true;
      say("the simulation diverged at " + format_seconds(r.time) +
          " (a state blew up): paused. Reset, or undo the last edit." + video, video_failed);
    } else {
      const std::string where = format_seconds(r.time) + ", " + format_number(r.distance, "m");
      // What keeps stepping after the walker is its ghost (cmd::SetGhost).
      const std::string ghost = !self().keeps_stepping() ? ""
                                : auto_restart_            ? "; the ghost walks on, and the restart waits for it"
                                                           : "; the ghost walks on";
      // Which terrain: a walker that falls in a tenth of the paper's terrains falls on some of
      // them (sil.json on terrains 1 to 3), which a user took for the walker being broken.
      const std::string terrain = " on terrain " + std::to_string(self().terrain_seed_) + " (Random tries another)";
      say((r.fell() ? "the walker fell at " + where + ": " + trial::describe(r.fall_reason) + terrain
                    : "the trial ended at " + where + ": the walker " + trial::describe(r.end, self().budget_counts_work(), self().budget_counts_only_positive_work(), self().budget_pools_motor_power())) +
          ghost + video, video_failed);
      if (auto_restart_) {
        restart_countdown_ = 1.0;
        restart_message_ = r.fell() ? "restarted after the fall (" + trial::describe(r.fall_reason) + ")"
                                    : "restarted: the last trial " + trial::describe(r.end, self().budget_counts_work(), self().budget_counts_only_positive_work(), self().budget_pools_motor_power());
      }
    }
  }

  /// The walker's part of a snapshot, then what every live simulation says.
  void publish() {
    auto s = std::make_shared<Snapshot>();
    self().describe(*s);
    LiveStatus& status = *s;
    status.controller = controller_;
    status.controller_revision = controller_revision_;
    status.paused = paused_;
    status.finished = self().live_trial().finished();
    status.waiting = status.finished && restart_countdown_ < 0.0;
    status.diverged =
        status.finished && self().live_trial().result().fall_reason == trial::FallReason::kDiverged;
    status.speed = speed_;
    status.achieved_speed = achieved_speed_;
    status.applied_seq = applied_seq_;
    status.total_steps = total_steps_;
    status.trial_revision = trial_revision_;
    status.message = message_;
    status.message_seq = message_seq_;
    status.viewing = viewing_;
    status.message_is_error = message_is_error_;
    snapshot_.publish(std::move(s));
  }

  // Queue and published snapshot: the only state shared with other threads.
  CommandQueue<Command> queue_;
  LatestSnapshot<Snapshot> snapshot_;

  // Owned by the simulation thread once it runs.
  std::uint64_t controller_revision_ = 1;
  std::string label_;  ///< cmd::SetLabel's; shown_name() gives what the scene shows
  int pending_steps_ = 0;
  double speed_;
  bool auto_restart_;
  std::string restart_message_;  ///< what the restart says: why the last trial ended
  double restart_countdown_ = -1.0;  ///< [s] wall clock until the automatic restart
  std::uint64_t applied_seq_ = 0;
  std::uint64_t total_steps_ = 0;
  std::uint64_t trial_revision_ = 1;
  double achieved_speed_ = 0.0;
  std::string message_;
  std::uint64_t message_seq_ = 0;
  bool message_is_error_ = false;
  bool end_reported_ = false;

  std::thread thread_;  // started by start(), once Derived is ready
};

}  // namespace walklab::gui
