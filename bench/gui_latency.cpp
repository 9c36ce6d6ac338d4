// How long the workbench's GUI thread is busy while long work runs, and how
// soon a cancel is honoured: the figures behind the 50 ms responsiveness goal
// (docs/workbench.md). The GUI tests assert that the work runs off the GUI
// thread (the event loop keeps ticking); the milliseconds are measured here,
// because a shared machine's scheduler makes them noisy, never in a test.
//
//   gui_latency [--runs N]     (offscreen unless QT_QPA_PLATFORM says otherwise)
//
// The tuning run's walks are the panel's default (all of the demo's).
// Each figure is printed beside the idle GUI thread's own largest timer gap
// in the same run (what the scheduler alone costs).

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "app/main_window.h"
#include "document/subject_session.h"
#include "gap_probe.h"
#include "models/trajectory_model.h"
#include "scripted_sink.h"
#include "views/calibration_panel.h"
#include "views/compare_view.h"
#include "views/live_fit_panel.h"
#include "views/subject_panel.h"
#include "views/trajectory_view.h"
#include "views/tuning_panel.h"

namespace {

using namespace stepfis::ui;

constexpr int kWaitMs = 120000;

struct Figures {
  std::vector<double> idleGapMs, tuningHandlerMs, tuningGapMs, cvHandlerMs, cvGapMs, cancelMs, cancelHandlerMs,
      calibrationHandlerMs, calibrationGapMs, trajectoryUpdateMs, compareUpdateMs;
};

qint64 idleGap() {
  test::GapProbe idle;
  idle.start();
  QTest::qWait(500);
  return idle.maxGap;
}

bool tuningRun(MainWindow& w, Figures& f) {
  TuningPanel* panel = w.tuningPanel();
  panel->maxEvaluationsBox()->setValue(1500);
  QSignalSpy finished(panel, &TuningPanel::tuningFinished);
  test::GapProbe probe;
  probe.start();
  if (!panel->startTuning() || !finished.wait(kWaitMs)) return false;
  f.tuningHandlerMs.push_back(panel->maxHandlerMs());
  if (probe.ticks >= 2) f.tuningGapMs.push_back(static_cast<double>(probe.maxGap));
  return true;
}

// Cross-validate on the pending result of tuningRun (one tuning per walk).
bool crossValidation(MainWindow& w, Figures& f) {
  TuningPanel* panel = w.tuningPanel();
  QSignalSpy done(panel, &TuningPanel::crossValidationFinished);
  test::GapProbe probe;
  probe.start();
  if (!panel->startCrossValidation() || !done.wait(kWaitMs) || !done.front().front().toBool()) return false;
  f.cvHandlerMs.push_back(panel->maxHandlerMs());
  if (probe.ticks >= 2) f.cvGapMs.push_back(static_cast<double>(probe.maxGap));
  return true;
}

// From the click on Cancel to the run's end, with the recommended options
// (the ensemble's members running in parallel): the figure a user waits for.
bool tuningCancel(MainWindow& w, Figures& f) {
  TuningPanel* panel = w.tuningPanel();
  panel->setRecommended();
  panel->maxEvaluationsBox()->setValue(1000000);
  QSignalSpy reports(panel, &TuningPanel::progressReported);
  QSignalSpy finished(panel, &TuningPanel::tuningFinished);
  if (!panel->startTuning()) return false;
  while (reports.count() < 3)
    if (!reports.wait(kWaitMs)) return false;
  QElapsedTimer clock;
  clock.start();
  panel->cancelButton()->click();
  if (!finished.wait(kWaitMs)) return false;
  f.cancelMs.push_back(static_cast<double>(clock.nsecsElapsed()) / 1e6);
  f.cancelHandlerMs.push_back(panel->maxHandlerMs());
  return true;
}

bool calibrationFit(MainWindow& w, Figures& f) {
  CalibrationPanel* cal = w.subjectPanel()->calibrationPanel();
  QComboBox* box = cal->recordingBox();
  for (int i = 0; i < box->count(); ++i)
    if (QFileInfo(box->itemData(i).toString()).completeBaseName() == QStringLiteral("accel-calibration"))
      box->setCurrentIndex(i);
  QSignalSpy done(cal, &CalibrationPanel::calibrationFinished);
  test::GapProbe probe;
  probe.start();
  cal->runButton()->click();
  if (!done.wait(kWaitMs)) return false;
  f.calibrationHandlerMs.push_back(cal->longestGuiHandlerMs());
  if (probe.ticks >= 2) f.calibrationGapMs.push_back(static_cast<double>(probe.maxGap));
  return true;
}

bool views(MainWindow& w, Figures& f) {
  w.showPanel(Panel::Trajectory);
  TrajectoryModel* m = w.trajectoryView()->model();
  if (!QTest::qWaitFor([&] { return !m->isBusy() && m->result(); }, kWaitMs)) return false;
  f.trajectoryUpdateMs.push_back(w.trajectoryView()->lastUpdateMs());
  w.showPanel(Panel::Compare);
  CompareView* compare = w.compareView();
  compare->snapshotAsB();
  compare->refresh();
  if (!QTest::qWaitFor([&] { return !compare->isBusy(); }, kWaitMs)) return false;
  f.compareUpdateMs.push_back(compare->lastUpdateMs());
  return true;
}

bool oneRun(const QString& autosave, Figures& f) {
  test::SinkLog log;
  MainWindowOptions options;
  options.autosaveDirectory = autosave;
  MainWindow w(options);
  w.setMessageSink(std::make_unique<test::ScriptedSink>(log));
  w.show();
  const QString profile = QStringLiteral(STEPFIS_SOURCE_DIR) + QStringLiteral("/subject_profiles/demo-subject.json");
  if (!w.openSubject(profile) || !w.openFile(w.session()->modelPath())) return false;
  if (!QTest::qWaitFor([&] { return !w.liveFitPanel()->isBusy(); }, kWaitMs)) return false;
  f.idleGapMs.push_back(static_cast<double>(idleGap()));
  return tuningRun(w, f) && crossValidation(w, f) && tuningCancel(w, f) && calibrationFit(w, f) && views(w, f);
}

void print(const char* what, std::vector<double> v) {
  if (v.empty()) {
    std::printf("%-60s no figure: the work ended within one 10 ms timer tick\n", what);
    return;
  }
  std::sort(v.begin(), v.end());
  std::printf("%-60s median %8.2f ms, max %8.2f ms (%zu runs)\n", what, v[v.size() / 2], v.back(), v.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  QStandardPaths::setTestModeEnabled(true);  // the user's settings stay untouched
  int runs = 3;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--runs") runs = std::clamp(std::atoi(argv[i + 1]), 1, 100);
  QTemporaryDir dir;
  Figures f;
  for (int r = 0; r < runs; ++r) {
    if (!oneRun(dir.filePath(QStringLiteral("autosave-%1").arg(r)), f)) {
      std::fprintf(stderr, "gui_latency: run %d did not complete (demo subject or model did not open, or a wait timed out)\n", r + 1);
      return 1;
    }
  }
  std::printf("GUI thread latency, demo subject, %d runs (goal: handlers and updates < 50 ms)\n", runs);
  print("idle GUI thread: largest 10 ms timer gap", f.idleGapMs);
  print("tuning run: longest panel handler", f.tuningHandlerMs);
  print("tuning run: largest GUI timer gap", f.tuningGapMs);
  print("cross-validation (leave-one-walk-out): longest handler", f.cvHandlerMs);
  print("cross-validation: largest GUI timer gap", f.cvGapMs);
  print("tuning cancel (recommended, ensemble): click to run finished", f.cancelMs);
  print("tuning cancel: longest panel handler", f.cancelHandlerMs);
  print("calibration fit: longest panel handler", f.calibrationHandlerMs);
  print("calibration fit: largest GUI timer gap", f.calibrationGapMs);
  print("trajectory view: GUI-thread update", f.trajectoryUpdateMs);
  print("compare view: GUI-thread update", f.compareUpdateMs);
  return 0;
}
