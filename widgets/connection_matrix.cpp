#include "widgets/connection_matrix.hpp"

#include <QAbstractScrollArea>
#include <QApplication>
#include <QContextMenuEvent>
#include <QMenu>
#include <QDoubleValidator>
#include <QFontMetrics>
#include <QHelpEvent>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QResizeEvent>
#include <QTextDocument>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "widgets/controller_model.hpp"
#include "widgets/link_labels.hpp"
#include "widgets/widget_image.hpp"

namespace walklab::widgets {
namespace {

constexpr int kRowHeader = 96;     // [px] network names, at least
constexpr int kColumnHeader = 52;  // [px] input symbols, written upwards
constexpr int kLegend = 34;        // [px] the key under the matrix: two lines
constexpr int kMinCellW = 28, kMinCellH = 20;  // 20: the 3D page fits 1280×720 tall
// The 3D walker's 26 inputs (SPEC §4) get narrower cells (colour only, the value on hover).
constexpr int kManyInputs = 16, kMinCellWMany = 20;
// Compact (a 1024 px screen's side panel, about 380 px inside): colour-only cells, narrower
// still, so that all 16 (or 26) columns show in it.
constexpr int kCompactCellW = 18, kCompactCellWMany = 12;
// The cells' corner marks, drawn in the key in the same colours; the key's text.
const QColor kEditedMark(255, 170, 0), kOneOnlyMark(0, 140, 140), kFixedMark(40, 40, 40);
const QColor kKeyText(95, 95, 95);  // read, not a rule: darker than the grid's faint lines

int min_cell_width(const control::Controller& c, bool compact) {
  if (compact) return c.input_count > kManyInputs ? kCompactCellWMany : kCompactCellW;
  return c.input_count > kManyInputs ? kMinCellWMany : kMinCellW;
}

QString row_name(const control::Controller& c, int n) {
  return QStringLiteral("%1 %2").arg(n + 1).arg(readable_name(c.network_names[n]));
}
// Compact: the network by what it sets, so that a row reads as an output, not an input: in 2D
// the torque, τ with its joint's subscript ("3 τk,st" for the stance knee, whose own angle φk,st
// heads a column); in 3D, whose networks set desired angles (SPEC §4), the angle starred, the
// desired value ("7 φad*").
QString short_row_name(const control::Controller& c, int n) {
  const int own = c.networks[n].local_angle;
  if (own < 0 || own >= c.input_count) return QString::number(n + 1);
  QString symbol = input_symbol(c.input_names[own]);
  if (c.model == "3d")
    symbol += QLatin1Char('*');
  else if (!symbol.isEmpty())
    symbol[0] = QChar(0x03C4);  // φ (θ, ψ) → τ
  return QStringLiteral("%1 %2").arg(n + 1).arg(symbol);
}
constexpr int kDragThreshold = 4;  // [px] a press that moves less is a click

// A weight in a cell's few characters: whole numbers from 100 (to 9999, which fits a cell),
// thousands as "12k" beyond, three decimals below 0.005 so that no small weight reads "-0.00".
QString compact(double v) {
  const double a = std::abs(v);
  if (a >= 9999.5) return QString::number(v / 1000.0, 'f', 0) + QLatin1Char('k');
  if (a >= 99.5) return QString::number(v, 'f', 0);
  if (a >= 9.95) return QString::number(v, 'f', 1);
  if (a >= 0.005) return QString::number(v, 'f', 2);
  if (a >= 0.0005) return QString::number(v, 'f', 3);
  return QStringLiteral("0");
}

// compact(v), or where that does not fit `width` the same without its leading zero ("-.01"),
// with fewer decimals, then in thousands ("-1.2k", "-1k"); "~0" for a live weight too small for
// any of them, so that it never looks like a pruned link's empty cell; nothing where no form
// fits (the cell's colour still shows the weight).
QString fitted(double v, const QFontMetrics& fm, int width) {
  const QString text = compact(v);
  if (fm.horizontalAdvance(text) <= width) return text;
  QStringList shorter;
  const double a = std::abs(v);
  // "0.45" as ".45", "-0.4" as "-.4".
  const auto without_leading_zero = [](QString s) {
    const int at = s.startsWith(QLatin1Char('-')) ? 1 : 0;
    if (s.mid(at, 2) == QStringLiteral("0.")) s.remove(at, 1);
    return s;
  };
  if (a < 1.0) shorter << without_leading_zero(text);
  if (a >= 0.005 && a < 99.5)
    for (int decimals : {1, 0})
      if (a >= 0.5 * std::pow(10.0, -decimals)) {
        const QString rounded = QString::number(v, 'f', decimals);
        shorter << rounded;
        if (decimals == 1) shorter << without_leading_zero(rounded);
      }
  if (a < 0.05) shorter << QStringLiteral("~0");
  if (a >= 999.5)
    for (int decimals : {1, 0}) shorter << QString::number(v / 1000.0, 'f', decimals) + QLatin1Char('k');
  for (const QString& s : shorter)
    if (fm.horizontalAdvance(s) <= width && s != text) return s;
  return {};
}

double network_scale(const control::Controller& c, int network, bool initiation) {
  const control::Network& net = c.networks[network];
  const control::Weights& w = initiation ? net.init : net.walk;
  double scale = 0.0;
  for (int i = 0; i < c.input_count; ++i)
    if (net.mask[i]) scale = std::max(scale, std::abs(w[i]));
  return scale > 0.0 ? scale : 1.0;
}

}  // namespace

QColor diverging_colour(double value, double scale) {
  // ColorBrewer RdBu end points around an off-white centre; sqrt so small weights still show.
  const double t = std::clamp(value / scale, -1.0, 1.0);
  const double m = std::sqrt(std::abs(t));
  const QColor centre(247, 247, 247), end = t < 0 ? QColor(33, 102, 172) : QColor(178, 24, 43);
  const auto mix = [&](int a, int b) { return static_cast<int>(std::lround(a + m * (b - a))); };
  return {mix(centre.red(), end.red()), mix(centre.green(), end.green()),
          mix(centre.blue(), end.blue())};
}

ConnectionMatrix::ConnectionMatrix(ControllerModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  // The key names the walker compared with: its lines, and so the least height, may change.
  connect(model_, &ControllerModel::comparison_changed, this, [this] {
    updateGeometry();
    update();
  });
  connect(model_, &ControllerModel::changed, this, [this] {
    // Another walker's controller (2D ↔ 3D) has another shape: the layout asks again.
    const control::Controller& c = model_->controller();
    if (c.input_count != shown_inputs_ || c.network_count != shown_networks_) {
      shown_inputs_ = c.input_count;
      shown_networks_ = c.network_count;
      updateGeometry();
    }
    update();
  });
  // The first click of a double click must not toggle: wait for the double-click interval.
  click_timer_.setSingleShot(true);
  click_timer_.setInterval(QApplication::doubleClickInterval());
  connect(&click_timer_, &QTimer::timeout, this, [this] {
    // A local or bias link is not prunable: the click says so where it was, rather than nothing.
    if (pending_network_ >= 0 && !model_->toggle_link(pending_network_, pending_input_))
      QToolTip::showText(mapToGlobal(cell_rect(pending_network_, pending_input_).center()),
                         tooltip_text(pending_network_, pending_input_), this);
    pending_network_ = pending_input_ = -1;
  });
}

ConnectionMatrix::Layout ConnectionMatrix::layout() const {
  const control::Controller& c = model_->controller();
  Layout l;
  l.compact = width() < readable_width();
  l.left = row_header_width(l.compact);
  l.top = kColumnHeader;
  const int inputs = std::max(1, c.input_count), networks = std::max(1, c.network_count);
  l.cell_w = std::max(min_cell_width(c, l.compact), (width() - l.left - 4) / inputs);
  l.legend_h = legend_height(l.compact, width());
  l.cell_h = std::clamp((height() - kColumnHeader - l.legend_h - 4) / networks, kMinCellH, 40);
  return l;
}

QSize ConnectionMatrix::sizeHint() const {
  const control::Controller& c = model_->controller();
  const int cell_w = c.input_count > kManyInputs ? 24 : 40;
  const int width = row_header_width(false) + cell_w * std::max(16, c.input_count) + 4;
  return {width, kColumnHeader + 32 * std::max(6, c.network_count) + legend_height(false, width) + 4};
}

int ConnectionMatrix::readable_width() const {
  const control::Controller& c = model_->controller();
  return row_header_width(false) + min_cell_width(c, false) * std::max(16, c.input_count) + 4;
}

QSize ConnectionMatrix::readable_size() const {
  const control::Controller& c = model_->controller();
  const int width = readable_width();
  return {width, kColumnHeader + kMinCellH * std::max(6, c.network_count) + legend_height(false, width) + 4};
}

QSize ConnectionMatrix::minimumSizeHint() const {
  const control::Controller& c = model_->controller();
  const int least = row_header_width(true) + min_cell_width(c, true) * std::max(16, c.input_count) + 4;
  return {least, kColumnHeader + kMinCellH * std::max(6, c.network_count) + key_room(std::max(least, width())) + 4};
}

int ConnectionMatrix::key_room(int width) const {
  // Room for the key as it wraps at the width the matrix has (resizeEvent asks again when that
  // changes its lines): narrow, it wraps to more lines than a 1280×720 side panel can spare at
  // the least width. Room for the taller of the two keys: the long key may wrap to a line more
  // than the compact one where the matrix turns readable, and a least height that grew with
  // the width would make a scroll bar come and go for ever (it takes the width that decides).
  return std::max(legend_height(true, width), legend_height(false, width));
}

QString ConnectionMatrix::row_label(int network) const {
  return layout().compact ? short_row_name(model_->controller(), network) : row_name(model_->controller(), network);
}

int ConnectionMatrix::row_header_width(bool compact) const {
  // Wide enough for the longest network name (drawn from x = 4 to left - 6), e.g. "7 hip
  // adduction" of the 3D walker.
  // The row under the mouse is drawn bold: measure bold, so that it is not clipped then.
  const control::Controller& c = model_->controller();
  QFont bold = font();
  bold.setBold(true);
  const QFontMetrics fm(bold);
  int widest = 0;
  for (int n = 0; n < c.network_count; ++n)
    widest = std::max(widest, fm.horizontalAdvance(compact ? short_row_name(c, n) : row_name(c, n)));
  return compact ? widest + 14 : std::max(kRowHeader, widest + 14);
}

QString ConnectionMatrix::legend_text(bool compact) const {
  // The marks and words in the colours the cells draw them in (the key's ◢ was grey beside
  // the cells' amber), the rest in the key's grey.
  const auto in = [](const QColor& colour, const QString& text) {
    return QStringLiteral("<span style=\"color:%1\">%2</span>").arg(colour.name(), text);
  };
  const QString red = in(diverging_colour(1.0, 1.0), compact ? tr("red +") : tr("red positive"));
  const QString blue = in(diverging_colour(-1.0, 1.0), compact ? tr("blue −") : tr("blue negative"));
  const QString fixed = in(kFixedMark, QStringLiteral("◤")), pruned = QStringLiteral("⬚");
  const QString edited = in(kEditedMark, QStringLiteral("◢")), one_only = in(kOneOnlyMark, QStringLiteral("◥"));
  const QString marks =
      compact ? tr("%1, %2, shaded by row · %3 local/bias · %4 pruned · %5 edited").arg(red, blue, fixed, pruned, edited)
              : tr("%1, %2, shaded by the row's largest weight · %3 local/bias link (kept) · %4 pruned · %5 edited")
                    .arg(red, blue, fixed, pruned, edited);
  const QString actions =
      model_->comparison() ? tr("%1 kept here or in %2, not both").arg(one_only, model_->comparison_name().toHtmlEscaped())
      : compact            ? tr("hover: weight · click: prune · wheel, drag: weight · double click: type")
                           : tr("click: prune/restore · wheel or drag: weight · double click: type");
  return in(kKeyText, marks + QStringLiteral("<br>") + actions);
}

void ConnectionMatrix::lay_out_key(QTextDocument& key, bool compact, int width) const {
  key.setDocumentMargin(0);
  key.setDefaultFont(small_font());
  key.setTextWidth(std::max(1, width - 8));
  key.setHtml(legend_text(compact));
}

int ConnectionMatrix::legend_height(bool compact, int width) const {
  // Two lines where they fit (kLegend), more where the panel wraps them.
  QTextDocument key;
  lay_out_key(key, compact, width);
  return std::max(kLegend, static_cast<int>(std::ceil(key.size().height())) + 4);
}

int ConnectionMatrix::column_at(const QPoint& p) const {
  const Layout l = layout();
  if (p.y() < 0 || p.y() >= l.top || p.x() < l.left) return -1;
  const int i = (p.x() - l.left) / l.cell_w;
  return i < model_->controller().input_count ? i : -1;
}

int ConnectionMatrix::row_at(const QPoint& p) const {
  const Layout l = layout();
  if (p.x() < 0 || p.x() >= l.left || p.y() < l.top) return -1;
  const int n = (p.y() - l.top) / l.cell_h;
  return n < model_->controller().network_count ? n : -1;
}

void ConnectionMatrix::set_reference(const control::Controller& reference) {
  reference_ = reference;
  update();
}

bool ConnectionMatrix::is_edited(int network, int input) const {
  if (!reference_) return false;
  const control::Network &was = reference_->networks[network], &is = model_->controller().networks[network];
  if (was.mask[input] != is.mask[input]) return true;
  return is.mask[input] && (initiation_ ? was.init[input] != is.init[input] : was.walk[input] != is.walk[input]);
}

bool ConnectionMatrix::differs_from_comparison(int network, int input) const {
  const control::Controller* other = model_->comparison();
  return other && other->networks[network].mask[input] != model_->controller().networks[network].mask[input];
}

void ConnectionMatrix::show_initiation(bool initiation) {
  if (initiation == initiation_) return;
  close_editor();
  initiation_ = initiation;
  update();
}

void ConnectionMatrix::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  menu.addAction(tr("Compare links with…"), this, &ConnectionMatrix::compare_requested);
  if (!model_->comparison_name().isEmpty())
    menu.addAction(tr("Stop comparing with %1").arg(model_->comparison_name()), model_,
                   &ControllerModel::clear_comparison);
  menu.addSeparator();
  add_save_image_action(menu, *this, QStringLiteral("connection-matrix.png"));
  menu.exec(event->globalPos());
}

