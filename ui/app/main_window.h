#pragma once
// The main window stays thin: it owns the document, the autosave and the
// message sink, lays out the panels (ui/views) and runs the file commands.
// Part 2 (recordings, live fit, tuning, export) adds panels the same way.

#include <QImage>
#include <QMainWindow>
#include <memory>

class QAction;
class QDockWidget;
class QMenu;
class QProgressBar;
class QTabWidget;

namespace stepfis::fis {
struct Engine;
}

namespace stepfis::ui {

class Autosave;
class CompareView;
class ExportPanel;
class LiveFitPanel;
class MembershipEditor;
class MessageSink;
class ModelDocument;
class RecordingView;
class RuleTableView;
class RuleViewer;
class SubjectPanel;
class SubjectSession;
class SurfacePanel;
class TrajectoryView;
class TuningPanel;
class ValidationPanel;

struct MainWindowOptions {
  QString autosaveDirectory;        // empty: Autosave::defaultDirectory()
  int autosaveIntervalMs = 60000;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  enum class Panel { Membership = 0, Rules, Surface, Viewer, Subject, Recording, LiveFit, Tuning, Export, Compare, Trajectory };

  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] ModelDocument* document() const noexcept { return doc_; }
  [[nodiscard]] MembershipEditor* membershipEditor() const noexcept { return membership_; }
  [[nodiscard]] RuleTableView* ruleTableView() const noexcept { return rules_; }
  [[nodiscard]] SurfacePanel* surfacePanel() const noexcept { return surface_; }
  [[nodiscard]] RuleViewer* ruleViewer() const noexcept { return viewer_; }
  [[nodiscard]] ValidationPanel* validationPanel() const noexcept { return validation_; }
  [[nodiscard]] Autosave* autosave() const noexcept { return autosave_; }
  [[nodiscard]] QTabWidget* tabs() const noexcept { return tabs_; }
  [[nodiscard]] SubjectSession* session() const noexcept { return session_; }
  [[nodiscard]] SubjectPanel* subjectPanel() const noexcept { return subject_; }
  [[nodiscard]] RecordingView* recordingView() const noexcept { return recording_; }
  [[nodiscard]] LiveFitPanel* liveFitPanel() const noexcept { return liveFit_; }
  [[nodiscard]] TuningPanel* tuningPanel() const noexcept { return tuning_; }
  [[nodiscard]] ExportPanel* exportPanel() const noexcept { return export_; }
  [[nodiscard]] CompareView* compareView() const noexcept { return compare_; }
  [[nodiscard]] TrajectoryView* trajectoryView() const noexcept { return trajectory_; }
  // In the status bar while the session processes the recordings again after
  // a calibration write (hidden otherwise).
  [[nodiscard]] QProgressBar* reprocessIndicator() const noexcept { return reprocessBar_; }

  void setMessageSink(std::unique_ptr<MessageSink> sink);
  [[nodiscard]] MessageSink& messages() const noexcept { return *sink_; }

  void showPanel(Panel panel);
  // "membership", "rules", "surface", "viewer", "subject", "recording", "live",
  // "tuning", "export", "compare", "trajectory"; false if unknown.
  bool showPanel(const QString& name);

  // File commands; false when cancelled or failed (the sink got the message).
  void newModel(const fis::Engine& engine);  // asks about unsaved changes first
  bool openFile(const QString& path);         // .json, or .fis (import)
  bool importFis(const QString& path);
  bool exportFis(const QString& path);
  bool save();
  bool saveAs(const QString& path);  // empty: ask for a name
  // Asks Save/Discard/Cancel when there are unsaved changes; true to go on.
  bool maybeSave();
  // Subjects. A profile or recording that cannot be read is reported through
  // the sink and changes nothing.
  bool openSubject(const QString& profilePath);
  int addRecordings(const QStringList& paths);  // how many were added
  int reloadSubject();                           // F5: changed files re-read; how many
  // Offers copies left by crashed sessions; returns true if one was recovered.
  bool offerRecovery();

  [[nodiscard]] QStringList recentFiles() const;
  // The window as a picture, with the 3-D graph (which grab() cannot see) drawn in.
  [[nodiscard]] QImage renderScreenshot();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createActions();
  void updateTitle();
  void addRecentFile(const QString& path);
  void rebuildRecentMenu();
  void showShortcuts();
  void showAbout();
  void showReprocessing();
  bool loadJson(const QString& path);

  ModelDocument* doc_;
  Autosave* autosave_;
  std::unique_ptr<MessageSink> sink_;
  QTabWidget* tabs_;
  MembershipEditor* membership_;
  RuleTableView* rules_;
  SurfacePanel* surface_;
  RuleViewer* viewer_;
  ValidationPanel* validation_;
  SubjectSession* session_;
  SubjectPanel* subject_;
  RecordingView* recording_;
  LiveFitPanel* liveFit_;
  TuningPanel* tuning_ = nullptr;
  ExportPanel* export_ = nullptr;
  CompareView* compare_ = nullptr;
  TrajectoryView* trajectory_ = nullptr;
  QDockWidget* validationDock_;
  QMenu* recentMenu_ = nullptr;
  QProgressBar* reprocessBar_ = nullptr;
};

}  // namespace stepfis::ui
