// The workbench runs a model with the step-feature span it was tuned on
// (subject::featureSpanFor, metadata feature_span): the subject session
// computes the steps over it when such a model is opened and back when
// another is; the Validation panel states it; the tuning panel's "Step
// features over" choice loads the run's walks over a span as `stepfis tune
// --feature-span` loads them, and Apply records it in the model.
// Offscreen (QT_QPA_PLATFORM=offscreen, STEPFIS_NO_GL=1).

#include <QComboBox>
#include <QFile>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>
#include <filesystem>
#include <string>
#include <vector>

#include "app/main_window.h"
#include "document/model_document.h"
#include "document/subject_session.h"
#include "document/tuning_run.h"
#include "io/model_file.h"
#include "io/subject_profile.h"
#include "subject/model_feature_span.h"
#include "tuning/table_report.h"
#include "tuning/trial_loader.h"
#include "views/compare_view.h"
#include "models/table4_model.h"
#include "views/tuning_panel.h"
#include "views/validation_panel.h"
#include "workbench_fixture.h"

using namespace stepfis;
using namespace stepfis::ui;
using signal::StepFeatureSpan;

namespace {

// The walks as `stepfis tune --profile demo --feature-span S` loads them (cli::loadTuningTrials).
std::vector<tuning::TrialData> cliWalks(const SubjectSession& session, StepFeatureSpan span) {
  const std::filesystem::path file = session.profilePath().toStdString();
  tuning::LoadOptions options = tuning::loadOptionsFor(io::loadProfile(file), file);
  options.signal.featureSpan = span;
  std::vector<tuning::TrialData> out;
  for (const RecordingEntry& e : session.entries())
    if (e.trial) out.push_back(tuning::loadTrial(e.path.toStdString(), options));
  return out;
}

QStringList validationLines(const ValidationPanel* panel) {
  QStringList lines;
  for (int i = 0; i < panel->list()->count(); ++i) lines << panel->list()->item(i)->text();
  return lines;
}

}  // namespace

class TestFeatureSpan : public QObject, protected test::WorkbenchFixture {
  Q_OBJECT

 private:
  // The demo model with a span recorded (as stepfis tune --feature-span writes it), saved in the scratch folder.
  QString demoModelWith(const std::string& span) {
    fis::Engine model = io::loadModel(window_->session()->modelPath().toStdString());
    model.metadata.extra[subject::kFeatureSpanKey] = span;
    const QString file = path(QString::fromStdString("demo-" + span + ".json"));
    io::saveModel(model, file.toStdString());
    return file;
  }

 private slots:
  void initTestCase() { QVERIFY(prepareFixture()); }
  void init() { createWindow(); }
  void cleanup() { destroyWindow(); }

  void sessionComputesTheStepsOverTheOpenedModelsSpan() {
    QVERIFY(openDemoSubject());
    SubjectSession* session = window_->session();
    QCOMPARE(session->featureSpan(), StepFeatureSpan::Step);
    const std::vector<tuning::TrialData> perStep = session->walkTrials();
    QVERIFY(!perStep.empty());
    QSignalSpy trialData(session, &SubjectSession::trialDataChanged);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(window_->openFile(demoModelWith("pair")));
    qInfo("the demo subject's %zu recordings processed again over the pair: %lld ms", session->entries().size(),
          static_cast<long long>(clock.elapsed()));
    QCOMPARE(session->featureSpan(), StepFeatureSpan::PreviousPair);
    QCOMPARE(trialData.count(), 1);
    const QString againstCli = test::stepDifference(session->walkTrials(), cliWalks(*session, StepFeatureSpan::PreviousPair));
    QVERIFY2(againstCli.isEmpty(), qPrintable(againstCli));
    QVERIFY(!test::stepDifference(session->walkTrials(), perStep).isEmpty());
    // A model without the record: the paper's per-step features again.
    QVERIFY(window_->openFile(session->modelPath()));
    QCOMPARE(session->featureSpan(), StepFeatureSpan::Step);
    const QString back = test::stepDifference(session->walkTrials(), perStep);
    QVERIFY2(back.isEmpty(), qPrintable(back));
  }

