#pragma once
// The main window: creates the components and wires them together (DESIGN.md: the logic lives
// in the components, not here). The simulation thread owns the live trial; the widgets are
// views; a 60 Hz timer moves the newest snapshot into them. GUI thread only.
#include <QHash>
#include <QMainWindow>
#include <QRect>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "app/gui/simulation_thread.hpp"
#include "app/gui/simulation_thread3d.hpp"

class QAction;
class QLabel;
class QMenu;
class QSplitter;
class QStackedWidget;
class QTabWidget;

namespace walklab::evolution {
struct RunConfig;
}

namespace walklab::widgets {
class ConnectionMatrix;
class ControllerModel;
class EvolutionPanel;
class HistoryBar;
class NetworkDiagram;
struct EvolutionSettings;
class MessageBar;
class PdTuner;
class PlaybackBar;
class PushPanel;
class RoughnessPanel;
struct SweepSettings;
class SceneView;
class SceneView3D;
class TelemetryPlot;
class MotorCostTable;
class StepChart;
struct PushSpec;
}  // namespace walklab::widgets

namespace walklab::gui {

class EvolutionRunner;
class PushRecoveryRunner;
class RoughnessRunner;
class RunBrowser;

/// A window made to fit `available`, a screen's free area: `window` holds its frame's top-left
/// corner (QWidget::pos) and its size inside the frame (QWidget::size); the result is no larger
/// than the screen leaves for a frame (20 px across, 40 down, as the first size allows), and its
/// frame moved inside the screen. A size saved on a larger screen, or a position under the screen's bottom, would
/// leave the status bar or the side panel out of reach.
QRect fitted_to_screen(const QRect& window, const QRect& available);

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// A controller's provenance as the status bar's walker label shows it on pointing: its note,
  /// the command that made it, and its seed, generation and fitness where it has them.
  static QString provenance_text(const control::Provenance& provenance);

  struct Options {
    std::string controller_path;  ///< shown in the title and used by Save
    /// Terrain 2 by default: one the shipped default controller (default.json) walks across
    /// until its torque budget is spent (10.4 m), so the window opens on a walking gait rather
    /// than a fall and a restart on the same terrain. Measured with `walklab simulate -c
    /// assets/controllers/default.json --seed N`: seeds 1, 5 and 13 of 1 to 40 trip it (seed 1
    /// at 3.2 m); every other walks its budget.
    std::uint64_t terrain_seed = 2;
    double roughness = 1.0;
    bool start_paused = false;
    bool auto_restart = true;
    std::optional<trial::TrialConfig> trial_config;  ///< default: the controller's paper budget
    bool use_settings = true;  ///< recent files and window geometry in QSettings (off in tests)
  };

