#pragma once
// When the pushes of a live trial act (both walkers' threads): a push starts now plus its delay,
// or at its trigger leg's next touchdown plus its delay, or at a time of every trial, and acts
// for its duration. The walker applies the force; this keeps the times. Simulation thread only;
// no Qt.
#include <algorithm>
#include <array>
#include <vector>

namespace walklab::gui {

/// `Push` has `duration`, `delay` [s], `trigger_leg` (-1: no trigger; 0, 1: that leg's
/// touchdown) and `every_trial`, as cmd::Push and cmd::Push3D do. A touchdown is a foot landing
/// after a swing of kMinSwing or more, as the trials count strikes: a heel's bounce or a scuffing
/// swing foot starts no push, so that a push "at touchdown" lands at the same phase of every
/// walker's step. A push of `every_trial` (no trigger) acts at trial time `delay` in the trial it
/// is given to, if that time is still to come, and in every trial after it (a reset, a restart,
/// a new terrain), until cancel_all(): the same push at the same moment of every trial, so that
/// two walkers, or a walker before and after an edit, meet it alike. The same push of every
/// trial given twice (a second click of Push) is one push, not two forces at once.
template <class Push>
class PushSchedule {
 public:
  static constexpr double kMinSwing = 0.05;  ///< [s], as trial::Trial2D counts strikes

  /// A push given at simulated time `now` [s]. False for a push of every trial that is given
  /// already, which changes nothing.
  bool add(const Push& push, double now) {
    if (push.every_trial && push.trigger_leg < 0) {
      if (std::find(standing_.begin(), standing_.end(), push) != standing_.end()) return false;
      standing_.push_back(push);
      if (now + clock_offset_ <= push.delay + 1e-9)
        pushes_.push_back(Active{push, push.delay - clock_offset_, false});
      return true;
    }
    Active a{push, 0.0, push.trigger_leg >= 0};
    if (!a.waiting) a.start_time = now + push.delay;
    pushes_.push_back(a);
    return true;
  }
  /// A new trial, or a branch from time `now` of a trial, the feet as they are in it: the pushes
  /// given go, those of every trial still to come wait for their times. `clock_offset` [s] is
  /// the trial's time at the new trial's clock 0 (a 3D branch's clock starts again at 0).
  void clear(const std::array<bool, 2>& feet_down, double now = 0.0, double clock_offset = 0.0) {
    pushes_.clear();
    clock_offset_ = clock_offset;
    // A branch in the middle of one keeps the rest of it (a hair's tolerance: the branch's time
    // is a sum of steps, its push's a number typed).
    for (const Push& p : standing_)
      if (now + clock_offset < p.delay + p.duration - 1e-9)
        pushes_.push_back(Active{p, p.delay - clock_offset, false});
    foot_down_ = feet_down;
    lift_off_.fill(-1e9);  // a foot in the air at the start has swung long enough
    acting_ = false;
  }
  /// No pushes, not even those of every trial.
  void cancel_all() {
    standing_.clear();
    pushes_.clear();
    acting_ = false;
  }
  /// The pushes of every trial.
  int every_trial() const { return static_cast<int>(standing_.size()); }
  /// Calls `apply(push)` for every push acting at `now` (before a step); says whether any did.
  template <class Apply>
  bool apply_acting(double now, Apply&& apply) {
    acting_ = false;
    for (const Active& a : pushes_) {
      if (a.waiting || now < a.start_time) continue;
      apply(a.push);
      acting_ = true;
    }
    return acting_;
  }
  /// After a step: touchdowns start the pushes waiting for them, finished pushes go.
  void after_step(const std::array<bool, 2>& feet_down, double now) {
    for (int leg = 0; leg < 2; ++leg) {
      if (!feet_down[leg] && foot_down_[leg]) lift_off_[leg] = now;
      if (feet_down[leg] && !foot_down_[leg] && now - lift_off_[leg] >= kMinSwing)
        for (Active& a : pushes_)
          if (a.waiting && a.push.trigger_leg == leg) {
            a.waiting = false;
            a.start_time = now + a.push.delay;
          }
      foot_down_[leg] = feet_down[leg];
    }
    if (pushes_.empty()) acting_ = false;
    std::erase_if(pushes_, [&](const Active& a) { return !a.waiting && now >= a.start_time + a.push.duration; });
  }
  /// Calls `f(push)` for every push that acts at `now` (for the scene), changing nothing.
  template <class F>
  void for_each_acting(double now, F&& f) const {
    for (const Active& a : pushes_)
      if (!a.waiting && now >= a.start_time) f(a.push);
  }
  /// Pushes given that do not act at `now`: waiting for a touchdown or their delay.
  int waiting(double now) const {
    return static_cast<int>(std::count_if(pushes_.begin(), pushes_.end(), [now](const Active& a) {
      return a.waiting || now < a.start_time;
    }));
  }
  bool empty() const { return pushes_.empty(); }
  /// Pushes waiting or acting.
  int pending() const { return static_cast<int>(pushes_.size()); }
  /// A push acted in the newest step.
  bool acting() const { return acting_; }

 private:
  struct Active {
    Push push;
    double start_time = 0.0;  ///< [s] simulated, once not waiting
    bool waiting = true;      ///< for the trigger leg's touchdown
  };
  std::vector<Active> pushes_;
  std::vector<Push> standing_;  ///< the pushes of every trial
  double clock_offset_ = 0.0;   ///< [s] the trial's time at the clock's 0 (clear())
  std::array<bool, 2> foot_down_{};
  std::array<double, 2> lift_off_{-1e9, -1e9};  ///< [s] when each foot last left the ground
  bool acting_ = false;
};

}  // namespace walklab::gui
