// The live fit on the model views and the calibration in the subject panel,
// driven through the real widgets offscreen:
// - the demo subject's steps on the surface panel's heat map (one point per
//   detected step, coloured by fuzzy - truth as an independent evaluation
//   says, following edits and undo) and in the 3-D view's point list;
// - rugs and histograms on the membership charts (one tick per step);
// - the calibration recordings run from the subject panel give the residuals
//   and parameters `stepfis calibrate ... --dry-run --json` prints, without
//   blocking the GUI thread; Write puts them into the profile and Restore
//   writes the previous values back.
// Offscreen (QT_QPA_PLATFORM=offscreen, STEPFIS_NO_GL=1).

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStatusBar>
#include <QProgressBar>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <filesystem>
#include <optional>

#include "app/main_window.h"
#include "app/message_sink.h"
#include "document/model_document.h"
#include "document/subject_session.h"
#include "fis/evaluator.h"
#include "gap_probe.h"
#include "io/model_file.h"
#include "io/subject_profile.h"
#include "models/step_points.h"
#include "scripted_sink.h"
#include "tuning/trial_data.h"
#include "views/calibration_panel.h"
#include "views/heat_map_view.h"
#include "views/live_fit_panel.h"
#include "views/membership_chart.h"
#include "views/membership_editor.h"
#include "views/residual_bars.h"
#include "views/subject_panel.h"
#include "views/surface_3d_view.h"
#include "views/surface_panel.h"
#include "views/variable_editor.h"
#include "workbench_fixture.h"

using namespace stepfis;
using namespace stepfis::ui;

namespace {

QString demoProfile() { return test::demoProfilePath(); }

bool sameColour(const QColor& a, const QColor& b, int tolerance) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

// What `stepfis calibrate TRIAD RECORDING --profile P --dry-run [--json]` prints.
QByteArray runCli(const QStringList& args, int* exitCode) {
  QProcess p;
  p.start(QStringLiteral(STEPFIS_CLI), args);
  if (!p.waitForFinished(60000)) return {};
  *exitCode = p.exitCode();
  return p.readAllStandardOutput();
}

}  // namespace

class TestModelSteps : public QObject, protected test::WorkbenchFixture {
  Q_OBJECT

 private:
  QString profileCopy_;  // the demo profile with absolute paths, in dir_ (Write may change it)

  void openDemo(const QString& profile) {
    QVERIFY(openSubjectAndModel(profile));
    QVERIFY(waitForLiveFit());
  }

  [[nodiscard]] int walkSteps() const {
    int n = 0;
    for (const auto& t : window_->session()->walkTrials()) n += t.stepCount();
    return n;
  }

  // Fuzzy - truth per step, evaluated here on the document's model.
  [[nodiscard]] std::vector<double> independentErrors() const {
    fis::Evaluator ev(window_->document()->engine());
    std::vector<double> out;
    for (const auto& t : window_->session()->walkTrials())
      for (std::size_t k = 0; k < t.steps.size(); ++k)
        out.push_back(ev.stepLength(t.steps[k].frequencyHz, t.steps[k].strengthG) - t.targetCm[k]);
    return out;
  }

  void checkPointColours() {
    const std::vector<double> errors = independentErrors();
    const auto& points = window_->surfacePanel()->heatMap()->points();
    QCOMPARE(points.size(), errors.size());
    for (std::size_t k = 0; k < points.size(); ++k)
      QVERIFY2(points[k].color == divergingErrorColor(errors[k]),
               qPrintable(QStringLiteral("step %1: error %2").arg(k).arg(errors[k])));
  }

 private slots:
  void initTestCase() {
    QVERIFY(prepareFixture());
    profileCopy_ = demoProfileCopy(QStringLiteral("demo-subject.json"));
  }

  void init() { createWindow(); }
  void cleanup() { destroyWindow(); }

  void noSubjectNoPoints() {
    SurfacePanel* s = window_->surfacePanel();
    QVERIFY(s->heatMap()->points().empty());
    QVERIFY(s->surface3d()->points().empty());
    QVERIFY(!s->stepsCheck()->isEnabled());
    for (int v = 0; v < window_->membershipEditor()->editorCount(); ++v)
      QVERIFY(window_->membershipEditor()->editor(v)->chart()->samples().empty());
  }