QFont ConnectionMatrix::small_font() const {
  QFont small = font();
  small.setPointSizeF(std::max(6.5, font().pointSizeF() * 0.85));
  return small;
}

QString ConnectionMatrix::cell_text(int network, int input) const {
  return cell_text(network, input, cell_rect(network, input));
}

QString ConnectionMatrix::cell_text(int network, int input, const QRect& cell) const {
  const QRect r = cell.adjusted(1, 1, -1, -1);
  if (r.width() < 26) return {};
  return fitted(shown_weight(network, input), QFontMetrics(small_font()), r.width() - 2);
}

double ConnectionMatrix::shown_weight(int network, int input) const {
  const control::Network& n = model_->controller().networks[network];
  return initiation_ ? n.init[input] : n.walk[input];
}

QRect ConnectionMatrix::editor_rect(int network, int input) const {
  // Over the cell, wide enough for a weight typed in full ("-1234.56789"), inside the widget.
  const QRect cell = cell_rect(network, input);
  const int w = std::max(cell.width() + 24,
                         fontMetrics().horizontalAdvance(QStringLiteral("-0000.000000")) + 16);
  QRect r(0, cell.top() - 2, w, cell.height() + 4);
  r.moveCenter({cell.center().x(), r.center().y()});
  if (r.right() > width() - 1) r.moveRight(width() - 1);
  if (r.left() < 0) r.moveLeft(0);
  return r;
}

