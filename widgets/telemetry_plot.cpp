#include "widgets/telemetry_plot.hpp"

#include <QGraphicsLayout>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPainter>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "biped2d/joints.hpp"
#include "widgets/chart_style.hpp"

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
  kExternalForce,
  kChannelCount
};

}  // namespace

namespace {
QColor part_colour(TelemetryPlot::Part part) {
  using Part = TelemetryPlot::Part;
  // Hues of their own: the scene draws the stance leg blue and the swing leg orange, and the
  // connection matrix weights red and blue, so no joint here is either.
  switch (part) {
    case Part::kHip:
      return {148, 103, 189};
    case Part::kKnee:
      return {23, 170, 190};
    case Part::kAnkle:
      return {44, 160, 44};
    case Part::kAnkleRoll:  // the ankle's second angle (3D): its first's hue, lighter
      return QColor(44, 160, 44).lighter(150);
    case Part::kAdduction:
      return {199, 21, 133};
    case Part::kHeel:
      return {188, 189, 34};
    case Part::kToe:
    case Part::kFoot:
      return {140, 86, 75};
    case Part::kLean:
      return {80, 80, 80};
    case Part::kTorsoRoll:
      return QColor(80, 80, 80).lighter(150);
    case Part::kStance:
      return {0, 0, 0};
    case Part::kCost:
      return {214, 39, 40};
    case Part::kHipSpeed:
      return {227, 119, 194};
    case Part::kHipHeight:
      return {0, 100, 0};
    case Part::kHipSideways:
      return {128, 0, 0};
    case Part::kPush:  // the scene's push arrows' magenta
      return {200, 40, 170};
  }
  return {127, 127, 127};
}
}  // namespace

namespace {
// A short stroke in a channel's pen, before its name in the list: the list is the legend too,
// where the chart's has no room for every name.
QIcon pen_icon(QPen pen) {
  QPixmap pixmap(18, 10);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  pen.setWidthF(2.5);
  // The left leg's dashes short enough that a stroke this long shows some.
  if (pen.style() != Qt::SolidLine) pen.setDashPattern({2.0, 1.2});
  painter.setPen(pen);
  painter.drawLine(QPointF(1, 5), QPointF(17, 5));
  return QIcon(pixmap);
}
}  // namespace

QPen TelemetryPlot::channel_pen(const Channel& channel) {
  QPen pen(channel.torque ? part_colour(channel.part).darker(165) : part_colour(channel.part), 1.6);
  if (channel.side == Side::kLeft) pen.setStyle(Qt::DashLine);
  return pen;
}

const std::vector<TelemetryPlot::Channel>& TelemetryPlot::channels() {
  static const std::vector<Channel> list = {
      {tr("right hip angle"), QStringLiteral("rad"), Part::kHip, Side::kRight},
      {tr("right knee angle"), QStringLiteral("rad"), Part::kKnee, Side::kRight},
      {tr("right ankle angle"), QStringLiteral("rad"), Part::kAnkle, Side::kRight},
      {tr("left hip angle"), QStringLiteral("rad"), Part::kHip, Side::kLeft},
      {tr("left knee angle"), QStringLiteral("rad"), Part::kKnee, Side::kLeft},
      {tr("left ankle angle"), QStringLiteral("rad"), Part::kAnkle, Side::kLeft},
      {tr("upper-body lean"), QStringLiteral("rad"), Part::kLean},
      {tr("right hip torque"), QStringLiteral("N m"), Part::kHip, Side::kRight, true},
      {tr("right knee torque"), QStringLiteral("N m"), Part::kKnee, Side::kRight, true},
      {tr("right ankle torque"), QStringLiteral("N m"), Part::kAnkle, Side::kRight, true},
      {tr("left hip torque"), QStringLiteral("N m"), Part::kHip, Side::kLeft, true},
      {tr("left knee torque"), QStringLiteral("N m"), Part::kKnee, Side::kLeft, true},
      {tr("left ankle torque"), QStringLiteral("N m"), Part::kAnkle, Side::kLeft, true},
      {tr("right heel contact"), QStringLiteral("0/1"), Part::kHeel, Side::kRight},
      {tr("right toe contact"), QStringLiteral("0/1"), Part::kToe, Side::kRight},
      {tr("left heel contact"), QStringLiteral("0/1"), Part::kHeel, Side::kLeft},
      {tr("left toe contact"), QStringLiteral("0/1"), Part::kToe, Side::kLeft},
      {tr("stance leg (0 right)"), QStringLiteral(""), Part::kStance},
      {tr("torque cost"), QStringLiteral("N m s"), Part::kCost},
      {tr("hip speed"), QStringLiteral("m/s"), Part::kHipSpeed},
      {tr("hip height"), QStringLiteral("m"), Part::kHipHeight},
      {tr("push / drag force"), QStringLiteral("N"), Part::kPush}};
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
      return s.state.contacts[biped2d::kRightHeel].touching ? 1.0 : 0.0;
    case kRightToe:
      return s.state.contacts[biped2d::kRightToe].touching ? 1.0 : 0.0;
    case kLeftHeel:
      return s.state.contacts[biped2d::kLeftHeel].touching ? 1.0 : 0.0;
    case kLeftToe:
      return s.state.contacts[biped2d::kLeftToe].touching ? 1.0 : 0.0;
    case kStanceLeg:
      return s.stance;
    case kTorqueCost:
      return s.torque_cost;
    case kHipSpeed:
      return s.state.qd[kHipX];
    case kHipHeight:
      return q[kHipY];
    case kExternalForce:
      return s.external_force;
  }
  return 0.0;
}

