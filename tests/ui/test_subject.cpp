// The subject side of the workbench driven like a user: the demo subject opened (the live
// table must show what `stepfis report` prints), recordings dropped on the
// subject panel (a malformed one changes nothing), F5, the recording view,
// a tuning run to completion, a cancelled one, apply + undo, and a C header
// exported from the panel and compiled with gcc -std=c99.
// Offscreen (QT_QPA_PLATFORM=offscreen, STEPFIS_NO_GL=1).

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QToolButton>
#include <QLineEdit>
#include <QListWidget>
#include <QGroupBox>
#include <QSignalSpy>
#include <QStatusBar>
#include <QProgressBar>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTreeWidget>
#include <QtTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "app/main_window.h"
#include "app/message_sink.h"
#include "document/model_document.h"
#include "document/subject_session.h"
#include "gap_probe.h"
#include "io/model_file.h"
#include "io/recording_reader.h"
#include "io/subject_profile.h"
#include "scripted_sink.h"
#include "signal/mounting.h"
#include "signal/sensor_calibration.h"
#include "tuning/recommended_options.h"
#include "tuning/table_report.h"
#include "tuning/trial_loader.h"
#include "tuning/tune_options_check.h"
#include "tuning/walk_coverage.h"
#include "tuning/walk_selection.h"
#include "tuning/weinberg.h"
#include "document/tuning_run.h"
#include "tuning/cross_validation.h"
#include "tuning/progress.h"
#include "views/export_panel.h"
#include "views/heat_map_view.h"
#include "views/live_fit_panel.h"
#include "views/recording_view.h"
#include "views/subject_panel.h"
#include "views/time_series_chart.h"
#include "views/tuning_panel.h"
#include "workbench_fixture.h"

using namespace stepfis;
using namespace stepfis::ui;

namespace {

const QString kSource = QStringLiteral(STEPFIS_SOURCE_DIR);
QString demoProfile() { return test::demoProfilePath(); }
QString demoRecording(const QString& stem) { return kSource + QStringLiteral("/recordings/demo-subject/") + stem; }

// The cells of the Markdown table rows `stepfis report` prints (toMarkdown).
QList<QStringList> markdownRows(const std::string& markdown, const QString& firstCellPrefix) {
  QList<QStringList> rows;
  for (const QString& line : QString::fromStdString(markdown).split(QLatin1Char('\n'))) {
    if (!line.startsWith(QStringLiteral("| "))) continue;
    QStringList cells = line.split(QLatin1Char('|'));
    cells.removeFirst();
    cells.removeLast();
    for (QString& c : cells) c = c.trimmed();
    if (cells.front().startsWith(firstCellPrefix)) rows << cells;
  }
  return rows;
}

// Drops files on a widget as a file manager would.
void dropFiles(QWidget* target, const QStringList& paths) {
  QMimeData mime;
  QList<QUrl> urls;
  for (const QString& p : paths) urls << QUrl::fromLocalFile(p);
  mime.setUrls(urls);
  const QPointF at(target->width() / 2.0, target->height() / 2.0);
  QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &enter);
  QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(target, &drop);
}

QString modelJson(const ModelDocument* doc) { return QString::fromStdString(io::modelToJson(doc->engine())); }

}  // namespace

class TestSubject : public QObject, protected test::WorkbenchFixture {
  Q_OBJECT

 private:
  void openDemo() {
    QVERIFY(openSubjectAndModel());
    QVERIFY(waitForLiveFit());
  }

 private slots:
  void initTestCase() { QVERIFY(prepareFixture()); }
  void init() { createWindow(); }
  void cleanup() { destroyWindow(); }

  void subjectPanelListsTheProfile() {
    openDemo();
    const io::SubjectProfile profile = io::loadProfile(demoProfile().toStdString());
    QTableWidget* t = window_->subjectPanel()->table();
    QCOMPARE(t->rowCount(), static_cast<int>(profile.trials.size()));
    for (int r = 0; r < t->rowCount(); ++r) {
      const io::Recording rec = io::readRecording(
          io::resolveProfilePath(demoProfile().toStdString(), profile.trials[static_cast<std::size_t>(r)]));
      QCOMPARE(t->item(r, SubjectPanel::Name)->text(), QString::fromStdString(rec.stem()));
      QCOMPARE(t->item(r, SubjectPanel::Kind)->text(), QString::fromStdString(std::string(io::recordingKindName(rec.info.kind))));
      if (rec.info.markerStepLengthCm)
        QCOMPARE(t->item(r, SubjectPanel::Marker)->text(), QString::number(*rec.info.markerStepLengthCm, 'f', 1));
    }
    QVERIFY(window_->subjectPanel()->profileLabel()->text().contains(QStringLiteral("demo-subject")));
    QVERIFY(log_.errors.isEmpty());
  }

  // The acceptance check: the live table shows the numbers `stepfis report`
  // prints, as the core computes them from the same files.
  void liveTableMatchesStepfisReport() {
    openDemo();
    const std::filesystem::path profileFile = demoProfile().toStdString();
    const io::SubjectProfile profile = io::loadProfile(profileFile);
    const tuning::LoadOptions options = tuning::loadOptionsFor(profile);
    std::vector<tuning::TrialData> trials;
    for (const auto& p : tuning::profileTrials(profile, profileFile)) trials.push_back(tuning::loadTrial(p, options));
    const double k = profile.weinbergK ? *profile.weinbergK : tuning::fitWeinberg(trials).k;
    const fis::Engine model = io::loadModel(window_->session()->modelPath().toStdString());
    const std::string md = tuning::toMarkdown(tuning::buildReport(model, k, trials));

    const QList<QStringList> rows = markdownRows(md, QString());
    QList<QStringList> trialRows;
    QStringList total;
    for (const QStringList& r : rows) {
      if (!r.front().isEmpty() && r.front().front().isDigit()) trialRows << r;
      if (r.front() == QStringLiteral("Total")) total = r;
    }
    QTableWidget* t = window_->liveFitPanel()->table();
    QCOMPARE(static_cast<int>(trialRows.size()), static_cast<int>(trials.size()));
    QCOMPARE(t->rowCount(), static_cast<int>(trialRows.size()) + 1);
    for (int r = 0; r < static_cast<int>(trialRows.size()); ++r)
      for (int c = 0; c <= LiveFitPanel::WeinbergDistance; ++c)
        QCOMPARE(t->item(r, c)->text(), trialRows[r][c]);
    const int tr = t->rowCount() - 1;
    QCOMPARE(t->item(tr, LiveFitPanel::RefSteps)->text(), total[1]);
    QCOMPARE(t->item(tr, LiveFitPanel::EstSteps)->text(), total[2]);
    QCOMPARE(t->item(tr, LiveFitPanel::RefDistance)->text(), total[8]);
    QCOMPARE(t->item(tr, LiveFitPanel::FuzzyDistance)->text(), total[9]);
    QCOMPARE(t->item(tr, LiveFitPanel::WeinbergDistance)->text(), total[10]);

    // The error lines.
    QTableWidget* e = window_->liveFitPanel()->errorTable();
    const QStringList errorLabels{QStringLiteral("total distance error (%)"), QStringLiteral("mean per-trial distance error (%)"),
                                  QStringLiteral("max per-trial mean step error (cm)"), QStringLiteral("per-step RMSE (cm)")};
    for (int r = 0; r < errorLabels.size(); ++r) {
      const QList<QStringList> line = markdownRows(md, errorLabels[r]);
      QCOMPARE(line.size(), 1);
      QCOMPARE(e->item(r, 0)->text(), line[0][1]);
      QCOMPARE(e->item(r, 1)->text(), line[0][2]);
    }
    // Every detected step is a point on the heat map.
    int steps = 0;
    for (const auto& tr2 : trials) steps += tr2.stepCount();
    QCOMPARE(static_cast<int>(window_->liveFitPanel()->heatMap()->points().size()), steps);
  }

