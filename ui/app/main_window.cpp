#include "app/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <algorithm>

#include "app/message_sink.h"
#include "app/panel_table.h"
#include "document/autosave.h"
#include "document/model_document.h"
#include "document/subject_session.h"
#include "fis/paper_model.h"
#include "io/atomic_file.h"
#include "io/fis_file.h"
#include "io/import/read_any.h"
#include "io/io_error.h"
#include "io/model_file.h"
#include "views/compare_view.h"
#include "views/export_panel.h"
#include "views/live_fit_panel.h"
#include "views/membership_editor.h"
#include "views/recording_view.h"
#include "views/rule_table_view.h"
#include "views/rule_viewer.h"
#include "views/subject_panel.h"
#include "views/surface_3d_view.h"
#include "views/surface_panel.h"
#include "views/trajectory_view.h"
#include "views/tuning_panel.h"
#include "views/validation_panel.h"

namespace stepfis::ui {

namespace {
constexpr int kMaxRecent = 8;
const QString kRecentKey = QStringLiteral("recentFiles");
const QString kJsonFilter = QStringLiteral("stepfis models (*.json);;All files (*)");
const QString kFisFilter = QStringLiteral("MATLAB fuzzy systems (*.fis);;All files (*)");

bool isFis(const QString& path) { return path.endsWith(QStringLiteral(".fis"), Qt::CaseInsensitive); }
QString what(const std::exception& e) { return QString::fromStdString(e.what()); }
}  // namespace

MainWindow::MainWindow(MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), sink_(std::make_unique<DialogMessageSink>()) {
  doc_ = new ModelDocument(this);
  doc_->reset(fis::paperTargetSubjectModel(), {}, false);
  autosave_ = new Autosave(doc_,
                           options.autosaveDirectory.isEmpty() ? Autosave::defaultDirectory() : options.autosaveDirectory,
                           options.autosaveIntervalMs, this);

  session_ = new SubjectSession(this);
  // The steps' features over the span the model was tuned on (before the panels hear of the model).
  connect(doc_, &ModelDocument::modelChanged, session_, [this] {
    const QStringList failed = session_->followModel(doc_->engine());
    if (!failed.isEmpty())
      sink_->error(this, tr("Recordings not processed again"),
                   tr("The model's step-feature span changed, but these recordings no longer read, so they keep their "
                      "steps over the previous span:\n%1").arg(failed.join(QLatin1Char('\n'))));
  });
  tabs_ = new QTabWidget(this);
  tabs_->setDocumentMode(true);
  createPanels();
  connectPanels();
  setCentralWidget(tabs_);

  validation_ = new ValidationPanel(doc_, this);
  validationDock_ = new QDockWidget(tr("Validation"), this);
  validationDock_->setObjectName(QStringLiteral("validationDock"));
  validationDock_->setWidget(validation_);
  validationDock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable);
  addDockWidget(Qt::BottomDockWidgetArea, validationDock_);
  resizeDocks({validationDock_}, {120}, Qt::Vertical);  // a few lines; the panels need the room

