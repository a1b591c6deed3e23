#include "widgets/history_bar.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>

namespace walklab::widgets {

HistoryBar::HistoryBar(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 0, 4, 0);
  row->addWidget(new QLabel(tr("History"), this));
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, 0);
  slider_->setToolTip(tr("Scrub back through the recorded trial (pauses the simulation)"));
  // Room to scrub: with the split dragged far left the slider shrank to its handle (it read as
  // an unchecked box); this keeps the scene's column from going narrower instead.
  slider_->setMinimumWidth(kSliderLeast);
  row->addWidget(slider_, 1);
  label_ = new QLabel(this);
  label_->setMinimumWidth(120);
  row->addWidget(label_);
  live_ = new QPushButton(tr("Live"), this);
  live_->setToolTip(tr("Back to the running trial"));
  branch_ = new QPushButton(tr("Branch here"), this);
  branch_->setToolTip(
      tr("Continue from the moment shown with the current weights; the later history goes"));
  row->addWidget(live_);
  row->addWidget(branch_);
  connect(slider_, &QSlider::valueChanged, this,
          [this](int v) { emit seek_requested(static_cast<std::size_t>(v)); });
  connect(live_, &QPushButton::clicked, this, &HistoryBar::live_requested);
  connect(branch_, &QPushButton::clicked, this, [this] {
    emit branch_requested(static_cast<std::size_t>(viewing_ >= 0 ? viewing_ : slider_->value()));
  });
  show_state(0, -1, 0.01, 0.0);
}

void HistoryBar::show_state(std::size_t size, long long viewing, double interval,
                            double live_time) {
  viewing_ = viewing;
  const int last = size > 0 ? static_cast<int>(size) - 1 : 0;
  if (!slider_->isSliderDown()) {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, last);
    slider_->setValue(viewing >= 0 ? static_cast<int>(viewing) : last);
  }
  live_->setEnabled(viewing >= 0);
  branch_->setEnabled(viewing >= 0);
  label_->setText(
      viewing >= 0
          ? tr("%1 s of %2 s").arg(viewing * interval, 0, 'f', 2).arg(last * interval, 0, 'f', 2)
          : tr("live, %1 s").arg(live_time, 0, 'f', 2));
}

}  // namespace walklab::widgets
