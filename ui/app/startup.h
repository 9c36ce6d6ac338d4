#pragma once
// The command line, where the default model comes from, and the run itself.
//   stepfis-workbench [--model M] [--profile P] [--screenshot FILE.png]
//                     [--screenshot-panel NAME (a PanelSpec::name)] [--compare-with B]
//                     [--more-options] [--recording STEM] [FILE]

#include <QString>
#include <QStringList>
#include <functional>
#include <optional>

#include "app/panel_table.h"

namespace stepfis::ui {

struct StartupOptions {
  QString model;            // --model or the positional FILE
  QString profile;          // --profile: the subject to open (its model too, unless --model is given)
  QString screenshot;       // render the main window to this PNG and exit
  std::optional<Panel> screenshotPanel;  // which panel to show (for the screenshot)
  bool noRecovery = false;  // --no-recovery: don't offer crashed sessions
  QString compareWith;      // --compare-with: model B of the compare tab
  bool moreOptions = false;  // --more-options: the tuning panel's opt-in section open
  QString recording;        // --recording: the subject's recording the Recording tab shows (its stem)
};

class MainWindow;

// Before the QApplication exists: without a display (no DISPLAY or
// WAYLAND_DISPLAY, no QT_QPA_PLATFORM), --help, --version and --screenshot
// run on Qt's offscreen platform; an interactive start prints why it cannot
// open a window and what to run instead, and returns the exit code.
[[nodiscard]] std::optional<int> chooseDisplayPlatform(int argc, char** argv);

// Parses QCoreApplication::arguments(); on --help/--version or an error,
// prints and returns nullopt with `exitCode` set.
[[nodiscard]] std::optional<StartupOptions> parseStartupOptions(const QStringList& arguments, int& exitCode);


// After the window is set up: loads --compare-with as model B. For a
// --screenshot of the compare, trajectory or tuning tab, also prepares what the
// picture needs and calls `capture` once it is ready (compare without
// --compare-with: a tuning with the panel's defaults is run and applied, so
// that B is the model before it; trajectory: the first track has been drawn;
// tuning: a run is started and caught mid-run). Returns true when it will call
// `capture` itself.
bool prepareStartupPanels(MainWindow& window, const StartupOptions& options, const std::function<void()>& capture);

// The window for `options`: opens the subject and the model, shows the panel;
// with --screenshot renders it once and quits. Returns the exit code.
[[nodiscard]] int runWorkbench(const StartupOptions& options);

}  // namespace stepfis::ui