  connect(doc_, &ModelDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(doc_, &ModelDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(doc_, &ModelDocument::modelChanged, this, &MainWindow::updateTitle);

  createActions();
  updateTitle();
  showReprocessing();
  statusBar()->showMessage(tr("Ready. F1 lists the shortcuts."));
  resize(1400, 900);
}

MainWindow::~MainWindow() = default;

void MainWindow::createPanels() {
  const PanelContext context{doc_, session_, tabs_};
  for (const PanelSpec& spec : panelTable()) {
    QWidget* page = spec.create(context);
    panels_.push_back(page);
    tabs_->setTabToolTip(tabs_->addTab(page, panelTitle(spec)), panelToolTip(spec));
  }
}

QWidget* MainWindow::panel(Panel id) const {
  const auto table = panelTable();
  for (std::size_t k = 0; k < table.size() && k < panels_.size(); ++k)  // panels_ fills in createPanels()
    if (table[k].id == id) return panels_[k];
  return nullptr;
}

MembershipEditor* MainWindow::membershipEditor() const { return static_cast<MembershipEditor*>(panel(Panel::Membership)); }
RuleTableView* MainWindow::ruleTableView() const { return static_cast<RuleTableView*>(panel(Panel::Rules)); }
SurfacePanel* MainWindow::surfacePanel() const { return static_cast<SurfacePanel*>(panel(Panel::Surface)); }
RuleViewer* MainWindow::ruleViewer() const { return static_cast<RuleViewer*>(panel(Panel::Viewer)); }
SubjectPanel* MainWindow::subjectPanel() const { return static_cast<SubjectPanel*>(panel(Panel::Subject)); }
RecordingView* MainWindow::recordingView() const { return static_cast<RecordingView*>(panel(Panel::Recording)); }
LiveFitPanel* MainWindow::liveFitPanel() const { return static_cast<LiveFitPanel*>(panel(Panel::LiveFit)); }
TuningPanel* MainWindow::tuningPanel() const { return static_cast<TuningPanel*>(panel(Panel::Tuning)); }
ExportPanel* MainWindow::exportPanel() const { return static_cast<ExportPanel*>(panel(Panel::Export)); }
CompareView* MainWindow::compareView() const { return static_cast<CompareView*>(panel(Panel::Compare)); }
TrajectoryView* MainWindow::trajectoryView() const { return static_cast<TrajectoryView*>(panel(Panel::Trajectory)); }

// What one panel does to another; the panels know only the document and the session.
void MainWindow::connectPanels() {
  SubjectPanel* subject = subjectPanel();
  RecordingView* recording = recordingView();
  TrajectoryView* trajectory = trajectoryView();
  CompareView* compare = compareView();
  ExportPanel* exporter = exportPanel();
  connect(compare, &CompareView::loadRequested, this, [this, compare] {
    const QString path = sink_->openFileName(this, tr("Load model B"), tr("Models (*.json *.fis);;All files (*)"));
    if (path.isEmpty()) return;
    QString error;
    if (!compare->loadModelB(path, &error))
      sink_->error(this, tr("Cannot load model B"), tr("%1 could not be opened:\n%2").arg(QDir::toNativeSeparators(path), error));
  });
  // The trajectory follows the recording chosen in the subject panel and the recording view.
  connect(subject, &SubjectPanel::recordingActivated, trajectory, &TrajectoryView::showRecording);
  connect(subject->table(), &QTableWidget::itemSelectionChanged, this, [subject, trajectory] {
    if (const int k = subject->selectedRecording(); k >= 0) trajectory->showRecording(k);  // a cleared selection keeps the track
  });
  connect(recording->recordingBox(), &QComboBox::activated, this,
          [recording, trajectory] { trajectory->showRecording(recording->currentRecording()); });
  connect(exporter, &ExportPanel::saveRequested, this, [this, exporter] {
    const QString suggestion = QFileInfo(doc_->filePath()).completeBaseName();
    const QString path = sink_->saveFileName(this, tr("Save C header"),
                                             (suggestion.isEmpty() ? QStringLiteral("step_length") : suggestion) +
                                                 QStringLiteral(".h"),
                                             tr("C headers (*.h);;All files (*)"));
    if (path.isEmpty()) return;
    QString error;
    if (exporter->saveTo(path, &error)) statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
    else sink_->error(this, tr("Cannot export C"), tr("%1 was not written:\n%2").arg(QDir::toNativeSeparators(path), error));
  });
  connect(subject, &SubjectPanel::recordingActivated, this, [this, recording](int index) {
    recording->showRecording(index);
    showPanel(Panel::Recording);
  });
  connect(subject, &SubjectPanel::filesDropped, this, [this](const QStringList& paths) { addRecordings(paths); });
  connect(subject, &SubjectPanel::addRequested, this, [this] {
    const QString path = sink_->openFileName(this, tr("Add recording"), tr("Recordings (*.json *.csv);;All files (*)"));
    if (!path.isEmpty()) addRecordings({path});
  });
  connect(subject, &SubjectPanel::reloadRequested, this, [this] { reloadSubject(); });
  connect(subject, &SubjectPanel::openRequested, this, [this] {
    const QString path = sink_->openFileName(this, tr("Open subject profile"), tr("Subject profiles (*.json);;All files (*)"));
    if (!path.isEmpty()) openSubject(path);
  });
  // A picked point on the surface is inspected in the rule viewer.
  connect(surfacePanel(), &SurfacePanel::pointPicked, this, [this](double f, double s) {
    ruleViewer()->setPoint(f, s);
    statusBar()->showMessage(tr("f = %1 Hz, s = %2 g: step length %3 cm (%4 for the rule viewer)")
                                 .arg(f, 0, 'f', 2)
                                 .arg(s, 0, 'f', 2)
                                 .arg(doc_->stepLength(f, s), 0, 'f', 1)
                                 .arg(panelShortcutText(panelSpec(Panel::Viewer))));
  });
}

void MainWindow::showReprocessing() {
  // After a calibration write the recordings are processed again on a worker;
  // the window stays usable meanwhile (the views keep the previous data).
  reprocessBar_ = new QProgressBar(this);
  reprocessBar_->setObjectName(QStringLiteral("reprocessProgress"));
  reprocessBar_->setMaximumWidth(180);
  reprocessBar_->setFormat(tr("%v / %m recordings"));
  reprocessBar_->setToolTip(tr("The recordings are processed again with the calibration just written (on a worker)"));
  reprocessBar_->hide();
  statusBar()->addPermanentWidget(reprocessBar_);
  connect(session_, &SubjectSession::reprocessProgress, this, [this](int done, int total) {
    reprocessBar_->setRange(0, std::max(total, 1));
    reprocessBar_->setValue(done);
    reprocessBar_->show();
    statusBar()->showMessage(tr("Processing the recordings again with the new calibration (%1 of %2 done) ...")
                                 .arg(done)
                                 .arg(total));
  });
  connect(session_, &SubjectSession::reprocessFinished, this, [this](bool adopted, const QStringList& failed, double ms) {
    reprocessBar_->hide();
    if (!adopted) {
      statusBar()->showMessage(tr("Calibration written; the subject was closed before its recordings were processed "
                                  "again"),
                               8000);
    } else if (failed.isEmpty()) {
      statusBar()->showMessage(tr("Recordings processed again with the new calibration (%1 ms on a worker)").arg(ms, 0, 'f', 0),
                               5000);
    } else {
      statusBar()->showMessage(tr("Recordings processed again with the new calibration; %n no longer read and keep "
                                  "their old data",
                                  nullptr, static_cast<int>(failed.size())),
                               8000);
    }
  });
}

void MainWindow::setMessageSink(std::unique_ptr<MessageSink> sink) { sink_ = std::move(sink); }

void MainWindow::createActions() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* a = file->addAction(tr("&New (paper model)"), this, [this] { newModel(fis::paperTargetSubjectModel()); });
  a->setShortcut(QKeySequence::New);
  a->setToolTip(tr("Start from the paper's 5 x 7 model"));
  a = file->addAction(tr("&Open..."), this, [this] {
    if (!maybeSave()) return;
    const QString path = sink_->openFileName(this, tr("Open model"), tr("Models (*.json *.fis);;All files (*)"));
    if (!path.isEmpty()) openFile(path);
  });
  a->setShortcut(QKeySequence::Open);
  a = file->addAction(tr("Open &Subject..."), this, [this] {
    const QString path = sink_->openFileName(this, tr("Open subject profile"), tr("Subject profiles (*.json);;All files (*)"));
    if (!path.isEmpty()) openSubject(path);
  });
  a->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
  a = file->addAction(tr("&Add Recordings..."), this, [this] {
    const QString path = sink_->openFileName(this, tr("Add recording"), tr("Recordings (*.json *.csv);;All files (*)"));
    if (!path.isEmpty()) addRecordings({path});
  });
  a = file->addAction(tr("Re&load Changed Recordings"), this, [this] { reloadSubject(); });
  a->setShortcut(QKeySequence(Qt::Key_F5));
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  rebuildRecentMenu();
  file->addSeparator();
  a = file->addAction(tr("&Save"), this, [this] { save(); });
  a->setShortcut(QKeySequence::Save);
  a = file->addAction(tr("Save &As..."), this, [this] { saveAs({}); });
  a->setShortcut(QKeySequence::SaveAs);
  file->addSeparator();
  a = file->addAction(tr("&Import MATLAB .fis..."), this, [this] {
    if (!maybeSave()) return;
    const QString path = sink_->openFileName(this, tr("Import MATLAB .fis"), kFisFilter);
    if (!path.isEmpty()) importFis(path);
  });
  a->setShortcut(QKeySequence(tr("Ctrl+I")));
  a = file->addAction(tr("&Export MATLAB .fis..."), this, [this] {
    const QString suggestion = QFileInfo(doc_->filePath()).completeBaseName();
    const QString path = sink_->saveFileName(this, tr("Export MATLAB .fis"),
                                             (suggestion.isEmpty() ? doc_->displayName() : suggestion) + QStringLiteral(".fis"),
                                             kFisFilter);
    if (!path.isEmpty()) exportFis(path);
  });
  a->setShortcut(QKeySequence(tr("Ctrl+E")));
  file->addSeparator();
  a = file->addAction(tr("&Quit"), this, &QWidget::close);
  a->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  a = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  a->setShortcut(QKeySequence::Undo);
  edit->addAction(a);
  a = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  a->setShortcuts({QKeySequence::Redo, QKeySequence(tr("Ctrl+Y"))});
  edit->addAction(a);

  createViewMenu();

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  a = help->addAction(tr("&Shortcuts"), this, &MainWindow::showShortcuts);
  a->setShortcut(QKeySequence::HelpContents);
  help->addAction(tr("&About stepfis workbench"), this, &MainWindow::showAbout);
}

void MainWindow::createViewMenu() {
  viewMenu_ = menuBar()->addMenu(tr("&View"));
  for (const PanelSpec& spec : panelTable()) {
    QAction* a = viewMenu_->addAction(panelTitle(spec), this, [this, id = spec.id] { showPanel(id); });
    a->setShortcut(QKeySequence(spec.shortcut));
  }
  viewMenu_->addSeparator();
  viewMenu_->addAction(validationDock_->toggleViewAction());
}

void MainWindow::updateTitle() {
  setWindowTitle(QStringLiteral("%1[*] - stepfis workbench").arg(doc_->displayName()));
  setWindowModified(doc_->isModified());
}

void MainWindow::showPanel(Panel id) { tabs_->setCurrentWidget(panel(id)); }

bool MainWindow::showPanel(const QString& name) {
  const PanelSpec* spec = findPanel(name);
  if (spec == nullptr) return false;
  showPanel(spec->id);
  return true;
}

void MainWindow::newModel(const fis::Engine& engine) {
  if (!maybeSave()) return;
  doc_->reset(engine, {}, false);
  statusBar()->showMessage(tr("New model from the paper's structure"), 5000);
}

bool MainWindow::loadJson(const QString& path) {
  try {
    fis::Engine e = io::loadModel(path.toStdString());
    doc_->reset(std::move(e), QFileInfo(path).absoluteFilePath(), false);
  } catch (const std::exception& e) {
    // A failed open changes nothing: the current model stays.
    sink_->error(this, tr("Cannot open model"), tr("%1 could not be opened:\n%2").arg(QDir::toNativeSeparators(path), what(e)));
    return false;
  }
  addRecentFile(QFileInfo(path).absoluteFilePath());
  statusBar()->showMessage(tr("Opened %1").arg(path), 5000);
  return true;
}

bool MainWindow::openFile(const QString& path) { return isFis(path) ? importFis(path) : loadJson(path); }

bool MainWindow::importFis(const QString& path) {
  io::FisImport imported;
  try {
    imported = io::parseFis(io::readTextFile(path.toStdString()), path.toStdString());
  } catch (const std::exception& e) {
    sink_->error(this, tr("Cannot import .fis"), tr("%1 could not be imported:\n%2").arg(QDir::toNativeSeparators(path), what(e)));
    return false;
  }
  if (!imported.unsupported.empty()) {
    QStringList lines;
    for (const std::string& s : imported.unsupported) lines << QStringLiteral("  ") + QString::fromStdString(s);
    const QString text = tr("%1 uses features stepfis cannot represent exactly:\n%2\n\n"
                            "Import it anyway? The model would evaluate differently from MATLAB.")
                             .arg(QFileInfo(path).fileName(), lines.join(QLatin1Char('\n')));
    if (!sink_->askYesNo(this, tr("Unsupported .fis features"), text)) {
      statusBar()->showMessage(tr("Import cancelled: the model is unchanged"), 5000);
      return false;
    }
  }
  // An import is a new, unsaved model: Save asks for a .json name.
  doc_->reset(std::move(imported.engine), {}, true);
  addRecentFile(QFileInfo(path).absoluteFilePath());
  statusBar()->showMessage(tr("Imported %1 (not saved yet)").arg(path), 5000);
  return true;
}

bool MainWindow::exportFis(const QString& path) {
  const fis::Engine& e = doc_->engine();
  if (!doc_->validation().ok()) {
    sink_->error(this, tr("Cannot export"), tr("The model has errors (see the Validation panel); fix them first."));
    return false;
  }
  if (!(e.defuzzifier.mode == fis::DefuzzMode::CentroidSampled && e.defuzzifier.samples == 101) &&
      !(e.defuzzifier.mode == fis::DefuzzMode::CentroidSampledTrapz && e.defuzzifier.samples == 101) &&
      !sink_->askYesNo(this, tr("Export MATLAB .fis"),
                       tr("MATLAB computes the centroid as a plain sum over 101 points, Octave's fuzzy-logic-toolkit "
                          "with trapz over 101 points; this model uses %1. In those tools the exported file can "
                          "evaluate slightly differently (stepfis reads its own setting back). Export?")
                           .arg(QString::fromUtf8(fis::toString(e.defuzzifier.mode).data(),
                                                  static_cast<qsizetype>(fis::toString(e.defuzzifier.mode).size()))))) {
    return false;
  }
  try {
    io::writeFileAtomically(path.toStdString(), io::fisText(e));
  } catch (const std::exception& ex) {
    sink_->error(this, tr("Cannot export"), tr("%1 could not be written:\n%2").arg(QDir::toNativeSeparators(path), what(ex)));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
  return true;
}

bool MainWindow::save() {
  if (doc_->filePath().isEmpty()) return saveAs({});
  return saveAs(doc_->filePath());
}

bool MainWindow::saveAs(const QString& requested) {
  QString path = requested;
  if (path.isEmpty()) {
    path = sink_->saveFileName(this, tr("Save model"), doc_->displayName() + QStringLiteral(".json"), kJsonFilter);
    if (path.isEmpty()) return false;
  }
  if (isFis(path)) return exportFis(path);  // .fis is an export: the document stays unsaved
  try {
    io::saveModel(doc_->engine(), path.toStdString());
  } catch (const std::exception& e) {
    sink_->error(this, tr("Cannot save"), tr("%1 could not be saved:\n%2").arg(QDir::toNativeSeparators(path), what(e)));
    return false;
  }
  doc_->markSaved(QFileInfo(path).absoluteFilePath());
  addRecentFile(doc_->filePath());
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  return true;
}

bool MainWindow::maybeSave() {
  if (!doc_->isModified()) return true;
  switch (sink_->askSaveChanges(this, doc_->displayName())) {
    case MessageSink::SaveChoice::Save: return save();
    case MessageSink::SaveChoice::Discard: return true;
    case MessageSink::SaveChoice::Cancel: return false;
  }
  return false;
}

bool MainWindow::openSubject(const QString& profilePath) {
  QString error;
  if (!session_->open(profilePath, &error)) {
    sink_->error(this, tr("Cannot open subject"),
                 tr("%1 could not be opened:\n%2").arg(QDir::toNativeSeparators(profilePath), error));
    return false;
  }
  int problems = 0;
  for (const RecordingEntry& e : session_->entries()) problems += e.warnings.isEmpty() && e.trialError.isEmpty() ? 0 : 1;
  statusBar()->showMessage(tr("Subject %1: %2 recordings (%3 with warnings)")
                               .arg(QString::fromStdString(session_->profile().id))
                               .arg(session_->entries().size())
                               .arg(problems),
                           8000);
  return true;
}

int MainWindow::addRecordings(const QStringList& paths) {
  if (!session_->isOpen()) {
    sink_->error(this, tr("Cannot add recordings"), tr("Open a subject first (File > Open Subject): its calibration and "
                                                        "mounting are needed to process a recording."));
    return 0;
  }
  // A dropped pair (stem.csv + stem.json) is one recording.
  QStringList stems;
  for (const QString& p : paths) {
    const QFileInfo fi(p);
    // A vendor file (or a phone logger's folder) is imported as it is; only a trial's pair folds into its stem.
    bool trial = true;
    try {
      trial = io::detectFormat(p.toStdString()) == io::VendorFormat::StepfisTrial;
    } catch (const std::exception&) {
      // unreadable: addRecording names the problem
    }
    const QString stem = trial ? fi.dir().filePath(fi.completeBaseName()) : p;
    if (!stems.contains(stem)) stems << stem;
  }
  int added = 0;
  for (const QString& stem : stems) {
    QString error;
    if (session_->addRecording(stem, &error)) {
      ++added;
    } else {
      sink_->error(this, tr("Cannot add recording"), tr("%1 was not added:\n%2").arg(QDir::toNativeSeparators(stem), error));
    }
  }
  if (added > 0) statusBar()->showMessage(tr("Added %n recording(s)", nullptr, added), 5000);
  return added;
}

int MainWindow::reloadSubject() {
  if (!session_->isOpen()) return 0;
  QStringList errors;
  const int n = session_->reloadChanged(&errors);
  if (!errors.isEmpty())
    sink_->error(this, tr("Cannot reload"), tr("These files changed but no longer read (their old data is kept):\n%1")
                                                .arg(errors.join(QLatin1Char('\n'))));
  statusBar()->showMessage(n == 0 ? tr("No recording changed on disk") : tr("Reloaded %n recording(s)", nullptr, n), 5000);
  return n;
}

bool MainWindow::offerRecovery() {
  const auto sessions = autosave_->recoverable();
  if (sessions.empty()) return false;
  const RecoverableSession& s = sessions.front();  // the newest
  const QString from = s.originalPath.isEmpty() ? tr("an untitled model") : QDir::toNativeSeparators(s.originalPath);
  const bool yes = sink_->askYesNo(
      this, tr("Recover unsaved changes"),
      tr("The workbench did not close normally last time. An autosaved copy of %1 from %2 exists.\n\nRecover it?")
          .arg(from, QFileInfo(s.modelPath).lastModified().toString(Qt::ISODate)));
  bool recovered = false;
  if (yes) {
    try {
      doc_->reset(io::loadModel(s.modelPath.toStdString()), s.originalPath, true);
      recovered = true;
      statusBar()->showMessage(tr("Recovered the autosaved copy; save it to keep it"), 8000);
    } catch (const std::exception& e) {
      sink_->error(this, tr("Cannot recover"), tr("The autosaved copy could not be read:\n%1").arg(what(e)));
      return false;  // keep the copy: nothing is lost
    }
  }
  for (const RecoverableSession& old : sessions) Autosave::remove(old);
  return recovered;
}

QStringList MainWindow::recentFiles() const { return QSettings().value(kRecentKey).toStringList(); }

void MainWindow::addRecentFile(const QString& path) {
  QSettings settings;
  QStringList list = settings.value(kRecentKey).toStringList();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > kMaxRecent) list.removeLast();
  settings.setValue(kRecentKey, list);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  if (recentMenu_ == nullptr) return;
  recentMenu_->clear();
  const QStringList list = recentFiles();
  for (int k = 0; k < list.size(); ++k) {
    const QString path = list[k];
    recentMenu_->addAction(QStringLiteral("&%1 %2").arg(k + 1).arg(QFileInfo(path).fileName()), this, [this, path] {
      if (maybeSave()) openFile(path);
    })->setToolTip(path);
  }
  recentMenu_->setEnabled(!list.isEmpty());
}

void MainWindow::showShortcuts() {
  sink_->information(this, tr("Shortcuts"),
                     tr("Files: Ctrl+N new, Ctrl+O open, Ctrl+S save, Ctrl+Shift+S save as, Ctrl+I import .fis, "
                        "Ctrl+E export .fis, Ctrl+Q quit.\n"
                        "Edit: Ctrl+Z undo, Ctrl+Shift+Z / Ctrl+Y redo (a whole drag is one step).\n"
                        "Panels: %1.\n"
                        "Compare: Alt+D load model B, Alt+N B = before the last tuning, Alt+S B = snapshot of A; "
                        "click a map to read A, B and B - A.\n"
                        "Trajectory: Alt+K picks the walk (it also follows the subject panel); Alt+Y colours by step "
                        "length or time; on the track, wheel or +/- zoom, drag or arrows "
                        "pan, Home or double-click resets.\n"
                        "Subject: Ctrl+Shift+O open a profile, F5 reload changed recordings; drop recordings on the "
                        "subject panel to add them.\n"
                        "Recording charts: drag to zoom in time, wheel zooms, Shift+wheel or middle-drag pans, "
                        "double-click, right-click or Home resets.\n\n"
                        "Membership chart: drag a vertex; click a term to select it; Up/Down select a term, "
                        "Left/Right shift it by 1% of the range (Shift: 10%). The table takes exact values "
                        "(F2 or type to edit).\n"
                        "Rule table: arrows move; 1..7 or the term name set the cell; 0, Delete or Backspace "
                        "remove the rule; Enter/F2 or double-click opens a list; right-click for a menu.\n"
                        "Surface: click the heat map to inspect a point; drag the 3-D view with the right "
                        "mouse button to rotate it.")
                         .arg(panelShortcutHelp()));
}

void MainWindow::showAbout() {
  sink_->information(this, tr("About stepfis workbench"),
                     tr("stepfis workbench %1\n\nEdit, see and check the Mamdani fuzzy model that estimates step "
                        "length from step frequency and strength for waist-mounted pedestrian dead reckoning "
                        "(after Wang et al., ISPRS Int. J. Geo-Inf. 2016, 5, 70).")
                         .arg(QStringLiteral(STEPFIS_VERSION)));
}

QImage MainWindow::renderScreenshot() {
  QImage shot = grab().toImage();
  Surface3DView* s3d = surfacePanel()->surface3d();
  if (s3d->isVisible() && s3d->hasGraph()) {
    const QImage graph = s3d->renderImage();
    if (!graph.isNull()) {
      QPainter p(&shot);
      const QPoint at = s3d->mapTo(this, QPoint(0, 0));
      p.drawImage(QRect(at, s3d->size()), graph);
    }
  }
  return shot;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  autosave_->discard();
  event->accept();
}

}  // namespace stepfis::ui
