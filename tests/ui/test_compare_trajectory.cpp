// The Compare tab and the Trajectory tab driven through
// the real window: identical models compare to 0 everywhere, a loaded model B
// differs by what an independent evaluation says, editing A into B brings the
// difference back to 0, a failed load changes nothing, an applied tuning
// becomes "B = before the last tuning"; the track has one marker per detected
// step and ends where `stepfis pdr --json` says, follows the recording
// selection and model edits (off the GUI thread), and draws the simulator's
// true path. Offscreen (QT_QPA_PLATFORM=offscreen, STEPFIS_NO_GL=1).

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "app/main_window.h"
#include "app/message_sink.h"
#include "document/model_document.h"
#include "document/subject_session.h"
#include "fis/evaluator.h"
#include "fis/paper_model.h"
#include "io/atomic_file.h"
#include "io/model_file.h"
#include "io/recording_reader.h"
#include "models/surface_difference.h"
#include "models/table4_model.h"
#include "models/trajectory_model.h"
#include "models/true_path.h"
#include "scripted_sink.h"
#include "signal/sensor_calibration.h"
#include "tuning/table_report.h"
#include "views/compare_difference_map.h"
#include "views/compare_view.h"
#include "views/heat_map_view.h"
#include "views/subject_panel.h"
#include "views/surface_panel.h"
#include "views/time_series_chart.h"
#include "views/trajectory_view.h"
#include "views/tuning_panel.h"
#include "workbench_fixture.h"

using namespace stepfis;
using namespace stepfis::ui;

namespace {

QString demoProfile() { return test::demoProfilePath(); }

// The paper model with output term `term` moved by `shiftCm` (all its vertices).
fis::Engine shiftedOutputTerm(fis::Engine e, int term, double shiftCm) {
  auto& p = e.output.terms[static_cast<std::size_t>(term)].params;
  for (double& v : p) v += shiftCm;
  return e;
}

// max |b - a| over the n x n grid of the common input box, evaluated here
// (fis::Evaluator), apart from the view's code path.
double independentMaxDifference(const fis::Engine& a, const fis::Engine& b, int n) {
  fis::Evaluator ea(a), eb(b);
  const double x0 = std::max(a.inputs[0].min, b.inputs[0].min), x1 = std::min(a.inputs[0].max, b.inputs[0].max);
  const double y0 = std::max(a.inputs[1].min, b.inputs[1].min), y1 = std::min(a.inputs[1].max, b.inputs[1].max);
  double m = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double f = x0 + (x1 - x0) * i / (n - 1), s = y0 + (y1 - y0) * j / (n - 1);
      m = std::max(m, std::abs(eb.stepLength(f, s) - ea.stepLength(f, s)));
    }
  return m;
}

// `stepfis pdr --json` on a recording, as a user would run it.
QJsonObject cliPdr(const QString& recording, const QString& model) {
  QProcess p;
  p.start(QStringLiteral(STEPFIS_CLI), {QStringLiteral("pdr"), recording, QStringLiteral("--profile"), demoProfile(),
                                        QStringLiteral("--model"), model, QStringLiteral("--json")});
  if (!p.waitForFinished(120000) || p.exitCode() != 0) {
    qWarning("stepfis pdr failed: %s", p.readAllStandardError().constData());
    return {};
  }
  return QJsonDocument::fromJson(p.readAllStandardOutput()).object();
}

}  // namespace

class TestCompareTrajectory : public QObject, protected test::WorkbenchFixture {
  Q_OBJECT

 private:
  ModelDocument& doc() { return *window_->document(); }
  CompareView& compare() { return *window_->compareView(); }
  // Starts the compare tab's update and waits for its worker.
  bool refreshCompare() {
    compare().refresh();
    return QTest::qWaitFor([&] { return !compare().isBusy(); }, 60000);
  }
  void openDemo() { QVERIFY(openSubjectAndModel()); }
  // Waits until the track is up to date with the document.
  bool waitForTrack() {
    TrajectoryModel* m = window_->trajectoryView()->model();
    return QTest::qWaitFor(
        [&] { return !m->isBusy() && m->result() && m->result()->modelRevision == doc().revision(); }, 60000);
  }

