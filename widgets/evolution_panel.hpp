#pragma once
// The evolution panel (issue 6): set up a short run (topology, population, generations, seed,
// threads, trial length, start from the current controller, an optional run folder), start
// and cancel it, watch the fitness chart, progress and ETA, and adopt the best controller.
// A view: it emits what the user asks for; app/gui's EvolutionRunner does the work and reports
// back through the on_* slots. GUI thread only.
#include <QElapsedTimer>
#include <QWidget>
#include <cstdint>

#include "control/controller.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace walklab::widgets {

class FitnessChart;

struct EvolutionSettings {
  control::Topology topology = control::Topology::kLPD;
  int population = 30;
  int generations = 20;
  std::uint64_t seed = 1;
  int threads = 1;
  double trial_seconds = 20.0;  ///< [s] each evaluation's time cap (TrialConfig::max_time)
  double roughness = 1.0;
  bool from_current = true;  ///< bootstrap the population from the live controller
  QString out_dir;           ///< write a run folder there when not empty
};

class EvolutionPanel : public QWidget {
  Q_OBJECT

 public:
  explicit EvolutionPanel(QWidget* parent = nullptr);

  EvolutionSettings settings() const;
  void set_settings(const EvolutionSettings& s);
  FitnessChart* chart() const { return chart_; }
  QPushButton* start_button() const { return start_; }
  QPushButton* cancel_button() const { return cancel_; }
  QPushButton* adopt_button() const { return adopt_; }
  QString status() const;

 public slots:
  void on_started(const walklab::widgets::EvolutionSettings& s);
  void on_evaluated(int done, int total);
  void on_generation(int generation, double best, double mean, double fall_percent, double elite);
  void on_finished(bool completed, const QString& message);
  void on_error(const QString& message);

 signals:
  void start_requested(const walklab::widgets::EvolutionSettings& settings);
  void cancel_requested();
  void adopt_requested();

 private:
  void update_progress();

  QComboBox* topology_;
  QSpinBox* population_;
  QSpinBox* generations_;
  QSpinBox* seed_;
  QSpinBox* threads_;
  QDoubleSpinBox* trial_seconds_;
  QDoubleSpinBox* roughness_;
  QCheckBox* from_current_;
  QLineEdit* out_dir_;
  QPushButton* start_;
  QPushButton* cancel_;
  QPushButton* adopt_;
  QProgressBar* progress_;
  QLabel* status_;
  FitnessChart* chart_;
  QElapsedTimer clock_;
  int total_generations_ = 0, population_size_ = 0, generations_done_ = 0, evaluated_ = 0;
  bool have_best_ = false;
};

}  // namespace walklab::widgets