  void liveTableFollowsEditsWithoutReextracting() {
    openDemo();
    LiveFitPanel* live = window_->liveFitPanel();
    const auto means = [live] {
      QStringList m;
      for (int r = 0; r < live->table()->rowCount(); ++r) m << live->table()->item(r, LiveFitPanel::FuzzyMean)->text();
      return m;
    };
    const QStringList before = means();
    const int evals = live->evaluations();
    // Shift the middle step-length term by 10 cm.
    ModelDocument* doc = window_->document();
    const int out = doc->variableCount() - 1;
    std::array<double, 4> p = doc->variable(out).terms.at(3).params;
    for (double& v : p) v += 10.0;
    QElapsedTimer editClock;
    editClock.start();
    doc->setTermParams(out, 3, p);
    const double editMs = static_cast<double>(editClock.nsecsElapsed()) / 1e6;
    QVERIFY(live->isBusy());  // scheduled on the worker, not run on the GUI thread
    QVERIFY(waitForLiveFit());
    QCOMPARE(live->evaluations(), evals + 1);  // one fuzzy re-evaluation per change
    QVERIFY(means() != before);
    // Three quick edits while the worker runs: the table ends on the last, the middle one is skipped.
    for (int i = 0; i < 3; ++i) {
      for (double& v : p) v += 1.0;
      doc->setTermParams(out, 3, p);
    }
    QVERIFY(waitForLiveFit());
    QVERIFY(live->evaluations() <= evals + 4);
    const QStringList afterThree = means();
    const std::vector<tuning::TrialData> walks = window_->session()->walkTrials();
    QElapsedTimer reportClock;
    reportClock.start();
    const tuning::Table4Report direct = tuning::buildReport(doc->engine(), window_->session()->weinbergK(), walks);
    qInfo("one edit's modelChanged handlers on the GUI thread: %.1f ms; the live fit's table (now on a worker): %.1f ms",
          editMs, static_cast<double>(reportClock.nsecsElapsed()) / 1e6);
    QCOMPARE(live->report()->rows.size(), direct.rows.size());
    for (std::size_t r = 0; r < direct.rows.size(); ++r)
      QCOMPARE(live->report()->rows[r].fuzzy.meanCm, direct.rows[r].fuzzy.meanCm);
    for (int i = 0; i < 4; ++i) doc->undoStack()->undo();
    QVERIFY(waitForLiveFit());
    QCOMPARE(means(), before);
    QVERIFY(afterThree != before);
  }

  void malformedDropShowsReaderMessageAndChangesNothing() {
    openDemo();
    // A recording whose CSV has a broken line.
    QFile::copy(demoRecording(QStringLiteral("design-60cm-1.5hz.json")), path(QStringLiteral("broken.json")));
    QFile src(demoRecording(QStringLiteral("design-60cm-1.5hz.csv")));
    QVERIFY(src.open(QIODevice::ReadOnly));
    QByteArray csv = src.readAll();
    const qsizetype third = csv.indexOf('\n', csv.indexOf('\n', csv.indexOf('\n') + 1) + 1);
    csv.insert(third + 1, "0.5,abc,1,2\n");
    QFile dst(path(QStringLiteral("broken.csv")));
    QVERIFY(dst.open(QIODevice::WriteOnly));
    dst.write(csv);
    dst.close();
    QString readerMessage;
    try {
      (void)io::readRecording(path(QStringLiteral("broken.csv")).toStdString());
      QFAIL("the reader accepted a malformed recording");
    } catch (const std::exception& e) {
      readerMessage = QString::fromStdString(e.what());
    }
    const auto entries = window_->session()->entries().size();
    const QString table = modelJson(window_->document());
    const quint64 revision = window_->document()->revision();
    const int evals = window_->liveFitPanel()->evaluations();
    const int rows = window_->subjectPanel()->table()->rowCount();

    dropFiles(window_->subjectPanel(), {path(QStringLiteral("broken.csv")), path(QStringLiteral("broken.json"))});

    QCOMPARE(log_.errors.size(), 1);  // one message for the pair
    QVERIFY2(log_.errors[0].contains(readerMessage), qPrintable(log_.errors[0]));
    QCOMPARE(window_->session()->entries().size(), entries);
    QCOMPARE(window_->subjectPanel()->table()->rowCount(), rows);
    QCOMPARE(window_->document()->revision(), revision);
    QCOMPARE(modelJson(window_->document()), table);
    QCOMPARE(window_->liveFitPanel()->evaluations(), evals);
  }

  void goodDropAddsARecordingAndAWalk() {
    openDemo();
    for (const QString& ext : {QStringLiteral(".csv"), QStringLiteral(".json")})
      QVERIFY(QFile::copy(demoRecording(QStringLiteral("validation-61cm-1") + ext), path(QStringLiteral("extra-61cm") + ext)));
    const auto entries = window_->session()->entries().size();
    const int liveRows = window_->liveFitPanel()->table()->rowCount();
    dropFiles(window_->subjectPanel(), {path(QStringLiteral("extra-61cm.json"))});
    QVERIFY(waitForLiveFit());
    QVERIFY2(log_.errors.isEmpty(), qPrintable(log_.errors.join('\n')));
    QCOMPARE(window_->session()->entries().size(), entries + 1);
    QCOMPARE(window_->liveFitPanel()->table()->rowCount(), liveRows + 1);
    QVERIFY(window_->subjectPanel()->table()->item(static_cast<int>(entries), 0)->text().contains(QStringLiteral("added")));
    // The same file again is refused, with a message.
    dropFiles(window_->subjectPanel(), {path(QStringLiteral("extra-61cm.csv"))});
    QCOMPARE(log_.errors.size(), 1);
    QCOMPARE(window_->session()->entries().size(), entries + 1);
  }

  // A vendor file dropped onto the subject panel is imported into the
  // subject's folder (the same readers as `stepfis import`) and added; the
  // same file again is refused and nothing is overwritten.
  void droppedVendorFileIsImportedIntoTheSubjectFolder() {
    const QString vendor = QStringLiteral(STEPFIS_SHARED_DIR) +
                           QStringLiteral("/datasets/vendor-samples/xsens_mtmanager_csv/S02-Trial-Walk-1-000_00B40B91.txt");
    if (!QFileInfo::exists(vendor)) QSKIP("no ../shared/datasets/vendor-samples");
    QDir().mkpath(path(QStringLiteral("vsubj")));
    io::SubjectProfile profile;
    profile.id = "vendor-test";
    const QString profilePath = path(QStringLiteral("vsubj/profile.json"));
    io::saveProfile(profile, profilePath.toStdString());
    QVERIFY(window_->openSubject(profilePath));
    const auto entries = window_->session()->entries().size();
    dropFiles(window_->subjectPanel(), {vendor});
    QVERIFY2(log_.errors.isEmpty(), qPrintable(log_.errors.join('\n')));
    QCOMPARE(window_->session()->entries().size(), entries + 1);
    const QString sidecar = path(QStringLiteral("vsubj/S02-Trial-Walk-1-000_00B40B91.json"));
    QVERIFY(QFileInfo::exists(sidecar));
    QVERIFY(QFileInfo::exists(path(QStringLiteral("vsubj/S02-Trial-Walk-1-000_00B40B91.csv"))));
    QCOMPARE(io::readRecording(sidecar.toStdString()).info.subject, std::string("vendor-test"));
    const QDateTime written = QFileInfo(sidecar).lastModified();
    dropFiles(window_->subjectPanel(), {vendor});
    QCOMPARE(log_.errors.size(), 1);
    QVERIFY2(log_.errors.front().contains(QStringLiteral("exists")), qPrintable(log_.errors.front()));
    QCOMPARE(window_->session()->entries().size(), entries + 1);
    QCOMPARE(QFileInfo(sidecar).lastModified(), written);
  }