 private slots:
  void initTestCase() { QVERIFY(prepareFixture()); }
  void init() { createWindow(); }
  void cleanup() { destroyWindow(); }

  // ------------------------------------------------------------ compare

  void surfaceDifferenceIsExact() {
    const fis::Engine a = fis::paperTargetSubjectModel();
    const InputBox box = *commonInputBox(a, a);
    const SurfaceDifference same = surfaceDifference(computeSurfaceOver(a, 41, box), computeSurfaceOver(a, 41, box));
    QVERIFY(same.valid());
    QCOMPARE(same.maxAbs, 0.0);
    const fis::Engine b = shiftedOutputTerm(a, 3, 4.0);
    const SurfaceDifference d = surfaceDifference(computeSurfaceOver(a, 41, box), computeSurfaceOver(b, 41, box));
    QVERIFY(d.maxAbs > 0.5);
    QVERIFY(std::abs(d.maxAbs - independentMaxDifference(a, b, 41)) < 1e-12);
    // The reported place is where the difference is that large.
    fis::Evaluator ea(a), eb(b);
    QVERIFY(std::abs(std::abs(eb.stepLength(d.maxX, d.maxY) - ea.stepLength(d.maxX, d.maxY)) - d.maxAbs) < 1e-9);
    // Grids over other boxes are not compared.
    InputBox other = box;
    other.xMax -= 0.5;
    QVERIFY(!surfaceDifference(computeSurfaceOver(a, 41, box), computeSurfaceOver(a, 41, other)).valid());
  }