namespace {
enum Channel3D : int {
  k3RightHip,
  k3RightKnee,
  k3RightAnkle,
  k3RightAnkleRoll,
  k3LeftHip,
  k3LeftKnee,
  k3LeftAnkle,
  k3LeftAnkleRoll,
  k3HipAdduction,
  k3TorsoPitch,
  k3TorsoRoll,
  k3RightHipTorque,
  k3RightKneeTorque,
  k3RightAnkleTorque,
  k3LeftHipTorque,
  k3LeftKneeTorque,
  k3LeftAnkleTorque,
  k3AdductionTorque,
  k3RightFoot,
  k3LeftFoot,
  k3StanceLeg,
  k3TorqueCost,
  k3HipSpeed,
  k3HipHeight,
  k3HipSideways,
  k3ExternalForce,
  k3ChannelCount
};
}  // namespace

const std::vector<TelemetryPlot::Channel>& TelemetryPlot::channels_3d() {
  static const std::vector<Channel> list = {
      {tr("right hip angle"), QStringLiteral("rad"), Part::kHip, Side::kRight},
      {tr("right knee angle"), QStringLiteral("rad"), Part::kKnee, Side::kRight},
      {tr("right ankle pitch"), QStringLiteral("rad"), Part::kAnkle, Side::kRight},
      {tr("right ankle roll"), QStringLiteral("rad"), Part::kAnkleRoll, Side::kRight},
      {tr("left hip angle"), QStringLiteral("rad"), Part::kHip, Side::kLeft},
      {tr("left knee angle"), QStringLiteral("rad"), Part::kKnee, Side::kLeft},
      {tr("left ankle pitch"), QStringLiteral("rad"), Part::kAnkle, Side::kLeft},
      {tr("left ankle roll"), QStringLiteral("rad"), Part::kAnkleRoll, Side::kLeft},
      {tr("hip adduction"), QStringLiteral("rad"), Part::kAdduction},
      {tr("torso pitch"), QStringLiteral("rad"), Part::kLean},
      {tr("torso roll"), QStringLiteral("rad"), Part::kTorsoRoll},
      {tr("right hip torque"), QStringLiteral("N m"), Part::kHip, Side::kRight, true},
      {tr("right knee torque"), QStringLiteral("N m"), Part::kKnee, Side::kRight, true},
      {tr("right ankle torque"), QStringLiteral("N m"), Part::kAnkle, Side::kRight, true},
      {tr("left hip torque"), QStringLiteral("N m"), Part::kHip, Side::kLeft, true},
      {tr("left knee torque"), QStringLiteral("N m"), Part::kKnee, Side::kLeft, true},
      {tr("left ankle torque"), QStringLiteral("N m"), Part::kAnkle, Side::kLeft, true},
      {tr("hip adduction torque"), QStringLiteral("N m"), Part::kAdduction, Side::kNone, true},
      {tr("right foot contact"), QStringLiteral("0/1"), Part::kFoot, Side::kRight},
      {tr("left foot contact"), QStringLiteral("0/1"), Part::kFoot, Side::kLeft},
      {tr("stance leg (0 right)"), QStringLiteral(""), Part::kStance},
      {tr("torque cost"), QStringLiteral("N m s"), Part::kCost},
      {tr("hip speed"), QStringLiteral("m/s"), Part::kHipSpeed},
      {tr("hip height"), QStringLiteral("m"), Part::kHipHeight},
      {tr("hip sideways (left +)"), QStringLiteral("m"), Part::kHipSideways},
      {tr("push / drag force"), QStringLiteral("N"), Part::kPush}};
  return list;
}

