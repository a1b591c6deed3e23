#pragma once
// The controller drawn like the paper's Figure 3: inputs on the left, one summing node per
// network, its actuator on the right. Each connected link is a line as thick as its contribution
// over the last stride, |W(n, i)| times the spread (max - min) of normalised input i over the
// recent history (for a constant input, the bias, its value), red for positive weights, blue for
// negative. A pruned link is not drawn, so a sparse network reads at a glance. The 2D walker
// feeds it every recorded step; the 3D walker, which records no history, one reading of its
// inputs per refreshed frame (about 60 a second at 1×), which gives the same spread to within
// the inputs' change in a frame. Widths share one scale over all networks (the strongest link
// anywhere is the thickest), so that networks compare; or, to read a weak network's own
// structure, each network's strongest link is the thickest (set_shared_scale(false), also in the
// context menu, with Save image…). GUI thread only.
#include <QWidget>
#include <array>
#include <deque>
#include <vector>

#include "control/controller.hpp"
#include "widgets/sim_sample.hpp"

namespace walklab::widgets {

class ControllerModel;

class NetworkDiagram : public QWidget {
  Q_OBJECT

 public:
  explicit NetworkDiagram(ControllerModel* model, QWidget* parent = nullptr);

  /// Recent samples of the live 2D trial (the last `stride_seconds` are kept).
  void append(const std::vector<SimSample>& samples);
  /// One reading of the raw (not normalised) inputs at simulated `time` [s], of any walker.
  void append_inputs(double time, const std::array<double, control::kMaxInputs>& raw_inputs);
  void clear();
  /// Contribution of link (network, input) as drawn: |W| × the input's spread [N m].
  double contribution(int network, int input) const;
  /// Spread of normalised input i over the kept samples (0 with fewer than two).
  double input_spread(int input) const { return spread_[input]; }

  /// Short: it takes the height the side panel has left (a stretch), and a page of the side
  /// panel whose sizeHint outgrows its viewport scrolls once a wrapped label (the comparison's)
  /// gives the page a height for its width.
  QSize sizeHint() const override { return {520, 300}; }

  /// Draws the initiation weights W_init rather than the walking ones (as the matrix shows them),
  /// and says so in its last line.
  void show_initiation(bool initiation);
  bool showing_initiation() const { return initiation_; }
  /// One width scale for all networks (the default), or each network its own.
  void set_shared_scale(bool shared);
  bool shared_scale() const { return shared_scale_; }
  /// What the widths mean now, as the diagram's last line says it.
  QString scale_text() const;

  /// The input or network under the mouse (-1 for none): its links are drawn, the rest faded, and
  /// focus_summary() lists them, strongest first (also the tooltip), so that one network's or
  /// one input's links can be read out of a full network's tangle.
  int focus_input() const { return focus_input_; }
  int focus_network() const { return focus_network_; }
  QString focus_summary() const;
  /// Where input i's dot and network n's summing node are drawn (tests, hover).
  QPointF input_point(int input) const;
  QPointF network_point(int network) const;
  /// Where input i's label is written and in what font. Rows too low for the widget's font
  /// (the 3D walker's 26 inputs in a short diagram) put their labels in up to three staggered
  /// columns, each label with a leader to its dot, so that a label may be as tall as two or
  /// three rows: at 1280 × 720 they stay near the widget's size instead of shrinking to 5 pt.
  QRectF input_label_rect(int input) const;
  QFont input_label_font() const;

 protected:
  void paintEvent(QPaintEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void leaveEvent(QEvent*) override;
  void contextMenuEvent(QContextMenuEvent*) override;
  bool event(QEvent*) override;  ///< the tooltip: the focus's links, else what the widths mean

 private:
  void recompute_spread();
  struct Geometry {
    double margin, label_w, top, bottom, x_in, x_sum, x_out, in_step, net_step;
    int label_columns;   ///< staggered columns of input labels, 1 to 3
    double label_scale;  ///< the labels' font size over the widget's (at most 1)
    double in_y(int i) const { return top + (i + 0.5) * in_step; }
    double net_y(int n) const { return top + (n + 0.5) * net_step; }
  };
  Geometry geometry() const;
  /// What the networks put out: "N m" (2D torques) or "rad" (the 3D walker's desired angles).
  QString output_unit() const;
  int output_decimals() const;
  /// Whether link (n, i) is drawn in full: no focus, or it touches the focus.
  bool in_focus(int network, int input) const;
  int focus_input_ = -1;
  int focus_network_ = -1;
  bool shared_scale_ = true;
  bool initiation_ = false;
  /// The weight of link (n, i) drawn: walking or initiation.
  double weight(int network, int input) const;
  /// The strongest contribution of network n's links, or of all networks' with a shared scale.
  double strongest(int network) const;

  ControllerModel* model_;
  struct Reading {
    double time;  ///< [s]
    std::array<double, control::kMaxInputs> raw;
  };
  void push(double time, const std::array<double, control::kMaxInputs>& raw);

  std::deque<Reading> readings_;
  std::array<double, control::kMaxInputs> spread_{};
  double stride_seconds_ = 1.2;  ///< [s] about one stride of the paper's gaits (two steps)
};

}  // namespace walklab::widgets