QRect ConnectionMatrix::cell_rect(int network, int input) const { return cell_rect(layout(), network, input); }

QRect ConnectionMatrix::cell_rect(const Layout& l, int network, int input) {
  return {l.left + input * l.cell_w, l.top + network * l.cell_h, l.cell_w, l.cell_h};
}

bool ConnectionMatrix::cell_at(const QPoint& p, int* network, int* input) const {
  const control::Controller& c = model_->controller();
  const Layout l = layout();
  if (p.x() < l.left || p.y() < l.top) return false;
  const int i = (p.x() - l.left) / l.cell_w, n = (p.y() - l.top) / l.cell_h;
  if (i >= c.input_count || n >= c.network_count) return false;
  *network = n;
  *input = i;
  return true;
}

QString ConnectionMatrix::tooltip_text(int n, int i) const {
  const control::Controller& c = model_->controller();
  const bool on = c.networks[n].mask[i];
  QString kind;
  if (i == c.networks[n].local_angle)
    kind = tr("local angle link: not prunable");
  else if (i == c.networks[n].local_rate)
    kind = tr("local rate link: not prunable");
  else if (i == c.bias_input())
    kind = tr("bias: not prunable");
  else
    kind = on ? tr("click to prune") : tr("pruned: click to restore");
  QString compared;
  if (const control::Controller* other = model_->comparison()) {
    const control::Network& there = other->networks[n];
    const QString name = model_->comparison_name().toHtmlEscaped();
    compared = there.mask[i] ? tr("<br>in %1: weight %2%3")
                                   .arg(name, QString::number(initiation_ ? there.init[i] : there.walk[i], 'g', 6),
                                        on ? QString() : tr(", <b>kept there, pruned here</b>"))
                             : tr("<br>in %1: pruned%2").arg(name, on ? tr(", <b>kept here</b>") : QString());
  }
  return tr("<b>%1</b> → network <b>%2</b><br>input %3<br>weight %4%5%6<br><i>%7</i>")
      .arg(input_symbol(c.input_names[i]).toHtmlEscaped(), readable_name(c.network_names[n]),
           QString::fromStdString(c.input_names[i]), QString::number(shown_weight(n, i), 'g', 6),
           on ? QString() : tr(" (not applied)"), compared, kind);
}

