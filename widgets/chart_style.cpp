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

void set_nice_range(QValueAxis& axis, double max) {
  if (!(max > 0.0)) max = 1.0;
  const double rough_step = max / 4.0;
  const double decade = std::pow(10.0, std::floor(std::log10(rough_step)));
  double step = 10.0 * decade;
  for (const double m : {1.0, 2.0, 2.5, 5.0})
    if (m * decade >= rough_step) {
      step = m * decade;
      break;
    }
  const double top = step * std::ceil(max / step - 1e-9);
  axis.setTickType(QValueAxis::TicksDynamic);
  axis.setTickAnchor(0.0);
  axis.setTickInterval(step);
  axis.setRange(0.0, top);
}

}  // namespace walklab::widgets
