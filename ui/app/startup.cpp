#include "app/startup.h"

#include "subject/subject.h"

#include <QApplication>
#include <QComboBox>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QSpinBox>
#include <QToolButton>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "app/main_window.h"
#include "app/message_sink.h"
#include "app/panel_table.h"
#include "document/subject_session.h"
#include "models/trajectory_model.h"
#include "views/compare_view.h"
#include "views/recording_view.h"
#include "views/trajectory_view.h"
#include "views/tuning_panel.h"

namespace stepfis::ui {

std::optional<int> chooseDisplayPlatform(int argc, char** argv) {
  if (!qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") || !qEnvironmentVariableIsEmpty("DISPLAY") ||
      !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    return std::nullopt;
  for (int i = 1; i < argc; ++i) {
    const QString a = QString::fromLocal8Bit(argv[i]);
    if (a == QLatin1String("-h") || a == QLatin1String("--help") || a == QLatin1String("-v") ||
        a == QLatin1String("--version") || a == QLatin1String("--screenshot") || a.startsWith(QLatin1String("--screenshot="))) {
      qputenv("QT_QPA_PLATFORM", "offscreen");
      return std::nullopt;
    }
  }
  std::fprintf(stderr,
               "stepfis-workbench: no display (DISPLAY and WAYLAND_DISPLAY are not set), so no window can open.\n"
               "  Run it on a desktop, or under a virtual one: xvfb-run -a build/bin/stepfis-workbench ...\n"
               "  A picture without a display: build/bin/stepfis-workbench --screenshot FILE.png [--profile P]\n"
               "  Everything without a window: build/bin/stepfis (the CLI), or ./scripts/run --headless\n");
  return 2;
}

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
                                 QStringLiteral("Panel to show: %1. With --screenshot, tuning is captured mid-run; "
                                                "compare without --compare-with after a tuning that was run and applied "
                                                "(B is the model before it); trajectory once its track is drawn.")
                                     .arg(panelNames().join(QStringLiteral(", "))),
                                 QStringLiteral("NAME"));
  const QCommandLineOption noRecovery(QStringLiteral("no-recovery"), QStringLiteral("Don't offer to recover crashed sessions."));
  const QCommandLineOption compareWith(QStringLiteral("compare-with"),
                                       QStringLiteral("Model B of the Compare tab (.json or MATLAB .fis)."), QStringLiteral("B"));
  const QCommandLineOption moreOptions(QStringLiteral("more-options"),
                                       QStringLiteral("Open the tuning panel's 'More options (opt-in)' section (e.g. for "
                                                      "a screenshot of it)."));
  const QCommandLineOption recording(QStringLiteral("recording"),
                                     QStringLiteral("Show this recording of the subject in the Recording tab (its name, e.g. "
                                                    "free-course-1)."),
                                     QStringLiteral("STEM"));
  p.addOptions({model, profile, shot, panel, noRecovery, compareWith, moreOptions, recording});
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
  o.noRecovery = p.isSet(noRecovery) || !o.screenshot.isEmpty();
  o.compareWith = p.value(compareWith);
  o.moreOptions = p.isSet(moreOptions);
  o.recording = p.value(recording);
  if (const QString name = p.value(panel); !name.isEmpty()) {
    const PanelSpec* spec = findPanel(name);
    if (spec == nullptr) {
      std::fprintf(stderr, "stepfis-workbench: --screenshot-panel must be one of %s, not '%s'\n",
                   qPrintable(panelNames().join(QStringLiteral(", "))), qPrintable(name));
      exitCode = 2;
      return std::nullopt;
    }
    o.screenshotPanel = spec->id;
  }
  return o;
}

namespace {

bool isScreenshotOf(const StartupOptions& options, Panel panel) {
  return !options.screenshot.isEmpty() && options.screenshotPanel == panel;
}

// B = the model before a tuning: run one with the panel's defaults, apply it.
void tuneThenCaptureCompare(MainWindow& window, const std::function<void()>& settleThenCapture,
                            const std::function<void()>& capture) {
  TuningPanel* tuning = window.tuningPanel();
  QObject::connect(tuning, &TuningPanel::tuningFinished, &window, [&window, tuning, settleThenCapture](bool completed) {
    if (!completed || !tuning->applyResult()) std::fprintf(stderr, "stepfis-workbench: the tuning did not complete\n");
    window.showPanel(Panel::Compare);
    settleThenCapture();
  });
  QTimer::singleShot(300, &window, [tuning, capture] {
    if (!tuning->startTuning()) {
      std::fprintf(stderr, "stepfis-workbench: the tuning could not start\n");
      capture();
    }
  });
}

// The first track drawn (or 30 s passed).
void captureTrajectoryWhenDrawn(MainWindow& window, const std::function<void()>& settleThenCapture,
                                const std::function<void()>& capture) {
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
}

// Mid-run: a tuning is started and captured after some progress reports.
void captureTuningMidRun(MainWindow& window, const std::function<void()>& capture) {
  TuningPanel* tuning = window.tuningPanel();
  constexpr int kReportsBeforeShot = 12;
  QObject::connect(tuning, &TuningPanel::progressReported, &window, [capture](int count) {
    if (count == kReportsBeforeShot) QTimer::singleShot(0, capture);
  });
  QObject::connect(tuning, &TuningPanel::tuningFinished, &window, [capture](bool) { capture(); });
  // A global search with a large budget runs long enough to be caught mid-run.
  tuning->algorithmBox()->setCurrentText(QStringLiteral("GN_CRS2_LM"));
  tuning->maxEvaluationsBox()->setValue(20000);
  QTimer::singleShot(300, &window, [tuning] {
    if (!tuning->startTuning()) std::fprintf(stderr, "stepfis-workbench: the tuning could not start\n");
  });
}

}  // namespace

