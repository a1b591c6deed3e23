#include "widgets/fitness_chart.hpp"

#include <QtCharts/QChart>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

namespace walklab::widgets {

FitnessChart::FitnessChart(QWidget* parent) : QChartView(parent) {
  auto* chart = new QChart;
  chart->setTitle(tr("Fitness per generation"));
  chart->setMargins(QMargins(4, 4, 4, 4));
  chart->legend()->setAlignment(Qt::AlignBottom);
  best_ = new QLineSeries(chart);
  best_->setName(tr("best [m]"));
  best_->setPen(QPen(QColor(178, 24, 43), 2));
  mean_ = new QLineSeries(chart);
  mean_->setName(tr("mean [m]"));
  mean_->setPen(QPen(QColor(33, 102, 172), 2));
  chart->addSeries(best_);
  chart->addSeries(mean_);
  x_ = new QValueAxis(chart);
  x_->setTitleText(tr("generation"));
  x_->setLabelFormat(QStringLiteral("%d"));
  y_ = new QValueAxis(chart);
  y_->setTitleText(tr("distance [m]"));
  chart->addAxis(x_, Qt::AlignBottom);
  chart->addAxis(y_, Qt::AlignLeft);
  for (QLineSeries* s : {best_, mean_}) {
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  setChart(chart);
  setRenderHint(QPainter::Antialiasing);
  setMinimumSize(280, 180);
  clear();
}

void FitnessChart::clear() {
  best_->clear();
  mean_->clear();
  y_min_ = 0.0;
  y_max_ = 1.0;
  x_->setRange(0, 10);
  y_->setRange(y_min_, y_max_);
}

void FitnessChart::add_generation(int generation, double best, double mean) {
  best_->append(generation, best);
  mean_->append(generation, mean);
  y_max_ = std::max({y_max_, best, mean});
  y_min_ = std::min({y_min_, best, mean});
  x_->setRange(0, std::max(10, generation + 1));
  y_->setRange(y_min_, y_max_ * 1.05);
  x_->applyNiceNumbers();  // round ticks: 0, 2, 4, ... rather than 0, 2.5, 5
  y_->applyNiceNumbers();
}

int FitnessChart::point_count() const {
  return static_cast<int>(best_->count());
}

QPointF FitnessChart::best_point(int index) const {
  return best_->at(index);
}

}  // namespace walklab::widgets
