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
  Phase p = add_phase(tr("best"), tr("mean"), kPhaseBest, kPhaseMean);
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
  markers_.push_back({line, generation, label, {}});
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
  // Markers span the plot, their labels (drawn centred over a line's top end) in the band over
  // the data: each on the highest of the band's lines where it clears the labels already on it,
  // so that close markers' labels do not overlap however many there are (every third shared a
  // line: a resumed run's third marker sat on its first); the top line's label a line under the
  // plot's top (it was cut off there); a label near the plot's side drawn inside it (padded
  // with spaces on the other side: Qt centres it; "pruning stopped" was cut at the right edge).
  // Before the chart is laid out, 6 % of the range a line.
  const QRectF plot = chart()->plotArea();
  const QFontMetricsF metrics(markers_.empty() ? QFont() : markers_.front().line->pointLabelsFont());
  const double line = metrics.height() + 2.0;
  const double step = plot.height() > 0.0 ? std::min(0.25, line / plot.height()) : 0.06;
  // The band over the data (rescale's 1.3 of its top), and in a short chart down over the
  // curves' top, at least three lines.
  const int lines = std::max({1, std::min(3, static_cast<int>(0.9 / step)), static_cast<int>(0.22 / step)});
  std::vector<double> right_ends(static_cast<std::size_t>(lines), -1e9);
  const double range = y_->max() - y_->min();
  for (Marker& m : markers_) {
    const double centre = plot.width() > 0.0 ? chart()->mapToPosition(QPointF(m.x, y_->min()), m.line).x() : 0.0;
    const double width = metrics.horizontalAdvance(m.label);
    const double left = std::clamp(centre - width / 2, plot.left(), std::max(plot.left(), plot.right() - width));
    int level = 0;
    while (level < lines && right_ends[static_cast<std::size_t>(level)] + 4.0 > left) ++level;
    if (level == lines)  // no line clear: the one whose last label ends first
      level = static_cast<int>(std::min_element(right_ends.begin(), right_ends.end()) - right_ends.begin());
    right_ends[static_cast<std::size_t>(level)] = left + width;
    const double top = y_->min() + (1.0 - step * (level + 1)) * range;
    m.line->replace(0, QPointF(m.x, y_->min()));
    m.line->replace(1, QPointF(m.x, top));
    // Qt draws the label centred over the point: spaces on one side move its text to `left`.
    const double shift = left - (centre - width / 2);
    const double space = std::max(1.0, metrics.horizontalAdvance(QLatin1Char(' ')));
    const int pad = static_cast<int>(std::ceil(2.0 * std::abs(shift) / space));
    const QString padding(pad, QLatin1Char(' '));
    m.line->setPointLabelsFormat(shift > 0 ? padding + m.label : shift < 0 ? m.label + padding : m.label);
    const double baseline_y = plot.height() > 0.0 ? chart()->mapToPosition(QPointF(m.x, top), m.line).y() : 0.0;
    m.label_rect = plot.height() > 0.0 ? QRectF(centre - width / 2 + std::copysign(pad * space / 2, shift),
                                                baseline_y - metrics.height(), width, metrics.height())
                                       : QRectF();
  }
}

QList<QRectF> FitnessChart::marker_label_rects() const {
  QList<QRectF> rects;
  for (const Marker& m : markers_) rects.push_back(m.label_rect);
  return rects;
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
