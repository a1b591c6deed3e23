#include "widgets/telemetry_plot.hpp"

#include <QHBoxLayout>
#include <QListWidget>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "biped2d/joints.hpp"

namespace walklab::widgets {

using namespace walklab::biped2d;

namespace {
enum ChannelId : int {
  kRightHip,
  kRightKnee,
  kRightAnkle,
  kLeftHip,
  kLeftKnee,
  kLeftAnkle,
  kBodyLean,
  kRightHipTorque,
  kRightKneeTorque,
  kRightAnkleTorque,
  kLeftHipTorque,
  kLeftKneeTorque,
  kLeftAnkleTorque,
  kRightHeel,
  kRightToe,
  kLeftHeel,
  kLeftToe,
  kStanceLeg,
  kTorqueCost,
  kHipSpeed,
  kHipHeight,
  kChannelCount
};

// Colours that tell right (blue family) from left (orange family).
QColor channel_colour(int c) {
  static const QColor palette[] = {
      QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
      QColor(188, 189, 34),  QColor(23, 190, 207)};
  return palette[c % 10];
}
}  // namespace

const std::vector<TelemetryPlot::Channel>& TelemetryPlot::channels() {
  static const std::vector<Channel> list = {{tr("right hip angle"), QStringLiteral("rad")},
                                            {tr("right knee angle"), QStringLiteral("rad")},
                                            {tr("right ankle angle"), QStringLiteral("rad")},
                                            {tr("left hip angle"), QStringLiteral("rad")},
                                            {tr("left knee angle"), QStringLiteral("rad")},
                                            {tr("left ankle angle"), QStringLiteral("rad")},
                                            {tr("upper-body lean"), QStringLiteral("rad")},
                                            {tr("right hip torque"), QStringLiteral("N m")},
                                            {tr("right knee torque"), QStringLiteral("N m")},
                                            {tr("right ankle torque"), QStringLiteral("N m")},
                                            {tr("left hip torque"), QStringLiteral("N m")},
                                            {tr("left knee torque"), QStringLiteral("N m")},
                                            {tr("left ankle torque"), QStringLiteral("N m")},
                                            {tr("right heel contact"), QStringLiteral("0/1")},
                                            {tr("right toe contact"), QStringLiteral("0/1")},
                                            {tr("left heel contact"), QStringLiteral("0/1")},
                                            {tr("left toe contact"), QStringLiteral("0/1")},
                                            {tr("stance leg (0 right)"), QStringLiteral("")},
                                            {tr("torque cost"), QStringLiteral("N m s")},
                                            {tr("hip speed"), QStringLiteral("m/s")},
                                            {tr("hip height"), QStringLiteral("m")}};
  return list;
}

double TelemetryPlot::channel_value(int c, const SimSample& s) {
  const Vec9& q = s.state.q;
  switch (c) {
    case kRightHip:
      return joint_angle(q, kHip, kRight);
    case kRightKnee:
      return joint_angle(q, kKnee, kRight);
    case kRightAnkle:
      return joint_angle(q, kAnkle, kRight);
    case kLeftHip:
      return joint_angle(q, kHip, kLeft);
    case kLeftKnee:
      return joint_angle(q, kKnee, kLeft);
    case kLeftAnkle:
      return joint_angle(q, kAnkle, kLeft);
    case kBodyLean:
      return body_lean(q);
    case kRightHipTorque:
      return s.applied.hip[kRight];
    case kRightKneeTorque:
      return s.applied.knee[kRight];
    case kRightAnkleTorque:
      return s.applied.ankle[kRight];
    case kLeftHipTorque:
      return s.applied.hip[kLeft];
    case kLeftKneeTorque:
      return s.applied.knee[kLeft];
    case kLeftAnkleTorque:
      return s.applied.ankle[kLeft];
    case kRightHeel:
      return s.state.contacts[kRightHeel].touching ? 1.0 : 0.0;
    case kRightToe:
      return s.state.contacts[kRightToe].touching ? 1.0 : 0.0;
    case kLeftHeel:
      return s.state.contacts[kLeftHeel].touching ? 1.0 : 0.0;
    case kLeftToe:
      return s.state.contacts[kLeftToe].touching ? 1.0 : 0.0;
    case kStanceLeg:
      return s.stance;
    case kTorqueCost:
      return s.torque_cost;
    case kHipSpeed:
      return s.state.qd[kHipX];
    case kHipHeight:
      return q[kHipY];
  }
  return 0.0;
}

TelemetryPlot::TelemetryPlot(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 4, 4, 4);
  list_ = new QListWidget(this);
  list_->setMaximumWidth(190);
  list_->setToolTip(tr("Tick what to plot"));
  chart_ = new QChart;
  chart_->setMargins(QMargins(2, 2, 2, 2));
  chart_->legend()->setAlignment(Qt::AlignRight);
  x_ = new QValueAxis(chart_);
  x_->setTitleText(tr("time [s]"));
  y_ = new QValueAxis(chart_);
  chart_->addAxis(x_, Qt::AlignBottom);
  chart_->addAxis(y_, Qt::AlignLeft);
  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  row->addWidget(list_);
  row->addWidget(view_, 1);

