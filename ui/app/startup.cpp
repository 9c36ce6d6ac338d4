#include "app/startup.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "app/main_window.h"
#include "app/subject_session.h"
#include "models/trajectory_model.h"
#include "views/compare_view.h"
#include "views/trajectory_view.h"
#include "views/tuning_panel.h"

namespace stepfis::ui {

std::optional<StartupOptions> parseStartupOptions(const QStringList& arguments, int& exitCode) {
  QCommandLineParser p;
  p.setApplicationDescription(QStringLiteral("stepfis workbench: edit, see and check a fuzzy step-length model."));
  p.addHelpOption();
  p.addVersionOption();
  const QCommandLineOption model(QStringLiteral("model"), QStringLiteral("Open this model (.json or MATLAB .fis)."),
                                 QStringLiteral("M"));
  const QCommandLineOption profile(QStringLiteral("profile"),
                                   QStringLiteral("Open this subject profile (stepfis-profile/1): its recordings, live fit, tuning."),
                                   QStringLiteral("P"));
  const QCommandLineOption shot(QStringLiteral("screenshot"),
                                QStringLiteral("Render the main window to this PNG and exit."), QStringLiteral("FILE.png"));
  const QCommandLineOption panel(QStringLiteral("screenshot-panel"),
                                 QStringLiteral("Panel to show: membership, rules, surface, viewer, subject, recording, live, "
                                                "tuning (a run is started and captured mid-run), export, compare (with "
                                                "--screenshot and no --compare-with: a tuning is run and applied, B is the "
                                                "model before it) or trajectory."),
                                 QStringLiteral("NAME"));
  const QCommandLineOption noRecovery(QStringLiteral("no-recovery"), QStringLiteral("Don't offer to recover crashed sessions."));
  const QCommandLineOption compareWith(QStringLiteral("compare-with"),
                                       QStringLiteral("Model B of the Compare tab (.json or MATLAB .fis)."), QStringLiteral("B"));
  p.addOptions({model, profile, shot, panel, noRecovery, compareWith});
  p.addPositionalArgument(QStringLiteral("file"), QStringLiteral("Model to open (same as --model)."), QStringLiteral("[FILE]"));
  if (!p.parse(arguments)) {
    std::fprintf(stderr, "stepfis-workbench: %s\n", qPrintable(p.errorText()));
    exitCode = 2;
    return std::nullopt;
  }
  if (p.isSet(QStringLiteral("help"))) {
    std::fputs(qPrintable(p.helpText()), stdout);
    exitCode = 0;
    return std::nullopt;
  }
  if (p.isSet(QStringLiteral("version"))) {
    std::printf("stepfis-workbench %s\n", qPrintable(QCoreApplication::applicationVersion()));
    exitCode = 0;
    return std::nullopt;
  }
  StartupOptions o;
  o.model = p.value(model);
  if (o.model.isEmpty() && !p.positionalArguments().isEmpty()) o.model = p.positionalArguments().constFirst();
  if (p.positionalArguments().size() > 1) {
    std::fprintf(stderr, "stepfis-workbench: only one model file can be opened\n");
    exitCode = 2;
    return std::nullopt;
  }
  o.profile = p.value(profile);
  o.screenshot = p.value(shot);
  o.screenshotPanel = p.value(panel);
  o.noRecovery = p.isSet(noRecovery) || !o.screenshot.isEmpty();
  o.compareWith = p.value(compareWith);
  static const QStringList kPanels{QString(),
                                   QStringLiteral("membership"),
                                   QStringLiteral("rules"),
                                   QStringLiteral("surface"),
                                   QStringLiteral("viewer"),
                                   QStringLiteral("subject"),
                                   QStringLiteral("recording"),
                                   QStringLiteral("live"),
                                   QStringLiteral("tuning"),
                                   QStringLiteral("export"),
                                   QStringLiteral("compare"),
                                   QStringLiteral("trajectory")};
  if (!kPanels.contains(o.screenshotPanel)) {
    std::fprintf(stderr, "stepfis-workbench: --screenshot-panel must be membership, rules, surface, viewer, subject, "
                 "recording, live, tuning, export, compare or trajectory, not '%s'\n",
                 qPrintable(o.screenshotPanel));
    exitCode = 2;
    return std::nullopt;
  }
  return o;
}

QString findDefaultModelFile() {
  const QString rel = QStringLiteral("fis_models/paper-target-subject.json");
  const QStringList candidates{
      QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../../") + rel),
      QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("../") + rel),
      QDir::current().filePath(rel),
  };
  for (const QString& c : candidates)
    if (QFileInfo::exists(c)) return QFileInfo(c).canonicalFilePath();
  return {};
}

}  // namespace stepfis::ui

namespace stepfis::ui {

bool prepareStartupPanels(MainWindow& window, const StartupOptions& options, const std::function<void()>& capture) {
  CompareView* compare = window.compareView();
  bool haveB = false;
  if (!options.compareWith.isEmpty()) {
    QString error;
    haveB = compare->loadModelB(options.compareWith, &error);
    if (!haveB) std::fprintf(stderr, "stepfis-workbench: --compare-with %s: %s\n", qPrintable(options.compareWith), qPrintable(error));
  }
  if (options.screenshot.isEmpty()) return false;
  const auto settleThenCapture = [&window, capture] { QTimer::singleShot(600, &window, capture); };

  if (options.screenshotPanel == QStringLiteral("compare")) {
    TuningPanel* tuning = window.tuningPanel();
    if (haveB || !window.session()->hasWalkTrials()) {
      if (!haveB) compare->snapshotAsB();  // no subject to tune on: B = A (a zero difference)
      settleThenCapture();
      return true;
    }
    // B = the model before a tuning: run one with the panel's defaults, apply it.
    QObject::connect(tuning, &TuningPanel::tuningFinished, &window, [&window, tuning, settleThenCapture](bool completed) {
      if (!completed || !tuning->applyResult()) std::fprintf(stderr, "stepfis-workbench: the tuning did not complete\n");
      window.showPanel(MainWindow::Panel::Compare);
      settleThenCapture();
    });
    QTimer::singleShot(300, &window, [tuning, capture] {
      if (!tuning->startTuning()) {
        std::fprintf(stderr, "stepfis-workbench: the tuning could not start\n");
        capture();
      }
    });
    return true;
  }
  if (options.screenshotPanel == QStringLiteral("trajectory")) {
    if (!window.session()->isOpen()) {  // no walk, no track: the panel says so
      settleThenCapture();
      return true;
    }
    TrajectoryModel* track = window.trajectoryView()->model();
    auto done = std::make_shared<bool>(false);
    const auto ready = [track, done, settleThenCapture] {
      if (*done || track->isBusy() || !track->result()) return;
      *done = true;
      settleThenCapture();
    };
    QObject::connect(track, &TrajectoryModel::resultChanged, &window, ready);
    QTimer::singleShot(0, &window, ready);
    QTimer::singleShot(30000, &window, [done, capture] {  // never hang: capture what there is
      if (*done) return;
      *done = true;
      std::fprintf(stderr, "stepfis-workbench: no track after 30 s\n");
      capture();
    });
    return true;
  }
  return false;
}

}  // namespace stepfis::ui