  void aSubjectOpenedAfterTheModelGetsItsSpan() {
    QVERIFY(openSubjectAndModel());
    QVERIFY(window_->openFile(demoModelWith("centred")));
    QVERIFY(window_->openSubject(test::demoProfilePath()));  // again, as a new subject
    SubjectSession* session = window_->session();
    QCOMPARE(session->featureSpan(), StepFeatureSpan::CentredStride);
    const QString diff = test::stepDifference(session->walkTrials(), cliWalks(*session, StepFeatureSpan::CentredStride));
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
  }

  // The Compare tab scores model B on the span B was tuned on, as `stepfis report --model B` does,
  // not on model A's (the session's).
  void compareScoresModelBOnItsOwnSpan() {
    QVERIFY(openDemoSubject());
    SubjectSession* session = window_->session();
    QCOMPARE(session->featureSpan(), StepFeatureSpan::Step);
    fis::Engine b = io::loadModel(session->modelPath().toStdString());
    b.metadata.extra[subject::kFeatureSpanKey] = "pair";
    CompareView* compare = window_->compareView();
    compare->setModelB(b, QStringLiteral("pair model"));
    window_->showPanel(MainWindow::Panel::Compare);
    compare->refresh();
    QVERIFY(QTest::qWaitFor([&] { return !compare->isBusy(); }, 60000));
    const auto& reportA = compare->tableModelA()->report();
    const auto& reportB = compare->tableModelB()->report();
    QVERIFY(reportA && reportB);
    const double k = session->weinbergK();
    const auto expectedB = tuning::buildReport(b, k, cliWalks(*session, StepFeatureSpan::PreviousPair));
    const auto overStep = tuning::buildReport(b, k, cliWalks(*session, StepFeatureSpan::Step));
    QCOMPARE(reportB->rows.size(), expectedB.rows.size());
    bool differsFromStep = false;
    for (std::size_t i = 0; i < expectedB.rows.size(); ++i) {
      QCOMPARE(reportB->rows[i].fuzzy.meanCm, expectedB.rows[i].fuzzy.meanCm);
      differsFromStep = differsFromStep || reportB->rows[i].fuzzy.meanCm != overStep.rows[i].fuzzy.meanCm;
    }
    QVERIFY(differsFromStep);
    QCOMPARE(session->featureSpan(), StepFeatureSpan::Step);  // A's side is untouched
    QCOMPARE(reportA->rows.front().fuzzy.meanCm,
             tuning::buildReport(window_->document()->engine(), k, session->walkTrials()).rows.front().fuzzy.meanCm);
  }

  // A recording that no longer reads when the model's span changes keeps its old steps, and the window says so.
  void aRecordingThatNoLongerReadsOnASpanChangeIsNamed() {
    const QString profilePath =
        copyOfDemoSubject(QStringLiteral("subj"), {QStringLiteral("design-30cm-1.5hz"), QStringLiteral("design-60cm-1.5hz")});
    QVERIFY(!profilePath.isEmpty());
    QVERIFY(window_->openSubject(profilePath));
    QVERIFY(QFile::remove(path(QStringLiteral("subj/design-60cm-1.5hz.csv"))));
    const int errorsBefore = static_cast<int>(log_.errors.size());
    fis::Engine pair = window_->document()->engine();
    pair.metadata.extra[subject::kFeatureSpanKey] = "pair";
    window_->document()->reset(pair, {}, false);
    QCOMPARE(window_->session()->featureSpan(), StepFeatureSpan::PreviousPair);
    QCOMPARE(static_cast<int>(log_.errors.size()), errorsBefore + 1);
    QVERIFY2(log_.errors.back().contains(QStringLiteral("design-60cm-1.5hz")), qPrintable(log_.errors.back()));
    // An edit that does not change the span reloads nothing and says nothing more.
    window_->document()->reset(pair, {}, false);
    QCOMPARE(static_cast<int>(log_.errors.size()), errorsBefore + 1);
  }

  void validationStatesTheSpanAndWarnsOfAnUnreadableOne() {
    QVERIFY(openDemoSubject());
    ValidationPanel* validation = window_->validationPanel();
    QVERIFY(window_->openFile(demoModelWith("pair")));
    QVERIFY2(validationLines(validation).join('\n').contains(QStringLiteral("step pair")),
             qPrintable(validationLines(validation).join('\n')));
    QVERIFY2(validation->statusText().contains(QStringLiteral("no warnings")), qPrintable(validation->statusText()));
    QVERIFY(window_->openFile(demoModelWith("stride")));
    QCOMPARE(window_->session()->featureSpan(), StepFeatureSpan::Step);
    const QString lines = validationLines(validation).join('\n');
    QVERIFY2(lines.contains(QStringLiteral("feature_span")) && lines.contains(QStringLiteral("'stride'")), qPrintable(lines));
    QVERIFY2(validation->statusText().contains(QStringLiteral("1 warning")), qPrintable(validation->statusText()));
    // The tuning panel refuses to guess: a span must be chosen.
    QVERIFY(!window_->tuningPanel()->startTuning());
    QVERIFY(window_->tuningPanel()->statusLabel()->text().contains(QStringLiteral("feature_span")));
  }