  void stepsOnHeatMapAndSurface() {
    openDemo(demoProfile());
    window_->showPanel(MainWindow::Panel::Surface);  // hidden, the panel waits with its points
    SurfacePanel* s = window_->surfacePanel();
    const int steps = walkSteps();
    QVERIFY(steps > 500);  // the demo subject: about 1000 detected steps
    QCOMPARE(static_cast<int>(s->heatMap()->points().size()), steps);
    QCOMPARE(static_cast<int>(s->surface3d()->points().size()), steps);
    QCOMPARE(static_cast<int>(s->stepPoints().size()), steps);
    checkPointColours();

    // The panels agree: the fuzzy lengths are the live table's.
    const auto& report = window_->liveFitPanel()->report();
    QVERIFY(report.has_value());
    std::size_t k = 0;
    for (const auto& row : report->rows)
      for (double len : row.fuzzy.lengthsCm) QCOMPARE(s->stepPoints().at(k++).fuzzyCm, len);
    QCOMPARE(k, s->stepPoints().size());

    // 3-D height: the truth (the gap to the surface is the error), or on the surface.
    QVERIFY(s->truthHeightCheck()->isChecked());
    int withTruth = 0;
    for (std::size_t i = 0; i < s->stepPoints().size(); ++i) {
      const StepPoint& p = s->stepPoints()[i];
      const double z = s->surface3d()->points()[i].z;
      if (std::isfinite(p.truthCm)) {
        ++withTruth;
        QCOMPARE(z, p.truthCm);
      } else {
        QCOMPARE(z, p.fuzzyCm);
      }
    }
    QVERIFY(withTruth > 0);
    s->truthHeightCheck()->setChecked(false);
    for (std::size_t i = 0; i < s->stepPoints().size(); ++i)
      QCOMPARE(s->surface3d()->points()[i].z, s->stepPoints()[i].fuzzyCm);

    // The points are painted where they are: the last one drawn shows its colour at its centre.
    window_->showPanel(MainWindow::Panel::Surface);
    QCoreApplication::processEvents();
    const HeatMapPoint last = s->heatMap()->points().back();
    const QImage shot = s->heatMap()->grab().toImage();
    const QPointF at = s->heatMap()->toWidget(last.x, last.y) * shot.devicePixelRatio();
    const QColor seen = shot.pixelColor(at.toPoint());
    QVERIFY2(sameColour(seen, last.color, 8), qPrintable(QStringLiteral("pixel %1 vs point %2")
                                                             .arg(seen.name(), last.color.name())));

    // Toggle off and on.
    s->stepsCheck()->setChecked(false);
    QVERIFY(s->heatMap()->points().empty());
    QVERIFY(s->surface3d()->points().empty());
    s->stepsCheck()->setChecked(true);
    QCOMPARE(static_cast<int>(s->heatMap()->points().size()), steps);
  }

  void pointsFollowModelEditsAndUndo() {
    openDemo(demoProfile());
    window_->showPanel(MainWindow::Panel::Surface);
    const auto colours = [this] {
      std::vector<QRgb> c;
      for (const HeatMapPoint& p : window_->surfacePanel()->heatMap()->points()) c.push_back(p.color.rgb());
      return c;
    };
    const std::vector<QRgb> before = colours();
    // Lengthen the middle step-length term by 10 cm: every step it covers gets another error.
    ModelDocument* doc = window_->document();
    const int out = doc->variableCount() - 1;
    std::array<double, 4> p = doc->variable(out).terms.at(3).params;
    for (double& v : p) v += 10.0;
    doc->setTermParams(out, 3, p);
    QVERIFY(colours() != before);
    checkPointColours();
    doc->undoStack()->undo();
    QVERIFY(colours() == before);
    checkPointColours();
  }

  void rugsAndHistogramsOnMembershipCharts() {
    openDemo(demoProfile());
    MembershipEditor* m = window_->membershipEditor();
    QCOMPARE(m->editorCount(), 3);
    const auto trials = window_->session()->walkTrials();
    std::vector<double> f, s, truth;
    for (const auto& t : trials) {
      for (const auto& st : t.steps) {
        f.push_back(st.frequencyHz);
        s.push_back(st.strengthG);
      }
      for (double c : t.targetCm)
        if (std::isfinite(c)) truth.push_back(c);
    }
    const std::array<const std::vector<double>*, 3> expected{&f, &s, &truth};
    for (int v = 0; v < 3; ++v) {
      MembershipChart* chart = m->editor(v)->chart();
      const std::vector<double>& want = *expected[static_cast<std::size_t>(v)];
      QCOMPARE(chart->samples(), want);
      const fis::Variable& var = window_->document()->variable(v);
      int inside = 0;
      for (double x : want) inside += x >= var.min && x <= var.max ? 1 : 0;
      QCOMPARE(chart->rugTickCount(), inside);  // one tick per step inside the axis
      int binned = 0;
      for (int c : chart->histogram()) binned += c;
      QCOMPARE(binned, inside);
      QCOMPARE(static_cast<int>(chart->histogram().size()), MembershipChart::kHistogramBins);
      (void)chart->grab();  // paints rug and histogram
    }
    QCOMPARE(static_cast<int>(m->editor(0)->chart()->samples().size()), walkSteps());  // ticks: those inside 0.6 .. 3 Hz
    m->stepsCheck()->setChecked(false);
    for (int v = 0; v < 3; ++v) QVERIFY(m->editor(v)->chart()->samples().empty());
    m->stepsCheck()->setChecked(true);
    QCOMPARE(m->editor(1)->chart()->samples(), s);
  }