  // Two recordings whose mounting is estimated (their sidecars give none, nor
  // does the demo profile): 10 s of standing, where no walking says which way
  // is forward (measured confidence 0.00), and a demo walk (0.72).
  void lowMountingConfidenceIsMarkedInTheListAndTheRecordingView() {
    openDemo();
    {
      QFile csv(path(QStringLiteral("standing.csv")));
      QVERIFY(csv.open(QIODevice::WriteOnly | QIODevice::Text));
      QTextStream out(&csv);
      out << "t,ax,ay,az,gx,gy,gz\n";
      for (int i = 0; i < 1000; ++i) {
        const double n = 0.002 * std::sin(0.7 * i);  // a little sensor noise
        out << QString::number(i / 100.0, 'f', 2) << ',' << 1.0 + n << ',' << n << ',' << -n << ",0,0,0\n";
      }
      QFile json(path(QStringLiteral("standing.json")));
      QVERIFY(json.open(QIODevice::WriteOnly | QIODevice::Text));
      json.write(R"({"format": "stepfis-trial/1", "subject": "demo-subject", "kind": "free", "sample_rate_hz": 100.0,
                     "accel_unit": "g", "gyro_unit": "deg/s"})");
    }
    QVERIFY(QFile::copy(demoRecording(QStringLiteral("validation-61cm-1.csv")), path(QStringLiteral("walk.csv"))));
    QFile sidecar(demoRecording(QStringLiteral("validation-61cm-1.json")));
    QVERIFY(sidecar.open(QIODevice::ReadOnly));
    QJsonObject walk = QJsonDocument::fromJson(sidecar.readAll()).object();
    QVERIFY(walk.contains(QStringLiteral("sensor_to_body")));
    walk.remove(QStringLiteral("sensor_to_body"));
    QFile walkJson(path(QStringLiteral("walk.json")));
    QVERIFY(walkJson.open(QIODevice::WriteOnly));
    walkJson.write(QJsonDocument(walk).toJson());
    walkJson.close();