bool prepareStartupPanels(MainWindow& window, const StartupOptions& options, const std::function<void()>& capture) {
  CompareView* compare = window.compareView();
  bool haveB = false;
  if (!options.compareWith.isEmpty()) {
    QString error;
    haveB = compare->loadModelB(options.compareWith, &error);
    if (!haveB) std::fprintf(stderr, "stepfis-workbench: --compare-with %s: %s\n", qPrintable(options.compareWith), qPrintable(error));
  }
  const auto settleThenCapture = [&window, capture] { QTimer::singleShot(600, &window, capture); };
  if (isScreenshotOf(options, Panel::Compare)) {
    if (haveB || !window.session()->hasWalkTrials()) {
      if (!haveB) compare->snapshotAsB();  // no subject to tune on: B = A (a zero difference)
      settleThenCapture();
    } else {
      tuneThenCaptureCompare(window, settleThenCapture, capture);
    }
    return true;
  }
  if (isScreenshotOf(options, Panel::Trajectory)) {
    if (window.session()->isOpen()) captureTrajectoryWhenDrawn(window, settleThenCapture, capture);
    else settleThenCapture();  // no walk, no track: the panel says so
    return true;
  }
  if (isScreenshotOf(options, Panel::Tuning)) {
    captureTuningMidRun(window, capture);
    return true;
  }
  return false;
}

namespace {

// --recording: the entry of that name in the Recording tab; an unknown name is an error (2).
std::optional<int> showStartupRecording(MainWindow& window, const QString& stem) {
  if (stem.isEmpty()) return std::nullopt;
  const auto& entries = window.session()->entries();
  for (int k = 0; k < static_cast<int>(entries.size()); ++k)
    if (entries[static_cast<std::size_t>(k)].name == stem) {
      window.recordingView()->showRecording(k);
      return std::nullopt;
    }
  std::fprintf(stderr, "stepfis-workbench: --recording %s: the subject has no recording of that name%s\n", qPrintable(stem),
               window.session()->isOpen() ? "" : " (no subject open: give --profile)");
  return 2;
}

// The subject, then the model by the CLI's rule (subject::resolveModelFile):
// --model, else the one the profile names, else the built-in model the window
// starts with. A file that cannot be opened ends an unattended run (1).
std::optional<int> openStartupFiles(MainWindow& window, const StartupOptions& options) {
  const bool unattended = !options.screenshot.isEmpty();
  if (!options.profile.isEmpty() && !window.openSubject(options.profile) && unattended) {
    std::fprintf(stderr, "stepfis-workbench: cannot open the subject %s\n", qPrintable(options.profile));
    return 1;
  }
  subject::Subject who;
  if (window.session()->isOpen()) who = window.session()->loadOptions().subject;
  if (!options.model.isEmpty()) who.overrides.model = options.model.toStdString();
  const QString model = QString::fromStdString(subject::resolveModelFile(who).value.string());
  if (!model.isEmpty() && !window.openFile(model) && !options.model.isEmpty() && unattended) {
    std::fprintf(stderr, "stepfis-workbench: cannot open %s\n", qPrintable(model));
    return 1;
  }
  return showStartupRecording(window, options.recording);
}

}  // namespace

int runWorkbench(const StartupOptions& options) {
  MainWindow window;
  // No modal dialog may block an unattended screenshot run.
  if (!options.screenshot.isEmpty()) window.setMessageSink(std::make_unique<ConsoleMessageSink>());
  if (const auto exitCode = openStartupFiles(window, options)) return *exitCode;
  if (options.screenshotPanel) window.showPanel(*options.screenshotPanel);
  if (options.moreOptions) window.tuningPanel()->moreOptionsButton()->setChecked(true);
  window.show();

  if (options.screenshot.isEmpty()) {
    prepareStartupPanels(window, options, {});  // --compare-with
    if (!options.noRecovery) QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return QApplication::exec();
  }
  auto captured = std::make_shared<bool>(false);
  const auto capture = [&window, &options, captured] {
    if (*captured) return;
    *captured = true;
    const QImage shot = window.renderScreenshot();
    const bool ok = shot.save(options.screenshot, "PNG");
    if (!ok) std::fprintf(stderr, "stepfis-workbench: cannot write %s\n", qPrintable(options.screenshot));
    else std::printf("wrote %s (%dx%d)\n", qPrintable(options.screenshot), shot.width(), shot.height());
    QApplication::exit(ok ? 0 : 1);
  };
  // Let layouts settle and the 3-D graph render once before grabbing.
  if (!prepareStartupPanels(window, options, capture)) QTimer::singleShot(800, &window, capture);
  return QApplication::exec();
}

}  // namespace stepfis::ui