double ConnectionMatrix::weight_step(int network) const {
  // 2 % of the row's largest weight a notch, whatever its units: the 2D walker's torque weights
  // run to hundreds, the 3D walker's desired-angle weights to about one (a floor of 0.05 made
  // three notches there turn -0.07 into +0.08 and the walker fall).
  // (A floor of 1e-3 keeps a row of tiny weights turning.)
  return std::max(1e-3, 0.02 * network_scale(model_->controller(), network, initiation_));
}

void ConnectionMatrix::paintEvent(QPaintEvent*) {
  const control::Controller& c = model_->controller();
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing, false);
  p.fillRect(rect(), palette().base());
  const Layout l = layout();
  const QFont small = small_font();
  const QColor text = palette().color(QPalette::Text);
  const QColor faint = palette().color(QPalette::Mid);

  // Column headers: the paper's symbols; row headers: the networks.
  p.setFont(font());
  for (int i = 0; i < c.input_count; ++i) {
    // Written upwards so that 16 (or 26) symbols fit over narrow cells; in the cells' smaller
    // font over cells narrower than a line of the widget's.
    QFont f = l.cell_w < fontMetrics().height() ? small : font();
    f.setBold(i == hover_input_);
    p.setFont(f);
    p.setPen(text);
    p.save();
    p.translate(l.left + (i + 0.5) * l.cell_w, l.top - 4);
    p.rotate(-90);
    const int h = p.fontMetrics().height();
    p.drawText(QRect(0, -h / 2, l.top - 6, h), Qt::AlignLeft | Qt::AlignVCenter,
               input_symbol(c.input_names[i]));
    p.restore();
  }
  for (int n = 0; n < c.network_count; ++n) {
    const QRect r(4, l.top + n * l.cell_h, l.left - 10, l.cell_h);
    QFont f = font();
    f.setBold(n == hover_network_);
    p.setFont(f);
    p.setPen(text);
    p.drawText(r, Qt::AlignRight | Qt::AlignVCenter, l.compact ? short_row_name(c, n) : row_name(c, n));
  }

  // Cells. The corner marks shrink with a compact cell, so that three of them leave its colour.
  p.setFont(small);
  const int mark = std::clamp((l.cell_w - 2) / 2, 5, 8);
  for (int n = 0; n < c.network_count; ++n) {
    const double scale = network_scale(c, n, initiation_);
    for (int i = 0; i < c.input_count; ++i) {
      const QRect cell = cell_rect(l, n, i), r = cell.adjusted(1, 1, -1, -1);
      const bool on = c.networks[n].mask[i];
      const double w = shown_weight(n, i);
      if (on) {
        const QColor fill = diverging_colour(w, scale);
        p.fillRect(r, fill);
        p.setPen(fill.lightness() < 120 ? Qt::white : QColor(30, 30, 30));
        p.drawText(r, Qt::AlignCenter, cell_text(n, i, cell));
      } else {
        // Pruned: an empty cell, outlined in dots, with the weight a click restores in grey.
        p.fillRect(r, palette().base());
        p.setPen(QPen(faint, 1, Qt::DotLine));
        p.drawRect(r.adjusted(1, 1, -1, -1));
        if (w != 0.0) {
          p.setPen(faint);
          p.drawText(r, Qt::AlignCenter, cell_text(n, i, cell));
        }
      }
      if (reference_ && is_edited(n, i)) {
        // Changed by hand since the walker came in: an amber corner, bottom right.
        const QPoint b = r.bottomRight();
        const QPolygon edited({b, b - QPoint(mark - 1, 0), b - QPoint(0, mark - 1)});
        p.setPen(Qt::NoPen);
        p.setBrush(kEditedMark);
        p.drawPolygon(edited);
        p.setBrush(Qt::NoBrush);
      }
      if (differs_from_comparison(n, i)) {
        // Kept by only one of this walker and the one compared with: a teal corner, top right.
        const QPoint a = r.topRight();
        const QPolygon one_only({a, a - QPoint(mark + 1, 0), a + QPoint(0, mark + 1)});
        p.setPen(Qt::NoPen);
        p.setBrush(kOneOnlyMark);
        p.drawPolygon(one_only);
        p.setBrush(Qt::NoBrush);
      }
      if (!c.prunable(n, i)) {
        // Not prunable: a dark corner.
        const QPoint a = r.topLeft();
        const QPolygon corner({a, a + QPoint(mark, 0), a + QPoint(0, mark)});
        p.setPen(Qt::NoPen);
        p.setBrush(kFixedMark);
        p.drawPolygon(corner);
        p.setBrush(Qt::NoBrush);
      }
    }
  }
  // Grid and hover outline.
  p.setPen(QPen(faint, 1));
  p.drawRect(QRect(l.left, l.top, l.cell_w * c.input_count, l.cell_h * c.network_count));
  if (hover_network_ >= 0) {
    p.setPen(QPen(palette().color(QPalette::Highlight), 2));
    p.drawRect(cell_rect(l, hover_network_, hover_input_).adjusted(1, 1, -1, -1));
  }

  // Legend.
  const int y = l.top + l.cell_h * c.network_count + 4;
  QTextDocument key;
  lay_out_key(key, l.compact, width());
  p.save();
  p.translate(4, y + std::max(0.0, (l.legend_h - key.size().height()) / 2));
  key.drawContents(&p);
  p.restore();
}