double TelemetryPlot::channel_value_3d(int c, const SimSample3D& s) {
  namespace b3 = biped3d;
  const b3::Sensors& q = s.sensors;
  const b3::MotorCommand& m = s.step.motor;
  switch (c) {
    case k3RightHip:
      return q.hip_angle(b3::kRight);
    case k3RightKnee:
      return q.knee_angle(b3::kRight);
    case k3RightAnkle:
      return q.ankle_angle(b3::kRight);
    case k3RightAnkleRoll:
      return q.ankle_roll(b3::kRight);
    case k3LeftHip:
      return q.hip_angle(b3::kLeft);
    case k3LeftKnee:
      return q.knee_angle(b3::kLeft);
    case k3LeftAnkle:
      return q.ankle_angle(b3::kLeft);
    case k3LeftAnkleRoll:
      return q.ankle_roll(b3::kLeft);
    case k3HipAdduction:
      return q.q[b3::kHipAdduction];
    case k3TorsoPitch:
      return q.q[b3::kTorsoPitch];
    case k3TorsoRoll:
      return q.q[b3::kTorsoRoll];
    case k3RightHipTorque:
      return m.hip[b3::kRight];
    case k3RightKneeTorque:
      return m.knee[b3::kRight];
    case k3RightAnkleTorque:
      return m.ankle[b3::kRight];
    case k3LeftHipTorque:
      return m.hip[b3::kLeft];
    case k3LeftKneeTorque:
      return m.knee[b3::kLeft];
    case k3LeftAnkleTorque:
      return m.ankle[b3::kLeft];
    case k3AdductionTorque:
      return m.hip_adduction;
    case k3RightFoot:
      return q.foot_touching(b3::kRight) ? 1.0 : 0.0;
    case k3LeftFoot:
      return q.foot_touching(b3::kLeft) ? 1.0 : 0.0;
    case k3StanceLeg:
      return s.stance;
    case k3TorqueCost:
      return s.torque_cost;
    case k3HipSpeed:
      return q.qd[b3::kHipX];
    case k3HipHeight:
      return q.q[b3::kHipZ];
    case k3HipSideways:
      return q.q[b3::kHipY];
    case k3ExternalForce:
      return s.external_force;
  }
  return 0.0;
}

TelemetryPlot::TelemetryPlot(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 4, 4, 4);
  list_ = new QListWidget(this);
  list_->setMaximumWidth(215);  // "right knee angle [rad]" whole after its stroke
  // A long name ("hip adduction torque [N m]") loses its middle, keeping its unit, and has its
  // whole name in its tooltip, rather than the list scrolling sideways under its last rows.
  list_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  list_->setTextElideMode(Qt::ElideMiddle);
  list_->setIconSize(QSize(18, 10));
  list_->setToolTip(tr("Tick what to plot"));
  chart_ = new QChart;
  chart_->setMargins(QMargins(2, 2, 2, 2));
  chart_->legend()->setAlignment(Qt::AlignRight);
  chart_->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);  // the left leg's dashes too
  x_ = new QValueAxis(chart_);
  x_->setTitleText(tr("time [s]"));
  y_ = new QValueAxis(chart_);
  y2_ = new QValueAxis(chart_);
  chart_->addAxis(x_, Qt::AlignBottom);
  // The time's labels follow the plot's width as the chart lays it out (after a resize or a
  // legend that comes or goes), not as it was when the curves were drawn.
  connect(chart_, &QChart::plotAreaChanged, this, &TelemetryPlot::fit_time_ticks);
  chart_->addAxis(y_, Qt::AlignLeft);
  chart_->addAxis(y2_, Qt::AlignRight);
  y2_->setVisible(false);
  y2_->setGridLineVisible(false);  // its ticks are not the left axis's: one grid
  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  row->addWidget(list_);
  row->addWidget(view_, 1);

  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    const int c = list_->row(item);
    if (c < 0 || c >= static_cast<int>(series_.size())) return;
    QLineSeries* s = series_[c];
    const bool shown = item->checkState() == Qt::Checked;
    const bool attached = chart_->series().contains(s);
    if (shown && !attached) {
      // The legend lists the series in the order they were added: the shown channels after
      // this one go and come back behind it, so that it reads in the list's order, not the
      // order of the ticks. (redraw moves each to its unit's axis.)
      std::vector<QLineSeries*> after;
      for (int later = c + 1; later < static_cast<int>(series_.size()); ++later)
        if (QLineSeries* other = series_[static_cast<std::size_t>(later)]; chart_->series().contains(other)) {
          chart_->removeSeries(other);
          other->setParent(chart_);
          after.push_back(other);
        }
      after.insert(after.begin(), s);
      for (QLineSeries* series : after) {
        chart_->addSeries(series);
        series->attachAxis(x_);
        series->attachAxis(y_);
      }
    } else if (!shown && attached) {
      chart_->removeSeries(s);
      s->setParent(chart_);
    }
    dirty_ = true;
    redraw();
  });
  build_channels();
  timer_.setInterval(100);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (dirty_ && isVisible()) redraw();
  });
  timer_.start();
}

