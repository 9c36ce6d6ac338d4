// The workbench driven like a user: mouse drags on the membership chart,
// keys in the rule table, undo/redo, save and reopen, a .fis import with an
// unsupported feature, closing with unsaved changes, crash recovery.
// Runs on the offscreen platform; questions go to a scripted MessageSink.

#include <QAction>
#include <QElapsedTimer>
#include <QMenu>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "app/main_window.h"
#include "app/message_sink.h"
#include "app/panel_table.h"
#include "app/startup.h"
#include "document/autosave.h"
#include "document/model_document.h"
#include "fis/paper_model.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "models/rule_table_model.h"
#include "models/surface_grid.h"
#include "views/heat_map_view.h"
#include "views/live_fit_panel.h"
#include "views/membership_chart.h"
#include "views/membership_editor.h"
#include "views/rule_table_view.h"
#include "views/rule_viewer.h"
#include "views/surface_panel.h"
#include "views/validation_panel.h"
#include "views/variable_editor.h"

using namespace stepfis;
using namespace stepfis::ui;

namespace {

// Records what the window asked and answers from a script.
struct SinkLog {
  QStringList errors;
  QStringList infos;
  QStringList questions;
  int saveAsks = 0;
  MessageSink::SaveChoice saveAnswer = MessageSink::SaveChoice::Cancel;
  bool yesNoAnswer = false;
  QString openAnswer;
  QString saveAnswerPath;
};

class ScriptedSink final : public MessageSink {
 public:
  explicit ScriptedSink(SinkLog& log) : log_(log) {}
  void error(QWidget*, const QString& title, const QString& text) override { log_.errors << title + ": " + text; }
  void information(QWidget*, const QString& title, const QString& text) override { log_.infos << title + ": " + text; }
  SaveChoice askSaveChanges(QWidget*, const QString&) override {
    ++log_.saveAsks;
    return log_.saveAnswer;
  }
  bool askYesNo(QWidget*, const QString& title, const QString& text) override {
    log_.questions << title + ": " + text;
    return log_.yesNoAnswer;
  }
  QString openFileName(QWidget*, const QString&, const QString&) override { return log_.openAnswer; }
  QString saveFileName(QWidget*, const QString&, const QString&, const QString&) override { return log_.saveAnswerPath; }

 private:
  SinkLog& log_;
};

// A MATLAB .fis that stepfis cannot represent exactly: product implication.
const char* const kProdFis = R"([System]
Name='prodimp'
Type='mamdani'
Version=2.0
NumInputs=2
NumOutputs=1
NumRules=2
AndMethod='min'
OrMethod='max'
ImpMethod='prod'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='frequency'
Range=[0.6 3]
NumMFs=2
MF1='L':'trimf',[0.6 0.6 3]
MF2='H':'trimf',[0.6 3 3]

[Input2]
Name='strength'
Range=[2 25]
NumMFs=2
MF1='W':'trimf',[2 2 25]
MF2='S':'trimf',[2 25 25]

[Output1]
Name='step_length'
Range=[20 105]
NumMFs=2
MF1='S':'trimf',[20 20 105]
MF2='L':'trimf',[20 105 105]

[Rules]
1 1, 1 (1) : 1
2 2, 2 (1) : 1
)";

}  // namespace

