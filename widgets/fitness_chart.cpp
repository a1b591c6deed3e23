#include "widgets/fitness_chart.hpp"

#include <QtCharts/QChart>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QFontMetricsF>
#include <algorithm>
#include <cmath>

#include "widgets/chart_style.hpp"

namespace walklab::widgets {
namespace {
// The colours of the phases after the first (pruning): orange best, teal mean.
const QColor kPhaseBest(217, 95, 2);
const QColor kPhaseMean(27, 158, 119);
}  // namespace

FitnessChart::FitnessChart(QWidget* parent) : QChartView(parent) {
  // No title: its line went to the plot, which had too little height at 1280 × 720 for the
  // axis labels (they read "..."); the axes and the legend say what it shows. Short names, as
  // the legend's "best" and "mean" (of the distances): the chart may be 80 px tall.
  const ChartAxes axes = set_up_chart(*this, QString(), tr("generation"), tr("m"));
  x_ = axes.x;
  y_ = axes.y;
  clear();
  connect(chart(), &QChart::plotAreaChanged, this, &FitnessChart::place_markers);
}

FitnessChart::Phase FitnessChart::add_phase(const QString& best_name, const QString& mean_name,
                                            QColor best_colour, QColor mean_colour) {
  Phase p{new QLineSeries(chart()), new QLineSeries(chart()), 0};
  p.best->setName(best_name);
  p.best->setPen(QPen(best_colour, 2));
  p.mean->setName(mean_name);
  p.mean->setPen(QPen(mean_colour, 2));
  for (QLineSeries* s : {p.best, p.mean}) {
    chart()->addSeries(s);
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  return p;
}

void FitnessChart::clear() {
  for (const Phase& p : phases_)
    for (QLineSeries* s : {p.best, p.mean}) {
      chart()->removeSeries(s);
      delete s;
    }
  for (const Marker& m : markers_) {
    chart()->removeSeries(m.line);
    delete m.line;
  }
  phases_.clear();
  markers_.clear();
  if (roughness_) {
    chart()->removeSeries(roughness_);
    delete roughness_;
    roughness_ = nullptr;
  }
  if (roughness_axis_) {
    chart()->removeAxis(roughness_axis_);
    delete roughness_axis_;
    roughness_axis_ = nullptr;
  }
  phases_.push_back(
      add_phase(tr("best"), tr("mean"), QColor(178, 24, 43), QColor(33, 102, 172)));
  y_min_ = 0.0;
  y_max_ = 1.0;
  x_max_ = 10;
  rescale();
}

void FitnessChart::add_generation(int generation, double best, double mean) {
  phases_.back().best->append(generation, best);
  phases_.back().mean->append(generation, mean);
  y_max_ = std::max({y_max_, best, mean});
  y_min_ = std::min({y_min_, best, mean});
  x_max_ = std::max(x_max_, generation + 1);
  rescale();
}

void FitnessChart::set_target(int generations) {
  x_max_ = std::max(1, generations);
  rescale();
}

double FitnessChart::x_end() const { return x_->max(); }
double FitnessChart::x_tick_interval() const { return x_->tickInterval(); }

void FitnessChart::add_roughness(int generation, double roughness) {
  if (!std::isfinite(roughness)) return;
  if (!roughness_) {
    roughness_ = new QLineSeries(chart());
    roughness_->setName(tr("terrain roughness (right axis)"));
    roughness_->setPen(QPen(QColor(110, 110, 110), 1.5));
    roughness_->setVisible(false);
    roughness_min_ = roughness_max_ = roughness;
    chart()->addSeries(roughness_);
    roughness_axis_ = new QValueAxis(chart());
    roughness_axis_->setTitleText(tr("roughness"));
    roughness_axis_->setLabelFormat(QStringLiteral("%g"));
    roughness_axis_->setVisible(false);
    chart()->addAxis(roughness_axis_, Qt::AlignRight);
    roughness_->attachAxis(x_);
    roughness_->attachAxis(roughness_axis_);
    for (QLegendMarker* m : chart()->legend()->markers(roughness_)) m->setVisible(false);
  }
  roughness_->append(generation, roughness);
  roughness_min_ = std::min(roughness_min_, roughness);
  roughness_max_ = std::max(roughness_max_, roughness);
  if (roughness_max_ > roughness_min_ && !roughness_->isVisible()) {
    roughness_->setVisible(true);
    roughness_axis_->setVisible(true);
    for (QLegendMarker* m : chart()->legend()->markers(roughness_)) m->setVisible(true);
  }
  roughness_axis_->setRange(std::min(0.0, roughness_min_), std::max(roughness_max_, 1e-9) * 1.05);
  roughness_axis_->applyNiceNumbers();
  x_max_ = std::max(x_max_, generation + 1);
  rescale();
}

bool FitnessChart::roughness_shown() const { return roughness_ && roughness_->isVisible(); }

void FitnessChart::begin_phase(const QString& name, int first_generation) {
  const Phase& last = phases_.back();
  Phase p = add_phase(tr("best, %1").arg(name), tr("mean, %1").arg(name), kPhaseBest, kPhaseMean);
  // Draw on from the previous phase's last point, so the curves join.
  if (last.best->count() > 0) {
    p.best->append(last.best->at(last.best->count() - 1));
    p.mean->append(last.mean->at(last.mean->count() - 1));
    p.joined = 1;
  }
  phases_.push_back(p);
  add_marker(first_generation, name);
}

void FitnessChart::add_marker(double generation, const QString& label) {
  auto* line = new QLineSeries(chart());
  line->setPen(QPen(QColor(90, 90, 90), 1, Qt::DashLine));
  line->append(generation, 0.0);
  line->append(generation, 1.0);
  // The label sits at the top end only.
  line->setPointLabelsFormat(label);
  line->setPointLabelsVisible(true);
  line->setPointLabelsColor(QColor(70, 70, 70));
  line->setPointConfiguration(0, QXYSeries::PointConfiguration::LabelVisibility, false);
  chart()->addSeries(line);
  line->attachAxis(x_);
  line->attachAxis(y_);
  for (QLegendMarker* m : chart()->legend()->markers(line)) m->setVisible(false);
  markers_.push_back({line, generation});
  x_max_ = std::max(x_max_, static_cast<int>(std::ceil(generation)) + 1);
  rescale();
}

void FitnessChart::rescale() {
  // Whole generations on round ticks (0, 2, 4 rather than 0, 2.5, 5), the axis ending at the
  // first tick past the last generation. (Qt's applyNiceNumbers may double the range: a run of
  // 51 generations drew on 0 to 100.)
  double step = nice_tick_interval(x_max_);
  if (step != std::floor(step)) step = std::max(1.0, std::floor(step));
  x_->setTickType(QValueAxis::TicksDynamic);
  x_->setTickAnchor(0.0);
  x_->setTickInterval(step);
  x_->setRange(0, step * std::ceil(x_max_ / step - 1e-9));
  // Marked phases get a band above the data for their labels (the curves run near the top).
  set_nice_range(*y_, y_min_, y_max_ * (markers_.empty() ? 1.05 : 1.3));
  place_markers();
}

void FitnessChart::place_markers() {
  // Markers span the plot, their labels under its top, each a label's line lower than the one
  // before so that close markers' labels do not overlap (a fixed 6 % of the range put "pruning"
  // and "pruning stopped" over each other in a chart 90 px tall); before the chart is laid out,
  // 6 %.
  const double plot_height = chart()->plotArea().height();
  const double line = markers_.empty() ? 0.0 : QFontMetricsF(markers_.front().line->pointLabelsFont()).height() + 2.0;
  const double step = plot_height > 0.0 ? std::min(0.25, line / plot_height) : 0.06;
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    const double top = y_->min() + (0.96 - step * static_cast<double>(i % 3)) * (y_->max() - y_->min());
    markers_[i].line->replace(0, QPointF(markers_[i].x, y_->min()));
    markers_[i].line->replace(1, QPointF(markers_[i].x, top));
  }
}

QList<QPointF> FitnessChart::marker_tops() const {
  QList<QPointF> tops;
  for (const Marker& m : markers_) tops.push_back(chart()->mapToPosition(m.line->at(1), m.line));
  return tops;
}

int FitnessChart::point_count() const {
  int n = 0;
  for (const Phase& p : phases_) n += static_cast<int>(p.best->count()) - p.joined;
  return n;
}

QPointF FitnessChart::best_point(int index) const {
  for (const Phase& p : phases_) {
    const int n = static_cast<int>(p.best->count()) - p.joined;
    if (index < n) return p.best->at(index + p.joined);
    index -= n;
  }
  return {};
}

}  // namespace walklab::widgets
