#pragma once
// When the pushes of a live trial act (both walkers' threads): a push starts now plus its delay,
// or at its trigger leg's next touchdown plus its delay, and acts for its duration. The walker
// applies the force; this keeps the times. Simulation thread only; no Qt.
#include <algorithm>
#include <array>
#include <vector>

namespace walklab::gui {

/// `Push` has `duration`, `delay` [s] and `trigger_leg` (-1: no trigger; 0, 1: that leg's
/// touchdown), as cmd::Push and cmd::Push3D do. A touchdown is a foot landing after a swing of
/// kMinSwing or more, as the trials count strikes: a heel's bounce or a scuffing swing foot
/// starts no push, so that a push "at touchdown" lands at the same phase of every walker's step.
template <class Push>
class PushSchedule {
 public:
  static constexpr double kMinSwing = 0.05;  ///< [s], as trial::Trial2D counts strikes

  /// A push given at simulated time `now` [s].
  void add(const Push& push, double now) {
    Active a{push, 0.0, push.trigger_leg >= 0};
    if (!a.waiting) a.start_time = now + push.delay;
    pushes_.push_back(a);
  }
  /// A new trial: no pushes, the feet as they are in it.
  void clear(const std::array<bool, 2>& feet_down) {
    pushes_.clear();
    foot_down_ = feet_down;
    lift_off_.fill(-1e9);  // a foot in the air at the start has swung long enough
    acting_ = false;
  }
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
  std::array<bool, 2> foot_down_{};
  std::array<double, 2> lift_off_{-1e9, -1e9};  ///< [s] when each foot last left the ground
  bool acting_ = false;
};

}  // namespace walklab::gui