void ConnectionMatrix::resizeEvent(QResizeEvent* e) {
  if (editor_) editor_->setGeometry(editor_rect(edit_network_, edit_input_));
  // The key's lines follow the width, and the least height follows them (minimumSizeHint).
  if (e->size().width() != e->oldSize().width() &&
      (e->oldSize().width() <= 0 || key_room(e->size().width()) != key_room(e->oldSize().width())))
    updateGeometry();
}

void ConnectionMatrix::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  int n, i;
  if (!cell_at(e->position().toPoint(), &n, &i)) return;
  press_network_ = n;
  press_input_ = i;
  press_pos_ = e->position().toPoint();
  press_weight_ = shown_weight(n, i);
  dragging_ = false;
}

void ConnectionMatrix::mouseMoveEvent(QMouseEvent* e) {
  const QPoint pos = e->position().toPoint();
  if (press_network_ >= 0 && (e->buttons() & Qt::LeftButton)) {
    // A vertical drag turns the weight: up increases, ten pixels a step, Shift a tenth of that.
    const int dy = press_pos_.y() - pos.y();
    if (!dragging_ && std::abs(dy) < kDragThreshold) return;
    const bool first = !dragging_;
    dragging_ = true;
    const QPoint tip = mapToGlobal(cell_rect(press_network_, press_input_).topRight());
    if (!model_->controller().networks[press_network_].mask[press_input_]) {
      // A pruned link's weight is not applied: turning it would change nothing to see.
      if (first) QToolTip::showText(tip, tr("pruned: click to restore it, then turn its weight"), this);
      return;
    }
    const double fine = (e->modifiers() & Qt::ShiftModifier) ? 0.1 : 1.0;
    const double value = press_weight_ + fine * weight_step(press_network_) * dy / 10.0;
    model_->set_weight(press_network_, press_input_, value, !first, initiation_);
    // The number as it turns: a compact cell shows only its colour, shaded by its row.
    QToolTip::showText(tip, tr("weight %1").arg(QString::number(shown_weight(press_network_, press_input_), 'g', 5)), this);
    return;
  }
  int n = -1, i = -1;
  if (!cell_at(pos, &n, &i)) n = i = -1;
  if (n != hover_network_ || i != hover_input_) {
    hover_network_ = n;
    hover_input_ = i;
    update();
  }
}

