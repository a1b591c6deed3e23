#include "widgets/roughness_panel.hpp"

#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QTabWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>

#include "widgets/chart_style.hpp"
#include "widgets/form_fields.hpp"

namespace walklab::widgets {
namespace {
// One colour per curve, in the order the sweeps were made (ColorBrewer's Dark2, then Set1).
constexpr std::array<QRgb, 8> kCurveColours{0x1b9e77, 0xd95f02, 0x7570b3, 0xe7298a,
                                            0x66a61e, 0xe6ab02, 0xa6761d, 0x377eb8};
}  // namespace

std::vector<double> SweepSettings::values() const {
  std::vector<double> v;
  const int n = std::max(1, points);
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? max_roughness : max_roughness * i / (n - 1));
  return v;
}

RoughnessPanel::RoughnessPanel(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row_ = row;
  row->setContentsMargins(4, 4, 4, 4);
  auto* left = new QVBoxLayout;
  auto* form = new QGridLayout;
  form->setHorizontalSpacing(6);
  form->setVerticalSpacing(4);
  max_roughness_ = new QDoubleSpinBox(this);
  max_roughness_->setRange(0.0, 5.0);
  max_roughness_->setSingleStep(0.1);
  max_roughness_->setToolTip(
      tr("The roughest terrain, as on the playback bar: 1 is the paper's terrain (2D), the "
         "tournament's r = 0.01 (3D)"));
  points_ = new QSpinBox(this);
  points_->setRange(1, 21);
  points_->setToolTip(tr("Roughness values from 0 to the roughest, evenly spaced"));
  trials_ = new QSpinBox(this);
  trials_->setRange(1, 10000);
  trials_->setToolTip(
      tr("Terrains at each roughness: the same terrains, flatter or steeper, at every point"));
  seed_ = new SeedField(this);
  threads_ = threads_field(this);
  trial_seconds_ = trial_seconds_field(this, tr("Each trial"));
  const auto add = [&](int r, int c, const QString& label, QWidget* field) {
    add_field(*form, r, c, label, field);
  };
  add(0, 0, tr("Roughest"), max_roughness_);
  add(0, 1, tr("Points"), points_);
  add(1, 0, tr("Terrains"), trials_);
  add(1, 1, tr("Seed"), seed_);
  add(2, 0, tr("Threads"), threads_);
  add(2, 1, tr("Trial length"), trial_seconds_);
  left->addLayout(form);
  auto* buttons = new QHBoxLayout;
  sweep_ = new QPushButton(tr("Sweep"), this);
  sweep_->setToolTip(
      tr("Evaluate the current controller (with its edits) at every roughness under the "
         "window's trial rules; a new curve"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setEnabled(false);
  clear_ = new QPushButton(tr("Clear"), this);  // short: the buttons set the form's least width
  clear_->setToolTip(tr("Remove every curve"));
  clear_->setEnabled(false);
  buttons->addWidget(sweep_);
  buttons->addWidget(cancel_);
  buttons->addWidget(clear_);
  save_ = new QPushButton(tr("Save CSV…"), this);
  save_->setEnabled(false);
  save_->setToolTip(
      tr("The curves' points with every measure, as walklab plot roughness --csv writes them"));
  buttons->addWidget(save_);
  left->addLayout(buttons);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  left->addWidget(progress_);
  status_ = new QLabel(hint_text(), this);
  status_->setWordWrap(true);
  status_->setMinimumHeight(3 * status_->fontMetrics().lineSpacing());  // a wrapped line or three
  left->addWidget(status_);
  left->addStretch(1);
  row->addLayout(left, 0);

  falls_view_ = new QChartView(this);
  const ChartAxes falls = // A short axis title: the bottom dock is low and a rotated "falls [%]" was cut to "falls …".
  set_up_chart(*falls_view_, tr("Falls [%]"), tr("roughness"), tr("%"));
  falls_x_ = falls.x;
  falls_y_ = falls.y;
  cmt_view_ = new QChartView(this);
  // A title a chart of 280 px holds whole ("Cost of transport of the trials that w…").
  const ChartAxes cmt = set_up_chart(*cmt_view_, tr("Cmt of the trials that walked"),
                                     tr("roughness"), tr("Cmt"));
  cmt_x_ = cmt.x;
  cmt_y_ = cmt.y;
  for (QValueAxis* x : {falls_x_, cmt_x_}) x->setLabelFormat(QStringLiteral("%.2g"));
  falls_y_->setLabelFormat(QStringLiteral("%d"));
  falls_y_->setTickType(QValueAxis::TicksDynamic);  // 0, 50, 100 on the axis's -3 to 103
  falls_y_->setTickAnchor(0.0);
  falls_y_->setTickInterval(50.0);
  cmt_y_->setLabelFormat(QStringLiteral("%.2f"));
  row->addWidget(falls_view_, 1);
  row->addWidget(cmt_view_, 1);
  chart_tabs_ = new QTabWidget(this);
  chart_tabs_->setDocumentMode(true);
  chart_tabs_->hide();
  row->addWidget(chart_tabs_, 1);
  // 250 px a chart rather than chart_style's 280: side by side they fit a 1600 px window's
  // 912 px page.
  chart_minimum_ = QSize(250, falls_view_->minimumHeight());
  for (QChartView* view : {falls_view_, cmt_view_}) {
    view->setToolTip(view->chart()->title());
    // The page asks for the height its form and a chart's least height need, not for a chart
    // view's hint, which grows with the height it was last given (the page kept what it had
    // borrowed once, and borrowed it again at every resize).
    view->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
  }
  chart_tabs_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
  connect(chart_tabs_, &QTabWidget::currentChanged, this, [this](int tab) {
    if (charts_tabbed_ && tab >= 0) chart_tab_ = tab;
  });
  measure();

  set_settings(SweepSettings{});
  rescale();
  connect(sweep_, &QPushButton::clicked, this, [this] { emit sweep_requested(settings()); });
  connect(cancel_, &QPushButton::clicked, this, &RoughnessPanel::cancel_requested);
  connect(clear_, &QPushButton::clicked, this, &RoughnessPanel::clear_curves);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save the sweeps"), QDir::home().filePath(QStringLiteral("walklab-roughness.csv")),
        tr("CSV (*.csv)"));  // in the home folder, as the telemetry and figures are (not the working folder)
    QString error;
    if (!path.isEmpty() && !save_csv(path, &error))
      QMessageBox::warning(this, tr("Save the sweeps"), error);
  });
}

