#pragma once
// The connection matrix (issue 6): networks × inputs, each cell a link W(n, i). Cell colour is
// the weight on a diverging colour map (blue negative, red positive, scaled per network); a
// pruned link is an empty cell; local and bias links carry a mark: they are not prunable.
// A click toggles a link, the wheel or a vertical drag changes its weight, a double click types
// a value, hovering tells the input, the network and the value. A view of a ControllerModel:
// every change goes through it (so it is undoable and reaches the simulation). GUI thread only.
#include <QElapsedTimer>
#include <QPoint>
#include <QTimer>
#include <QWidget>
#include <optional>

#include "control/controller.hpp"

class QLineEdit;
class QTextDocument;

namespace walklab::widgets {

class ControllerModel;

class ConnectionMatrix : public QWidget {
  Q_OBJECT

 public:
  explicit ConnectionMatrix(ControllerModel* model, QWidget* parent = nullptr);

  /// The cell of link (network, input) in widget coordinates (tests, tooltips).
  QRect cell_rect(int network, int input) const;
  /// Where the typed-weight editor sits: over the cell, wide enough for a whole number.
  QRect editor_rect(int network, int input) const;
  /// The link under a widget point, or false.
  bool cell_at(const QPoint& p, int* network, int* input) const;
  /// What hovering over a cell shows.
  QString tooltip_text(int network, int input) const;
  /// Opens the inline editor on a cell (what a double click does).
  void edit_cell(int network, int input);
  /// The inline editor while it is open (tests), else null.
  QLineEdit* editor() const { return editor_; }
  /// Which weights the cells show and edit: the walking weights W_walk (the default) or the
  /// initiation weights W_init the walker blends from over its first t_init seconds (eq. 3).
  /// The links, and pruning them, are the same for both.
  void show_initiation(bool initiation);
  bool showing_initiation() const { return initiation_; }
  /// The weight of link (network, input) the cells show.
  double shown_weight(int network, int input) const;
  /// The text its cell shows: the weight in as few characters as fit the cell ("-1233", or
  /// "-1.2k" in a narrow one); empty where the cell is too narrow for any.
  QString cell_text(int network, int input) const;
  /// The walker as it came in (opened, loaded, adopted, saved): links whose shown weight or
  /// whose being pruned differs from it are marked, so that hand edits show.
  void set_reference(const control::Controller& reference);
  bool is_edited(int network, int input) const;
  /// Whether link (network, input) is kept by one of this walker and the one it is compared
  /// with (ControllerModel::comparison) and pruned by the other: such cells are marked, and the
  /// tooltip gives the other's weight.
  bool differs_from_comparison(int network, int input) const;

  QSize sizeHint() const override;
  /// The compact layout's least size: where the panel is narrower than readable_size() (a
  /// 1024 px screen), the rows are named by their torque's symbol ("3 τk,st", the full name on
  /// hover), the cells narrow to colour alone (the weight on hover) and the key is shorter,
  /// so that every column shows rather than hiding behind a scroll bar.
  QSize minimumSizeHint() const override;
  /// The least size with the networks' names and a weight in every cell: what the window gives
  /// the side panel where the scene can spare it.
  QSize readable_size() const;
  /// Whether the matrix is laid out compact (narrower than readable_size()).
  bool compact() const { return layout().compact; }
  /// What a row's header reads: "3 stance knee", or "3 τk,st" when compact.
  QString row_label(int network) const;

 signals:
  /// The context menu's "Compare links with…": the window asks for the file.
  void compare_requested();

 protected:
  void paintEvent(QPaintEvent*) override;
  void contextMenuEvent(QContextMenuEvent*) override;  ///< Save image…
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void leaveEvent(QEvent*) override;
  bool event(QEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  bool initiation_ = false;
  std::optional<control::Controller> reference_;
  struct Layout {
    int left = 0, top = 0, cell_w = 30, cell_h = 26, legend_h = 34;
    bool compact = false;
  };
  Layout layout() const;
  static QRect cell_rect(const Layout& l, int network, int input);
  QString cell_text(int network, int input, const QRect& cell) const;
  /// [px] readable_size()'s width, without measuring the key.
  int readable_width() const;
  /// The cells' and headers' font, a little smaller than the widget's.
  QFont small_font() const;
  /// [px] the network names' column: kRowHeader or the longest name; or, compact, the longest
  /// short label.
  int row_header_width(bool compact) const;
  /// The key under the cells (rich text: its marks in their cells' colours), laid out for a
  /// width, and [px] the height it takes wrapped there.
  QString legend_text(bool compact) const;
  void lay_out_key(QTextDocument& key, bool compact, int width) const;
  int legend_height(bool compact, int width) const;
  /// [px] the key's room in the least height at a width: the taller of the two keys'.
  int key_room(int width) const;
  /// The network whose row header is under a point, or -1; the input whose column header is.
  int row_at(const QPoint& p) const;
  int column_at(const QPoint& p) const;
  /// Whether the panel the matrix sits in scrolls up and down (its wheel is then the page's
  /// until the matrix is clicked).
  bool in_scrolling_panel() const;
  /// A weight change of one wheel notch or ten pixels of drag: 2 % of the network's largest
  /// weight (at least 0.05), so every network turns at a rate that shows.
  double weight_step(int network) const;
  void commit_editor();
  void close_editor();

  ControllerModel* model_;
  int hover_network_ = -1, hover_input_ = -1;
  // A press becomes a click (toggle), a drag (weight) or the first half of a double click.
  int press_network_ = -1, press_input_ = -1;
  QPoint press_pos_;
  double press_weight_ = 0.0;
  bool dragging_ = false;
  QTimer click_timer_;
  int pending_network_ = -1, pending_input_ = -1;
  // Consecutive wheel notches on one cell are one undo step.
  QElapsedTimer wheel_clock_;
  QElapsedTimer page_wheel_clock_;  ///< the last wheel notch left to the panel
  int wheel_network_ = -1, wheel_input_ = -1;
  QLineEdit* editor_ = nullptr;
  int edit_network_ = -1, edit_input_ = -1;
  int shown_inputs_ = -1, shown_networks_ = -1;  ///< the controller shape laid out for
};

/// The diverging colour of a weight relative to `scale` (> 0): white at 0, blue below, red above.
QColor diverging_colour(double value, double scale);

}  // namespace walklab::widgets