class TestWorkbench : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  SinkLog log_;

  ModelDocument& doc() { return *window_->document(); }
  QString path(const QString& name) const { return dir_.filePath(name); }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(dir_.isValid());
  }

  void init() {
    log_ = SinkLog{};
    MainWindowOptions options;
    options.autosaveDirectory = path(QStringLiteral("autosave"));
    window_ = std::make_unique<MainWindow>(options);
    window_->setMessageSink(std::make_unique<ScriptedSink>(log_));
    window_->resize(1280, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanup() {
    log_.saveAnswer = MessageSink::SaveChoice::Discard;
    window_.reset();
  }

  void startsWithThePaperModel() {
    QCOMPARE(doc().engine(), fis::paperTargetSubjectModel());
    QVERIFY(!window_->isWindowModified());
    QVERIFY(window_->windowTitle().contains(QStringLiteral("[*]")));
    QCOMPARE(window_->membershipEditor()->editorCount(), 3);
    QVERIFY(window_->validationPanel()->statusText().contains(QStringLiteral("valid")));
  }

  void draggingAVertexChangesTheModelAndTheSurface() {
    window_->showPanel(MainWindow::Panel::Surface);  // computes the surface
    window_->showPanel(MainWindow::Panel::Membership);
    MembershipChart* chart = window_->membershipEditor()->editor(0)->chart();
    QVERIFY(chart->isVisible());
    // Frequency 'M' (term 2) peaks at 1.8 Hz; drag its peak to the right.
    const fis::Engine before = doc().engine();
    const auto start = chart->handlePosition(2, 1);
    QVERIFY(start.has_value());
    const QPoint from = start->toPoint();
    // A probe between the old and the new peak, on the 41 x 41 surface grid.
    const SurfaceGrid& grid = window_->surfacePanel()->grid();
    QVERIFY(grid.valid());
    const int pi = 23, pj = 20;  // f = 1.98 Hz, s = 13.5 g
    QCOMPARE(grid.x(pi), 0.6 + 2.4 * 23 / 40);
    const double probeBefore = grid.at(pi, pj);
    const double modelBefore = doc().stepLength(grid.x(pi), grid.y(pj));
    QCOMPARE(probeBefore, modelBefore);

    QTest::mousePress(chart, Qt::LeftButton, Qt::NoModifier, from);
    for (int dx = 10; dx <= 60; dx += 10) QTest::mouseMove(chart, from + QPoint(dx, 0));
    QTest::mouseRelease(chart, Qt::LeftButton, Qt::NoModifier, from + QPoint(60, 0));

    const auto& after = doc().engine().inputs[0].terms[2].params;
    const double expectedPeak = chart->valueAt(from.x() + 60);
    QVERIFY2(std::abs(after[1] - expectedPeak) < 1e-9, qPrintable(QString::number(after[1])));
    QVERIFY(after[1] > 1.9 && after[1] <= after[2]);
    QCOMPARE(after[0], before.inputs[0].terms[2].params[0]);
    QCOMPARE(after[2], before.inputs[0].terms[2].params[2]);
    QCOMPARE(doc().undoStack()->count(), 1);  // six moves, one undo step
    QVERIFY(window_->isWindowModified());
    // The surface tab is hidden: it waits, and catches up when shown.
    QVERIFY(window_->surfacePanel()->isStale());
    QCOMPARE(window_->surfacePanel()->grid().at(pi, pj), probeBefore);
    window_->showPanel(MainWindow::Panel::Surface);
    QVERIFY(!window_->surfacePanel()->isStale());
    const double probeAfter = window_->surfacePanel()->grid().at(pi, pj);
    QVERIFY2(std::abs(probeAfter - probeBefore) > 0.1,
             qPrintable(QStringLiteral("%1 -> %2").arg(probeBefore).arg(probeAfter)));
    QCOMPARE(probeAfter, doc().stepLength(grid.x(pi), grid.y(pj)));

    // Undo restores the exact parameters; redo the exact dragged ones.
    const fis::Engine dragged = doc().engine();
    doc().undoStack()->undo();
    QCOMPARE(doc().engine(), before);
    QCOMPARE(window_->surfacePanel()->grid().at(pi, pj), probeBefore);
    QVERIFY(!window_->isWindowModified());
    doc().undoStack()->redo();
    QCOMPARE(doc().engine(), dragged);
    QCOMPARE(window_->surfacePanel()->grid().at(pi, pj), probeAfter);
  }

  // The surface is not recomputed while its tab is hidden; shown, it matches the model.
  void hiddenSurfaceWaitsUntilShown() {
    SurfacePanel* s = window_->surfacePanel();
    window_->showPanel(MainWindow::Panel::Surface);
    QVERIFY(!s->isStale());
    const int shownOnce = s->recomputeCount();
    QVERIFY(shownOnce >= 1);
    QSignalSpy recomputed(s, &SurfacePanel::recomputed);
    const auto start = doc().engine().inputs[0].terms[2].params;
    int k = 0;
    // 20 merged edits of frequency 'M' (as a drag): GUI-thread time per edit.
    const auto edits = [&] {
      QElapsedTimer t;
      t.start();
      for (int i = 0; i < 20; ++i) {
        auto p = start;
        p[1] += 0.001 * (++k % 100);
        doc().setTermParams(0, 2, p, 1);
      }
      return static_cast<double>(t.nsecsElapsed()) / 1e6 / 20.0;
    };
    window_->showPanel(MainWindow::Panel::Membership);
    QVERIFY(!s->isVisible());
    edits();
    QCOMPARE(s->recomputeCount(), shownOnce);  // hidden: none
    QCOMPARE(recomputed.count(), 0);
    QVERIFY(s->isStale());
    window_->showPanel(MainWindow::Panel::Surface);
    QCOMPARE(s->recomputeCount(), shownOnce + 1);  // shown: once, for all the edits
    QCOMPARE(recomputed.count(), 1);
    QVERIFY(!s->isStale());
    const SurfaceGrid expected = computeSurface(doc().engine(), kSurfaceGridPoints);
    QCOMPARE(s->grid().n, expected.n);
    QCOMPARE(s->grid().z, expected.z);
    for (int i = 0; i < s->grid().n; i += 8)
      for (int j = 0; j < s->grid().n; j += 8) QCOMPARE(s->grid().at(i, j), doc().stepLength(s->grid().x(i), s->grid().y(j)));
    // Shown, every edit recomputes at once.
    edits();
    QCOMPARE(s->recomputeCount(), shownOnce + 21);
    QCOMPARE(s->grid().z, computeSurface(doc().engine(), kSurfaceGridPoints).z);

    // What an edit costs the GUI thread with the surface tab hidden and shown (alternately, 5 rounds of 20).
    std::vector<double> hidden, shown;
    for (int round = 0; round < 5; ++round) {
      window_->showPanel(MainWindow::Panel::Membership);
      hidden.push_back(edits());
      window_->showPanel(MainWindow::Panel::Surface);
      shown.push_back(edits());
    }
    std::sort(hidden.begin(), hidden.end());
    std::sort(shown.begin(), shown.end());
    // (Not a before/after: the other tab shown differs too.)
    qInfo("one edit on the GUI thread (median of 5 x 20), no subject: %.2f ms with the Membership tab shown (surface "
          "hidden), %.2f ms with the Surface tab shown",
          hidden[2], shown[2]);
    doc().undoStack()->undo();
    QCOMPARE(doc().engine(), fis::paperTargetSubjectModel());
  }

  // The other hidden surfaces (the rule viewer's picker, the live fit's heat map) wait the same way.
  void hiddenPickerAndLiveFitMapWaitUntilShown() {
    RuleViewer* viewer = window_->ruleViewer();
    window_->showPanel(MainWindow::Panel::Viewer);
    QVERIFY(!viewer->isPickerStale());
    window_->showPanel(MainWindow::Panel::Membership);
    auto p = doc().engine().output.terms[3].params;
    for (double& v : p) v += 5.0;
    doc().setTermParams(doc().variableCount() - 1, 3, p);
    QVERIFY(viewer->isPickerStale());
    QVERIFY(viewer->picker()->grid().z != computeSurface(doc().engine(), 31).z);
    window_->showPanel(MainWindow::Panel::Viewer);
    QVERIFY(!viewer->isPickerStale());
    QCOMPARE(viewer->picker()->grid().z, computeSurface(doc().engine(), 31).z);
    window_->showPanel(MainWindow::Panel::LiveFit);
    QCOMPARE(window_->liveFitPanel()->heatMap()->grid().z, computeSurface(doc().engine(), kSurfaceGridPoints).z);
  }

  // A few firing rules use the room (they were 26 px rows in a tall panel);
  // all 35 keep the compact height and scroll.
  void ruleViewerRowsShareTheHeight() {
    RuleViewerCanvas canvas;
    canvas.resize(640, 700);
    const auto eval = doc().evaluateAt(1.66, 12.35);
    canvas.setContent(doc().engine(), eval, true);
    QVERIFY2(canvas.rowHeight() > 40.0, qPrintable(QString::number(canvas.rowHeight())));
    QVERIFY(canvas.rowHeight() <= 64.0);
    canvas.setContent(doc().engine(), eval, false);
    canvas.resize(640, std::max(700, canvas.minimumHeight()));
    QCOMPARE(canvas.rowHeight(), 26.0);
  }

  void dragIsLimitedByTheNeighbouringVertex() {
    MembershipChart* chart = window_->membershipEditor()->editor(0)->chart();
    const auto c = doc().engine().inputs[0].terms[2].params[2];
    const QPoint from = chart->handlePosition(2, 1)->toPoint();
    QTest::mousePress(chart, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(chart, from + QPoint(2000, 0));
    QTest::mouseRelease(chart, Qt::LeftButton, Qt::NoModifier, from + QPoint(2000, 0));
    QCOMPARE(doc().engine().inputs[0].terms[2].params[1], c);  // b stops at c
    QVERIFY(doc().validation().ok());
  }

  void keyboardEditsARuleCell() {
    window_->showPanel(MainWindow::Panel::Rules);
    RuleGridView* grid = window_->ruleTableView()->grid();
    grid->setFocus();
    grid->setCurrentIndex(grid->model()->index(1, 1));  // paper: M (3)
    QCOMPARE(doc().ruleTable()->at(1, 1), 2);
    QTest::keyClick(grid, Qt::Key_5);  // 5th term: ML
    QCOMPARE(doc().ruleTable()->at(1, 1), 4);
    QTest::keyClicks(grid, QStringLiteral("vl"));  // by name
    QCOMPARE(doc().ruleTable()->at(1, 1), 6);
    QTest::keyClick(grid, Qt::Key_Delete);
    QCOMPARE(doc().ruleTable()->at(1, 1), fis::kNoRule);
    QVERIFY(grid->model()->index(1, 1).data(RuleTableModel::NoRuleFiresRole).toBool());
    QTest::keyClick(grid, Qt::Key_Right);
    QCOMPARE(grid->currentIndex().column(), 2);
    QTest::keyClick(grid, Qt::Key_0);
    QCOMPARE(doc().ruleTable()->at(1, 2), fis::kNoRule);
    QCOMPARE(doc().undoStack()->count(), 4);
    QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);  // undo by shortcut
    QCOMPARE(doc().ruleTable()->at(1, 2), 3);
    for (int k = 0; k < 3; ++k) doc().undoStack()->undo();
    QCOMPARE(doc().engine(), fis::paperTargetSubjectModel());
  }

  void typingExactNumbersInTheTermTable() {
    QTableView* table = window_->membershipEditor()->editor(2)->table();  // step length
    QAbstractItemModel* m = table->model();
    QVERIFY(m->setData(m->index(3, 3), 60.0));  // b of 'M'
    QCOMPARE(doc().engine().output.terms[3].params[1], 60.0);
    // Break the order on purpose: the validation panel says so and the surface goes blank.
    QVERIFY(m->setData(m->index(3, 2), 70.0));
    QVERIFY(!doc().validation().ok());
    window_->showPanel(MainWindow::Panel::Surface);
    QVERIFY(!window_->surfacePanel()->grid().valid());
    QVERIFY(window_->validationPanel()->statusText().contains(QStringLiteral("error")));
    doc().undoStack()->undo();
    QVERIFY(doc().validation().ok());
    QVERIFY(window_->surfacePanel()->grid().valid());
  }

  void saveAndReopenRoundTrips() {
    fis::Engine edited = doc().engine();
    edited.inputs[1].terms[2].params = {5.5, 9.25, 13.125, 0.0};
    edited.output.terms[0].name = "tiny";
    doc().replaceEngine(edited, QStringLiteral("test edit"));
    doc().setRuleCell(4, 6, fis::kNoRule);
    const fis::Engine expected = doc().engine();
    const QString file = path(QStringLiteral("round-trip.json"));
    QVERIFY(window_->saveAs(file));
    QVERIFY(!window_->isWindowModified());
    QVERIFY(window_->windowTitle().startsWith(QStringLiteral("round-trip.json")));
    QVERIFY(window_->recentFiles().contains(QFileInfo(file).absoluteFilePath()));

    window_->newModel(fis::paperTargetSubjectModel());
    QCOMPARE(doc().engine(), fis::paperTargetSubjectModel());
    QVERIFY(window_->openFile(file));
    QCOMPARE(doc().engine(), expected);
    QCOMPARE(doc().filePath(), QFileInfo(file).absoluteFilePath());
    QVERIFY(!doc().isModified());
    QVERIFY(log_.errors.isEmpty());
  }

  void aBrokenFileChangesNothing() {
    const QString file = path(QStringLiteral("broken.json"));
    io::writeFileAtomically(file.toStdString(), "{ \"format\": \"stepfis-fis/1\", \"inputs\": [ ");
    const fis::Engine before = doc().engine();
    QVERIFY(!window_->openFile(file));
    QCOMPARE(log_.errors.size(), 1);
    QVERIFY(log_.errors.front().contains(QStringLiteral("broken.json")));
    QCOMPARE(doc().engine(), before);
  }

  void fisImportWithUnsupportedFeatureShowsTheMessage() {
    const QString file = path(QStringLiteral("prod.fis"));
    io::writeFileAtomically(file.toStdString(), kProdFis);
    const fis::Engine before = doc().engine();
    log_.yesNoAnswer = false;  // "import anyway?" -> no
    QVERIFY(!window_->importFis(file));
    QCOMPARE(log_.questions.size(), 1);
    QVERIFY2(log_.questions.front().contains(QStringLiteral("ImpMethod")), qPrintable(log_.questions.front()));
    QVERIFY(log_.errors.isEmpty());
    QCOMPARE(doc().engine(), before);  // a declined import changes nothing
    // Accepting imports the approximation as an unsaved, untitled model.
    log_.yesNoAnswer = true;
    QVERIFY(window_->openFile(file));
    QCOMPARE(doc().engine().inputs[0].termCount(), 2);
    QVERIFY(doc().isModified());
    QVERIFY(doc().filePath().isEmpty());
  }

  void fisExportThenImport() {
    const QString file = path(QStringLiteral("paper.fis"));
    log_.yesNoAnswer = true;  // accept the sampled-centroid note
    QVERIFY(window_->exportFis(file));
    QVERIFY(window_->importFis(file));
    const fis::Engine& e = doc().engine();
    const fis::Engine paper = fis::paperTargetSubjectModel();
    QCOMPARE(e.inputs, paper.inputs);
    QCOMPARE(e.output, paper.output);
    QCOMPARE(e.rules, paper.rules);
  }

  void closingWithUnsavedChangesAsks() {
    doc().setRuleCell(0, 0, 6);
    QVERIFY(window_->isWindowModified());
    log_.saveAnswer = MessageSink::SaveChoice::Cancel;
    QVERIFY(!window_->close());
    QCOMPARE(log_.saveAsks, 1);
    QVERIFY(window_->isVisible());
    // Save with no name yet: asks for one; cancelling that keeps the window too.
    log_.saveAnswer = MessageSink::SaveChoice::Save;
    log_.saveAnswerPath.clear();
    QVERIFY(!window_->close());
    QCOMPARE(log_.saveAsks, 2);
    log_.saveAnswerPath = path(QStringLiteral("saved-on-close.json"));
    QVERIFY(window_->close());
    QCOMPARE(io::loadModel(log_.saveAnswerPath.toStdString()), doc().engine());
  }

  void closingWithoutChangesDoesNotAsk() {
    QVERIFY(window_->close());
    QCOMPARE(log_.saveAsks, 0);
  }

  void autosaveWritesAndRecoveryOffersTheCopy() {
    doc().setRuleCell(2, 2, 0);
    const fis::Engine edited = doc().engine();
    QVERIFY(window_->autosave()->saveNow());
    QVERIFY(QFileInfo::exists(window_->autosave()->modelPath()));
    QCOMPARE(io::loadModel(window_->autosave()->modelPath().toStdString()), edited);
    // A copy left by a crashed session (no live lock) is offered.
    const QString crashed = path(QStringLiteral("autosave/autosave-999999.json"));
    QVERIFY(QFile::copy(window_->autosave()->modelPath(), crashed));
    QVERIFY(window_->autosave()->recoverable().size() == 1);
    log_.saveAnswer = MessageSink::SaveChoice::Discard;
    window_->newModel(fis::paperTargetSubjectModel());
    QVERIFY(!QFileInfo::exists(window_->autosave()->modelPath()));  // clean again: own copy removed
    log_.yesNoAnswer = true;
    QVERIFY(window_->offerRecovery());
    QCOMPARE(doc().engine(), edited);
    QVERIFY(doc().isModified());
    QVERIFY(!QFileInfo::exists(crashed));
    QVERIFY(!window_->offerRecovery());
  }

  void clickingTheHeatMapInspectsThePoint() {
    window_->showPanel(MainWindow::Panel::Surface);
    HeatMapView* map = window_->surfacePanel()->heatMap();
    QVERIFY(map->isVisible());
    const QPoint at = map->toWidget(1.2, 20.0).toPoint();
    QTest::mouseClick(map, Qt::LeftButton, Qt::NoModifier, at);
    RuleViewer* viewer = window_->ruleViewer();
    QVERIFY(std::abs(viewer->frequency() - 1.2) < 0.02);
    QVERIFY(std::abs(viewer->strength() - 20.0) < 0.2);
    QVERIFY(viewer->evaluation().has_value());
    QCOMPARE(viewer->evaluation()->value, doc().stepLength(viewer->frequency(), viewer->strength()));
    int fired = 0;
    for (double w : viewer->evaluation()->firing) fired += w > 0 ? 1 : 0;
    QVERIFY(fired >= 1 && fired <= 4);  // a Ruspini partition: at most 2 x 2 rules fire
  }

  // The panel table is the one list: every entry has a tab (in table order), a
  // View menu entry with its shortcut, a line in the shortcut help and a
  // --screenshot-panel name, and each of them shows that panel.
  void everyPanelHasATabAMenuEntryAShortcutAndAName() {
    const auto table = panelTable();
    QCOMPARE(table.size(), static_cast<std::size_t>(Panel::Trajectory) + 1);  // every Panel is in it
    QCOMPARE(window_->tabs()->count(), static_cast<int>(table.size()));
    const QList<QAction*> actions = window_->viewMenu()->actions();
    QTest::keyClick(window_.get(), Qt::Key_F1);
    QCOMPARE(log_.infos.size(), 1);
    const QString help = log_.infos.front();
    QStringList names;
    QList<QKeySequence> shortcuts;
    for (std::size_t k = 0; k < table.size(); ++k) {
      const PanelSpec& spec = table[k];
      const QString name = QString::fromLatin1(spec.name);
      QWidget* page = window_->panel(spec.id);
      QVERIFY2(page != nullptr, qPrintable(name));
      const int tab = static_cast<int>(k);
      QCOMPARE(window_->tabs()->widget(tab), page);
      QCOMPARE(window_->tabs()->tabText(tab), panelTitle(spec));
      QVERIFY(window_->tabs()->tabToolTip(tab).contains(panelShortcutText(spec)));

      const auto entry = std::find_if(actions.begin(), actions.end(), [&](QAction* a) { return a->text() == panelTitle(spec); });
      QVERIFY2(entry != actions.end(), qPrintable(name));
      const QKeySequence shortcut = (*entry)->shortcut();
      QVERIFY2(!shortcut.isEmpty(), qPrintable(name));
      QCOMPARE(shortcut, QKeySequence(spec.shortcut));
      QVERIFY2(!shortcuts.contains(shortcut), qPrintable(name));
      shortcuts << shortcut;
      QVERIFY2(help.contains(panelShortcutText(spec) + QLatin1Char(' ') + panelPlainTitle(spec)), qPrintable(help));

      QVERIFY(!name.isEmpty() && !names.contains(name));
      names << name;
      int exitCode = -1;
      const auto options = parseStartupOptions(
          {QStringLiteral("stepfis-workbench"), QStringLiteral("--screenshot-panel"), name}, exitCode);
      QVERIFY2(options && options->screenshotPanel == spec.id, qPrintable(name));

      // Each road shows the panel.
      const Panel other = k == 0 ? table[1].id : table[0].id;
      window_->showPanel(other);
      (*entry)->trigger();
      QCOMPARE(window_->tabs()->currentWidget(), page);
      window_->showPanel(other);
      QVERIFY(window_->showPanel(name));
      QCOMPARE(window_->tabs()->currentWidget(), page);
    }
    QCOMPARE(panelNames(), names);
    int exitCode = -1;
    QVERIFY(!parseStartupOptions({QStringLiteral("stepfis-workbench"), QStringLiteral("--screenshot-panel"),
                                  QStringLiteral("nosuch")},
                                 exitCode));
    QCOMPARE(exitCode, 2);
    QVERIFY(!window_->showPanel(QStringLiteral("nosuch")));
    const auto withRecording = parseStartupOptions(
        {QStringLiteral("stepfis-workbench"), QStringLiteral("--recording"), QStringLiteral("free-course-1")}, exitCode);
    QVERIFY(withRecording && withRecording->recording == QStringLiteral("free-course-1"));
  }

  // Without a display: --help, --version and --screenshot go offscreen; a
  // window start refuses with exit code 2 (and says what to run instead).
  void withoutADisplayOnlyTextAndScreenshotsStart() {
    const QByteArray saved[] = {qgetenv("QT_QPA_PLATFORM"), qgetenv("DISPLAY"), qgetenv("WAYLAND_DISPLAY")};
    const char* names[] = {"QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"};
    const auto clear = [&] {
      for (const char* n : names) qunsetenv(n);
    };
    const auto run = [](std::vector<std::string> args) {
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      return chooseDisplayPlatform(static_cast<int>(argv.size()), argv.data());
    };
    clear();
    const auto interactive = run({"stepfis-workbench", "--profile", "p.json"});
    const bool interactiveSetPlatform = qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
    std::vector<std::optional<int>> textOnly;
    std::vector<QByteArray> platforms;
    for (const char* flag : {"--help", "--version", "--screenshot", "--screenshot=a.png"}) {
      clear();
      textOnly.push_back(run({"stepfis-workbench", flag, "x.png"}));
      platforms.push_back(qgetenv("QT_QPA_PLATFORM"));
    }
    qputenv("DISPLAY", ":99");
    const auto withDisplay = run({"stepfis-workbench"});
    for (std::size_t i = 0; i < 3; ++i) {
      if (saved[i].isNull()) qunsetenv(names[i]);
      else qputenv(names[i], saved[i]);
    }
    QCOMPARE(interactive, std::optional<int>(2));
    QVERIFY(!interactiveSetPlatform);
    for (std::size_t i = 0; i < textOnly.size(); ++i) {
      QVERIFY(!textOnly[i]);
      QCOMPARE(platforms[i], QByteArray("offscreen"));
    }
    QVERIFY(!withDisplay);
  }

  void shortcutsAndScreenshot() {
    QTest::keyClick(window_.get(), Qt::Key_3, Qt::ControlModifier);
    QCOMPARE(window_->tabs()->currentIndex(), 2);
    QTest::keyClick(window_.get(), Qt::Key_F1);
    QCOMPARE(log_.infos.size(), 1);
    QVERIFY(log_.infos.front().contains(QStringLiteral("Ctrl+Z")));
    const QImage shot = window_->renderScreenshot();
    QCOMPARE(shot.size(), window_->size() * window_->devicePixelRatio());
  }
};

QTEST_MAIN(TestWorkbench)
#include "test_workbench.moc"
