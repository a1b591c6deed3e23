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

/// The axis from 0 to `max` rounded up to a tick, with ticks every 1, 2, 2.5 or 5 × 10^k so that
/// there are about four of them (0, 0.2, 0.4, 0.6 rather than Qt's evenly split 0, 0.15, 0.3).
/// QValueAxis::applyNiceNumbers would also round the ends but may halve the ticks and double
/// the range.
void set_nice_range(QValueAxis& axis, double max);

/// The axis from `min` to `max`, both rounded outwards to a tick of the same kind (for values of
/// either sign, as the live telemetry's: -0.4, 0, 0.4, 0.8 rather than -0.39, 0.31, 0.66).
void set_nice_range(QValueAxis& axis, double min, double max);

/// Ticks every 1, 2, 2.5 or 5 × 10^k on multiples of it, about `intervals` (four) over `span`,
/// the range left as it is: a window that scrolls (the telemetry's last seconds) keeps its
/// ticks on round values. Fewer intervals for a narrow chart, whose labels Qt cuts to "…".
void set_nice_ticks(QValueAxis& axis, double span, int intervals = 4);

/// The tick interval the functions above use for `span`: 1, 2, 2.5 or 5 × 10^k, at least
/// span / intervals.
double nice_tick_interval(double span, int intervals = 4);

}  // namespace walklab::widgets