  void tuningPanelsSpanChoiceReachesTheRunAndApplyRecordsIt() {
    QVERIFY(openDemoSubject());
    TuningPanel* panel = window_->tuningPanel();
    SubjectSession* session = window_->session();
    auto* span = panel->findChild<QComboBox*>(QStringLiteral("featureSpan"));
    QVERIFY(span);
    QCOMPARE(span->currentIndex(), 0);  // the model's (no request), as stepfis tune without --feature-span
    QVERIFY(span->currentText().contains(QStringLiteral("the step")));
    span->setCurrentIndex(span->findData(static_cast<int>(StepFeatureSpan::CentredStride)));
    panel->maxEvaluationsBox()->setValue(60);
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    QVERIFY(panel->startTuning());
    qInfo("Run with the walks loaded over the centred stride: longest panel handler %.1f ms", panel->maxHandlerMs());
    QVERIFY(finished.wait(120000));
    QVERIFY(panel->hasResult());
    QCOMPARE(panel->runFeatureSpan(), StepFeatureSpan::CentredStride);
    const std::vector<tuning::TrialData>& tuned = panel->pendingResult()->trials();
    const QString diff = test::stepDifference(tuned, cliWalks(*session, StepFeatureSpan::CentredStride));
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
    QVERIFY(!test::stepDifference(tuned, session->walkTrials()).isEmpty());
    QCOMPARE(session->featureSpan(), StepFeatureSpan::Step);  // nothing changes before Apply

    QVERIFY(panel->applyResult());
    QCOMPARE(window_->document()->engine().metadata.extra.count(subject::kFeatureSpanKey), std::size_t{1});
    QCOMPARE(window_->document()->engine().metadata.extra.at(subject::kFeatureSpanKey), std::string("centred"));
    QCOMPARE(session->featureSpan(), StepFeatureSpan::CentredStride);
    span->setCurrentIndex(0);
    QVERIFY(span->currentText().contains(QStringLiteral("centred stride")));
    window_->document()->undoStack()->undo();
    QCOMPARE(session->featureSpan(), StepFeatureSpan::Step);
  }

  void applyRecordsTheStepWhenAStrideModelIsTunedPerStep() {
    QVERIFY(openDemoSubject());
    QVERIFY(window_->openFile(demoModelWith("pair")));
    TuningPanel* panel = window_->tuningPanel();
    auto* span = panel->findChild<QComboBox*>(QStringLiteral("featureSpan"));
    QVERIFY(span);
    span->setCurrentIndex(span->findData(static_cast<int>(StepFeatureSpan::Step)));
    // "Fit its scales only": the result is the start model scaled, its metadata (the record) kept.
    auto* scales = panel->findChild<QComboBox*>(QStringLiteral("scales"));
    QVERIFY(scales);
    scales->setCurrentIndex(2);
    panel->maxEvaluationsBox()->setValue(60);
    QSignalSpy finished(panel, &TuningPanel::tuningFinished);
    QVERIFY(panel->startTuning());
    QVERIFY(finished.wait(120000));
    QVERIFY(panel->hasResult());
    const QString diff = test::stepDifference(panel->pendingResult()->trials(), cliWalks(*window_->session(), StepFeatureSpan::Step));
    QVERIFY2(diff.isEmpty(), qPrintable(diff));
    QCOMPARE(panel->pendingResult()->outcome().result->model.metadata.extra.count(subject::kFeatureSpanKey), std::size_t{1});
    QVERIFY(panel->applyResult());
    // The start's record does not survive into a model tuned on per-step features.
    QCOMPARE(window_->document()->engine().metadata.extra.count(subject::kFeatureSpanKey), std::size_t{0});
    QCOMPARE(window_->session()->featureSpan(), StepFeatureSpan::Step);
  }
};

QTEST_MAIN(TestFeatureSpan)
#include "test_feature_span.moc"