void RoughnessPanel::set_charts_tabbed(bool tabbed) {
  charts_tabbed_ = tabbed;
  // One chart at a time has the place: a little narrower, but taller, so that the page borrows
  // the height its axes need from the scene (at 190 px a curve's legend turned every tick label
  // into "..."); the tab names the chart, its tooltip has the title.
  for (QChartView* view : {falls_view_, cmt_view_}) {
    view->setMinimumSize(tabbed ? QSize(chart_minimum_.width() * 7 / 10, kTabbedChartHeight) : chart_minimum_);
    view->chart()->setTitle(tabbed ? QString() : view->toolTip());
  }
  if (tabbed != (chart_tabs_->count() > 0)) move_charts(tabbed);
  if (falls_x_) rescale();  // the ticks a chart has room for (not while the constructor builds it)
  if (tabbed) {  // the tab widget's least height is its chart's and its bar's (its hint is ignored)
    chart_tabs_->setMinimumHeight(0);
    chart_tabs_->setMinimumHeight(chart_tabs_->minimumSizeHint().height());
  }
  row_->invalidate();
}

void RoughnessPanel::move_charts(bool tabbed) {
  const QSignalBlocker keep(chart_tabs_);  // filling or emptying the tabs is not the user choosing one
  if (tabbed) {
    row_->removeWidget(falls_view_);
    row_->removeWidget(cmt_view_);
    chart_tabs_->addTab(falls_view_, tr("Falls"));
    chart_tabs_->addTab(cmt_view_, tr("Cost of transport"));
    chart_tabs_->setTabToolTip(0, falls_view_->toolTip());
    chart_tabs_->setTabToolTip(1, cmt_view_->toolTip());
    chart_tabs_->setCurrentIndex(chart_tab_);  // the one chosen before they went side by side
    chart_tabs_->show();
  } else {
    while (chart_tabs_->count() > 0) chart_tabs_->removeTab(0);
    chart_tabs_->hide();
    row_->insertWidget(row_->indexOf(chart_tabs_), falls_view_, 1);
    row_->insertWidget(row_->indexOf(chart_tabs_), cmt_view_, 1);
    for (QChartView* view : {falls_view_, cmt_view_}) {
      view->setParent(this);
      view->show();
    }
  }
}

void RoughnessPanel::measure() {
  remeasure_pending_ = false;
  const bool was_tabbed = charts_tabbed_;
  set_charts_tabbed(false);
  row_->invalidate();  // the children's new hints, before the panel is shown
  side_by_side_width_ = row_->minimumSize().width();
  set_charts_tabbed(true);
  row_->invalidate();
  tabbed_minimum_ = row_->minimumSize();
  // Laid out once, the width it has decides (a hidden page keeps its width); before, its first
  // resize does.
  set_charts_tabbed(testAttribute(Qt::WA_Resized) ? width() < side_by_side_width_ : was_tabbed);
  updateGeometry();
}