void ConnectionMatrix::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || press_network_ < 0) return;
  if (!dragging_) {
    pending_network_ = press_network_;
    pending_input_ = press_input_;
    click_timer_.start();
  }
  press_network_ = press_input_ = -1;
  dragging_ = false;
}

void ConnectionMatrix::mouseDoubleClickEvent(QMouseEvent* e) {
  click_timer_.stop();
  pending_network_ = pending_input_ = -1;
  int n, i;
  if (cell_at(e->position().toPoint(), &n, &i)) edit_cell(n, i);
}

bool ConnectionMatrix::in_scrolling_panel() const {
  for (const QWidget* p = parentWidget(); p; p = p->parentWidget())
    if (const auto* area = qobject_cast<const QAbstractScrollArea*>(p))
      return area->verticalScrollBar()->maximum() > 0;
  return false;
}

void ConnectionMatrix::wheelEvent(QWheelEvent* e) {
  int n, i;
  // Off the cells (the headers, the key) or sideways, the wheel scrolls the panel instead; so
  // too over a pruned link (its weight is not applied), and, where the panel scrolls, until the
  // matrix has been clicked: a wheel turned to scroll the page edited the weight under it.
  // A wheel turn that went to the page stays with it while it goes on (notches less than
  // 0.4 s apart), though the pointer passes over live cells.
  if (!cell_at(e->position().toPoint(), &n, &i) || !model_->controller().networks[n].mask[i] ||
      (!hasFocus() && in_scrolling_panel()) || (page_wheel_clock_.isValid() && page_wheel_clock_.elapsed() < 400)) {
    page_wheel_clock_.start();
    e->ignore();
    return;
  }
  const double notches = e->angleDelta().y() / 120.0;
  if (notches == 0.0) {
    e->ignore();
    return;
  }
  const double fine = (e->modifiers() & Qt::ShiftModifier) ? 0.1 : 1.0;
  const bool merge = wheel_network_ == n && wheel_input_ == i && wheel_clock_.isValid() &&
                     wheel_clock_.elapsed() < 1500;
  wheel_network_ = n;
  wheel_input_ = i;
  wheel_clock_.start();
  model_->set_weight(n, i, shown_weight(n, i) + notches * fine * weight_step(n), merge,
                     initiation_);
  e->accept();
}

