#pragma once
// The look the desktop's line charts share (fitness, step to step): a titled chart with the
// legend below in a slightly smaller font, two value axes, antialiased. GUI thread only.
#include <QString>

class QChartView;
class QValueAxis;

namespace walklab::widgets {

struct ChartAxes {
  QValueAxis* x;
  QValueAxis* y;
};

/// Gives `view` a new chart titled `title` with a bottom axis `x_title` and a left one `y_title`.
ChartAxes set_up_chart(QChartView& view, const QString& title, const QString& x_title, const QString& y_title);

}  // namespace walklab::widgets