QSize RoughnessPanel::sizeHint() const {
  return QWidget::sizeHint().expandedTo(QSize(0, row_->totalMinimumSize().height()));
}

QSize RoughnessPanel::minimumSizeHint() const {
  return tabbed_minimum_;
}

void RoughnessPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  // Decided on the width given, which the tabs do not change: no flicker between the two.
  if (const bool tabbed = width() < side_by_side_width_; tabbed != charts_tabbed_) {
    set_charts_tabbed(tabbed);
    emit charts_tabbed_changed(tabbed);
  }
}

void RoughnessPanel::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  // A new font or style reaches the children in no set order: measure once they all have it.
  if ((event->type() == QEvent::FontChange || event->type() == QEvent::StyleChange) && !remeasure_pending_) {
    remeasure_pending_ = true;
    QTimer::singleShot(0, this, [this] {
      const bool was = charts_tabbed_;
      measure();
      if (charts_tabbed_ != was) emit charts_tabbed_changed(charts_tabbed_);
    });
  }
}

QString RoughnessPanel::hint_text() const {
  return tr("Sweep the current controller over rougher and rougher terrain; each sweep adds a "
            "curve, to compare a controller with its edits.");
}

SweepSettings RoughnessPanel::settings() const {
  SweepSettings s;
  s.max_roughness = max_roughness_->value();
  s.points = points_->value();
  s.trials = trials_->value();
  s.seed = seed_->value();
  s.threads = threads_->value();
  s.trial_seconds = trial_seconds_->value();
  return s;
}

void RoughnessPanel::set_settings(const SweepSettings& s) {
  max_roughness_->setValue(s.max_roughness);
  points_->setValue(s.points);
  trials_->setValue(s.trials);
  seed_->setValue(s.seed);
  threads_->setValue(s.threads);
  trial_seconds_->setValue(s.trial_seconds);
}

void RoughnessPanel::set_three_d(bool three_d) {
  if (three_d == three_d_) return;
  three_d_ = three_d;
  // A curve's roughness is the terrain's own (2D: SPEC §2.1's scale; 3D: r), so curves of the
  // other walker would share an axis with other units: they go, the one being swept too (its
  // remaining points are dropped; the window cancels its sweep).
  const bool running = cancel_->isEnabled();  // its end, "sweep dropped", follows
  const bool had_curves = !curves_.empty();
  clear_curves();
  if (!running) {  // the last sweep's summary and full bar go with its curves
    progress_->setValue(0);
    status_->setText(!had_curves ? hint_text()
                     : three_d   ? tr("The 2D walker's curves went: sweep the 3D walker over terrain scale r.")
                                 : tr("The 3D walker's curves went: sweep the 2D walker over roughness."));
  }
  const QString title = three_d ? tr("terrain scale r") : tr("roughness");
  falls_x_->setTitleText(title);
  cmt_x_->setTitleText(title);
}

QString RoughnessPanel::status() const {
  return status_->text();
}

QString RoughnessPanel::curve_name(int curve) const {
  return curves_.at(curve).name;
}

QList<QPointF> RoughnessPanel::fall_points(int curve) const {
  return curves_.at(curve).falls->points();
}
QList<QPointF> RoughnessPanel::cmt_points(int curve) const {
  return curves_.at(curve).cmt->points();
}

void RoughnessPanel::on_started(const QString& label, int total, const QString& rules) {
  // Two sweeps of one name (the same file, before and after an edit): number the later ones.
  QString name = label;
  for (int n = 2;
       std::any_of(curves_.begin(), curves_.end(), [&](const Curve& c) { return c.name == name; });
       ++n)
    name = QStringLiteral("%1 (%2)").arg(label).arg(n);
  const QColor colour(kCurveColours[curves_.size() % kCurveColours.size()]);
  Curve c{name,
          {name.toStdString(), {}},
          new QLineSeries(falls_view_->chart()),
          new QLineSeries(cmt_view_->chart())};
  struct View {
    QLineSeries* series;
    QChart* chart;
    QValueAxis* x;
    QValueAxis* y;
  };
  for (const View& v : {View{c.falls, falls_view_->chart(), falls_x_, falls_y_},
                        View{c.cmt, cmt_view_->chart(), cmt_x_, cmt_y_}}) {
    v.series->setName(name);
    v.series->setPen(QPen(colour, 2));
    v.series->setPointsVisible(true);
    v.chart->addSeries(v.series);
    v.series->attachAxis(v.x);
    v.series->attachAxis(v.y);
  }
  curves_.push_back(c);
  sweeping_ = true;
  progress_->setRange(0, std::max(1, total));
  progress_->setValue(0);
  status_->setText(tr("Sweeping %1: %2 trials…").arg(name).arg(total) +
                   (rules.isEmpty() ? QString() : QStringLiteral(" ") + rules));
  set_running(true);
}