void ConnectionMatrix::leaveEvent(QEvent*) {
  hover_network_ = hover_input_ = -1;
  update();
}

bool ConnectionMatrix::event(QEvent* e) {
  if (e->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(e);
    int n, i;
    if (cell_at(help->pos(), &n, &i)) {
      QToolTip::showText(help->globalPos(), tooltip_text(n, i), this, cell_rect(n, i));
    } else if (const int row = row_at(help->pos()); row >= 0) {
      // A compact row says only its torque's symbol: the name is here (on one line).
      const Layout l = layout();
      const QString name = readable_name(model_->controller().network_names[row]).replace(QLatin1Char(' '), QStringLiteral("&nbsp;"));
      QToolTip::showText(help->globalPos(), tr("network&nbsp;%1:&nbsp;<b>%2</b>").arg(row + 1).arg(name), this,
                         QRect(0, l.top + row * l.cell_h, l.left, l.cell_h));
    } else if (const int column = column_at(help->pos()); column >= 0) {
      // A column header is the paper's symbol: its input in words.
      const control::Controller& c = model_->controller();
      const Layout l = layout();
      QToolTip::showText(help->globalPos(),
                         tr("<b>%1</b>: input %2, %3").arg(input_symbol(c.input_names[column]).toHtmlEscaped()).arg(column + 1)
                             .arg(readable_name(c.input_names[column])),
                         this, QRect(l.left + column * l.cell_w, 0, l.cell_w, l.top));
    } else {
      QToolTip::hideText();
      e->ignore();
    }
    return true;
  }
  return QWidget::event(e);
}