  // The acceptance check: the panel's residuals are those `stepfis calibrate` prints.
  void calibrationResidualsMatchTheCli_data() {
    QTest::addColumn<QString>("triad");
    QTest::newRow("accel") << QStringLiteral("accel");
    QTest::newRow("gyro") << QStringLiteral("gyro");
  }

  void calibrationResidualsMatchTheCli() {
    QFETCH(QString, triad);
    openDemo(demoProfile());  // read only here: nothing is written
    CalibrationPanel* cal = window_->subjectPanel()->calibrationPanel();
    QComboBox* box = cal->recordingBox();
    QCOMPARE(box->count(), 2);  // the demo subject's accel and gyro calibration recordings
    int index = -1;
    for (int i = 0; i < box->count(); ++i)
      if (QFileInfo(box->itemData(i).toString()).completeBaseName() == triad + QStringLiteral("-calibration")) index = i;
    QVERIFY(index >= 0);
    box->setCurrentIndex(index);
    const QString recording = box->itemData(index).toString();

    QSignalSpy done(cal, &CalibrationPanel::calibrationFinished);
    test::GapProbe idle;  // the machine's own scheduling noise, for comparison
    idle.start();
    QTest::qWait(300);
    idle.timer.stop();
    qInfo("idle GUI timer gap over 300 ms: %lld ms", idle.maxGap);
    test::GapProbe probe;
    probe.start();
    QTest::mouseClick(cal->runButton(), Qt::LeftButton);
    // Still running when the click returns: the fit is on a worker thread (the
    // GUI thread's milliseconds are measured by bench/gui_latency, not here).
    QVERIFY(cal->isRunning());
    QVERIFY(!cal->runButton()->isEnabled());
    QVERIFY(done.wait(60000));
    QTest::qWait(40);  // so that the probe ticks once after the last handler
    probe.timer.stop();
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    QVERIFY(cal->outcome() && cal->outcome()->ok);
    qInfo("calibrate %s: worker %.3f s, longest panel handler %.2f ms, largest GUI timer gap %lld ms",
          qPrintable(triad), cal->outcome()->seconds, cal->longestGuiHandlerMs(), probe.maxGap);

    int code = -1;
    const QByteArray json = runCli({QStringLiteral("calibrate"), triad, recording, QStringLiteral("--profile"), demoProfile(),
                                    QStringLiteral("--dry-run"), QStringLiteral("--json")},
                                   &code);
    QCOMPARE(code, 0);
    const QJsonObject cli = QJsonDocument::fromJson(json).object();
    QVERIFY2(!cli.isEmpty(), json.constData());
    const signal::CalibrationFit& fit = cal->outcome()->fit;
    const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); };
    QVERIFY(close(fit.rmsPercent, cli[QStringLiteral("residual_rms_percent")].toDouble()));
    QVERIFY(close(fit.maxAbsPercent, cli[QStringLiteral("residual_max_percent")].toDouble()));
    QVERIFY(close(fit.rmsPercentBefore, cli[QStringLiteral("raw_rms_percent")].toDouble()));
    QCOMPARE(fit.iterations, cli[QStringLiteral("iterations")].toInt());
    const QJsonArray segs = cli[QStringLiteral("segments")].toArray();
    QCOMPARE(static_cast<int>(fit.segments.size()), static_cast<int>(segs.size()));
    QCOMPARE(cal->residualBars()->barCount(), static_cast<int>(segs.size()));
    const double toUnit = triad == QStringLiteral("accel") ? 10.0 : cli[QStringLiteral("reference")].toDouble() / 100.0;
    for (int i = 0; i < segs.size(); ++i) {
      const double cliResidual = segs[i].toObject()[QStringLiteral("residual_percent")].toDouble();
      QVERIFY(close(fit.residualPercent[static_cast<std::size_t>(i)], cliResidual));
      QVERIFY(close(cal->residualBars()->estimated()[static_cast<std::size_t>(i)], cliResidual * toUnit));
    }
    const QJsonObject c = cli[QStringLiteral("calibration")].toObject();
    for (int a = 0; a < 3; ++a) {
      const auto ax = static_cast<std::size_t>(a);
      QVERIFY(close(fit.calibration.scale[ax], c[QStringLiteral("scale")].toArray()[a].toDouble()));
      QVERIFY(close(fit.calibration.bias[ax], c[QStringLiteral("bias")].toArray()[a].toDouble()));
      QVERIFY(close(fit.calibration.nonorthogonalDeg[ax], c[QStringLiteral("nonorthogonal_deg")].toArray()[a].toDouble()));
      // The table shows them (6 decimals for scale and bias, as the CLI prints them).
      QCOMPARE(cal->parameterTable()->item(a, CalibrationPanel::Estimated)->text(),
               QString::number(c[QStringLiteral("scale")].toArray()[a].toDouble(), 'f', 6));
    }

    // The printed line: "residual |u| - reference: rms X %, max Y %" appears in the panel as printed.
    const QByteArray text = runCli({QStringLiteral("calibrate"), triad, recording, QStringLiteral("--profile"), demoProfile(),
                                    QStringLiteral("--dry-run")},
                                   &code);
    QCOMPARE(code, 0);
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("rms ([0-9.]+) %, max ([0-9.]+) %")).match(QString::fromUtf8(text));
    QVERIFY2(m.hasMatch(), text.constData());
    qInfo("stepfis calibrate %s: rms %s %%, max %s %%", qPrintable(triad), qPrintable(m.captured(1)), qPrintable(m.captured(2)));
    const QString label = cal->summaryLabel()->text();
    QVERIFY2(label.contains(QStringLiteral("rms <b>%1 %</b>, max %2 %").arg(m.captured(1), m.captured(2))), qPrintable(label));
    QVERIFY(log_.errors.isEmpty());

    // STEPFIS_SCREENSHOT_DIR=docs/screenshots refreshes the subject panel's picture (after the accel run).
    const QString shots = qEnvironmentVariable("STEPFIS_SCREENSHOT_DIR");
    if (!shots.isEmpty() && triad == QStringLiteral("accel")) {
      window_->resize(1400, 900);
      window_->showPanel(MainWindow::Panel::Subject);
      QCoreApplication::processEvents();
      QVERIFY(window_->renderScreenshot().save(QDir(shots).filePath(QStringLiteral("subject.png")), "PNG"));
    }
  }

  void writeIntoProfileAndRestore() {
    // The shipped profile holds what `stepfis calibrate` wrote from this very
    // recording; start from an uncalibrated accelerometer so the write shows.
    io::SubjectProfile original = io::loadProfile(profileCopy_.toStdString());
    original.calibration.accel = signal::TriadCalibration{};
    io::saveProfile(original, profileCopy_.toStdString());
    openDemo(profileCopy_);
    CalibrationPanel* cal = window_->subjectPanel()->calibrationPanel();
    QString error;
    QVERIFY(!cal->writeToProfile(&error));  // nothing estimated yet
    QVERIFY(!error.isEmpty());
    QComboBox* box = cal->recordingBox();
    for (int i = 0; i < box->count(); ++i)
      if (box->itemText(i).startsWith(QStringLiteral("accel-calibration"))) box->setCurrentIndex(i);
    QSignalSpy done(cal, &CalibrationPanel::calibrationFinished);
    QVERIFY(cal->startCalibration());
    QVERIFY(!cal->startCalibration());  // one at a time
    QVERIFY(done.wait(60000));
    const signal::TriadCalibration estimated = cal->outcome()->fit.calibration;
    QVERIFY(!(estimated == original.calibration.accel));
    QVERIFY(std::abs(estimated.bias[0] - 0.0506) < 0.002);  // the simulator's accel x bias (recording sidecar)
    QSignalSpy trialData(window_->session(), &SubjectSession::trialDataChanged);

    window_->showPanel(MainWindow::Panel::Subject);  // where the user clicks Write
    QVERIFY(cal->writeButton()->isVisible());
    QVERIFY(cal->writeButton()->isEnabled());
    QSignalSpy writtenSpy(cal, &CalibrationPanel::profileWritten);
    SubjectSession* session = window_->session();
    const std::vector<tuning::TrialData> trialsBefore = session->walkTrials();
    // The GUI thread's share of a write: the click (save, start the worker)
    // and, once the worker is done, the adoption with every receiver of the
    // session's signals (these connections run after all the others).
    // (calibrationChanged's other receiver, the trajectory model, only starts its worker.)
    test::GapProbe probe;
    QElapsedTimer stage;
    qint64 afterRecordingsNs = 0, afterTrialDataNs = 0, adoptionNs = 0;
    qint64 adoptedAt = 0;  // ms after the probe started
    connect(session, &SubjectSession::calibrationChanged, this, [&] {
      stage.start();
      adoptedAt = probe.clock.elapsed();
    });
    connect(session, &SubjectSession::recordingsChanged, this, [&] { afterRecordingsNs = stage.nsecsElapsed(); });
    connect(session, &SubjectSession::trialDataChanged, this, [&] { afterTrialDataNs = stage.nsecsElapsed(); });
    connect(session, &SubjectSession::reprocessFinished, this, [&] { adoptionNs = stage.nsecsElapsed(); });
    test::GapProbe idle;  // the machine's own scheduling noise, for comparison
    idle.start();
    QTest::qWait(300);
    idle.timer.stop();
    probe.start();
    QElapsedTimer writing;
    writing.start();
    QTest::mouseClick(cal->writeButton(), Qt::LeftButton);
    const qint64 clickNs = writing.nsecsElapsed();
    // The file holds the new triad at once; the recordings are processed again on the worker.
    QVERIFY(io::loadProfile(profileCopy_.toStdString()).calibration.accel == estimated);
    QVERIFY(session->isReprocessing());
    QVERIFY(cal->isWriting());
    QVERIFY(!(session->profile().calibration.accel == estimated));  // not adopted yet
    QCOMPARE(trialData.count(), 0);
    QVERIFY(!cal->writeButton()->isEnabled());  // the profile holds it already
    // The busy indicator.
    QVERIFY(window_->reprocessIndicator()->isVisible());
    QVERIFY2(window_->statusBar()->currentMessage().startsWith(QStringLiteral("Processing the recordings again")),
             qPrintable(window_->statusBar()->currentMessage()));
    QVERIFY(writtenSpy.wait(60000));
    QTest::qWait(40);
    probe.timer.stop();
    QCOMPARE(writtenSpy.takeFirst().at(0).toBool(), false);
    QVERIFY(!session->isReprocessing());
    QVERIFY(!window_->reprocessIndicator()->isVisible());
    QVERIFY2(window_->statusBar()->currentMessage().startsWith(QStringLiteral("Recordings processed again")),
             qPrintable(window_->statusBar()->currentMessage()));
    qInfo("Write into profile (%d recordings processed again on the worker): %lld ms in all; GUI thread: click "
          "(save + start) %.2f ms, adoption %.2f ms (recordingsChanged receivers %.2f ms, trialDataChanged receivers "
          "%.2f ms); longest panel handler %.2f ms; largest GUI timer gap %lld ms, ending %lld ms after the click (the "
          "adoption began at %lld ms; idle just before: %lld ms)",
          static_cast<int>(session->entries().size()), writing.elapsed(), static_cast<double>(clickNs) / 1e6,
          static_cast<double>(adoptionNs) / 1e6, static_cast<double>(afterRecordingsNs) / 1e6,
          static_cast<double>(afterTrialDataNs - afterRecordingsNs) / 1e6, cal->longestGuiHandlerMs(), probe.maxGap,
          probe.maxGapEnd, adoptedAt, idle.maxGap);
    // The adopted data is what the chain gives with the new calibration, computed here.
    const std::vector<tuning::TrialData> adopted = session->walkTrials();
    const QString differs = test::stepDifference(
        adopted, test::walksOf(SubjectSession::reprocess(io::loadProfile(profileCopy_.toStdString()), test::entryPaths(*session))));
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
    const bool changed = !test::stepDifference(adopted, trialsBefore).isEmpty();
    QVERIFY(changed);  // the new accelerometer calibration changed the strengths
    QCOMPARE(trialData.count(), 1);  // the recordings were processed again
    const io::SubjectProfile written = io::loadProfile(profileCopy_.toStdString());
    QVERIFY(written.calibration.accel == estimated);
    QVERIFY(written.calibration.gyro == original.calibration.gyro);  // the other triad is kept
    QCOMPARE(written.trials, original.trials);
    QCOMPARE(written.id, original.id);
    QVERIFY(window_->session()->profile().calibration.accel == estimated);
    // The table now shows the written values as the profile's.
    QCOMPARE(cal->parameterTable()->item(0, CalibrationPanel::Profile)->text(),
             cal->parameterTable()->item(0, CalibrationPanel::Estimated)->text());

    QVERIFY(cal->restoreButton()->isEnabled());
    QTest::mouseClick(cal->restoreButton(), Qt::LeftButton);
    QVERIFY(cal->isWriting());
    QVERIFY(writtenSpy.wait(60000));
    QCOMPARE(writtenSpy.takeFirst().at(0).toBool(), true);
    const io::SubjectProfile restored = io::loadProfile(profileCopy_.toStdString());
    QVERIFY(restored.calibration == original.calibration);
    QVERIFY(window_->session()->profile().calibration == original.calibration);
    QVERIFY(!cal->restoreButton()->isEnabled());
    QVERIFY(cal->writeButton()->isEnabled());  // the estimate differs from the profile again
    QVERIFY(log_.errors.isEmpty());
  }

  // Accelerometer written, then the gyroscope fitted and written while the
  // recordings may still be processed for the first: the file and the session
  // end with both triads; Restore undoes only the newest write.
  void writingBothTriadsQuicklyKeepsBoth() {
    const QString profile = demoProfileCopy(QStringLiteral("both-triads.json"));
    io::SubjectProfile original = io::loadProfile(profile.toStdString());
    original.calibration = signal::SensorCalibration{};  // both uncalibrated
    io::saveProfile(original, profile.toStdString());
    openDemo(profile);
    window_->showPanel(MainWindow::Panel::Subject);
    CalibrationPanel* cal = window_->subjectPanel()->calibrationPanel();
    SubjectSession* session = window_->session();
    const auto fit = [&](const QString& prefix) -> std::optional<signal::TriadCalibration> {
      QComboBox* box = cal->recordingBox();
      for (int i = 0; i < box->count(); ++i)
        if (box->itemText(i).startsWith(prefix)) box->setCurrentIndex(i);
      QSignalSpy done(cal, &CalibrationPanel::calibrationFinished);
      if (!cal->startCalibration() || !done.wait(60000) || !cal->outcome()->ok) return std::nullopt;
      return cal->outcome()->fit.calibration;
    };
    const auto accel = fit(QStringLiteral("accel-calibration"));
    QVERIFY(accel.has_value());
    QSignalSpy adopted(session, &SubjectSession::calibrationChanged);
    QSignalSpy written(cal, &CalibrationPanel::profileWritten);
    QString error;
    QVERIFY2(cal->writeToProfile(&error), qPrintable(error));
    QVERIFY(cal->runButton()->isEnabled());  // the next fit need not wait for the reprocessing
    const auto gyro = fit(QStringLiteral("gyro-calibration"));
    QVERIFY(gyro.has_value());
    const bool overlapped = session->isReprocessing();
    QVERIFY2(cal->writeToProfile(&error), qPrintable(error));
    QVERIFY(QTest::qWaitFor([&] { return !session->isReprocessing(); }, 60000));
    QTest::qWait(50);
    qInfo("second write %s the first one's reprocessing", overlapped ? "overlapped" : "came after");
    QCOMPARE(adopted.count(), overlapped ? 1 : 2);
    QCOMPARE(written.count(), overlapped ? 1 : 2);
    const io::SubjectProfile both = io::loadProfile(profile.toStdString());
    QVERIFY(both.calibration.accel == *accel);
    QVERIFY(both.calibration.gyro == *gyro);
    QVERIFY(session->profile().calibration == both.calibration);
    QVERIFY(!cal->writeButton()->isEnabled());  // the profile holds the estimate
    // Restore: the gyroscope as before, the accelerometer stays.
    QVERIFY(cal->restorePrevious(&error));
    QVERIFY(QTest::qWaitFor([&] { return !session->isReprocessing(); }, 60000));
    const io::SubjectProfile restored = io::loadProfile(profile.toStdString());
    QVERIFY(restored.calibration.accel == *accel);
    QVERIFY(restored.calibration.gyro == original.calibration.gyro);
    QVERIFY(session->profile().calibration == restored.calibration);
    QVERIFY(log_.errors.isEmpty());
  }
};

QTEST_MAIN(TestModelSteps)
#include "test_model_steps.moc"