  MainWindow(const biped2d::Params& params, const control::Controller& controller, Options options,
             QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads a controller file into the live simulation. On any problem it shows a message that
  /// names it, changes nothing and returns false. Not `undoable`: the file becomes the start of
  /// the history (`walklab FILE.json`), with nothing before it to undo back to.
  bool open_controller(const QString& path, bool undoable = true);
  /// As File → Open recent does: asks first about unsaved edits (may_drop_edits), then
  /// open_controller. False when the user kept the edits or the file did not load.
  bool open_controller_asking(const QString& path);
  /// Where the save dialog starts: the controller's own file, unless it is a bundled one.
  QString proposed_save_path() const;
  /// Saves the current controller; a message on failure.
  bool save_controller(const QString& path);
  /// The live walker as a file of it says it (a save, a desktop run's start.json): named by its
  /// links (control::topology_of_links), and, edited by hand since it came in, with what
  /// changed and from what in its provenance (control::edited_provenance); `edited` says which.
  control::Controller walker_as_saved(bool* edited = nullptr) const;
  /// Writes the live trial's recorded history (every telemetry channel, a row each 10 ms of
  /// simulated time) as CSV; says where in the status bar, or why not in the message bar.
  bool export_telemetry(const QString& path);
  /// The 2D trial's rules (Simulation → Trial rules…); the trial starts again under them.
  void set_trial_rules(const trial::TrialRules& rules);
  const trial::TrialRules& trial_rules() const { return trial_rules_; }
  /// Opens a run folder in the run browser; a message on failure.
  bool open_run_folder(const QString& dir);
  /// File → Compare links with…: holds the live walker's links against another walker's file
  /// (a SIL against the FIL it was pruned from): the matrix and the diagram mark the links only
  /// one of the two keeps, and a line over the matrix counts them. A message, and no change, if
  /// the file does not load or its networks are not the live walker's.
  bool compare_with(const QString& path);
  void ask_compare();  ///< asks for the file, then compare_with
  void stop_comparing();
  /// The line over the matrix while comparing ("against fil.json: ..."), else empty.
  QString comparison_text() const;
  /// Simulation → Ghost: another walker, or this one as it is now, walks the same terrain beside
  /// the live one, paler and unpushed, from a new trial (cmd::SetGhost): a SIL against its FIL,
  /// or the walker before hand edits against the same walker after them. Either model (the 3D
  /// ghost since session 24); a message, and no change, if the file does not load or is of the
  /// other model than the live walker.
  bool ghost_from_file(const QString& path);
  /// The same for a walker at hand (the run browser's Walk beside as a ghost), named `name`.
  bool set_ghost(control::Controller ghost, const QString& name);
  void ghost_of_this_walker();  ///< the weights as they are now
  void clear_ghost();
  /// The status bar's line about the ghost ("ghost fil.json 0.4 m ahead"), empty without one.
  QString ghost_text() const;
  /// ghost_text's words for a ghost named `name` whose hip is `gap` [m] ahead of the walker's.
  QString ghost_words(const QString& name, double gap, const trial::TrialResult& r) const;
  /// The push panel's Find the largest push: the walker as edited, on `terrains` new terrains
  /// of the live roughness (seeds from the live terrain's), under the trial rules but no budget,
  /// pushed as `spec` says `spec.delay` after its 6th touchdown (analysis::push_recovery).
  void find_largest_push(const widgets::PushSpec& spec, int terrains);
  /// Records the live trial, 2D or 3D, to a video with the view's camera and overlays (the
  /// simulation thread writes it); `spec` gives the file, size, frame rate and slow motion.
  /// stop_recording ends it.
  void start_recording(cmd::StartRecording spec);
  /// What File → Record video… proposes: the walker's name and terrain seed, in the last
  /// video's folder (else the home folder), numbered after the takes there.
  QString proposed_video_path() const;
  void stop_recording();
  /// One tick of the display timer: takes the newest snapshot into the views (tests call it).
  void refresh();

  SimulationThread& simulation() { return *simulation_; }
  widgets::ControllerModel& controller_model() { return *model_; }
  widgets::SceneView* scene_view() const { return scene_; }
  widgets::ConnectionMatrix* matrix() const { return matrix_; }
  widgets::PdTuner* pd_tuner() const { return pd_tuner_; }
  widgets::PlaybackBar* playback() const { return playback_; }
  widgets::PushPanel* push_panel() const { return push_panel_; }
  widgets::MessageBar* message_bar() const { return message_bar_; }
  widgets::EvolutionPanel* evolution_panel() const { return evolution_panel_; }
  widgets::TelemetryPlot* telemetry() const { return telemetry_; }
  widgets::MotorCostTable* motor_costs() const { return motor_costs_; }
  widgets::StepChart* step_chart() const { return step_chart_; }
  widgets::NetworkDiagram* network_diagram() const { return diagram_; }
  QAction* record_action() const { return record_action_; }
  QAction* stop_record_action() const { return stop_record_action_; }
  widgets::HistoryBar* history_bar() const { return history_bar_; }
  RunBrowser* run_browser() const { return run_browser_; }
  EvolutionRunner& evolution() { return *evolution_; }
  widgets::RoughnessPanel* roughness_panel() const { return roughness_panel_; }
  RoughnessRunner& roughness_runner() { return *roughness_runner_; }
  QTabWidget* side_tabs() const { return side_tabs_; }
  /// Under the matrix: the network diagram and the PD tuner, one at a time.
  QTabWidget* controller_views() const { return controller_views_; }
  QTabWidget* bottom_tabs() const { return bottom_tabs_; }
  QSplitter* scene_split() const { return scene_split_; }
  /// Brings the tab holding `page` (a tab's page or a widget inside one, e.g. a panel in its
  /// scroll area) to the front. False: no tab holds it.
  bool show_tab(QWidget* page);
  // The 3D walker: a controller with model "3d" (File → Open, recent, undo) runs on its own
  // thread in the 3D view; a 2D one brings the 2D walker back. The 2D-only tools wait meanwhile.
  bool is_3d() const { return simulation3d_ != nullptr; }
  /// The live 3D simulation while a 3D controller is open, else null.
  SimulationThread3D* simulation3d() const { return simulation3d_.get(); }
  widgets::SceneView3D* scene_view3d() const { return scene3d_; }
  /// Holds scene_view() and scene_view3d(); shows the live one.
  QStackedWidget* scene_stack() const { return scene_stack_; }

 protected:
  void closeEvent(QCloseEvent*) override;
  /// Lays the split out for the new width (lay_out_split); once the user has dragged it, a
  /// narrower window takes from the scene first what the matrix needs to stay whole.
  void resizeEvent(QResizeEvent*) override;
  void showEvent(QShowEvent*) override;
  /// Notes the side's width as a resize of the splitter begins (for resizeEvent).
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// A bottom page taller than its pane (the Evolution panel at 1280 × 720) grows the pane while
  /// it is shown, up to what the scene keeps; the next page gets the user's split back. Again
  /// on a resize of the window.
  /// `may_shrink` false (the page's content changed: a result, a refusal): it only grows, so
  /// that a shorter line does not move the page's buttons under the mouse (the History bar
  /// and the Evolution panel had moved 55 px as a tournament's result line came).
  void fit_bottom_page(bool may_shrink = true);
  void build_menus();
  void build_status_bar();
  void wire();
  void send_push(const widgets::PushSpec& spec);
  void start_evolution(const widgets::EvolutionSettings& settings);
  /// A terrain sweep of the current controller (the Terrain sweep tab).
  void start_sweep(const widgets::SweepSettings& settings);
  void start_pruning(const widgets::EvolutionSettings& settings);
  void start_evolution_3d(const widgets::EvolutionSettings& settings);
  /// Starts `config` from the panel's settings (bootstrap, threads, folder) and tells the panel.
  void launch_run(const walklab::evolution::RunConfig& config, const widgets::EvolutionSettings& settings);
  void start_tournament(const widgets::EvolutionSettings& settings);
  /// Goes on with the run in folder `dir` from its checkpoint (the panel's Resume…), to
  /// `generations` if it has run all of its own.
  void resume_evolution(const QString& dir, int threads, int generations);
  void adopt_best();
  void add_recent(const QString& path);
  void rebuild_recent_menu();
  /// What an error in the message bar refused, so that its success alone takes it away.
  enum class ErrorSource { kOther, kCompare, kGhost, kRunFolder };
  void show_error(const QString& text);
  void show_error(ErrorSource source, const QString& text);
  void clear_error(ErrorSource source);
  /// Adopt, Prune and Tournament off, with why, where they cannot go now: the runner's reasons,
  /// and while the run in memory is of the other model than the live walker.
  void show_follow_up_refusals();
  /// The controller's name, or its file's when it has none.
  QString controller_name() const;
  /// The name and, if it was edited by hand since it came in, what changed ("sil (1 weight
  /// changed)"): a terrain sweep's curve is named so.
  QString walker_label() const;
  void update_title();
  /// Asks where to save the controller (a file dialog); false when cancelled or the save failed.
  bool ask_save_controller();
  /// File → Save (Ctrl+S): into the file the walker came from where it is the user's (not a
  /// shipped one), else as ask_save_controller().
  bool save_controller_here();
  /// True when the controller has no unsaved edits, or the user saved or dropped them when asked;
  /// false to keep the window open.
  bool may_drop_edits();
  /// Remembers the controller as it came in (a file opened or saved, a run's elite loaded or
  /// adopted, the one the window opened on) at this point of the undo history, with where it
  /// came from; what a save says was edited by hand is measured from it.
  void note_origin(const QString& source, const QString& path = {}, bool as_in_file = false);
  /// Edits not in any file: the undo history is away from the last open or save, and not at
  /// another walker as its file has it (an undone Open is the earlier walker, unedited).
  bool has_unsaved_edits() const;
  void read_history();
  void read_history3d();
  void ask_recording();
  // The 3D walker (the live simulation follows the controller's model).
  void take_controller(const control::Controller& controller);
  bool load_params3d(QString* error);
  void enter_3d(const control::Controller& controller);
  void leave_3d();
  void set_2d_tools_enabled(bool enabled);
  void refresh3d();
  /// The newest message of either walker's snapshot (once: `seen_message` remembers it), then
  /// show_recording().
  void show_live_status(const LiveStatus& s, std::uint64_t& seen_message);
  /// The status bar's REC label and the record actions, for either walker's snapshot.
  void show_recording(const LiveStatus& s);
  /// A playback command to whichever simulation is live.
  void post_live(Command3D command);
  void post_step();
  bool live_paused() const;
  /// The live trial has ended and waits (no restart when a trial ends), shown as it ended.
  bool live_waiting() const;
  /// A walker brought in whole (opened, adopted, loaded from a run folder) in place of the
  /// current one, undoably. If the trial had ended and waits, it starts again: the result on
  /// screen was the old walker's.
  void replace_walker(const control::Controller& controller, const QString& undo_text);
  /// True when `controller` runs on the live walker's model; otherwise says so in the status bar.
  bool same_model(const control::Controller& controller);

  Options options_;
  std::unique_ptr<SimulationThread> simulation_;
  widgets::ControllerModel* model_;
  widgets::SceneView* scene_;
  widgets::ConnectionMatrix* matrix_ = nullptr;
  QLabel* comparison_label_ = nullptr;  ///< over the matrix, while comparing (compare_with)
  widgets::PdTuner* pd_tuner_;
  widgets::PlaybackBar* playback_;
  widgets::PushPanel* push_panel_;
  widgets::MessageBar* message_bar_;
  widgets::EvolutionPanel* evolution_panel_ = nullptr;
  widgets::TelemetryPlot* telemetry_;
  widgets::MotorCostTable* motor_costs_;  ///< the live trial's cost by motor role
  widgets::StepChart* step_chart_;        ///< the live trial's transitions, step by step
  QAction* trial_rules_action_ = nullptr;  ///< Simulation → Trial rules… (2D only)
  trial::TrialRules trial_rules_;         ///< what the 2D trial was last given
  widgets::NetworkDiagram* diagram_;
  widgets::HistoryBar* history_bar_;
  RunBrowser* run_browser_ = nullptr;
  QLabel* status_recording_ = nullptr;
  QAction* record_action_ = nullptr;
  QAction* stop_record_action_ = nullptr;
  EvolutionRunner* evolution_;
  RoughnessRunner* roughness_runner_;
  widgets::RoughnessPanel* roughness_panel_;
  QTabWidget* side_tabs_;
  QTabWidget* controller_views_ = nullptr;  ///< the diagram and the PD tuner, under the matrix
  QTabWidget* bottom_tabs_;
  QSplitter* split_ = nullptr;  ///< the scene and bottom tabs | the side tabs
  QSplitter* scene_split_ = nullptr;  ///< the scene over the bottom tabs (kept between sessions)
  int side_width_before_resize_ = 0;  ///< the side tabs' width as the splitter's last resize began
  /// The side tabs' width and the window's before the window was made narrower (0: it was not,
  /// or the split has been dragged since): made wider again, the window gets that split back.
  int side_before_narrowing_ = 0;
  /// Widens the side to its pages' least width and a scroll bar's, from the scene's spare.
  void keep_side_least();
  /// The side's width in a splitter this wide as the window lays it out: about 600 px for the
  /// matrix, or 42 % of a narrower window, but the matrix's whole readable width where the
  /// scene keeps 600 px (a 1280 px screen), or 480 px for the 3D walker, whose perspective
  /// view reads well at that width where a matrix behind a scroll bar does not.
  int side_width_for(int split_width) const;
  /// Until the user drags the split, the window lays it out by side_width_for at every size
  /// and walker, so that one size gives one layout however it was reached: opened narrow and
  /// made wider, the splitter's shares kept a compact matrix; a restored geometry, the split
  /// laid out for the default size.
  void lay_out_split();
  /// The user has moved the handle, for the 2D walker [0] or the 3D one [1]: that walker's
  /// split is theirs from then on, the other's still laid out (a split dragged for the 3D
  /// walker's wide matrix had squeezed the 2D walker's scene).
  bool split_dragged_[2] = {false, false};
  QList<int> dragged_split_[2];  ///< a dragged split as its walker left it, given back when it returns
  bool split_is_dragged() const { return split_dragged_[is_3d() ? 1 : 0]; }
  int width_before_narrowing_ = 0;
  int split_total_before_narrowing_ = 0;  ///< the splitter's two widths then, summed
  int split_total_before_resize_ = 0;     ///< the same as the splitter's last resize began
  /// The split before fit_bottom_page() borrowed height for a tall page, given back when the
  /// page is left (and kept in the settings) unless the user has moved the handle since.
  QList<int> scene_split_before_fit_;
  bool scene_split_borrowed_ = false;  ///< set by fit_bottom_page(), cleared by a drag of the handle
  ErrorSource error_source_ = ErrorSource::kOther;  ///< of the error the message bar shows
  /// `path` was written (saved over, a tournament's winner.json): the walkers of the history
  /// that came from it are no longer what it holds.
  void file_written(const QString& path);
  QString compare_path_;  ///< the file compared with, while a comparison holds (compare_with)
  QString video_dir_;  ///< the folder of the last video recorded (Record video… proposes it), kept between sessions
  /// The side tabs' frame, scroll bar and group box around the matrix [px].
  static constexpr int kSidePanelMargins = 64;
  /// [px] The scene's least width where the side takes the matrix's whole readable width: 600,
  /// or 480 for the 3D walker, whose perspective view reads well at that width (side_width_for).
  static constexpr int kSceneKeeps2D = 600, kSceneKeeps3D = 480;
  /// [px] the narrowest window whose status bar also shows the time, distance and budget.
  static constexpr int kStatusTimeWidth = 1400;
  QLabel* status_time_ = nullptr;
  QLabel* status_speed_ = nullptr;
  QLabel* status_controller_ = nullptr;
  QLabel* status_ghost_ = nullptr;  ///< ghost_text(), while a ghost walks
  bool ghost_walks_ = false;        ///< status_ghost_ has something to say
  QString status_message_;          ///< the message the status bar shows, if any
  bool status_crowded_ = false;     ///< it takes the fields' room (show_status_fields)
  /// The status bar's fields as the window's width, the ghost and a message allow: while a
  /// message shows, the walker's name, the ghost's and the time give it their room (the bar's
  /// messages were cut off where the fields began, at any width); the speed and a recording's
  /// mark stay.
  /// `decide`: whether the message takes their room is decided anew (a new message, a resize).
  void show_status_fields(bool decide = false);
  QMenu* ghost_menu_ = nullptr;     ///< Simulation → Ghost
  PushRecoveryRunner* push_recovery_ = nullptr;  ///< Find the largest push
  QString largest_asked_;  ///< what the running search asks, in words, for its result's second line
  double largest_top_ = 0.0;  ///< [N] the running search's largest force
  QMenu* recent_menu_ = nullptr;
  QAction* run_action_ = nullptr;
  QTimer timer_;
  std::optional<BodyPoint> drag_point_;
  std::optional<cmd::SetDrag3D> drag3d_;  ///< the 3D spring being dragged
  std::shared_ptr<const Snapshot> shown_;
  std::uint64_t seen_message_ = 0;
  std::uint64_t shown_trial_ = 0;
  // How far the views have read the history, and of which epoch (a reset starts a new one).
  History::Cursor history_;      ///< what the views have read of the 2D history
  History3D::Cursor history3d_;  ///< and of the 3D one
  QString controller_path_;
  struct Origin {
    int undo_index;
    control::Controller controller;
    QString source;  ///< a file name, or a run's elite in words
    QString path;    ///< the file it came from or was saved to; empty for a run's elite
    /// The walker as its file has it (opened or saved there, the file not saved over since), or
    /// as the window started: back at this point, nothing is unsaved.
    bool as_in_file = false;
  };
  std::vector<Origin> origins_;  ///< by undo index, rising
  QString posted_label_;  ///< the last walker_label() the simulations were given
  /// The origin of the controller at the undo stack's index, or null.
  const Origin* current_origin() const;
  // The 3D walker, live while a 3D controller is open.
  std::optional<biped3d::Params> params3d_;
  std::unique_ptr<SimulationThread3D> simulation3d_;
  widgets::SceneView3D* scene3d_ = nullptr;
  QStackedWidget* scene_stack_ = nullptr;
  std::shared_ptr<const Snapshot3D> shown3d_;
  std::uint64_t seen_message3d_ = 0;
  std::uint64_t shown_trial3d_ = 0;
  std::uint64_t seed3d_ = 1;               ///< the 3D terrain, kept from one 3D session to the next
  double roughness3d_ = kLiveRoughness3d;  ///< r
  bool auto_restart_ = true;
  QHash<QWidget*, QString> tooltips_2d_;  ///< of the 2D-only tools while they wait
};

}  // namespace walklab::gui
