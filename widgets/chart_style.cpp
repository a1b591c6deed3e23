#include "widgets/chart_style.hpp"

#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QValueAxis>

#include <cmath>

namespace walklab::widgets {

ChartAxes set_up_chart(QChartView& view, const QString& title, const QString& x_title, const QString& y_title) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setMargins(QMargins(4, 4, 4, 4));
  chart->legend()->setAlignment(Qt::AlignBottom);
  // A little smaller than the labels, so that four or five names fit under a narrow plot.
  QFont legend_font = chart->legend()->font();
  legend_font.setPointSizeF(legend_font.pointSizeF() * 0.85);
  chart->legend()->setFont(legend_font);
  // Each line's own pen in the legend, so that a dashed reference and the solid measurement of
  // one colour are told apart.
  chart->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
  ChartAxes axes{new QValueAxis(chart), new QValueAxis(chart)};
  axes.x->setTitleText(x_title);
  axes.x->setLabelFormat(QStringLiteral("%d"));
  axes.y->setTitleText(y_title);
  chart->addAxis(axes.x, Qt::AlignBottom);
  chart->addAxis(axes.y, Qt::AlignLeft);
  view.setChart(chart);
  view.setRenderHint(QPainter::Antialiasing);
  view.setMinimumSize(280, 180);
  return axes;
}

double nice_tick_interval(double span, int intervals) {
  if (!(span > 0.0) || !std::isfinite(span)) span = 1.0;
  const double rough_step = span / std::max(1, intervals);
  const double decade = std::pow(10.0, std::floor(std::log10(rough_step)));
  for (const double m : {1.0, 2.0, 2.5, 5.0})
    if (m * decade >= rough_step) return m * decade;
  return 10.0 * decade;
}

void set_nice_ticks(QValueAxis& axis, double span, int intervals) {
  axis.setTickType(QValueAxis::TicksDynamic);
  axis.setTickAnchor(0.0);
  axis.setTickInterval(nice_tick_interval(span, intervals));
}

void set_nice_range(QValueAxis& axis, double max) {
  if (!(max > 0.0)) max = 1.0;
  set_nice_range(axis, 0.0, max);
}

void set_nice_range(QValueAxis& axis, double min, double max) {
  if (!std::isfinite(min) || !std::isfinite(max)) return;  // Qt refuses such a range; keep the last
  if (!(max > min)) {  // one value (or none): a unit around it
    const double centre = min;
    min = centre - 0.5;
    max = centre + 0.5;
  }
  const double step = nice_tick_interval(max - min);
  const double bottom = step * std::floor(min / step + 1e-9);
  const double top = step * std::ceil(max / step - 1e-9);
  set_nice_ticks(axis, max - min);
  axis.setRange(bottom, top);
}

}  // namespace walklab::widgets
