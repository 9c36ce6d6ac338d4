#pragma once
// One tuning run on a worker thread (QThread), so that the window stays
// responsive: tuning::tune() with a progress sink that forwards, at most
// every `reportIntervalMs`, to the GUI thread (queued), and that Cancel stops
// from any thread. The Table-4 numbers before and after are computed on the
// worker too. The run owns copies of the model and the trials: the document
// and the subject may change meanwhile without touching it.

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "fis/engine.h"
#include "tuning/table_report.h"
#include "tuning/trial_data.h"
#include "tuning/tuner.h"

class QThread;

namespace stepfis::ui {

struct TuningOutcome {
  std::optional<tuning::TuneResult> result;  // empty when tune() threw
  QString error;
  std::optional<tuning::Table4Report> before;
  std::optional<tuning::Table4Report> after;  // only when not cancelled
};

class TuningRun : public QObject {
  Q_OBJECT

 public:
  TuningRun(fis::Engine start, std::vector<tuning::TrialData> trials, tuning::TuneOptions options, double weinbergK,
            QObject* parent = nullptr);
  // Cancels and waits for the worker: never leaves a thread behind.
  ~TuningRun() override;

  void start();
  void cancel();
  [[nodiscard]] bool isRunning() const;
  [[nodiscard]] int reportCount() const noexcept { return reports_; }
  // Valid after finished().
  [[nodiscard]] const TuningOutcome& outcome() const noexcept { return *outcome_; }
  void setReportIntervalMs(int ms) noexcept { reportIntervalMs_ = ms; }

 signals:
  // On the GUI thread. elapsedS since start; objective: best J so far (cm^2).
  void progress(double fraction, const QString& message, double objective, double elapsedS);
  void finished();

 private:
  class Sink;
  fis::Engine start_;
  std::vector<tuning::TrialData> trials_;
  tuning::TuneOptions options_;
  double weinbergK_;
  std::unique_ptr<Sink> sink_;
  std::shared_ptr<TuningOutcome> outcome_;
  QThread* thread_ = nullptr;
  int reports_ = 0;
  int reportIntervalMs_ = 40;
};

}  // namespace stepfis::ui
