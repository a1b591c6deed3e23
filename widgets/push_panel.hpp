#pragma once
// The push tool (issue 6): a force of a chosen magnitude and direction for a chosen time, at the
// upper body's centre of mass or the hip, now, at a gait phase (a leg's next touchdown plus a
// delay) or at a time of every trial. Pushes can be kept in a list and replayed. A view: it emits
// push_requested (cancel_requested) and the owner sends it to the simulation. GUI thread only.
#include <QWidget>
#include <vector>

class QComboBox;
class QLabel;
class QSpinBox;
class QDoubleSpinBox;
class QListWidget;
class QPushButton;

namespace walklab::widgets {

struct PushSpec {
  int segment = 2;          ///< biped2d::Coordinate of the segment pushed (2: upper body)
  double fraction = 0.527;  ///< along the drawn segment (upper body: 0.316 / 0.6 m, its CoM)
  double force_x = 0.0;     ///< [N] world, forward positive
  double force_y = 0.0;     ///< [N] world, up positive
  double duration = 0.1;    ///< [s]
  double delay = 0.0;       ///< [s] after now, or after the trigger
  int trigger_leg = -1;     ///< -1 now; 0 right, 1 left: that leg's next touchdown
  /// At trial time `delay` [s] of this trial (if still to come) and every trial after it, until
  /// cancelled: one push met alike by two walkers or by one walker before and after an edit.
  bool every_trial = false;
  double force_sideways = 0.0;  ///< [N] 3D walker only: to the walker's left positive
  double direction = 0.0;  ///< [rad] the direction field's, kept at a magnitude of 0 too (0 forward, π/2 up)
  /// In words, for the list and the status bar. The 3D walker is pushed at its torso's centre of
  /// mass, with the sideways force; the 2D walker where `segment` and `fraction` say, without it.
  QString describe(bool three_d = false) const;
};

class PushPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PushPanel(QWidget* parent = nullptr);
  ~PushPanel() override;

  /// The push the fields describe.
  PushSpec spec() const;
  /// The push the largest-push search starts from: spec(), its delay the one after a
  /// touchdown (the field shows a trial time in "at a time of every trial").
  PushSpec search_spec() const;
  void set_spec(const PushSpec& spec);
  QPushButton* push_button() const { return push_; }
  QPushButton* cancel_button() const { return cancel_; }
  /// What the live trial has: `pending` pushes waiting or acting, `every_trial` of every trial.
  void show_pushes_given(int pending, int every_trial);
  /// Find the largest push (2D): the search's progress and its result in words; while it runs
  /// the button stops it.
  void on_largest_started();
  void on_largest_progress(int done, int total);
  void on_largest_finished(const QString& text);
  QPushButton* find_largest_button() const { return find_largest_; }
  QLabel* largest_label() const { return largest_; }
  QSpinBox* largest_terrains() const { return largest_terrains_; }
  /// The 3D walker is live: the sideways force counts, and every push acts on the torso.
  void set_three_d(bool three_d);
  QDoubleSpinBox* sideways() const { return sideways_; }
  const std::vector<PushSpec>& saved() const { return saved_; }
  /// Keeps a push in the list (what Keep does).
  void keep(const PushSpec& spec);
  /// Writes the kept pushes to a JSON file, or replaces them with a file's; false with a
  /// one-line `error` naming the file and the problem (the list is then unchanged).
  bool save_pushes(const QString& path, QString* error) const;
  bool load_pushes(const QString& path, QString* error);

 signals:
  void push_requested(const walklab::widgets::PushSpec& spec);
  /// Cancel: every push given goes, those of every trial too.
  void cancel_requested();
  /// Find the largest push of the fields' direction and duration that the walker recovers from,
  /// `spec.delay` after its 6th touchdown, on `terrains` terrains; or stop the search going.
  void largest_requested(const walklab::widgets::PushSpec& spec, int terrains);
  void largest_cancel_requested();

 protected:
  /// The kept pushes' list is measured again when its font or style changes.
  bool eventFilter(QObject* watched, QEvent* e) override;

 private:
  void fit_list_height();  ///< six rows of the list's font, then it scrolls
  QDoubleSpinBox* magnitude_;
  QDoubleSpinBox* direction_;
  QDoubleSpinBox* duration_;
  QDoubleSpinBox* delay_;  ///< the delay, or in "at a time of every trial" the trial time
  bool at_time_shown_ = false;  ///< delay_ shows the trial time
  double gait_delay_ = 0.0;     ///< [s] the delay, kept while delay_ shows the trial time
  double at_time_ = 2.0;        ///< [s] the trial time, kept while delay_ shows the delay
  QDoubleSpinBox* sideways_;
  QComboBox* where_;
  QComboBox* when_;
  QPushButton* push_;
  QPushButton* cancel_ = nullptr;
  QLabel* given_ = nullptr;        ///< the pushes the live trial has
  QLabel* delay_label_ = nullptr;  ///< "Delay", or "At time" for a push of every trial
  QPushButton* find_largest_ = nullptr;
  QSpinBox* largest_terrains_ = nullptr;
  QLabel* largest_ = nullptr;
  bool searching_ = false;
  QListWidget* list_;
  QPushButton* replay_ = nullptr;
  QPushButton* save_list_ = nullptr;
  void update_list_buttons();
  void relabel_list();  ///< the kept pushes in words, for the walker live
  std::vector<PushSpec> saved_;
  bool three_d_ = false;
};

}  // namespace walklab::widgets
