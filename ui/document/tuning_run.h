#pragma once
// One tuning run on a worker thread (QThread), so that the window stays
// responsive: tuning::tune() -- or, for a finished run, the leave-one-walk-out
// cross-validation of it (tuning::crossValidate on the same model, walks and
// options) -- with a progress sink that forwards, at most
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
#include "tuning/cross_validation.h"
#include "tuning/table_report.h"
#include "tuning/trial_data.h"
#include "tuning/tuner.h"

class QThread;

namespace stepfis::ui {

enum class TuningJob : unsigned char { Tune, CrossValidate };

struct TuningOutcome {
  std::optional<tuning::TuneResult> result;  // Tune: empty when tune() threw
  QString error;
  std::optional<tuning::Table4Report> before;  // Tune
  // Tune: the tuned model's report (only when not cancelled). CrossValidate:
  // the tuned model's report with the held-out figures (cvFuzzy, cvWeinberg),
  // only when every fold ran.
  std::optional<tuning::Table4Report> after;
  std::vector<tuning::FoldResult> folds;  // CrossValidate: the folds that ran
  bool cancelled = false;
};

class TuningRun : public QObject {
  Q_OBJECT

 public:
  TuningRun(fis::Engine start, std::vector<tuning::TrialData> trials, tuning::TuneOptions options, double weinbergK,
            QObject* parent = nullptr);
  // Cancels and waits for the worker: never leaves a thread behind.
  ~TuningRun() override;
  // The leave-one-walk-out cross-validation of a completed Tune run: the same
  // start model, walks, options and K; its report is of `tuned`'s result.
  [[nodiscard]] static std::unique_ptr<TuningRun> crossValidation(const TuningRun& tuned, QObject* parent = nullptr);

  void start();
  void cancel();
  [[nodiscard]] bool isRunning() const;
  [[nodiscard]] int reportCount() const noexcept { return reports_; }
  // Valid after finished().
  [[nodiscard]] const TuningOutcome& outcome() const noexcept { return *outcome_; }
  void setReportIntervalMs(int ms) noexcept { reportIntervalMs_ = ms; }
  [[nodiscard]] TuningJob job() const noexcept { return job_; }
  // What the run works on (copies taken at construction).
  [[nodiscard]] const fis::Engine& startModel() const noexcept { return start_; }
  [[nodiscard]] const std::vector<tuning::TrialData>& trials() const noexcept { return trials_; }
  [[nodiscard]] const tuning::TuneOptions& options() const noexcept { return options_; }
  [[nodiscard]] double weinbergK() const noexcept { return weinbergK_; }

 signals:
  // On the GUI thread. elapsedS since start; objective: best J so far (cm^2).
  void progress(double fraction, const QString& message, double objective, double elapsedS);
  void finished();

 private:
  class Sink;
  // The worker's job; reads only its arguments (never `this`).
  static void work(TuningJob job, const fis::Engine& start, const std::optional<fis::Engine>& tuned,
                   const std::vector<tuning::TrialData>& trials, const tuning::TuneOptions& options, double k,
                   tuning::ProgressSink& sink, TuningOutcome& outcome);
  TuningJob job_ = TuningJob::Tune;
  fis::Engine start_;
  std::optional<fis::Engine> tuned_;  // CrossValidate: the model whose report it makes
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
