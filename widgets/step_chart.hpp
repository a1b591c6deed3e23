#pragma once
// The live trial's step-to-step transitions, step by step (analysis/transitions.hpp): for each
// heel strike, the trailing ankle's push-off before it and after it, what the strike took out
// through the ground, and the simplest walking model's figures for the same step (Kuo 2002):
// the strike's loss ½ m v² sin²2α, and the push-off just before the strike, ½ m v² tan²α, after
// which the strike loses only as much (up to four times less); and what a point mass arriving with the walker's centre of mass velocity would
// lose on a rigid leading leg (Transition::point_mass_strike_loss). A user moving a weight by
// hand sees the push-off move across the strike, and the strike's loss with it. Qt Charts; GUI
// thread only.
#include <QtCharts/QChartView>
#include <array>
#include <vector>

#include "analysis/transitions.hpp"
#include "biped2d/params.hpp"

class QLineSeries;
class QValueAxis;

namespace walklab::widgets {

class StepChart : public QChartView {
  Q_OBJECT

 public:
  enum Series {
    kPushOffBefore,       ///< stance ankle W⁺ in the single support before the strike [J]
    kPushOffAfter,        ///< ... in the double support after it [J]
    kStrikeLoss,          ///< minus the ground's work from strike to toe-off [J]
    kPointMassLoss,       ///< a point mass arriving as the centre of mass did: ½ m u² [J]
    kSimplestStrikeLoss,  ///< ½ m v² sin²2α [J], v the step's mean speed
    kSimplestPushOff,     ///< ½ m v² tan²α [J]
    kSeries
  };

  explicit StepChart(QWidget* parent = nullptr);

  /// Shows `steps`, the newest of a trial's steps, numbered from `first_number` (1 for the
  /// trial's first whole step). Nothing to redraw when they are the ones already shown (the
  /// same first number, count and newest toe-off; `params` are the walker's, fixed for a window).
  void show_steps(const std::vector<analysis::Transition>& steps, int first_number,
                  const biped2d::Params& params);
  /// Steps shown.
  int step_count() const;
  /// (step number, joules) of step `index` of those shown, in series `series` (tests).
  QPointF point(Series series, int index) const;

 private:
  std::array<QLineSeries*, kSeries> series_{};
  QValueAxis* x_;
  QValueAxis* y_;
  // What is shown: the first number, the count and the newest step's toe-off.
  int shown_first_ = 0;
  int shown_count_ = -1;
  double shown_last_toe_off_ = -1.0;
};

}  // namespace walklab::widgets