void TelemetryPlot::build_channels() {
  // The list and one series per channel of the walker shown; the old ones go.
  for (QLineSeries* s : series_) {
    if (chart_->series().contains(s)) chart_->removeSeries(s);
    delete s;
  }
  series_.clear();
  {
    const QSignalBlocker quiet(list_);
    list_->clear();
  }
  const auto& all = three_d_ ? channels_3d() : channels();
  for (int c = 0; c < static_cast<int>(all.size()); ++c) {
    auto* item = new QListWidgetItem(list_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    {
      const QSignalBlocker quiet(list_);
      item->setCheckState(Qt::Unchecked);
    }
    item->setIcon(pen_icon(channel_pen(all[c])));
    auto* series = new QLineSeries(chart_);
    series->setPen(channel_pen(all[c]));
    series_.push_back(series);
    label_channel(c);
  }
  // The joint angles a person tuning a gait looks at first: knees and hips (3D: and the
  // adduction that keeps the walker from falling sideways).
  if (three_d_) {
    for (int c : {k3RightKnee, k3LeftKnee, k3RightHip, k3LeftHip, k3HipAdduction})
      set_channel_shown(c, true);
  } else {
    for (int c : {kRightKnee, kLeftKnee, kRightHip, kLeftHip}) set_channel_shown(c, true);
  }
}

TelemetryPlot::Channel TelemetryPlot::as_shown(const Channel& channel, bool budget_in_joules) {
  if (channel.part != Part::kCost || !budget_in_joules) return channel;
  Channel work = channel;
  work.name = tr("budget spent (work)");
  work.unit = QStringLiteral("J");
  return work;
}

void TelemetryPlot::label_channel(int c) {
  const Channel shown = as_shown((three_d_ ? channels_3d() : channels())[static_cast<std::size_t>(c)],
                                 budget_in_joules_ && !three_d_);
  const QString text =
      shown.unit.isEmpty() ? shown.name : QStringLiteral("%1 [%2]").arg(shown.name, shown.unit);
  {
    const QSignalBlocker quiet(list_);
    list_->item(c)->setText(text);
    list_->item(c)->setToolTip(text);
  }
  QString legend = legend_units_ ? text : shown.name;
  if (short_legend_) {  // the leg a name begins with, not a direction within it ("(left +)")
    static const QRegularExpression right(QStringLiteral("^right\\b")), left(QStringLiteral("^left\\b"));
    legend.replace(right, QStringLiteral("R"));
    legend.replace(left, QStringLiteral("L"));
  }
  series_[static_cast<std::size_t>(c)]->setName(legend);
}

void TelemetryPlot::fit_time_ticks() {
  // About one label for every 60 px of plot, four at most: under some 240 px the time's labels
  // ("10.0") read "…" at four intervals.
  set_nice_ticks(*x_, x_->max() - x_->min(), std::clamp(static_cast<int>(chart_->plotArea().width() / 60.0), 2, 4));
}

void TelemetryPlot::fit_legend() {
  // The legend stands beside the plot, a line a channel: where the shown channels' lines do not
  // fit the chart's height, it goes (the list's strokes say which line is which) rather than
  // showing some names and cutting the rest. So too where its widest name does not fit the
  // width Qt Charts gives a legend at the side, 0.4 of the chart's inside: it cut the names
  // short with dots ("R knee an...") in the 3D walker's chart at 1280×720.
  const int line = QFontMetrics(chart_->legend()->font()).height() + 6;
  const int lines = static_cast<int>(shown_channels().size());
  const QMargins margins = chart_->margins();
  qreal layout_left = 0.0, layout_right = 0.0;  // the chart layout's own, as it lays out (its background)
  if (chart_->layout()) chart_->layout()->getContentsMargins(&layout_left, nullptr, &layout_right, nullptr);
  const qreal inside = chart_->size().width() - layout_left - layout_right - margins.left() - margins.right();
  const qreal wanted = chart_->legend()->effectiveSizeHint(Qt::PreferredSize).width();
  const bool fits = lines * line <= view_->height() - 24 && wanted <= 0.4 * inside + 0.5;
  if (chart_->legend()->isVisible() != fits) {
    chart_->legend()->setVisible(fits);
    dirty_ = true;  // the right axis's title says where the names are
  }
}

void TelemetryPlot::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  const int chart_width = width() - list_->width();
  if (const bool short_legend = chart_width < kShortLegendWidth; short_legend != short_legend_) {
    short_legend_ = short_legend;
    for (int c = 0; c < list_->count(); ++c) label_channel(c);
  }
  fit_legend();  // after the names change: their width decides
}

