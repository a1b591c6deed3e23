#include "widgets/network_diagram.hpp"

#include <QContextMenuEvent>
#include <QHelpEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolTip>
#include <algorithm>
#include <cmath>
#include <vector>

#include "control/biped2d_inputs.hpp"
#include "widgets/connection_matrix.hpp"
#include "widgets/controller_model.hpp"
#include "widgets/link_labels.hpp"
#include "widgets/widget_image.hpp"

namespace walklab::widgets {

namespace inputs = control::biped2d_inputs;

NetworkDiagram::NetworkDiagram(ControllerModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
  setMinimumSize(300, 200);
  setMouseTracking(true);
  connect(model_, &ControllerModel::changed, this, qOverload<>(&QWidget::update));
  connect(model_, &ControllerModel::comparison_changed, this, qOverload<>(&QWidget::update));
  setToolTip(
      tr("Link width: |weight| × the input's range over the last stride (its contribution); "
         "red positive, blue negative; pruned links are not drawn. Point at an input or a "
         "network to see its links alone, listed strongest first. Right-click: one width scale "
         "for all networks or each its own, and Save image…"));
}

void NetworkDiagram::append(const std::vector<SimSample>& samples) {
  if (samples.empty()) return;
  for (const SimSample& s : samples) push(s.state.time, inputs::read_inputs(s.state, s.stance));
  recompute_spread();
  update();
}

void NetworkDiagram::append_inputs(double time,
                                   const std::array<double, control::kMaxInputs>& raw_inputs) {
  push(time, raw_inputs);
  recompute_spread();
  update();
}

void NetworkDiagram::push(double time, const std::array<double, control::kMaxInputs>& raw) {
  // A reading from before the newest one means a new trial: the old stride no longer counts.
  if (!readings_.empty() && time < readings_.back().time) readings_.clear();
  readings_.push_back({time, raw});
  while (readings_.front().time < time - stride_seconds_) readings_.pop_front();
}

void NetworkDiagram::clear() {
  readings_.clear();
  spread_.fill(0.0);
  update();
}

void NetworkDiagram::recompute_spread() {
  const control::Controller& c = model_->controller();
  std::array<double, control::kMaxInputs> lo, hi;
  lo.fill(1e300);
  hi.fill(-1e300);
  for (const Reading& r : readings_) {
    for (int i = 0; i < c.input_count; ++i) {
      const double x = c.normalisation.scale[i] * r.raw[i] + c.normalisation.shift[i];
      lo[i] = std::min(lo[i], x);
      hi[i] = std::max(hi[i], x);
    }
  }
  for (int i = 0; i < c.input_count; ++i) spread_[i] = readings_.size() >= 2 ? hi[i] - lo[i] : 0.0;
}

double NetworkDiagram::contribution(int n, int i) const {
  const control::Controller& c = model_->controller();
  if (!c.networks[n].mask[i]) return 0.0;
  // A constant input (the bias) contributes its value, not a spread.
  const double reach = i == c.bias_input() ? 1.0 : spread_[i];
  return std::abs(weight(n, i)) * reach;
}

double NetworkDiagram::weight(int n, int i) const {
  const control::Network& net = model_->controller().networks[n];
  return initiation_ ? net.init[i] : net.walk[i];
}

void NetworkDiagram::show_initiation(bool initiation) {
  initiation_ = initiation;
  update();
}

NetworkDiagram::Geometry NetworkDiagram::geometry() const {
  const control::Controller& c = model_->controller();
  const QFontMetrics fm(font());
  Geometry g;
  g.margin = 8;
  g.label_w = fm.horizontalAdvance(QStringLiteral("φk,st′ ")) + 8;
  g.top = fm.height() + 14;
  g.bottom = height() - fm.height() - 10.0;  // the scale's caption goes under the drawing
  g.in_step = (g.bottom - g.top) / std::max(1, c.input_count);
  g.net_step = (g.bottom - g.top) / std::max(1, c.network_count);
  // A label may span as many rows as there are columns: the fewest columns that fit the font.
  const double rows_needed = fm.height() / std::max(1e-9, g.in_step);
  g.label_columns = std::clamp(static_cast<int>(std::ceil(rows_needed - 1e-9)), 1, 3);
  g.label_scale = std::min(1.0, g.label_columns / rows_needed);
  g.x_in = g.margin + g.label_columns * g.label_w;
  g.x_sum = width() * 0.62;
  g.x_out = width() - g.margin - fm.horizontalAdvance(QStringLiteral("stance ankle")) - 16;
  return g;
}

QFont NetworkDiagram::input_label_font() const {
  QFont f = font();
  const double scale = geometry().label_scale;
  if (scale < 1.0 && f.pointSizeF() > 0) f.setPointSizeF(std::max(5.0, f.pointSizeF() * scale));
  if (scale < 1.0 && f.pixelSize() > 0) f.setPixelSize(std::max(6, static_cast<int>(f.pixelSize() * scale)));
  return f;
}

QRectF NetworkDiagram::input_label_rect(int input) const {
  // Column 0 is next to the dots; input i sits in column i mod columns, centred on its row.
  const Geometry g = geometry();
  const int column = input % g.label_columns;
  const double right = g.x_in - 6 - column * g.label_w;
  const double tall = g.label_columns * g.in_step;
  return {right - (g.label_w - 6), g.in_y(input) - tall / 2, g.label_w - 6, tall};
}

QPointF NetworkDiagram::input_point(int input) const {
  const Geometry g = geometry();
  return {g.x_in, g.in_y(input)};
}

QPointF NetworkDiagram::network_point(int network) const {
  const Geometry g = geometry();
  return {g.x_sum, g.net_y(network)};
}

bool NetworkDiagram::in_focus(int network, int input) const {
  if (focus_network_ >= 0) return network == focus_network_;
  if (focus_input_ >= 0) return input == focus_input_;
  return true;
}

QString NetworkDiagram::focus_summary() const {
  const control::Controller& c = model_->controller();
  if (focus_network_ < 0 && focus_input_ < 0) return {};
  struct Link {
    int n, i;
    double share;
  };
  std::vector<Link> links;
  for (int n = 0; n < c.network_count; ++n)
    for (int i = 0; i < c.input_count; ++i)
      if (c.networks[n].mask[i] && in_focus(n, i)) links.push_back({n, i, contribution(n, i)});
  std::stable_sort(links.begin(), links.end(),
                   [](const Link& a, const Link& b) { return a.share > b.share; });
  const QString count = links.size() == 1 ? tr("1 link") : tr("%1 links").arg(links.size());
  QString text =
      focus_network_ >= 0
          ? tr("<b>%1</b>: %2").arg(readable_name(c.network_names[focus_network_]), count)
          : tr("<b>%1</b> (%2): %3")
                .arg(input_symbol(c.input_names[focus_input_]).toHtmlEscaped(),
                     QString::fromStdString(c.input_names[focus_input_]), count);
  constexpr std::size_t kListed = 10;
  for (std::size_t k = 0; k < std::min(links.size(), kListed); ++k) {
    const Link& l = links[k];
    const QString other = focus_network_ >= 0 ? input_symbol(c.input_names[l.i]).toHtmlEscaped()
                                              : readable_name(c.network_names[l.n]);
    text += tr("<br>%1: W %2, %3 %4")
                .arg(other)
                .arg(weight(l.n, l.i), 0, 'g', 3)
                .arg(l.share, 0, 'f', output_decimals())
                .arg(output_unit());
  }
  if (links.size() > kListed) text += tr("<br>… and %1 more").arg(links.size() - kListed);
  return text;
}

void NetworkDiagram::mouseMoveEvent(QMouseEvent* e) {
  // An input's label and dot, or a network's summing node and output: whichever row is nearest.
  const control::Controller& c = model_->controller();
  const Geometry g = geometry();
  const QPointF at = e->position();
  int input = -1, network = -1;
  if (at.x() <= g.x_in + 12 && c.input_count > 0) {
    input = std::clamp(static_cast<int>((at.y() - g.top) / g.in_step), 0, c.input_count - 1);
    // Over a staggered label (2 or 3 rows tall), the input whose label it is.
    for (int k = 0; k < c.input_count; ++k)
      if (input_label_rect(k).contains(at)) input = k;
  }
  else if (at.x() >= g.x_sum - 16 && c.network_count > 0)
    network = std::clamp(static_cast<int>((at.y() - g.top) / g.net_step), 0, c.network_count - 1);
  if (at.y() < g.top || at.y() > g.bottom) input = network = -1;
  if (input == focus_input_ && network == focus_network_) return;
  focus_input_ = input;
  focus_network_ = network;
  update();
  if (input >= 0 || network >= 0)
    QToolTip::showText(e->globalPosition().toPoint(), focus_summary(), this);
  else
    QToolTip::hideText();
}

bool NetworkDiagram::event(QEvent* e) {
  // Qt's tooltip, when the mouse rests, would put the widget's general text over the summary.
  if (e->type() == QEvent::ToolTip && (focus_input_ >= 0 || focus_network_ >= 0)) {
    QToolTip::showText(static_cast<QHelpEvent*>(e)->globalPos(), focus_summary(), this);
    return true;
  }
  return QWidget::event(e);
}

void NetworkDiagram::leaveEvent(QEvent*) {
  focus_input_ = focus_network_ = -1;
  update();
}

void NetworkDiagram::paintEvent(QPaintEvent*) {
  const control::Controller& c = model_->controller();
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  if (c.input_count == 0 || c.network_count == 0) return;

  const QFontMetrics fm(font());
  const Geometry g = geometry();
  const double x_in = g.x_in, x_sum = g.x_sum, x_out = g.x_out, net_step = g.net_step;
  const auto in_y = [&](int i) { return g.in_y(i); };
  const auto net_y = [&](int n) { return g.net_y(n); };

  // Headings, as in Figure 3.
  p.setPen(palette().color(QPalette::Text));
  QFont bold = font();
  bold.setBold(true);
  p.setFont(bold);
  p.drawText(QRectF(0, 2, x_in + 10, fm.height() + 4), Qt::AlignCenter, tr("inputs"));
  p.drawText(QRectF(x_sum - 60, 2, 120, fm.height() + 4), Qt::AlignCenter, tr("networks Σ"));
  p.drawText(
      QRectF(x_out - 20, 2, width() - x_out + 20, fm.height() + 4), Qt::AlignCenter,
      tr("outputs"));  // a network's torque, to its motor (stance hip for inter leg: Cost by motor)
  p.setFont(font());

  const auto link_path = [&](int n, int i) {
    QPainterPath path(QPointF(x_in, in_y(i)));
    const double mid = 0.5 * (x_in + x_sum);
    path.cubicTo(QPointF(mid, in_y(i)), QPointF(mid, net_y(n)), QPointF(x_sum - 12, net_y(n)));
    return path;
  };
  // Links the walker compared with keeps and this one has pruned: thin, dashed, teal (as the
  // matrix marks them), under the links this walker has.
  if (const control::Controller* other = model_->comparison()) {
    for (int n = 0; n < c.network_count; ++n)
      for (int i = 0; i < c.input_count; ++i) {
        if (c.networks[n].mask[i] || !other->networks[n].mask[i]) continue;
        QColor teal(0, 140, 140);
        teal.setAlphaF(in_focus(n, i) ? 0.8 : 0.15);
        p.setPen(QPen(teal, 1.2, Qt::DashLine, Qt::RoundCap));
        p.drawPath(link_path(n, i));
      }
  }

  // Links: width by contribution, on one scale for all networks or on each network's own.
  constexpr double kMaxWidth = 9.0;
  for (int n = 0; n < c.network_count; ++n) {
    const double thickest = strongest(n);
    for (int i = 0; i < c.input_count; ++i) {
      if (!c.networks[n].mask[i]) continue;
      const double share = thickest > 0 ? contribution(n, i) / thickest : 0.0;
      const double w = weight(n, i);
      QColor colour = diverging_colour(w, std::abs(w) > 0 ? std::abs(w) : 1.0);
      colour.setAlphaF(in_focus(n, i) ? 0.35 + 0.65 * std::sqrt(share) : 0.06);
      p.setPen(QPen(colour, 0.6 + kMaxWidth * share, Qt::SolidLine, Qt::RoundCap));
      p.drawPath(link_path(n, i));
    }
  }

  // Input labels and dots; the 3D walker's 26 labels stagger into columns (input_label_rect).
  const QFont label_font = input_label_font();
  for (int i = 0; i < c.input_count; ++i) {
    const QRectF box = input_label_rect(i);
    if (box.right() < x_in - 7) {  // a leader from a column further out to the dot
      QColor leader = palette().color(QPalette::Mid);
      leader.setAlphaF(0.6);
      p.setPen(QPen(leader, 0.8, Qt::DotLine));
      p.drawLine(QPointF(box.right() + 2, in_y(i)), QPointF(x_in - 4, in_y(i)));
    }
    QFont f = label_font;
    f.setBold(i == focus_input_);
    p.setFont(f);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(box, Qt::AlignRight | Qt::AlignVCenter, input_symbol(c.input_names[i]));
    p.setBrush(palette().color(QPalette::Text));
    p.setPen(Qt::NoPen);
    p.drawEllipse(QPointF(x_in, in_y(i)), 2.5, 2.5);
  }
  p.setFont(font());
  // Summing nodes and actuators.
  for (int n = 0; n < c.network_count; ++n) {
    const QPointF centre(x_sum, net_y(n));
    p.setBrush(QColor(250, 250, 250));
    p.setPen(QPen(QColor(60, 60, 60), 1.5));
    p.drawEllipse(centre, 12, 12);
    p.drawText(QRectF(centre.x() - 12, centre.y() - 12, 24, 24), Qt::AlignCenter,
               QStringLiteral("Σ"));
    p.drawLine(QPointF(x_sum + 12, net_y(n)), QPointF(x_out - 6, net_y(n)));
    QPolygonF arrow({QPointF(x_out - 6, net_y(n)), QPointF(x_out - 13, net_y(n) - 4),
                     QPointF(x_out - 13, net_y(n) + 4)});
    p.setBrush(QColor(60, 60, 60));
    p.drawPolygon(arrow);
    p.setPen(palette().color(QPalette::Text));
    QFont f = font();
    f.setBold(n == focus_network_);
    p.setFont(f);
    p.drawText(QRectF(x_out, net_y(n) - net_step / 2, width() - x_out, net_step),
               Qt::AlignLeft | Qt::AlignVCenter, readable_name(c.network_names[n]));
  }
  p.setFont(font());
  p.setPen(palette().color(QPalette::Mid));
  p.drawText(QRectF(0, height() - fm.height() - 4, width(), fm.height()), Qt::AlignCenter, scale_text());
}

double NetworkDiagram::strongest(int network) const {
  const control::Controller& c = model_->controller();
  double most = 0.0;
  for (int n = 0; n < c.network_count; ++n)
    if (shared_scale_ || n == network)
      for (int i = 0; i < c.input_count; ++i)
        if (c.networks[n].mask[i]) most = std::max(most, contribution(n, i));
  return most;
}

void NetworkDiagram::set_shared_scale(bool shared) {
  shared_scale_ = shared;
  update();
}

QString NetworkDiagram::scale_text() const {
  QString weights = initiation_ ? tr("initiation weights W_init · ") : QString();
  if (model_->comparison()) weights += tr("dashed: kept by %1 only · ").arg(model_->comparison_name());
  if (readings_.size() < 2) return weights + tr("widths appear once the walker moves");
  if (!shared_scale_) return weights + tr("widths: each network's strongest link the thickest");
  return weights + tr("widths: one scale, the thickest %1 %2").arg(strongest(0), 0, 'f', output_decimals()).arg(output_unit());
}

// Networks put out torques, or (the 3D walker's) the joints' desired angles, which servos
// follow (paper §2.5): a link's contribution is then in radians.
QString NetworkDiagram::output_unit() const {
  return model_->controller().output == control::OutputMode::kAngle ? tr("rad") : tr("N m");
}

int NetworkDiagram::output_decimals() const {
  return model_->controller().output == control::OutputMode::kAngle ? 3 : 1;
}

void NetworkDiagram::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  QAction* shared = menu.addAction(tr("One width scale for all networks"));
  shared->setCheckable(true);
  shared->setChecked(shared_scale_);
  connect(shared, &QAction::toggled, this, &NetworkDiagram::set_shared_scale);
  menu.addSeparator();
  add_save_image_action(menu, *this, QStringLiteral("network-diagram.png"));
  menu.exec(event->globalPos());
}

}  // namespace walklab::widgets
