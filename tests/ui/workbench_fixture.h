#pragma once
// The set-up the workbench GUI tests share: a scratch directory (autosave
// and written files stay in it), the scripted message sink and a fresh main
// window per test function, and the demo subject opened with its model. A
// test class derives from it beside QObject and calls the fixture's steps
// from its own initTestCase / init / cleanup slots.

#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QString>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/main_window.h"
#include "document/subject_session.h"
#include "io/subject_profile.h"
#include "scripted_sink.h"
#include "tuning/trial_data.h"
#include "views/live_fit_panel.h"

namespace stepfis::ui::test {

inline QString demoProfilePath() {
  return QStringLiteral(STEPFIS_SOURCE_DIR) + QStringLiteral("/subject_profiles/demo-subject.json");
}

// The session's recordings, in order (what SubjectSession::reprocess takes).
inline QStringList entryPaths(const SubjectSession& session) {
  QStringList paths;
  for (const RecordingEntry& e : session.entries()) paths << e.path;
  return paths;
}

// The walks' step data of a reprocess() result, in list order (as walkTrials()).
inline std::vector<tuning::TrialData> walksOf(const SubjectSession::Reprocessed& r) {
  std::vector<tuning::TrialData> out;
  for (const auto& e : r.entries)
    if (e && e->trial) out.push_back(*e->trial);
  return out;
}

// Empty if both hold the same steps (frequency and strength, exactly), else where they first differ.
inline QString stepDifference(const std::vector<tuning::TrialData>& a, const std::vector<tuning::TrialData>& b) {
  if (a.size() != b.size()) return QStringLiteral("%1 vs %2 walks").arg(a.size()).arg(b.size());
  for (std::size_t t = 0; t < a.size(); ++t) {
    if (a[t].steps.size() != b[t].steps.size())
      return QStringLiteral("walk %1: %2 vs %3 steps").arg(t).arg(a[t].steps.size()).arg(b[t].steps.size());
    for (std::size_t k = 0; k < a[t].steps.size(); ++k)
      if (a[t].steps[k].frequencyHz != b[t].steps[k].frequencyHz || a[t].steps[k].strengthG != b[t].steps[k].strengthG)
        return QStringLiteral("walk %1, step %2").arg(t).arg(k);
  }
  return {};
}

class WorkbenchFixture {
 protected:
  QTemporaryDir dir_;
  SinkLog log_;
  std::unique_ptr<MainWindow> window_;

  [[nodiscard]] QString path(const QString& name) const { return dir_.filePath(name); }

  // initTestCase: settings in test mode (not the user's), the scratch directory.
  [[nodiscard]] bool prepareFixture() {
    QStandardPaths::setTestModeEnabled(true);
    return dir_.isValid();
  }
  // init: a new window, its autosave in the scratch directory, shown.
  void createWindow() {
    log_ = SinkLog{};
    MainWindowOptions options;
    options.autosaveDirectory = path(QStringLiteral("autosave"));
    window_ = std::make_unique<MainWindow>(options);
    window_->setMessageSink(std::make_unique<ScriptedSink>(log_));
    window_->show();
  }
  // cleanup
  void destroyWindow() { window_.reset(); }

  // The live fit's table comes from a worker thread.
  [[nodiscard]] bool waitForLiveFit() {
    return QTest::qWaitFor([this] { return !window_->liveFitPanel()->isBusy(); }, 60000);
  }
  // A copy of the demo profile in the scratch directory with absolute paths,
  // so that a test may write it (calibration) without touching the shipped one.
  [[nodiscard]] QString demoProfileCopy(const QString& name) const {
    const std::filesystem::path src = demoProfilePath().toStdString();
    io::SubjectProfile p = io::loadProfile(src);
    p.model = io::resolveProfilePath(src, p.model).string();
    for (std::string& t : p.trials) t = io::resolveProfilePath(src, t).string();
    const QString copy = path(name);
    io::saveProfile(p, copy.toStdString());
    return copy;
  }
  // The subject (the demo one unless told) and the model its profile names;
  // false, with the reason in the sink's log, if either does not open.
  [[nodiscard]] bool openSubjectAndModel(const QString& profile = demoProfilePath()) {
    return window_->openSubject(profile) && window_->openFile(window_->session()->modelPath());
  }
  // The demo subject and its model, the live fit's table drawn.
  [[nodiscard]] bool openDemoSubject() { return openSubjectAndModel() && waitForLiveFit(); }
  // A small subject of copies of the demo's recordings `stems` in the scratch
  // folder `folder` (so that a file can change or go away), with the paper
  // model; returns its profile's path, or empty when a copy failed.
  [[nodiscard]] QString copyOfDemoSubject(const QString& folder, const QStringList& stems) {
    const QString demo = QStringLiteral(STEPFIS_SOURCE_DIR) + QStringLiteral("/recordings/demo-subject/");
    QDir().mkpath(path(folder));
    io::SubjectProfile profile = io::loadProfile(demoProfilePath().toStdString());
    profile.trials.clear();
    for (const QString& stem : stems) {
      for (const QString& ext : {QStringLiteral(".csv"), QStringLiteral(".json")})
        if (!QFile::copy(demo + stem + ext, path(folder + QLatin1Char('/') + stem + ext))) return {};
      profile.trials.push_back(stem.toStdString());
    }
    profile.model = (QStringLiteral(STEPFIS_SOURCE_DIR) + QStringLiteral("/fis_models/paper-target-subject.json")).toStdString();
    const QString profilePath = path(folder + QStringLiteral("/profile.json"));
    io::saveProfile(profile, profilePath.toStdString());
    return profilePath;
  }
};

}  // namespace stepfis::ui::test