  void table4ModelPassesTheModelTester() {
    Table4Model model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 0);
    openDemo();
    const tuning::Table4Report rep =
        tuning::buildReport(doc().engine(), window_->session()->weinbergK(), window_->session()->walkTrials());
    model.setReport(rep);
    QCOMPARE(model.rowCount(), static_cast<int>(rep.rows.size()) + 1);
    QCOMPARE(model.data(model.index(0, Table4Model::FuzzyMean)).toString(),
             QString::number(rep.rows[0].fuzzy.meanCm, 'f', 2));
    model.setReport(rep);  // same shape: dataChanged only
    model.setReport(std::nullopt);
    QCOMPARE(model.rowCount(), 0);
  }

  void identicalModelsCompareToZero() {
    openDemo();
    window_->showPanel(MainWindow::Panel::Compare);
    compare().snapshotAsB();
    QVERIFY(refreshCompare());
    QVERIFY(compare().difference().valid());
    QCOMPARE(compare().difference().maxAbs, 0.0);
    QVERIFY2(compare().differenceLabel()->text().contains(QStringLiteral("max |B - A| = 0.00 cm")),
             qPrintable(compare().differenceLabel()->text()));
    // Both tables: the same numbers, and those of `stepfis report`'s builder.
    Table4Model* a = compare().tableModelA();
    Table4Model* b = compare().tableModelB();
    QVERIFY(a->rowCount() > 1);
    QCOMPARE(a->rowCount(), b->rowCount());
    for (int r = 0; r < a->rowCount(); ++r)
      for (int c = 0; c < Table4Model::ColumnCount; ++c)
        QCOMPARE(a->data(a->index(r, c)).toString(), b->data(b->index(r, c)).toString());
    QCOMPARE(compare().summaryTable()->item(3, 2)->text(), QStringLiteral("0.00"));
  }

  void loadedModelDiffersAndEditingABackToBGivesZero() {
    openDemo();
    window_->showPanel(MainWindow::Panel::Compare);
    const fis::Engine a = doc().engine();
    const int term = 3;
    const fis::Engine b = shiftedOutputTerm(a, term, 4.0);
    const QString file = path(QStringLiteral("model-b.json"));
    io::saveModel(b, file.toStdString());
    log_.openAnswer = file;
    compare().loadButton()->click();  // the window asks for the name, the view loads it
    QVERIFY2(log_.errors.isEmpty(), qPrintable(log_.errors.join('\n')));
    QVERIFY(compare().hasModelB());
    QVERIFY(refreshCompare());
    const double expected = independentMaxDifference(a, b, kSurfaceGridPoints);
    QVERIFY(expected > 0.5);
    QVERIFY(std::abs(compare().difference().maxAbs - expected) < 1e-9);
    QVERIFY2(
        compare().differenceLabel()->text().contains(QStringLiteral("max |B - A| = %1 cm").arg(expected, 0, 'f', 2)),
        qPrintable(compare().differenceLabel()->text()));
    QCOMPARE(compare().differenceMap()->colourScale(), compare().difference().maxAbs);
    // Table B is B's Table 4.
    const tuning::Table4Report repB =
        tuning::buildReport(b, window_->session()->weinbergK(), window_->session()->walkTrials());
    Table4Model* tb = compare().tableModelB();
    const int total = tb->rowCount() - 1;
    QCOMPARE(tb->data(tb->index(total, Table4Model::FuzzyDistance)).toString(),
             QString::number(repB.fuzzy.distanceM, 'f', 2));
    QVERIFY(
        tb->data(tb->index(total, Table4Model::FuzzyDistance)).toString() !=
        compare().tableModelA()->data(compare().tableModelA()->index(total, Table4Model::FuzzyDistance)).toString());

    // Edit A into B (one undo step): the difference vanishes; undo brings it back.
    const auto& p = b.output.terms[static_cast<std::size_t>(term)].params;
    doc().setTermParams(a.inputCount(), term, {p[0], p[1], p[2], p[3]});
    QVERIFY(
        QTest::qWaitFor([&] { return compare().difference().valid() && compare().difference().maxAbs == 0.0; }, 30000));
    doc().undoStack()->undo();
    QVERIFY(QTest::qWaitFor([&] { return std::abs(compare().difference().maxAbs - expected) < 1e-9; }, 30000));
    qInfo("compare: max |B - A| %.3f cm; worker %.1f ms, GUI-thread update %.2f ms (%d updates)", expected,
          compare().lastWorkMs(), compare().lastUpdateMs(), compare().updateCount());
  }

  void hiddenCompareTabDoesNoWork() {
    openDemo();
    compare().snapshotAsB();
    window_->showPanel(MainWindow::Panel::Surface);
    QTest::qWait(100);
    const int before = compare().updateCount();
    for (int k = 0; k < 5; ++k) doc().setRuleCell(0, 0, k % 2 == 0 ? 1 : 0);
    QTest::qWait(200);
    QCOMPARE(compare().updateCount(), before);
    window_->showPanel(MainWindow::Panel::Compare);  // shown: brought up to date once
    QVERIFY(QTest::qWaitFor([&] { return !compare().isBusy(); }, 60000));
    QCOMPARE(compare().updateCount(), before + 1);
  }

  void unreadableModelBChangesNothing() {
    openDemo();
    compare().snapshotAsB();
    const QString label = compare().modelBLabel();
    const QString bad = path(QStringLiteral("broken.json"));
    io::writeFileAtomically(bad.toStdString(), "{\"format\": \"stepfis-fis/1\", \"inputs\": [");
    log_.openAnswer = bad;
    compare().loadButton()->click();
    QCOMPARE(log_.errors.size(), 1);
    QVERIFY(log_.errors.front().contains(QStringLiteral("broken.json")));
    QCOMPARE(compare().modelBLabel(), label);
  }

  void appliedTuningBecomesModelB() {
    openDemo();
    const fis::Engine start = doc().engine();
    QVERIFY(!compare().hasModelBeforeTuning());
    QVERIFY(!compare().beforeTuningButton()->isEnabled());
    TuningPanel* panel = window_->tuningPanel();
    panel->maxEvaluationsBox()->setValue(300);
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    QVERIFY(panel->startTuning());
    QVERIFY(finished.wait(120000));
    QVERIFY(finished.front().front().toBool());
    QVERIFY(panel->applyResult());
    QVERIFY(compare().hasModelBeforeTuning());
    QVERIFY(compare().beforeTuningButton()->isEnabled());
    QVERIFY(compare().hasModelB());  // B was empty: it became the model before the tuning
    window_->showPanel(MainWindow::Panel::Compare);
    QVERIFY(refreshCompare());
    const double expected = independentMaxDifference(doc().engine(), start, kSurfaceGridPoints);
    QVERIFY(expected > 0.0);
    QVERIFY(std::abs(compare().difference().maxAbs - expected) < 1e-9);
    // Undo the tuning: A is the start model again, which B is.
    doc().undoStack()->undo();
    QVERIFY(refreshCompare());
    QCOMPARE(compare().difference().maxAbs, 0.0);
    // Undo does not count as a new tuning: B stays what it was.
    QVERIFY(compare().modelBLabel().contains(QStringLiteral("before the last tuning")));
  }

  void panelsAreKeyboardReachable() {
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_0, Qt::ControlModifier);
    QCOMPARE(window_->tabs()->currentWidget(), static_cast<QWidget*>(window_->compareView()));
    QTest::keyClick(window_.get(), Qt::Key_T, Qt::ControlModifier);
    QCOMPARE(window_->tabs()->currentWidget(), static_cast<QWidget*>(window_->trajectoryView()));
    QVERIFY(window_->showPanel(QStringLiteral("compare")));
    QCOMPARE(window_->tabs()->currentWidget(), static_cast<QWidget*>(window_->compareView()));
  }

  // --------------------------------------------------------- trajectory

  void trajectoryMatchesStepfisPdr() {
    openDemo();
    window_->showPanel(MainWindow::Panel::Trajectory);
    TrajectoryView* view = window_->trajectoryView();
    QVERIFY(waitForTrack());
    const TrajectoryResult& res = *view->model()->result();
    QVERIFY2(res.pdr.has_value(), qPrintable(res.error));
    QCOMPARE(res.name, QStringLiteral("free-course-1"));  // the first closed course is shown first
    const RecordingEntry& entry = window_->session()->entries()[static_cast<std::size_t>(view->currentRecording())];

    const QJsonObject cli = cliPdr(entry.path, window_->session()->modelPath());
    QVERIFY(!cli.isEmpty());
    const int cliSteps = cli.value(QStringLiteral("step_count")).toInt();
    const QJsonArray end = cli.value(QStringLiteral("end_position_m")).toArray();
    QCOMPARE(end.size(), 2);
    TrackPlot* plot = view->trackPlot();
    qInfo(
        "trajectory %s: %lld markers, chain %zu steps, CLI %d; end (%.4f, %.4f) vs CLI (%.4f, %.4f); worker %.1f ms, "
        "GUI update %.2f ms",
        qPrintable(res.name), static_cast<long long>(plot->markerCount()), entry.processed.steps.size(), cliSteps,
        plot->endPoint()->x(), plot->endPoint()->y(), end[0].toDouble(), end[1].toDouble(), res.runMs,
        view->lastUpdateMs());
    QVERIFY(cliSteps > 100);
    QCOMPARE(plot->markerCount(), static_cast<qsizetype>(cliSteps));
    QCOMPARE(plot->markerCount(), static_cast<qsizetype>(entry.processed.steps.size()));
    QCOMPARE(static_cast<qsizetype>(plot->trackPoints().size()), plot->markerCount() + 1);
    QVERIFY(std::abs(plot->endPoint()->x() - end[0].toDouble()) < 1e-9);
    QVERIFY(std::abs(plot->endPoint()->y() - end[1].toDouble()) < 1e-9);
    QVERIFY(view->summaryLabel()->text().contains(QStringLiteral("%1 steps").arg(cliSteps)));

    // The heading beside it: per sample (thinned) and one point per step.
    QCOMPARE(view->headingChart()->seriesCount(), 2);
    QCOMPARE(view->headingChart()->pointCount(1), plot->markerCount());

    // The simulated course: a true path that ends where the simulator says the walk ended.
    QVERIFY(plot->truePathPointCount() > 100);
    const io::Recording rec = io::readRecording(entry.path.toStdString());
    const auto truth = simulatedTruePath(rec.info);
    QVERIFY(truth.has_value());
    const auto& simEnd = rec.info.raw["simulator"]["end_position_m"];
    QVERIFY(std::hypot(truth->stepEnds.back().x - simEnd[0].get<double>(),
                       truth->stepEnds.back().y - simEnd[1].get<double>()) < 0.05);
    QVERIFY(std::abs(truth->lengthM - *rec.info.referenceDistanceM) < 0.05);

    // Colour by time: the scale spans the walk's step times.
    view->colourBox()->setCurrentIndex(1);
    QCOMPARE(plot->colourBy(), TrackPlot::ColourBy::Time);
    QVERIFY(plot->colourRange().second > plot->colourRange().first + 30.0);
  }

  // A calibration written into the profile changes the track although no file changed.
  void trajectoryFollowsACalibrationWrite() {
    QVERIFY(openSubjectAndModel(demoProfileCopy(QStringLiteral("trajectory-calibration.json"))));
    window_->showPanel(MainWindow::Panel::Trajectory);
    TrajectoryModel* m = window_->trajectoryView()->model();
    QVERIFY(waitForTrack());
    const double distance = m->result()->pdr->distanceM;
    const int runs = m->runCount();
    signal::SensorCalibration c = window_->session()->profile().calibration;
    for (double& k : c.accel.scale) k *= 1.05;  // other strengths, other step lengths
    QSignalSpy finished(window_->session(), &SubjectSession::reprocessFinished);
    QString error;
    QVERIFY(window_->session()->startCalibrationWrite(c, &error));
    QVERIFY(finished.wait(60000));
    QVERIFY(waitForTrack());
    QVERIFY(m->runCount() > runs);
    QVERIFY(subject::resolveCalibration(window_->session()->loadOptions().subject).value == c);
    const double after = m->result()->pdr->distanceM;
    qInfo("trajectory distance %.3f -> %.3f m after the accelerometer scale grew by 5 %%", distance, after);
    QVERIFY(std::abs(after - distance) > 0.01);
  }

  void trajectoryFollowsSelectionAndModelEdits() {
    openDemo();
    window_->showPanel(MainWindow::Panel::Trajectory);
    TrajectoryView* view = window_->trajectoryView();
    QVERIFY(waitForTrack());
    // Pick a marker walk in the subject panel: the track follows.
    const auto& entries = window_->session()->entries();
    int marker = -1;
    for (std::size_t k = 0; k < entries.size(); ++k)
      if (entries[k].info.kind == io::RecordingKind::Marker) marker = static_cast<int>(k);
    QVERIFY(marker >= 0);
    window_->subjectPanel()->selectRecording(marker);
    QVERIFY(waitForTrack());
    QCOMPARE(view->currentRecording(), marker);
    QCOMPARE(view->model()->result()->name, entries[static_cast<std::size_t>(marker)].name);
    QCOMPARE(view->trackPlot()->markerCount(),
             static_cast<qsizetype>(entries[static_cast<std::size_t>(marker)].processed.steps.size()));
    // A non-walk (calibration) selection keeps the current track.
    int calibration = -1;
    for (std::size_t k = 0; k < entries.size(); ++k)
      if (!entries[k].isWalk()) calibration = static_cast<int>(k);
    QVERIFY(calibration >= 0);
    window_->subjectPanel()->selectRecording(calibration);
    QCOMPARE(view->currentRecording(), marker);

    // Model edits: longer steps, a longer track; a burst of edits is debounced into few runs.
    const double before = view->model()->result()->pdr->distanceM;
    const int runs = view->model()->runCount();
    for (int k = 1; k <= 10; ++k) {
      fis::Engine e = doc().engine();
      // The inner output terms 0.5 cm longer per edit (the outer ones keep the range).
      for (std::size_t t = 1; t + 1 < e.output.terms.size(); ++t)
        for (double& v : e.output.terms[t].params) v += 0.5;
      doc().replaceEngine(std::move(e), QStringLiteral("longer"));  // back to back, as a drag's moves
    }
    QVERIFY(view->model()->isBusy());  // scheduled, not run on the GUI thread
    QVERIFY(waitForTrack());
    QVERIFY2(view->model()->result()->pdr.has_value(), qPrintable(view->model()->result()->error));
    const double after = view->model()->result()->pdr->distanceM;
    qInfo("trajectory: distance %.3f -> %.3f m after 10 edits, %d worker run(s)", before, after,
          view->model()->runCount() - runs);
    QVERIFY(after > before + 0.5);
    QCOMPARE(view->model()->runCount() - runs, 1);  // debounced: one run for the burst
  }

  void trajectoryWithoutSubjectSaysWhy() {
    TrajectoryView* view = window_->trajectoryView();
    QCOMPARE(view->trackPlot()->markerCount(), 0);
    QVERIFY(!view->model()->result().has_value());
  }
};

QTEST_MAIN(TestCompareTrajectory)
#include "test_compare_trajectory.moc"