void RoughnessPanel::on_progress(int done, int total) {
  progress_->setRange(0, std::max(1, total));
  // Reports come from several evaluation threads and may arrive out of order: never go back.
  progress_->setValue(std::max(progress_->value(), done));
}

void RoughnessPanel::add_point(const analysis::RoughnessPoint& point) {
  if (!sweeping_) return;  // its curve was cleared (the walker changed)
  Curve& c = curves_.back();
  c.data.points.push_back(point);
  const trial::EvaluationSummary& s = point.summary;
  c.falls->append(point.roughness, s.fall_percent);
  // Where every trial fell there is no Cmt of walked trials: no point (the line joins its
  // neighbours; the falls chart shows why).
  if (s.cmt_trials > 0) c.cmt->append(point.roughness, s.cmt_mean);
  status_->setText(
      tr("%1 at roughness %2: %3 % falls, Cmt %4")
          .arg(c.name)
          .arg(point.roughness)
          .arg(s.fall_percent, 0, 'f', 1)
          .arg(s.cmt_trials > 0 ? QString::number(s.cmt_mean, 'f', 3)
                               : s.walked() > 0 ? tr("none (no trial got forward)") : tr("none (all fell)")));
  rescale();
}

void RoughnessPanel::on_finished(bool completed, const QString& message) {
  const bool dropped = !sweeping_;
  // A sweep stopped before its first point leaves no curve (nor a name the next one counts on).
  if (sweeping_ && curves_.back().data.points.empty()) remove_last_curve();
  sweeping_ = false;
  set_running(false);
  if (completed)
    progress_->setValue(progress_->maximum());
  else
    progress_->setValue(0);
  status_->setText(dropped ? tr("sweep dropped: the walker changed") : message);
}

void RoughnessPanel::on_error(const QString& message) {
  set_running(false);
  status_->setText(tr("Cannot sweep: %1").arg(message));
}

void RoughnessPanel::clear_curves() {
  while (!curves_.empty()) remove_last_curve();
  sweeping_ = false;
  clear_->setEnabled(false);
  save_->setEnabled(false);
  rescale();
}

void RoughnessPanel::remove_last_curve() {
  for (QLineSeries* s : {curves_.back().falls, curves_.back().cmt}) {
    s->chart()->removeSeries(s);
    delete s;
  }
  curves_.pop_back();
}

bool RoughnessPanel::save_csv(const QString& path, QString* error) const {
  std::vector<analysis::RoughnessCurve> curves;
  for (const Curve& c : curves_) curves.push_back(c.data);
  QSaveFile file(path);  // a crash or a full disk leaves the old file, not half a new one
  const std::string text = analysis::roughness_csv(curves);
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(text.data(), static_cast<qint64>(text.size())) < 0 || !file.commit()) {
    if (error) *error = tr("%1: cannot write: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

void RoughnessPanel::set_running(bool running) {
  sweep_->setEnabled(!running);
  cancel_->setEnabled(running);
  clear_->setEnabled(!running && !curves_.empty());
  save_->setEnabled(!running && !curves_.empty());
}

void RoughnessPanel::rescale() {
  double x_max = 0.0, cmt_max = 0.1;
  for (const Curve& c : curves_) {
    for (const QPointF& p : c.falls->points()) x_max = std::max(x_max, p.x());
    for (const QPointF& p : c.cmt->points()) cmt_max = std::max(cmt_max, p.y());
  }
  if (x_max <= 0.0) x_max = 1.0;  // no curve yet, or a sweep of flat ground only
  for (QValueAxis* x : {falls_x_, cmt_x_}) {
    set_nice_range(*x, x_max);
    // In tabs a chart has some 200 px: four intervals or more become half as many (the axis
    // still ends on a tick), or "0.25" and "0.75" read "0...." there.
    const long intervals = std::lround(x->max() / x->tickInterval());
    if (charts_tabbed_ && intervals >= 4 && intervals % 2 == 0) x->setTickInterval(2.0 * x->tickInterval());
    // The sweep's first and last points sit on the axis's ends, where the plot cut their
    // markers in half: a margin past them, the ticks still on the round values.
    const double margin = 0.03 * (x->max() - x->min());
    x->setRange(x->min() - margin, x->max() + margin);
  }
  falls_y_->setRange(-3.0, 103.0);  // a curve at 0 % or 100 % clear of the axis line
  set_nice_range(*cmt_y_, 1.05 * cmt_max);
}

}  // namespace walklab::widgets

