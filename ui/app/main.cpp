// stepfis-workbench: the Qt workbench. All logic lives in stepfis_ui.

#include <QApplication>
#include <QComboBox>
#include <QSpinBox>
#include <QDir>
#include <QFileInfo>
#include <QStatusBar>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "app/main_window.h"
#include "app/message_sink.h"
#include "app/startup.h"
#include "app/subject_session.h"
#include "views/tuning_panel.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("stepfis"));
  QApplication::setApplicationName(QStringLiteral("stepfis-workbench"));
  QApplication::setApplicationVersion(QStringLiteral(STEPFIS_VERSION));

  int exitCode = 0;
  const auto options = stepfis::ui::parseStartupOptions(QApplication::arguments(), exitCode);
  if (!options) return exitCode;

  stepfis::ui::MainWindow window;
  // No modal dialog may block an unattended screenshot run.
  if (!options->screenshot.isEmpty()) window.setMessageSink(std::make_unique<stepfis::ui::ConsoleMessageSink>());
  if (!options->profile.isEmpty() && !window.openSubject(options->profile) && !options->screenshot.isEmpty()) {
    std::fprintf(stderr, "stepfis-workbench: cannot open the subject %s\n", qPrintable(options->profile));
    return 1;
  }
  // The model: --model, else the one the profile names, else the default.
  QString model = options->model;
  if (model.isEmpty() && window.session()->isOpen()) model = window.session()->modelPath();
  if (model.isEmpty()) model = stepfis::ui::findDefaultModelFile();
  if (!model.isEmpty() && !window.openFile(model) && !options->model.isEmpty() && !options->screenshot.isEmpty()) {
    std::fprintf(stderr, "stepfis-workbench: cannot open %s\n", qPrintable(model));
    return 1;
  }
  if (!options->screenshotPanel.isEmpty()) window.showPanel(options->screenshotPanel);
  window.show();

  if (!options->screenshot.isEmpty()) {
    auto captured = std::make_shared<bool>(false);
    const auto capture = [&window, &options, captured] {
      if (*captured) return;
      *captured = true;
      const QImage shot = window.renderScreenshot();
      const bool ok = shot.save(options->screenshot, "PNG");
      if (!ok) std::fprintf(stderr, "stepfis-workbench: cannot write %s\n", qPrintable(options->screenshot));
      else std::printf("wrote %s (%dx%d)\n", qPrintable(options->screenshot), shot.width(), shot.height());
      QApplication::exit(ok ? 0 : 1);
    };
    // Compare and trajectory wait for their data (a tuning, a track): startup.h.
    if (stepfis::ui::prepareStartupPanels(window, *options, capture)) return QApplication::exec();
    if (options->screenshotPanel == QStringLiteral("tuning")) {
      // Mid-run: start a tuning and capture after some progress reports.
      stepfis::ui::TuningPanel* tuning = window.tuningPanel();
      constexpr int kReportsBeforeShot = 12;
      QObject::connect(tuning, &stepfis::ui::TuningPanel::progressReported, &window, [capture](int count) {
        if (count == kReportsBeforeShot) QTimer::singleShot(0, capture);
      });
      QObject::connect(tuning, &stepfis::ui::TuningPanel::tuningFinished, &window, [capture](bool) { capture(); });
      // A global search with a large budget runs long enough to be caught mid-run.
      tuning->algorithmBox()->setCurrentText(QStringLiteral("GN_CRS2_LM"));
      tuning->maxEvaluationsBox()->setValue(20000);
      QTimer::singleShot(300, &window, [tuning] {
        if (!tuning->startTuning()) std::fprintf(stderr, "stepfis-workbench: the tuning could not start\n");
      });
      return QApplication::exec();
    }
    // Let layouts settle and the 3-D graph render once before grabbing.
    QTimer::singleShot(800, &window, capture);
    return QApplication::exec();
  }
  stepfis::ui::prepareStartupPanels(window, *options, {});  // --compare-with
  if (!options->noRecovery) QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
  return QApplication::exec();
}