    const int first = static_cast<int>(window_->session()->entries().size());
    QCOMPARE(window_->addRecordings({path(QStringLiteral("standing.json")), path(QStringLiteral("walk.json"))}), 2);
    window_->showPanel(MainWindow::Panel::Recording);
    for (int k = first; k < first + 2; ++k) {
      const RecordingEntry& e = window_->session()->entries()[static_cast<std::size_t>(k)];
      QVERIFY2(e.processedOk, qPrintable(e.processError));
      const signal::MountingEstimate* estimate = e.mountingEstimate();
      QVERIFY(estimate != nullptr);
      const bool low = signal::isLowMountingConfidence(*estimate);
      QCOMPARE(low, k == first);
      const QTableWidgetItem* name = window_->subjectPanel()->table()->item(k, SubjectPanel::Name);
      QCOMPARE(!name->icon().isNull(), low);
      QCOMPARE(name->toolTip().contains(QStringLiteral("low confidence")), low);
      window_->recordingView()->showRecording(k);
      QLabel* warning = window_->recordingView()->mountingWarning();
      QCOMPARE(!warning->isHidden(), low);
      if (low) QVERIFY2(warning->text().contains(QString::number(estimate->confidence, 'f', 2)), qPrintable(warning->text()));
    }
  }

  // A model that records its tuning walks (the demo's 11 design walks): the recording view says
  // where the shown walk lies against them, as `stepfis steps` does; a model without them says nothing.
  void recordingViewSaysWhereAWalkLiesAgainstTheTuningWalks() {
    openDemo();
    std::vector<tuning::TrialData> design;
    for (const tuning::TrialData& t : window_->session()->walkTrials())
      if (t.name.rfind("design-", 0) == 0) design.push_back(t);
    QCOMPARE(design.size(), std::size_t{11});
    fis::Engine tuned = window_->document()->engine();
    tuned.metadata.tuningWalks = tuning::summarizeTuningWalks(design);
    window_->showPanel(MainWindow::Panel::Recording);
    RecordingView* view = window_->recordingView();
    const auto show = [&](const QString& stem) {
      const auto& entries = window_->session()->entries();
      for (int k = 0; k < static_cast<int>(entries.size()); ++k)
        if (entries[static_cast<std::size_t>(k)].name == stem) view->showRecording(k);
    };
    show(QStringLiteral("free-course-1"));
    QVERIFY(view->coverageLine()->isHidden());  // the profile's model records no tuning walks
    window_->document()->reset(tuned, {}, false);
    QVERIFY(!view->coverageLine()->isHidden());
    const QListWidget* validation = window_->findChild<QListWidget*>(QStringLiteral("validationList"));
    QVERIFY(validation != nullptr);
    bool listed = false;
    for (int i = 0; i < validation->count(); ++i)
      listed = listed || validation->item(i)->text().contains(QStringLiteral("tuned on 11 walks at 30, 60 and 90 cm"));
    QVERIFY(listed);
    QVERIFY2(view->coverageLine()->text().contains(QStringLiteral("between the 60 and 90 cm tuning walks")),
             qPrintable(view->coverageLine()->text()));
    show(QStringLiteral("validation-61cm-1"));
    QVERIFY2(view->coverageLine()->text().contains(QStringLiteral("on the 60 cm tuning walks")),
             qPrintable(view->coverageLine()->text()));
  }

  void reloadRereadsChangedFilesAndKeepsTheSelection() {
    // A small subject of copies, so that a file can change on disk.
    const QString profilePath =
        copyOfDemoSubject(QStringLiteral("subj"), {QStringLiteral("design-30cm-1.5hz"), QStringLiteral("design-60cm-1.5hz")});
    QVERIFY(!profilePath.isEmpty());
    QVERIFY(window_->openSubject(profilePath));
    window_->subjectPanel()->selectRecording(1);
    QCOMPARE(window_->reloadSubject(), 0);

    // Change the second recording's notes; make sure the time stamp moves.
    const QString json = path(QStringLiteral("subj/design-60cm-1.5hz.json"));
    QFile f(json);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QJsonObject sidecar = QJsonDocument::fromJson(f.readAll()).object();
    f.close();
    sidecar[QStringLiteral("notes")] = QStringLiteral("edited");
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(QJsonDocument(sidecar).toJson());
    f.close();
    QVERIFY(f.open(QIODevice::ReadWrite));
    f.setFileTime(QDateTime::currentDateTime().addSecs(5), QFileDevice::FileModificationTime);
    f.close();
    QCOMPARE(window_->reloadSubject(), 1);
    QCOMPARE(QString::fromStdString(window_->session()->entries()[1].info.notes), QStringLiteral("edited"));
    QCOMPARE(window_->subjectPanel()->selectedRecording(), 1);
    QVERIFY(log_.errors.isEmpty());
  }

  // ------------------------------------------- calibration write on the worker

  // Two writes in a row: the file holds the newest at once, the recordings are
  // processed on the worker and the newest is adopted exactly once.
  void twoQuickCalibrationWritesAdoptTheNewestOnce() {
    const QString profile = demoProfileCopy(QStringLiteral("twice.json"));
    QVERIFY(openSubjectAndModel(profile));
    QVERIFY(waitForLiveFit());
    SubjectSession* s = window_->session();
    const signal::SensorCalibration original = s->profile().calibration;
    signal::SensorCalibration a = original, b = original;
    a.accel.bias[2] += 0.02;
    b.accel.bias[2] += 0.04;
    b.gyro.bias[0] += 0.3;
    QSignalSpy started(s, &SubjectSession::reprocessStarted);
    QSignalSpy finished(s, &SubjectSession::reprocessFinished);
    QSignalSpy adopted(s, &SubjectSession::calibrationChanged);
    QSignalSpy trialData(s, &SubjectSession::trialDataChanged);
    QString error;
    QElapsedTimer gui;
    gui.start();
    QVERIFY(s->startCalibrationWrite(a, &error));
    const qint64 firstNs = gui.nsecsElapsed();
    QVERIFY(s->isReprocessing());
    QVERIFY(s->writtenCalibration() == a);
    QVERIFY(s->profile().calibration == original);  // the session's data follows later
    QVERIFY(s->startCalibrationWrite(b, &error));   // while the first is being processed
    QVERIFY(io::loadProfile(profile.toStdString()).calibration == b);
    QVERIFY(s->writtenCalibration() == b);
    QVERIFY(finished.wait(60000));
    QTest::qWait(50);  // nothing else may follow
    QCOMPARE(started.count(), 1);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), true);
    QCOMPARE(adopted.count(), 1);
    QCOMPARE(trialData.count(), 1);
    QVERIFY(!s->isReprocessing());
    QVERIFY(s->profile().calibration == b);
    qInfo("startCalibrationWrite on the GUI thread: %.2f ms (the reprocessing: %.0f ms on the worker)",
          static_cast<double>(firstNs) / 1e6, finished.at(0).at(2).toDouble());

    // The adopted steps are b's, computed here; a's differ.
    const QStringList paths = test::entryPaths(*s);
    io::SubjectProfile pa = io::loadProfile(profile.toStdString());
    pa.calibration = a;
    const QString fromB = test::stepDifference(
        s->walkTrials(), test::walksOf(SubjectSession::reprocess(io::loadProfile(profile.toStdString()), paths)));
    QVERIFY2(fromB.isEmpty(), qPrintable(fromB));
    const bool differsFromA = !test::stepDifference(s->walkTrials(), test::walksOf(SubjectSession::reprocess(pa, paths))).isEmpty();
    QVERIFY(differsFromA);
    QVERIFY(waitForLiveFit());
    // The hidden recording view refills its charts when shown, from the adopted data.
    RecordingView* view = window_->recordingView();
    QVERIFY(view->isStale());
    window_->showPanel(MainWindow::Panel::Recording);
    QVERIFY(!view->isStale());
    QVERIFY(view->currentRecording() >= 0);
    const RecordingEntry& shown = s->entries()[static_cast<std::size_t>(view->currentRecording())];
    QVERIFY(shown.trial.has_value());  // a walk is shown first
    QCOMPARE(view->chart(RecordingView::Velocity)->pointCount(0), static_cast<qsizetype>(shown.processed.traces.size()));
    QCOMPARE(view->stepTable()->item(0, RecordingView::Strength)->text(),
             QString::number(shown.trial->steps.front().strengthG, 'f', 2));
    QVERIFY(log_.errors.isEmpty());
  }

  // Another subject opened while the recordings are processed: the run is
  // dropped, the new subject is untouched (its file and its data).
  void openingAnotherSubjectDropsTheRunningWrite() {
    const QString first = demoProfileCopy(QStringLiteral("first.json"));
    const QString second = demoProfileCopy(QStringLiteral("second.json"));
    QVERIFY(openSubjectAndModel(first));
    SubjectSession* s = window_->session();
    const signal::SensorCalibration original = s->profile().calibration;
    signal::SensorCalibration a = original;
    a.accel.bias[2] += 0.02;
    QSignalSpy finished(s, &SubjectSession::reprocessFinished);
    QSignalSpy adopted(s, &SubjectSession::calibrationChanged);
    QString error;
    QVERIFY(s->startCalibrationWrite(a, &error));
    QVERIFY(window_->openSubject(second));
    QVERIFY(s->isReprocessing());  // the dropped run ends after its current recording
    QVERIFY(finished.wait(60000));
    QTest::qWait(50);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(finished.at(0).at(0).toBool(), false);
    QCOMPARE(adopted.count(), 0);
    QCOMPARE(s->profilePath(), QFileInfo(second).absoluteFilePath());
    QVERIFY(s->profile().calibration == original);
    QVERIFY(io::loadProfile(second.toStdString()).calibration == original);
    QVERIFY(io::loadProfile(first.toStdString()).calibration == a);  // the write itself stands
    QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("closed before")));
    QVERIFY(!window_->reprocessIndicator()->isVisible());
  }

  // A recording added while the recordings are processed is processed with
  // the new calibration too before anything is adopted.
  void recordingAddedDuringAWriteIsProcessedWithIt() {
    const QString profile = demoProfileCopy(QStringLiteral("added.json"));
    for (const QString& ext : {QStringLiteral(".csv"), QStringLiteral(".json")})
      QVERIFY(QFile::copy(demoRecording(QStringLiteral("validation-61cm-2") + ext), path(QStringLiteral("during-61cm") + ext)));
    QVERIFY(openSubjectAndModel(profile));
    SubjectSession* s = window_->session();
    signal::SensorCalibration a = s->profile().calibration;
    a.accel.bias[2] += 0.03;
    QSignalSpy finished(s, &SubjectSession::reprocessFinished);
    QSignalSpy adopted(s, &SubjectSession::calibrationChanged);
    QString error;
    QVERIFY(s->startCalibrationWrite(a, &error));
    QCOMPARE(window_->addRecordings({path(QStringLiteral("during-61cm.json"))}), 1);
    QVERIFY(finished.wait(60000));
    QTest::qWait(50);
    QCOMPARE(finished.count(), 1);
    QCOMPARE(adopted.count(), 1);
    QVERIFY(s->profile().calibration == a);
    const RecordingEntry& added = s->entries().back();
    QVERIFY(!added.fromProfile);
    QVERIFY(added.trial.has_value());
    io::SubjectProfile pa = io::loadProfile(profile.toStdString());
    QVERIFY(pa.calibration == a);
    const std::vector<tuning::TrialData> want = test::walksOf(SubjectSession::reprocess(pa, {added.path}));
    QCOMPARE(want.size(), std::size_t{1});
    const QString differs = test::stepDifference({*added.trial}, want);
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
  }

  // Closing the window while the worker runs neither hangs nor crashes; the file holds the write.
  void closingWhileAWriteRunsIsSafe() {
    const QString profile = demoProfileCopy(QStringLiteral("closing.json"));
    QVERIFY(openSubjectAndModel(profile));
    signal::SensorCalibration a = window_->session()->profile().calibration;
    a.gyro.bias[1] += 0.2;
    QString error;
    QVERIFY(window_->session()->startCalibrationWrite(a, &error));
    QElapsedTimer closing;
    closing.start();
    destroyWindow();  // the worker stops after the recording it is processing
    qInfo("window destroyed %lld ms after the write started its worker", closing.elapsed());
    QVERIFY(io::loadProfile(profile.toStdString()).calibration == a);
  }

  void recordingViewPlotsTracesAndSteps() {
    openDemo();
    const std::vector<int> walks = window_->session()->walkEntryIndices();
    QVERIFY(!walks.empty());
    RecordingView* view = window_->recordingView();
    view->showRecording(walks.front());
    const RecordingEntry& e = window_->session()->entries()[static_cast<std::size_t>(walks.front())];
    const auto n = static_cast<qsizetype>(e.processed.traces.size());
    QVERIFY(n > 100);
    QCOMPARE(view->chart(RecordingView::Accel)->seriesCount(), 3);
    QCOMPARE(view->chart(RecordingView::Gyro)->seriesCount(), 3);
    QCOMPARE(view->chart(RecordingView::Attitude)->seriesCount(), 2);
    QCOMPARE(view->chart(RecordingView::Velocity)->pointCount(0), n);
    QCOMPARE(view->stepTable()->rowCount(), e.trial->stepCount());
    // The fuzzy column is the current model's output for that step.
    const auto& s0 = e.trial->steps.front();
    QCOMPARE(view->stepTable()->item(0, RecordingView::Fuzzy)->text(),
             QString::number(window_->document()->stepLength(s0.frequencyHz, s0.strengthG), 'f', 1));
    // Zooming one chart zooms them all; reset restores the whole recording.
    const auto [lo, hi] = view->chart(RecordingView::Velocity)->xRange();
    view->chart(RecordingView::Velocity)->zoomX(0.25, 0.5 * (lo + hi));
    const auto zoomed = view->chart(RecordingView::Velocity)->xRange();
    QVERIFY(zoomed.second - zoomed.first < 0.3 * (hi - lo));
    QCOMPARE(view->chart(RecordingView::Accel)->xRange(), zoomed);
    view->chart(RecordingView::Accel)->panX(0.5);
    QCOMPARE(view->chart(RecordingView::Svm)->xRange(), view->chart(RecordingView::Accel)->xRange());
    view->resetZoom();
    QCOMPARE(view->chart(RecordingView::Gyro)->xRange(), std::make_pair(lo, hi));
  }

  void recordingChartsShareOnePlotAreaWidth() {
    openDemo();
    window_->showPanel(MainWindow::Panel::Recording);
    RecordingView* view = window_->recordingView();
    view->showRecording(window_->session()->walkEntryIndices().front());
    // Their y labels differ ("1" and "-0.1", "-20") and their legends too:
    // unaligned, a step boundary would sit at a different x in each chart.
    const auto aligned = [view] {
      const QRectF first = view->chart(RecordingView::Accel)->plotArea();
      for (int c = 0; c < RecordingView::ChartCount; ++c) {
        const QRectF a = view->chart(static_cast<RecordingView::Chart>(c))->plotArea();
        if (a.isEmpty() || std::abs(a.left() - first.left()) > 1.0 || std::abs(a.right() - first.right()) > 1.0)
          return false;
      }
      return true;
    };
    QTRY_VERIFY(aligned());
    // And again after the window (and so every chart) gets narrower.
    window_->resize(window_->width() - 200, window_->height());
    QTRY_VERIFY(aligned());
  }

  void tuningRunsToCompletionAndAppliesAsOneUndoStep() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    panel->maxEvaluationsBox()->setValue(1500);
    const QString start = modelJson(window_->document());
    const int undoCount = window_->document()->undoStack()->count();
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    // The same probe with nothing running: what the (shared, loaded) machine's scheduler alone costs.
    {
      test::GapProbe idle;
      idle.start();
      QTest::qWait(1000);
      idle.timer.stop();
      qInfo("GUI thread idle: max gap between 10 ms timer ticks over 1 s: %lld ms (%ld ticks)", idle.maxGap, idle.ticks);
    }
    test::GapProbe probe;
    probe.start();
    QVERIFY(panel->startTuning());
    QVERIFY(panel->isRunning());
    QVERIFY(finished.wait(120000));
    probe.timer.stop();
    qInfo("GUI thread: max gap between 10 ms timer ticks during a %s run: %lld ms (%ld ticks, %d progress reports); "
          "longest panel handler %.2f ms",
          qPrintable(panel->algorithmBox()->currentText()), probe.maxGap, probe.ticks, panel->progressReports(),
          panel->maxHandlerMs());
    QCOMPARE(finished.front().front().toBool(), true);
    QVERIFY(panel->hasResult());
    QVERIFY(panel->applyButton()->isEnabled());
    QVERIFY(!panel->comparison()->item(0, 1)->text().isEmpty());
    // The GUI thread's event loop ran during the run: the tuning is on a worker
    // thread (the milliseconds are measured by bench/gui_latency, not here).
    QVERIFY(probe.ticks > 5);
    QCOMPARE(modelJson(window_->document()), start);  // nothing changes before Apply

    QVERIFY(panel->applyResult());
    QCOMPARE(window_->document()->undoStack()->count(), undoCount + 1);
    QVERIFY(modelJson(window_->document()) != start);
    window_->document()->undoStack()->undo();
    QCOMPARE(modelJson(window_->document()), start);
    window_->document()->undoStack()->redo();
    QVERIFY(modelJson(window_->document()) != start);
  }

  void tuningPanelRunsTheCopyOfTheSubjectsLaw() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    auto* law = panel->findChild<QComboBox*>(QStringLiteral("lawStart"));
    QVERIFY(law);
    law->setCurrentIndex(2);  // the copy only: stages 1 and 2 of --law-first
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    QVERIFY(panel->startTuning());
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.front().front().toBool(), true);
    QVERIFY(panel->hasResult());
    const auto& result = panel->pendingResult()->outcome().result;
    QVERIFY(result);
    // The same run as `stepfis tune --law-only`: the copy, and how far it is from the law.
    QCOMPARE(QString::fromStdString(result->stopReason), QStringLiteral("law only"));
    QVERIFY(result->lawDepartureCm > 0.0 && result->lawDepartureCm < 5.0);
    law->setCurrentIndex(0);
  }

  void tuningPanelOffersTheRecommendedOptionsAndTheSmoothnessTerm() {
    TuningPanel* panel = window_->tuningPanel();
    auto* smoothness = panel->findChild<QDoubleSpinBox*>(QStringLiteral("smoothness"));
    auto* transient = panel->findChild<QDoubleSpinBox*>(QStringLiteral("transientWeight"));
    auto* starts = panel->findChild<QSpinBox*>(QStringLiteral("starts"));
    auto* recommended = panel->findChild<QPushButton*>(QStringLiteral("recommended"));
    QVERIFY(smoothness && transient && starts && recommended);
    smoothness->setValue(3.0);
    transient->setValue(0.0);
    starts->setValue(4);
    tuning::TuneOptions o = panel->options();
    QCOMPARE(o.objective.smoothnessWeight, 3.0);
    QCOMPARE(o.objective.transientWeight, 0.0);
    QCOMPARE(o.starts, 4);
    auto* ensemble = panel->findChild<QSpinBox*>(QStringLiteral("ensemble"));
    QVERIFY(ensemble);
    QVERIFY(!ensemble->isEnabled());  // multi-start keeps the best run, the ensemble their median: one or the other
    QCOMPARE(o.ensemble, 1);
    panel->maxEvaluationsBox()->setValue(123);
    QTest::mouseClick(recommended, Qt::LeftButton);
    o = panel->options();
    const tuning::TuneOptions r = tuning::recommendedOptions();
    QCOMPARE(o.searchRules, r.searchRules);
    QCOMPARE(o.monotone, r.monotone);
    QCOMPARE(o.objective.pullWeight, r.objective.pullWeight);
    QCOMPARE(o.objective.smoothnessWeight, r.objective.smoothnessWeight);
    QCOMPARE(o.objective.transientWeight, r.objective.transientWeight);
    QCOMPARE(o.objective.huberDeltaCm.has_value(), r.objective.huberDeltaCm.has_value());
    QCOMPARE(o.starts, r.starts);
    QCOMPARE(o.ensemble, r.ensemble);
    QVERIFY(ensemble->isEnabled());
    QCOMPARE(starts->isEnabled(), r.ensemble == 1);
    QCOMPARE(QString::fromStdString(o.algorithm), QString::fromStdString(r.algorithm));
    QCOMPARE(o.maxEvaluations, r.maxEvaluations);
    QCOMPARE(o.map.freeFeet, r.map.freeFeet);
    QCOMPARE(o.map.freeOutput, r.map.freeOutput);
    QCOMPARE(o.map.minWidth, r.map.minWidth);
    QCOMPARE(o.seed, r.seed);
    // The opt-in start from the subject's own law (stepfis tune --law-first / --law-only).
    auto* law = panel->findChild<QComboBox*>(QStringLiteral("lawStart"));
    QVERIFY(law);
    QCOMPARE(o.lawFirst, r.lawFirst);
    QCOMPARE(o.lawOnly, r.lawOnly);
    law->setCurrentIndex(1);
    QVERIFY(panel->options().lawFirst && !panel->options().lawOnly);
    law->setCurrentIndex(2);
    QVERIFY(panel->options().lawFirst && panel->options().lawOnly);
    QVERIFY(!tuning::validateTuneOptions(panel->options()));
    QTest::mouseClick(recommended, Qt::LeftButton);
    QCOMPARE(law->currentIndex(), 0);
  }

  void tuningPanelTakesItsLimitsAndChecksFromTheTuningOptions() {
    TuningPanel* panel = window_->tuningPanel();
    auto* starts = panel->findChild<QSpinBox*>(QStringLiteral("starts"));
    auto* ensemble = panel->findChild<QSpinBox*>(QStringLiteral("ensemble"));
    auto* minWidth = panel->findChild<QDoubleSpinBox*>(QStringLiteral("minWidth"));
    auto* rules = panel->findChild<QCheckBox*>(QStringLiteral("rules"));
    auto* monotone = panel->findChild<QCheckBox*>(QStringLiteral("monotone"));
    auto* recommended = panel->findChild<QPushButton*>(QStringLiteral("recommended"));
    QVERIFY(starts && ensemble && minWidth && rules && monotone && recommended);
    QCOMPARE(starts->maximum(), static_cast<int>(tuning::kStartsLimits.max));
    QCOMPARE(ensemble->maximum(), static_cast<int>(tuning::kEnsembleLimits.max));
    // The excluded end of [0, 0.5) is one step of the box's last decimal inside.
    QVERIFY(minWidth->maximum() < tuning::kMinWidthLimits.max);
    QVERIFY(tuning::withinLimits(minWidth->maximum(), tuning::kMinWidthLimits));
    QVERIFY(minWidth->maximum() > 0.49);
    // The Recommended tooltip lists what recommendedOptions() sets.
    for (const tuning::OptionSetting& s : tuning::recommendedSettings())
      QVERIFY2(recommended->toolTip().contains(QString::fromStdString(tuning::tuneOptionName(s.field))),
               qPrintable(recommended->toolTip()));
    QVERIFY(recommended->toolTip().contains(QStringLiteral("pull 5")));
    // Options that do not combine are refused before a run, naming the panel's labels.
    openDemo();
    rules->setChecked(false);
    monotone->setChecked(true);
    QVERIFY(!panel->startTuning());
    QVERIFY(!panel->isRunning());
    const QString status = panel->statusLabel()->text();
    QVERIFY2(status.contains(TuningPanel::fieldLabel(tuning::TuneOptionField::Monotone)), qPrintable(status));
    QVERIFY2(status.contains(TuningPanel::fieldLabel(tuning::TuneOptionField::SearchRules)), qPrintable(status));
  }

  void tuningPanelOffersTheOptInOptionsBehindMoreOptions() {
    TuningPanel* panel = window_->tuningPanel();
    auto* more = panel->findChild<QToolButton*>(QStringLiteral("moreOptions"));
    auto* box = panel->findChild<QGroupBox*>(QStringLiteral("optInTuning"));
    auto* scales = panel->findChild<QComboBox*>(QStringLiteral("scales"));
    auto* anchor = panel->findChild<QDoubleSpinBox*>(QStringLiteral("anchor"));
    auto* power = panel->findChild<QDoubleSpinBox*>(QStringLiteral("strengthPower"));
    auto* grid = panel->findChild<QCheckBox*>(QStringLiteral("gridOverModel"));
    auto* pulls = panel->findChild<QLineEdit*>(QStringLiteral("pullCandidates"));
    auto* folds = panel->findChild<QComboBox*>(QStringLiteral("pullFolds"));
    auto* recommended = panel->findChild<QPushButton*>(QStringLiteral("recommended"));
    QVERIFY(more && box && scales && anchor && power && grid && pulls && folds && recommended);
    // Shut until asked for: most runs need none of them.
    QVERIFY(box->isHidden());
    more->click();
    QVERIFY(!box->isHidden());
    QCOMPARE(anchor->maximum(), tuning::kAnchorLimits.max);
    QCOMPARE(power->maximum(), tuning::kStrengthSpacingLimits.max);
    // The same fields as stepfis tune --fit-scales --anchor 10 --strength-power 0.33
    // --grid-over-model --pull-cv 5,1000 --pull-cv-folds lengths.
    scales->setCurrentIndex(1);
    anchor->setValue(10.0);
    power->setValue(0.33);
    grid->setChecked(true);
    pulls->setText(QStringLiteral("5, 1000"));
    folds->setCurrentIndex(1);
    tuning::TuneOptions o = panel->options();
    QVERIFY(o.fitScales && !o.scalesOnly);
    QCOMPARE(o.objective.anchorWeight, 10.0);
    QCOMPARE(o.objective.smoothnessStrengthPower, 0.33);
    QVERIFY(o.gridOverModel);
    QCOMPARE(o.pullCandidates, (std::vector<double>{5.0, 1000.0}));
    QCOMPARE(o.pullFolds, tuning::PullFolds::Lengths);
    QVERIFY(!tuning::validateTuneOptions(o));
    auto* weights = panel->findChild<QCheckBox*>(QStringLiteral("freeWeights"));  // stepfis tune --free-weights
    QVERIFY(weights);
    QVERIFY(!o.map.freeWeights);
    weights->setChecked(true);
    QVERIFY(panel->options().map.freeWeights);
    scales->setCurrentIndex(2);
    QVERIFY(panel->options().fitScales && panel->options().scalesOnly);
    // A list that does not read is refused before a run, naming the field and the item.
    openDemo();
    pulls->setText(QStringLiteral("5,lots"));
    QVERIFY(!panel->startTuning());
    QVERIFY(!panel->isRunning());
    const QString status = panel->statusLabel()->text();
    QVERIFY2(status.contains(TuningPanel::fieldLabel(tuning::TuneOptionField::PullCandidates)), qPrintable(status));
    QVERIFY2(status.contains(QStringLiteral("'lots' is not a number")), qPrintable(status));
    // Recommended sets them back to what recommendedOptions() says.
    QTest::mouseClick(recommended, Qt::LeftButton);
    o = panel->options();
    const tuning::TuneOptions r = tuning::recommendedOptions();
    QCOMPARE(o.fitScales, r.fitScales);
    QCOMPARE(o.objective.anchorWeight, r.objective.anchorWeight);
    QCOMPARE(o.objective.smoothnessStrengthPower, r.objective.smoothnessStrengthPower);
    QCOMPARE(o.gridOverModel, r.gridOverModel);
    QCOMPARE(o.pullCandidates, r.pullCandidates);
    QCOMPARE(o.pullFolds, r.pullFolds);
    QCOMPARE(o.map.freeWeights, r.map.freeWeights);
    QVERIFY(pulls->text().isEmpty());
    more->click();
    QVERIFY(box->isHidden());
  }

  void ensembleRunShowsItsMembersAndTheirMedian() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    auto* ensemble = panel->findChild<QSpinBox*>(QStringLiteral("ensemble"));
    QVERIFY(ensemble);
    ensemble->setValue(3);
    // Long enough per member that each outlasts the run's 40 ms report throttle
    // (with 200 a member could finish unreported on an idle machine).
    panel->maxEvaluationsBox()->setValue(1000);
    QCOMPARE(panel->options().ensemble, 3);
    QStringList seen;
    connect(panel, &TuningPanel::progressReported, this, [&] { seen.append(panel->statusLabel()->text()); });
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    QVERIFY(panel->startTuning());
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.front().front().toBool(), true);
    QVERIFY2(!seen.filter(QStringLiteral("member 3/3")).isEmpty(), qPrintable(seen.join(QLatin1Char('\n'))));
    const QString done = panel->statusLabel()->text();
    QVERIFY2(done.contains(QStringLiteral("from their median")), qPrintable(done));
    QVERIFY(panel->hasResult());
  }

  void cancelledTuningLeavesTheModelUnchanged() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    panel->maxEvaluationsBox()->setValue(1000000);
    const QString start = modelJson(window_->document());
    const int undoCount = window_->document()->undoStack()->count();
    QSignalSpy reports(panel, &TuningPanel::progressReported);
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    test::GapProbe probe;
    probe.start();
    QVERIFY(panel->startTuning());
    while (reports.count() < 3) QVERIFY(reports.wait(60000));
    QVERIFY(panel->isRunning());
    QVERIFY(panel->cancelButton()->isEnabled());
    panel->cancelButton()->click();
    QVERIFY(finished.wait(60000));
    probe.timer.stop();
    qInfo("GUI thread: max gap between 10 ms timer ticks until cancelled: %lld ms (%ld ticks); longest panel handler %.2f ms",
          probe.maxGap, probe.ticks, panel->maxHandlerMs());
    QCOMPARE(finished.front().front().toBool(), false);
    QVERIFY(!panel->hasResult());
    QVERIFY(!panel->applyButton()->isEnabled());
    QVERIFY(panel->statusLabel()->text().contains(QStringLiteral("unchanged")));
    QCOMPARE(modelJson(window_->document()), start);
    QCOMPARE(window_->document()->undoStack()->count(), undoCount);
  }

  // The walks ticked in the tuning panel's list, by name.
  static QStringList tickedWalks(const TuningPanel* panel) {
    QStringList out;
    for (int i = 0; i < panel->walkList()->topLevelItemCount(); ++i)
      if (panel->walkList()->topLevelItem(i)->checkState(TuningPanel::WalkName) == Qt::Checked)
        out << panel->walkList()->topLevelItem(i)->text(TuningPanel::WalkName);
    return out;
  }

  static QStringList trialNames(const std::vector<tuning::TrialData>& trials) {
    QStringList out;
    for (const tuning::TrialData& t : trials) out << QString::fromStdString(t.name);
    return out;
  }

  // Tunes on one walk per length (few evaluations) and waits for the result.
  void tuneOnThreeWalks(TuningPanel* panel, int maxEvaluations) {
    panel->maxEvaluationsBox()->setValue(maxEvaluations);
    QTest::mouseClick(panel->onePerLengthButton(), Qt::LeftButton);
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    QVERIFY(panel->startTuning());
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.front().front().toBool(), true);
  }

  void tuningWalkListDefaultsToAllAndOffersOnePerLength() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    const std::vector<tuning::TrialData> walks = window_->session()->walkTrials();
    QVERIFY(walks.size() > 3);
    QCOMPARE(panel->walkList()->topLevelItemCount(), static_cast<int>(walks.size()));
    QCOMPARE(tickedWalks(panel), trialNames(walks));
    QCOMPARE(panel->walkList()->topLevelItem(0)->text(TuningPanel::WalkSteps), QString::number(walks[0].stepCount()));

    QTest::mouseClick(panel->onePerLengthButton(), Qt::LeftButton);
    const QStringList ticked = tickedWalks(panel);
    // The demo's marker walks lie at three design lengths (30/30.5, 60/61, 90/91.5 cm): one each.
    std::set<long> lengths, tickedLengths;
    for (const tuning::TrialData& t : walks)
      if (t.markerStepLengthCm) lengths.insert(std::lround(*t.markerStepLengthCm / 30.0));
    for (const tuning::TrialData& t : walks)
      if (ticked.contains(QString::fromStdString(t.name))) {
        QVERIFY2(t.markerStepLengthCm.has_value(), t.name.c_str());
        QVERIFY2(tickedLengths.insert(std::lround(*t.markerStepLengthCm / 30.0)).second, t.name.c_str());
      }
    QCOMPARE(lengths.size(), std::size_t{3});
    QCOMPARE(tickedLengths, lengths);
    QCOMPARE(ticked.size(), 3);
    // The same rule as the library's (the CLI's).
    QStringList rule;
    for (std::size_t i : tuning::onePerLength(walks)) rule << QString::fromStdString(walks[i].name);
    QCOMPARE(ticked, rule);

    // Among the ticked walks: with only the design walks ticked, one design walk per length.
    QStringList design;
    for (int i = 0; i < panel->walkList()->topLevelItemCount(); ++i) {
      QTreeWidgetItem* item = panel->walkList()->topLevelItem(i);
      const bool isDesign = item->text(TuningPanel::WalkName).startsWith(QStringLiteral("design-"));
      item->setCheckState(TuningPanel::WalkName, isDesign ? Qt::Checked : Qt::Unchecked);
      if (isDesign) design << item->text(TuningPanel::WalkName);
    }
    QVERIFY(design.size() > 3);
    QTest::mouseClick(panel->onePerLengthButton(), Qt::LeftButton);
    const QStringList designTicked = tickedWalks(panel);
    QCOMPARE(designTicked.size(), 3);
    for (const QString& name : designTicked) QVERIFY2(design.contains(name), qPrintable(name));
    std::vector<tuning::TrialData> designWalks;
    for (const tuning::TrialData& t : walks)
      if (design.contains(QString::fromStdString(t.name))) designWalks.push_back(t);
    QStringList designRule;
    for (std::size_t i : tuning::onePerLength(designWalks)) designRule << QString::fromStdString(designWalks[i].name);
    QCOMPARE(designTicked, designRule);
    // Only walks without a marker length ticked: the choice refuses and leaves the ticks.
    for (int i = 0; i < panel->walkList()->topLevelItemCount(); ++i) {
      QTreeWidgetItem* item = panel->walkList()->topLevelItem(i);
      item->setCheckState(TuningPanel::WalkName, item->text(TuningPanel::WalkName).startsWith(QStringLiteral("free-"))
                                                      ? Qt::Checked : Qt::Unchecked);
    }
    const QStringList freeOnly = tickedWalks(panel);
    QCOMPARE(freeOnly.size(), 2);
    QTest::mouseClick(panel->onePerLengthButton(), Qt::LeftButton);
    QCOMPARE(tickedWalks(panel), freeOnly);
    QVERIFY(panel->statusLabel()->text().contains(QStringLiteral("No marker walks")));

    QTest::mouseClick(panel->allWalksButton(), Qt::LeftButton);
    QCOMPARE(tickedWalks(panel), trialNames(walks));
    // Space on the current walk unticks it (keyboard use).
    panel->walkList()->setFocus();
    panel->walkList()->setCurrentItem(panel->walkList()->topLevelItem(0));
    QTest::keyClick(panel->walkList(), Qt::Key_Space);
    QCOMPARE(panel->walkList()->topLevelItem(0)->checkState(TuningPanel::WalkName), Qt::Unchecked);
    QCOMPARE(static_cast<std::size_t>(tickedWalks(panel).size()), walks.size() - 1);
  }

  void tuningRefusesFewerThanTwoWalks() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    for (int i = 1; i < panel->walkList()->topLevelItemCount(); ++i)
      panel->walkList()->topLevelItem(i)->setCheckState(TuningPanel::WalkName, Qt::Unchecked);
    QCOMPARE(tickedWalks(panel).size(), 1);
    const QString start = modelJson(window_->document());
    QVERIFY(!panel->startTuning());
    QVERIFY(!panel->isRunning());
    QVERIFY(!panel->hasResult());
    QVERIFY2(panel->statusLabel()->text().contains(QStringLiteral("at least 2 walks")), qPrintable(panel->statusLabel()->text()));
    QCOMPARE(modelJson(window_->document()), start);
  }

  void tuningOnTheTickedWalksUsesOnlyThose() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    tuneOnThreeWalks(panel, 200);
    const QStringList ticked = tickedWalks(panel);
    const TuningRun* run = panel->pendingResult();
    QVERIFY(run != nullptr);
    QCOMPARE(trialNames(run->trials()), ticked);
    QStringList reportRows;
    for (const tuning::ReportRow& r : run->outcome().after->rows) reportRows << QString::fromStdString(r.trial);
    QCOMPARE(reportRows, ticked);
    QCOMPARE(run->outcome().before->rows.size(), std::size_t{3});
    // Weinberg's K fitted on the walks tuned on, as `stepfis tune` fits it.
    QCOMPARE(run->weinbergK(), tuning::fitWeinberg(run->trials()).k);
    // The list shows in-sample errors for the walks used only; held out waits for Cross-validate.
    for (int i = 0; i < panel->walkList()->topLevelItemCount(); ++i) {
      const QTreeWidgetItem* item = panel->walkList()->topLevelItem(i);
      QCOMPARE(item->text(TuningPanel::FuzzyInSample).isEmpty(), !ticked.contains(item->text(TuningPanel::WalkName)));
      QVERIFY(item->text(TuningPanel::FuzzyHeldOut).isEmpty());
    }
    QVERIFY(panel->crossValidateButton()->isEnabled());
    QVERIFY(panel->crossValidationSummary()->text().contains(QStringLiteral("over the 3 walks used")));
    const auto labels = panel->findChildren<QLabel*>();
    QVERIFY(std::any_of(labels.begin(), labels.end(), [](const QLabel* l) {
      return l->text().contains(QStringLiteral("on the 3 walks tuned on"));
    }));
  }

  void crossValidationInThePanelMatchesTheLibrary() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    tuneOnThreeWalks(panel, 200);
    const QString start = modelJson(window_->document());
    const int undoCount = window_->document()->undoStack()->count();
    const TuningRun* run = panel->pendingResult();
    QVERIFY(run != nullptr);
    QSignalSpy reports(panel, &TuningPanel::progressReported);
    QSignalSpy done(panel, &TuningPanel::crossValidationFinished);
    QTest::mouseClick(panel->crossValidateButton(), Qt::LeftButton);
    QVERIFY(panel->isRunning());
    QVERIFY(panel->cancelButton()->isEnabled());
    QVERIFY(!panel->applyButton()->isEnabled());
    QVERIFY(done.wait(120000));
    QCOMPARE(done.front().front().toBool(), true);
    QVERIFY(reports.count() > 0);
    QVERIFY(panel->crossValidation().has_value());
    QCOMPARE(panel->pendingResult(), run);  // the tuned result still awaits Apply
    QCOMPARE(modelJson(window_->document()), start);
    QCOMPARE(window_->document()->undoStack()->count(), undoCount);

    tuning::NullProgress quiet;
    const std::vector<tuning::FoldResult> direct =
        tuning::crossValidate(run->startModel(), run->trials(), run->options(), quiet);
    const tuning::Table4Report& cv = *panel->crossValidation();
    QCOMPARE(cv.rows.size(), direct.size());
    for (std::size_t i = 0; i < direct.size(); ++i) {
      const tuning::ReportRow& row = cv.rows[i];
      QCOMPARE(row.trial, direct[i].trial);
      QVERIFY(row.cvFuzzy && row.cvWeinberg);
      QVERIFY2(std::abs(row.cvFuzzy->distanceM - direct[i].fuzzy.distanceM) < 1e-9, row.trial.c_str());
      QVERIFY2(std::abs(row.cvWeinberg->distanceM - direct[i].weinberg.distanceM) < 1e-9, row.trial.c_str());
      QVERIFY2(std::abs(row.cvFuzzy->meanCm - direct[i].fuzzy.meanCm) < 1e-9, row.trial.c_str());
      // The list shows the same held-out figure beside the in-sample one.
      const auto items = panel->walkList()->findItems(QString::fromStdString(row.trial), Qt::MatchExactly);
      QCOMPARE(items.size(), 1);
      const double ref = *row.referenceDistanceM;
      QCOMPARE(items.front()->text(TuningPanel::FuzzyHeldOut),
               QString::number(100.0 * (direct[i].fuzzy.distanceM - ref) / ref, 'f', 2));
      QCOMPARE(items.front()->text(TuningPanel::WeinbergHeldOut),
               QString::number(100.0 * (direct[i].weinberg.distanceM - ref) / ref, 'f', 2));
      QCOMPARE(items.front()->text(TuningPanel::FuzzyInSample),
               QString::number(100.0 * (row.fuzzy.distanceM - ref) / ref, 'f', 2));
    }
    const QString summary = panel->crossValidationSummary()->text();
    QVERIFY2(summary.contains(QStringLiteral("in-sample (tuned on all walks)")) &&
                 summary.contains(QStringLiteral("held out (leave-one-walk-out)")),
             qPrintable(summary));
    QVERIFY(panel->applyResult());
    QVERIFY(modelJson(window_->document()) != start);
  }

  // A picture of the panel after a run and its cross-validation at the default
  // budget, as a user sees it: only when STEPFIS_TEST_SHOT_DIR names a folder.
  void screenshotAfterCrossValidation() {
    const QString dir = qEnvironmentVariable("STEPFIS_TEST_SHOT_DIR");
    if (dir.isEmpty()) QSKIP("set STEPFIS_TEST_SHOT_DIR to write tuning-after-cv.png there");
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    QVERIFY(window_->showPanel(QStringLiteral("tuning")));
    tuneOnThreeWalks(panel, static_cast<int>(tuning::TuneOptions{}.maxEvaluations));
    QSignalSpy done(panel, &TuningPanel::crossValidationFinished);
    QVERIFY(panel->startCrossValidation());
    QVERIFY(done.wait(300000));
    QTest::qWait(300);
    QVERIFY(window_->renderScreenshot().save(QDir(dir).filePath(QStringLiteral("tuning-after-cv.png"))));
  }

  void cancelledCrossValidationChangesNothing() {
    openDemo();
    TuningPanel* panel = window_->tuningPanel();
    // All the walks: many folds, so Cancel lands while they run.
    panel->maxEvaluationsBox()->setValue(300);
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    QVERIFY(panel->startTuning());
    QVERIFY(finished.wait(120000));
    QCOMPARE(finished.front().front().toBool(), true);
    const TuningRun* run = panel->pendingResult();
    const QString start = modelJson(window_->document());
    const int undoCount = window_->document()->undoStack()->count();
    QStringList inSample;
    for (int i = 0; i < panel->walkList()->topLevelItemCount(); ++i)
      inSample << panel->walkList()->topLevelItem(i)->text(TuningPanel::FuzzyInSample);
    const QString summary = panel->crossValidationSummary()->text();

    QSignalSpy reports(panel, &TuningPanel::progressReported);
    QSignalSpy done(panel, &TuningPanel::crossValidationFinished);
    QVERIFY(panel->startCrossValidation());
    QVERIFY(reports.wait(60000));
    panel->cancelButton()->click();
    QVERIFY(done.wait(60000));
    QCOMPARE(done.front().front().toBool(), false);
    QVERIFY(!panel->crossValidation().has_value());
    QCOMPARE(panel->pendingResult(), run);
    QVERIFY(panel->applyButton()->isEnabled());
    QCOMPARE(modelJson(window_->document()), start);
    QCOMPARE(window_->document()->undoStack()->count(), undoCount);
    QCOMPARE(panel->crossValidationSummary()->text(), summary);
    for (int i = 0; i < panel->walkList()->topLevelItemCount(); ++i) {
      QCOMPARE(panel->walkList()->topLevelItem(i)->text(TuningPanel::FuzzyInSample), inSample[i]);
      QVERIFY(panel->walkList()->topLevelItem(i)->text(TuningPanel::FuzzyHeldOut).isEmpty());
    }
    QVERIFY2(panel->statusLabel()->text().contains(QStringLiteral("cancelled")), qPrintable(panel->statusLabel()->text()));
  }

  void exportedHeadersCompileWithC99() {
    const QString gcc = QStandardPaths::findExecutable(QStringLiteral("gcc"));
    if (gcc.isEmpty()) QSKIP("gcc not found");
    openDemo();
    ExportPanel* panel = window_->exportPanel();
    for (int v = 0; v < panel->variantBox()->count(); ++v) {
      panel->variantBox()->setCurrentIndex(v);
      panel->refresh();
      QVERIFY(panel->current().has_value());
      QVERIFY(panel->preview()->toPlainText().contains(QStringLiteral("StepFisStepLength")));
      QVERIFY(panel->accuracyLabel()->text().contains(QStringLiteral("max |error|")));
      const QString variant = panel->variantBox()->currentData().toString();
      const QString header = path(QStringLiteral("step_length_%1.h").arg(variant));
      log_.saveAnswer = header;
      QFile::remove(header);
      emit panel->saveRequested();  // what the button does: the window asks for the name, then saves
      QVERIFY2(QFile::exists(header), qPrintable(log_.errors.join('\n')));
      const QString mainC = path(QStringLiteral("main_%1.c").arg(variant));
      {
        std::ofstream c(mainC.toStdString());
        c << "#include <stdio.h>\n#include \"" << QFileInfo(header).fileName().toStdString() << "\"\n"
          << "int main(void) {\n  const float f[3] = {0.9f, 1.7f, 2.4f};\n  const float s[3] = {4.0f, 11.5f, 20.0f};\n"
          << "  for (int i = 0; i < 3; ++i) printf(\"%.6f\\n\", (double)StepFisStepLength(f[i], s[i]));\n  return 0;\n}\n";
      }
      const QString exe = path(QStringLiteral("main_%1").arg(variant));
      QProcess cc;
      cc.start(gcc, {QStringLiteral("-std=c99"), QStringLiteral("-Wall"), QStringLiteral("-Wextra"), QStringLiteral("-pedantic"),
                     QStringLiteral("-Werror"), QStringLiteral("-O2"), QStringLiteral("-I") + dir_.path(), mainC,
                     QStringLiteral("-o"), exe, QStringLiteral("-lm")});
      QVERIFY(cc.waitForFinished(60000));
      QVERIFY2(cc.exitCode() == 0, cc.readAllStandardError().constData());
      QProcess run;
      run.start(exe, {});
      QVERIFY(run.waitForFinished(10000));
      const QStringList out = QString::fromUtf8(run.readAllStandardOutput()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
      QCOMPARE(out.size(), 3);
      const std::array<std::pair<float, float>, 3> pts{{{0.9f, 4.0f}, {1.7f, 11.5f}, {2.4f, 20.0f}}};
      for (int i = 0; i < 3; ++i) {
        const double c = out[i].toDouble();
        const double cpp = panel->current()->stepLength(pts[static_cast<std::size_t>(i)].first, pts[static_cast<std::size_t>(i)].second);
        QVERIFY2(std::abs(c - cpp) < 1e-3, qPrintable(QStringLiteral("%1: C %2, C++ %3").arg(variant).arg(c).arg(cpp)));
        // And the header is as close to the engine as it claims.
        const double engine = window_->document()->stepLength(pts[static_cast<std::size_t>(i)].first, pts[static_cast<std::size_t>(i)].second);
        QVERIFY(std::abs(c - engine) <= panel->current()->reportedMaxError + 1e-3);
      }
    }
    QVERIFY(log_.errors.isEmpty());
  }
};

QTEST_MAIN(TestSubject)
#include "test_subject.moc"
