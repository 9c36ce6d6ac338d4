#pragma once
// The main window stays thin: it owns the document, the subject session, the
// autosave and the message sink, makes the panels of panelTable() (tabs,
// View menu, shortcuts), wires the panels to each other and runs the file
// commands.

#include <QImage>
#include <QMainWindow>
#include <memory>
#include <vector>

#include "app/panel_table.h"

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
  using Panel = ui::Panel;

  explicit MainWindow(MainWindowOptions options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] ModelDocument* document() const noexcept { return doc_; }
  // The panel's widget (its tab's page).
  [[nodiscard]] QWidget* panel(Panel id) const;
  [[nodiscard]] MembershipEditor* membershipEditor() const;
  [[nodiscard]] RuleTableView* ruleTableView() const;
  [[nodiscard]] SurfacePanel* surfacePanel() const;
  [[nodiscard]] RuleViewer* ruleViewer() const;
  [[nodiscard]] SubjectPanel* subjectPanel() const;
  [[nodiscard]] RecordingView* recordingView() const;
  [[nodiscard]] LiveFitPanel* liveFitPanel() const;
  [[nodiscard]] TuningPanel* tuningPanel() const;
  [[nodiscard]] ExportPanel* exportPanel() const;
  [[nodiscard]] CompareView* compareView() const;
  [[nodiscard]] TrajectoryView* trajectoryView() const;
  [[nodiscard]] ValidationPanel* validationPanel() const noexcept { return validation_; }
  [[nodiscard]] Autosave* autosave() const noexcept { return autosave_; }
  [[nodiscard]] QTabWidget* tabs() const noexcept { return tabs_; }
  [[nodiscard]] QMenu* viewMenu() const noexcept { return viewMenu_; }
  [[nodiscard]] SubjectSession* session() const noexcept { return session_; }
  // In the status bar while the session processes the recordings again after
  // a calibration write (hidden otherwise).
  [[nodiscard]] QProgressBar* reprocessIndicator() const noexcept { return reprocessBar_; }

  void setMessageSink(std::unique_ptr<MessageSink> sink);
  [[nodiscard]] MessageSink& messages() const noexcept { return *sink_; }

  void showPanel(Panel panel);
  // By PanelSpec::name; false if no panel has it.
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
  void createPanels();
  void connectPanels();
  void createActions();
  void createViewMenu();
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
  SubjectSession* session_;
  QTabWidget* tabs_;
  std::vector<QWidget*> panels_;  // in panelTable() order
  ValidationPanel* validation_;
  QDockWidget* validationDock_;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QProgressBar* reprocessBar_ = nullptr;
};

}  // namespace stepfis::ui
