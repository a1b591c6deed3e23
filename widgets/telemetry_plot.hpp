#pragma once
// Live plots of the recorded simulation (issue 6): joint angles, motor torques, contact states,
// torque cost and more, chosen from a list, over the last seconds of simulated time (Qt Charts).
// It is fed the samples the simulation thread recorded (SimSample for the 2D walker, SimSample3D
// for the 3D one, each with its own channels); it never steps anything. Redraws at most ten
// times a second. GUI thread only.
#include <QPen>
#include <QStringList>
#include <QTimer>
#include <QWidget>
#include <deque>
#include <ostream>
#include <vector>

#include "widgets/sim_sample.hpp"

class QListWidget;
class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace walklab::widgets {

class TelemetryPlot : public QWidget {
  Q_OBJECT

 public:
  /// What a channel measures, for its colour: a joint or a quantity of the whole walker.
  enum class Part {
    kHip,
    kKnee,
    kAnkle,
    kAnkleRoll,
    kAdduction,
    kLean,
    kTorsoRoll,
    kHeel,
    kToe,
    kFoot,
    kStance,
    kCost,
    kHipSpeed,
    kHipHeight,
    kHipSideways,
    kPush
  };
  enum class Side { kNone, kRight, kLeft };
  /// What can be plotted; the value of each channel in a sample is channel_value().
  struct Channel {
    QString name;
    QString unit;
    Part part;
    Side side = Side::kNone;
    bool torque = false;  ///< a motor's torque rather than its joint's angle
  };
  static const std::vector<Channel>& channels();
  /// How a channel is drawn: its joint or quantity by hue (hips purple, knees cyan, ankles
  /// green, ...; not the scene's blue and orange legs), a torque darker than its angle, the left
  /// leg dashed where the right is solid. It reads the channel's part, side and kind, never its
  /// name, which a translation changes.
  static QPen channel_pen(const Channel& channel);
  static double channel_value(int channel, const SimSample& sample);
  /// The 3D walker's channels and their values.
  static const std::vector<Channel>& channels_3d();
  static double channel_value_3d(int channel, const SimSample3D& sample);
  /// A channel as shown: the torque cost channel holds joules while the trial's budget counts
  /// work (trial::TrialConfig::budget_counts_work), and says so.
  static Channel as_shown(const Channel& channel, bool budget_in_joules);
  /// The samples as CSV for a spreadsheet or a script: a header (`time [s]`, then every channel
  /// as `name [unit]`), then a row a sample (the desktop's File → Export telemetry).
  static void write_csv(std::ostream& out, const std::vector<SimSample>& samples, bool budget_in_joules = false);
  /// The 3D trial keeps the paper's torque budget: `budget_in_joules` does not apply.
  static void write_csv(std::ostream& out, const std::vector<SimSample3D>& samples, bool budget_in_joules = false);

  explicit TelemetryPlot(QWidget* parent = nullptr);

  void append(const std::vector<SimSample>& samples);
  /// The 3D walker's samples (after set_three_d(true)).
  void append(const std::vector<SimSample3D>& samples);
  void clear();
  /// Switches between the 2D and the 3D walker's channels (the samples go, the default channels
  /// show).
  void set_three_d(bool three_d);
  bool three_d() const { return three_d_; }
  /// Shows or hides a channel (as ticking it in the list does).
  void set_channel_shown(int channel, bool shown);
  std::vector<int> shown_channels() const;
  /// Points of a shown channel's series after the last redraw (tests).
  int point_count(int channel) const;
  /// The channel's name in the chart's legend (with its unit only where the shown units mix).
  QString legend_name(int channel) const;
  /// The legend's names, top to bottom (tests).
  QStringList legend_names() const;
  /// Redraws now instead of at the next tick (tests).
  void redraw();
  /// The time (bottom) and value (left) axes (tests).
  const QValueAxis& time_axis() const { return *x_; }
  const QValueAxis& value_axis() const { return *y_; }
  /// The right axis: the channels of a second unit (a third shares it), hidden while one unit shows.
  const QValueAxis& second_value_axis() const { return *y2_; }
  /// The live trial's budget counts work [J] rather than torque [N m s]: the cost channel's
  /// name and unit follow (2D).
  void set_budget_in_joules(bool joules);
  bool budget_in_joules() const { return budget_in_joules_; }
  /// Simulated seconds shown [s].
  void set_window(double seconds) { window_ = seconds; }
  /// The list of channels, ticked where shown, each after a stroke of its line's pen (tests).
  const QListWidget& channel_list() const { return *list_; }
  /// Whether the chart's legend shows: only where every shown channel's name fits beside it.
  bool legend_shown() const;

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  QListWidget* list_;
  QChartView* view_;
  QChart* chart_;
  QValueAxis* x_;
  QValueAxis* y_;
  QValueAxis* y2_;
  /// A sample's time and every channel's value, computed once on arrival.
  struct Row {
    double time = 0.0;
    std::vector<double> values;
  };
  void build_channels();
  void keep_window();

  bool three_d_ = false;
  bool budget_in_joules_ = false;
  void label_channel(int channel);  ///< the list's and the legend's name of a channel
  void fit_time_ticks();  ///< the time axis's tick interval for the plot's width
  void fit_legend();
  /// The legend gives each channel's unit only while the shown channels have several (else the
  /// value axis names the one they share, and the names stay short enough to read whole).
  bool legend_units_ = true;
  /// Under kShortLegendWidth px of chart the legend writes right and left as R and L (the list
  /// keeps the words): at 1280 px a 3D walker's "right knee angle" was cut to "right knee a...".
  bool short_legend_ = false;
  static constexpr int kShortLegendWidth = 560;
  std::vector<QLineSeries*> series_;  // one per channel, attached while shown
  std::deque<Row> rows_;
  QTimer timer_;
  bool dirty_ = false;
  double window_ = 8.0;
};

}  // namespace walklab::widgets
