#include "widgets/step_chart.hpp"

#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>

#include "widgets/chart_style.hpp"

namespace walklab::widgets {

StepChart::StepChart(QWidget* parent) : QChartView(parent) {
  const ChartAxes axes = set_up_chart(*this, tr("Step to step: each heel strike's push-off and loss"), tr("step"),
                                      tr("work [J]"));
  x_ = axes.x;
  y_ = axes.y;
  y_->setLabelFormat(QStringLiteral("%d"));
  y_->setTickCount(5);
  QChart* chart = this->chart();
  chart->legend()->setAlignment(Qt::AlignRight);  // six names in a column: a row under a narrow plot cuts them

  struct Style {
    const char* name;
    QColor colour;
    Qt::PenStyle pen;
  };
  // Measured: solid with points; the simplest walker's references: dashed, in the colour of what
  // they are a reference for (the strike's loss, the push-off before it); the point mass: dotted.
  // The names say so (a legend's stroke is too short to show a dash), and "simplest" for "the
  // simplest walker", so that they stand whole beside the chart at 1024 px.
  const std::array<Style, kSeries> styles{{
      {QT_TR_NOOP("ankle W⁺ before the strike"), QColor(27, 158, 119), Qt::SolidLine},
      {QT_TR_NOOP("ankle W⁺ after it"), QColor(217, 95, 2), Qt::SolidLine},
      {QT_TR_NOOP("strike loss (ground)"), QColor(60, 60, 60), Qt::SolidLine},
      {QT_TR_NOOP("point mass: ½ m u² (dotted)"), QColor(117, 112, 179), Qt::DotLine},
      {QT_TR_NOOP("simplest: strike loss (dashed)"), QColor(60, 60, 60), Qt::DashLine},
      {QT_TR_NOOP("simplest: push-off before (dashed)"), QColor(27, 158, 119), Qt::DashLine},
  }};
  for (int i = 0; i < kSeries; ++i) {
    auto* s = new QLineSeries(chart);
    s->setName(tr(styles[i].name));
    s->setPen(QPen(styles[i].colour, 2, styles[i].pen));
    s->setPointsVisible(styles[i].pen == Qt::SolidLine);  // measured; the references are lines
    chart->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
    series_[i] = s;
  }
  setToolTip(tr("Each whole step of the live trial, from toe-off to toe-off. The simplest walking model "
                "(Kuo 2002) loses ½ m v² sin²2α in a heel strike at speed v (here the step's mean) and half "
                "inter-leg angle α; a "
                "push-off just before the strike of ½ m v² tan²α saves it (up to four times cheaper), one "
                "after the strike has to make the loss up. Dotted: what a point mass arriving with this walker's centre of "
                "mass velocity would lose on a rigid leading leg, ½ m u² for its approach u along that leg. Steps with a "
                "flight before the strike are left out."));
  show_steps({}, 1, biped2d::Params{});
}

void StepChart::show_steps(const std::vector<analysis::Transition>& steps, int first_number,
                           const biped2d::Params& params) {
  const int count = static_cast<int>(steps.size());
  const double last_toe_off = steps.empty() ? -1.0 : steps.back().toe_off_time;
  if (count == shown_count_ && first_number == shown_first_ && last_toe_off == shown_last_toe_off_) return;
  shown_count_ = count;
  shown_first_ = first_number;
  shown_last_toe_off_ = last_toe_off;

  std::array<QList<QPointF>, kSeries> points;
  double top = 10.0, bottom = 0.0;  // the ground can give a little back
  for (int i = 0; i < count; ++i) {
    const analysis::Transition& t = steps[static_cast<std::size_t>(i)];
    // At the step's mean speed, as `plot transitions` draws it: the walker's centre of mass
    // arrives faster but at a shallower angle than the model's 2α, and the two nearly cancel
    // (README, Inside one strike); the point-mass line shows the arrival itself.
    const analysis::SimplestWalkerWork simplest = analysis::simplest_walker_work(t, params);
    const std::array<double, kSeries> joules{t.stance_ankle_work_before_strike, t.stance_ankle_work_after_strike,
                                             -t.ground_work_double_support,
                                             t.point_mass_strike_loss(params.total_mass()), simplest.heel_strike_first,
                                             simplest.pre_emptive_push_off};
    const double x = first_number + i;
    for (int s = 0; s < kSeries; ++s) {
      points[s].append(QPointF(x, joules[s]));
      top = std::max(top, joules[s]);
      bottom = std::min(bottom, joules[s]);
    }
  }
  for (int s = 0; s < kSeries; ++s) series_[s]->replace(points[s]);
  // A step either side, so that a single step is a point inside the plot.
  x_->setRange(first_number - 0.5, first_number + std::max(count, 2) - 0.5);
  y_->setRange(bottom * 1.08, top * 1.08);
  y_->applyNiceNumbers();
  x_->setTickType(QValueAxis::TicksDynamic);
  x_->setTickAnchor(first_number);
  x_->setTickInterval(std::max(1, count / 8));
}

int StepChart::step_count() const { return static_cast<int>(series_[kPushOffBefore]->count()); }

QPointF StepChart::point(Series series, int index) const { return series_[series]->at(index); }

}  // namespace walklab::widgets
