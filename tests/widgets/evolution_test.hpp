#pragma once
#include <QObject>

namespace walklab::test {

class EvolutionTest : public QObject {
  Q_OBJECT
 private slots:
  void two_generations_from_gui_then_adopt_best();
  void cancel_stops_run();
  void fil_without_bootstrap_is_refused();
};

}  // namespace walklab::test