void TelemetryPlot::set_budget_in_joules(bool joules) {
  if (joules == budget_in_joules_) return;
  budget_in_joules_ = joules;
  for (int c = 0; c < list_->count(); ++c) label_channel(c);
  dirty_ = true;
}

void TelemetryPlot::set_three_d(bool three_d) {
  if (three_d == three_d_) return;
  three_d_ = three_d;
  rows_.clear();
  build_channels();
  dirty_ = true;
}

void TelemetryPlot::append(const std::vector<SimSample>& samples) {
  if (samples.empty() || three_d_) return;
  const int n = static_cast<int>(channels().size());
  for (const SimSample& s : samples) {
    Row row{s.state.time, std::vector<double>(static_cast<std::size_t>(n))};
    for (int c = 0; c < n; ++c) row.values[static_cast<std::size_t>(c)] = channel_value(c, s);
    rows_.push_back(std::move(row));
  }
  keep_window();
}

void TelemetryPlot::append(const std::vector<SimSample3D>& samples) {
  if (samples.empty() || !three_d_) return;
  const int n = static_cast<int>(channels_3d().size());
  for (const SimSample3D& s : samples) {
    Row row{s.sensors.time, std::vector<double>(static_cast<std::size_t>(n))};
    for (int c = 0; c < n; ++c) row.values[static_cast<std::size_t>(c)] = channel_value_3d(c, s);
    rows_.push_back(std::move(row));
  }
  keep_window();
}

void TelemetryPlot::keep_window() {
  const double newest = rows_.back().time;
  while (!rows_.empty() && rows_.front().time < newest - window_) rows_.pop_front();
  dirty_ = true;
}