  const auto& all = channels();
  for (int c = 0; c < static_cast<int>(all.size()); ++c) {
    auto* item = new QListWidgetItem(all[c].unit.isEmpty()
                                         ? all[c].name
                                         : QStringLiteral("%1 [%2]").arg(all[c].name, all[c].unit),
                                     list_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
    auto* series = new QLineSeries(chart_);
    series->setName(item->text());
    series->setPen(QPen(channel_colour(c), 1.6));
    series_.push_back(series);
  }
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    const int c = list_->row(item);
    QLineSeries* s = series_[c];
    const bool shown = item->checkState() == Qt::Checked;
    const bool attached = chart_->series().contains(s);
    if (shown && !attached) {
      chart_->addSeries(s);
      s->attachAxis(x_);
      s->attachAxis(y_);
    } else if (!shown && attached) {
      chart_->removeSeries(s);
      s->setParent(chart_);
    }
    dirty_ = true;
    redraw();
  });
  // The stance leg's joint angles by default: what a person tuning a gait looks at first.
  for (int c : {kRightKnee, kLeftKnee, kRightHip, kLeftHip}) set_channel_shown(c, true);
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (dirty_ && isVisible()) redraw();
  });
  timer_.start();
}

void TelemetryPlot::append(const std::vector<SimSample>& samples) {
  if (samples.empty()) return;
  samples_.insert(samples_.end(), samples.begin(), samples.end());
  const double newest = samples_.back().state.time;
  while (!samples_.empty() && samples_.front().state.time < newest - window_) samples_.pop_front();
  dirty_ = true;
}

void TelemetryPlot::clear() {
  samples_.clear();
  dirty_ = true;
}

void TelemetryPlot::set_channel_shown(int channel, bool shown) {
  list_->item(channel)->setCheckState(shown ? Qt::Checked : Qt::Unchecked);
}

std::vector<int> TelemetryPlot::shown_channels() const {
  std::vector<int> out;
  for (int c = 0; c < list_->count(); ++c)
    if (list_->item(c)->checkState() == Qt::Checked) out.push_back(c);
  return out;
}

int TelemetryPlot::point_count(int channel) const {
  return static_cast<int>(series_[channel]->count());
}

void TelemetryPlot::redraw() {
  dirty_ = false;
  double lo = 1e300, hi = -1e300;
  const double t1 = samples_.empty() ? window_ : samples_.back().state.time;
  const double t0 = std::max(0.0, t1 - window_);
  for (int c : shown_channels()) {
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(samples_.size()));
    for (const SimSample& s : samples_) {
      const double v = channel_value(c, s);
      points.append({s.state.time, v});
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    series_[c]->replace(points);
  }
  if (lo > hi) lo = -1.0, hi = 1.0;
  const double pad = std::max(0.05 * (hi - lo), 1e-3);
  x_->setRange(t0, std::max(t0 + window_, t1));
  y_->setRange(lo - pad, hi + pad);
}

}  // namespace walklab::widgets