void ConnectionMatrix::edit_cell(int network, int input) {
  close_editor();
  edit_network_ = network;
  edit_input_ = input;
  editor_ = new QLineEdit(this);
  editor_->setValidator(new QDoubleValidator(editor_));
  editor_->setAlignment(Qt::AlignCenter);
  editor_->setText(QString::number(shown_weight(network, input), 'g', 8));
  editor_->setGeometry(editor_rect(network, input));
  editor_->selectAll();
  editor_->installEventFilter(this);
  editor_->show();
  editor_->setFocus();
  connect(editor_, &QLineEdit::returnPressed, this, &ConnectionMatrix::commit_editor);
  connect(editor_, &QLineEdit::editingFinished, this, &ConnectionMatrix::close_editor,
          Qt::QueuedConnection);
}

bool ConnectionMatrix::eventFilter(QObject* watched, QEvent* e) {
  // Escape leaves the weight as it was.
  if (watched == editor_ && e->type() == QEvent::KeyPress &&
      static_cast<QKeyEvent*>(e)->key() == Qt::Key_Escape) {
    close_editor();
    return true;
  }
  return QWidget::eventFilter(watched, e);
}

void ConnectionMatrix::commit_editor() {
  if (!editor_) return;
  bool ok = false;
  const double value = QLocale().toDouble(editor_->text(), &ok);
  const double c_value = ok ? value : editor_->text().toDouble(&ok);
  if (ok && std::isfinite(c_value))
    model_->set_weight(edit_network_, edit_input_, c_value, false, initiation_);
  close_editor();
}

void ConnectionMatrix::close_editor() {
  if (!editor_) return;
  QLineEdit* e = editor_;
  editor_ = nullptr;
  e->hide();
  e->deleteLater();
  setFocus();
}

}  // namespace walklab::widgets