void TelemetryPlot::clear() {
  rows_.clear();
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

QString TelemetryPlot::legend_name(int channel) const { return series_[static_cast<std::size_t>(channel)]->name(); }
QStringList TelemetryPlot::legend_names() const {
  QStringList names;
  for (const QLegendMarker* marker : chart_->legend()->markers()) names << marker->label();
  return names;
}
bool TelemetryPlot::legend_shown() const { return chart_->legend()->isVisible(); }

int TelemetryPlot::point_count(int channel) const {
  return static_cast<int>(series_[channel]->count());
}

namespace {
double sample_time(const SimSample& s) {
  return s.state.time;
}
double sample_time(const SimSample3D& s) {
  return s.sensors.time;
}

template <class Sample, class Value>
void write_samples_csv(std::ostream& out, const std::vector<TelemetryPlot::Channel>& channels,
                       const std::vector<Sample>& samples, Value value, bool budget_in_joules) {
  out << "time [s]";
  for (const TelemetryPlot::Channel& channel : channels) {
    const TelemetryPlot::Channel c = TelemetryPlot::as_shown(channel, budget_in_joules);
    out << ',' << c.name.toStdString() << (c.unit.isEmpty() ? "" : " [" + c.unit.toStdString() + "]");
  }
  out << '\n';
  char number[32];
  for (const Sample& s : samples) {
    std::snprintf(number, sizeof number, "%.4f", sample_time(s));
    out << number;
    for (int c = 0; c < static_cast<int>(channels.size()); ++c) {
      // + 0.0 turns a negative zero (a push's force at rest) into "0", not "-0".
      std::snprintf(number, sizeof number, "%.9g", value(c, s) + 0.0);
      out << ',' << number;
    }
    out << '\n';
  }
}
}  // namespace

void TelemetryPlot::write_csv(std::ostream& out, const std::vector<SimSample>& samples, bool budget_in_joules) {
  write_samples_csv(out, channels(), samples, &TelemetryPlot::channel_value, budget_in_joules);
}

void TelemetryPlot::write_csv(std::ostream& out, const std::vector<SimSample3D>& samples, bool /*budget_in_joules*/) {
  write_samples_csv(out, channels_3d(), samples, &TelemetryPlot::channel_value_3d, false);
}

void TelemetryPlot::redraw() {
  dirty_ = false;
  const double t1 = rows_.empty() ? window_ : rows_.back().time;
  const double t0 = std::max(0.0, t1 - window_);
  // The units of the channels shown, in the list's order (the stance leg's 0/1 has none). The
  // first unit's channels (and those without one) are read on the left axis, the others on the
  // right: a torque of 200 N m on the axis of a 0.5 rad angle flattened the angle to a line.
  const auto& all = three_d_ ? channels_3d() : channels();
  const auto unit_of = [&](int c) {
    return as_shown(all[static_cast<std::size_t>(c)], budget_in_joules_ && !three_d_).unit;
  };
  QStringList units;
  for (int c : shown_channels())
    if (const QString unit = unit_of(c); !unit.isEmpty() && !units.contains(unit)) units << unit;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  QValueAxis* axes[2] = {y_, y2_};
  for (int c : shown_channels()) {
    const QString unit = unit_of(c);
    const int side = unit.isEmpty() || unit == units.value(0) ? 0 : 1;
    QLineSeries* series = series_[static_cast<std::size_t>(c)];
    if (!series->attachedAxes().contains(axes[side])) {
      series->detachAxis(axes[1 - side]);
      series->attachAxis(axes[side]);
    }
    QList<QPointF> points;
    points.reserve(static_cast<qsizetype>(rows_.size()));
    for (const Row& r : rows_) {
      const double v = r.values[static_cast<std::size_t>(c)];
      points.append({r.time, v});
      if (!std::isfinite(v)) continue;  // a blown-up state: drawn, not let into the range
      lo[side] = std::min(lo[side], v);
      hi[side] = std::max(hi[side], v);
    }
    series->replace(points);
  }
  // Round ticks: the time axis scrolls under ticks on whole values, the value axes end on ticks.
  const double t_end = std::max(t0 + window_, t1);
  x_->setRange(t0, t_end);
  fit_time_ticks();
  for (int side = 0; side < 2; ++side) {
    if (lo[side] > hi[side]) lo[side] = -1.0, hi[side] = 1.0;
    const double pad = std::max(0.02 * (hi[side] - lo[side]), 1e-3);
    set_nice_range(*axes[side], lo[side] - pad, hi[side] + pad);
  }
  y2_->setVisible(units.size() > 1);
  // The names first (with their units where there are two), then whether they fit.
  if (const bool with_units = units.size() > 1; with_units != legend_units_) {
    legend_units_ = with_units;
    for (int c = 0; c < list_->count(); ++c) label_channel(c);
  }
  fit_legend();
  // Each axis names its unit; a third unit shares the right axis, and the names say theirs.
  y_->setTitleText(units.isEmpty() ? QString() : QStringLiteral("[%1]").arg(units.front()));
  y2_->setTitleText(units.size() == 2  ? QStringLiteral("[%1]").arg(units[1])
                    : units.size() > 2 ? (chart_->legend()->isVisible() ? tr("mixed: see the legend")
                                                                        : tr("mixed: see the list"))
                                       : QString());
}

}  // namespace walklab::widgets
