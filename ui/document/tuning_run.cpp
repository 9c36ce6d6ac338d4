#include "document/tuning_run.h"

#include <QElapsedTimer>
#include <QMetaObject>
#include <QPointer>
#include <QThread>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "tuning/progress.h"

namespace stepfis::ui {

// Called on the worker: throttles and posts to the run's (GUI) thread.
class TuningRun::Sink final : public tuning::ProgressSink {
 public:
  explicit Sink(TuningRun* run) : run_(run) { clock_.start(); }
  void report(double fraction, std::string_view message, double objective) override {
    const qint64 now = clock_.elapsed();
    if (fraction < 1.0 && now - last_ < run_->reportIntervalMs_) return;
    last_ = now;
    const QString text = QString::fromUtf8(message.data(), static_cast<qsizetype>(message.size()));
    const double elapsed = static_cast<double>(now) / 1000.0;
    QPointer<TuningRun> run(run_);
    QMetaObject::invokeMethod(
        run_,
        [run, fraction, text, objective, elapsed] {
          TuningRun* r = run.data();
          if (r == nullptr) return;
          ++r->reports_;
          emit r->progress(fraction, text, objective, elapsed);
        },
        Qt::QueuedConnection);
  }

 private:
  TuningRun* run_;
  QElapsedTimer clock_;
  qint64 last_ = -1000000;
};

TuningRun::TuningRun(fis::Engine start, std::vector<tuning::TrialData> trials, tuning::TuneOptions options, double weinbergK,
                     QObject* parent)
    : QObject(parent),
      start_(std::move(start)),
      trials_(std::move(trials)),
      options_(std::move(options)),
      weinbergK_(weinbergK),
      sink_(std::make_unique<Sink>(this)),
      outcome_(std::make_shared<TuningOutcome>()) {}

TuningRun::~TuningRun() {
  if (thread_ != nullptr) {
    sink_->requestCancel();
    thread_->wait();
    delete thread_;  // finished: safe to delete here (no deleteLater: we may be going away)
  }
}

std::unique_ptr<TuningRun> TuningRun::crossValidation(const TuningRun& tuned, QObject* parent) {
  auto run = std::make_unique<TuningRun>(tuned.start_, tuned.trials_, tuned.options_, tuned.weinbergK_, parent);
  run->job_ = TuningJob::CrossValidate;
  if (tuned.outcome_->result) run->tuned_ = tuned.outcome_->result->model;
  return run;
}

void TuningRun::work(TuningJob job, const fis::Engine& start, const std::optional<fis::Engine>& tuned,
                     const std::vector<tuning::TrialData>& trials, const tuning::TuneOptions& options, double k,
                     tuning::ProgressSink& sink, TuningOutcome& outcome) {
  try {
    if (job == TuningJob::Tune) {
      outcome.before = tuning::buildReport(start, k, trials);
      outcome.result = tuning::tune(start, trials, options, sink);
      outcome.cancelled = outcome.result->cancelled;
      if (!outcome.cancelled) outcome.after = tuning::buildReport(outcome.result->model, k, trials);
      return;
    }
    if (!tuned) throw std::logic_error("cross-validation of a run that has no tuned model");
    outcome.folds = tuning::crossValidate(start, trials, options, sink);
    outcome.cancelled = sink.cancelled() || outcome.folds.size() < trials.size();
    if (!outcome.cancelled) outcome.after = tuning::buildReport(*tuned, k, trials, outcome.folds);
  } catch (const std::exception& e) {
    outcome.error = QString::fromStdString(e.what());
  }
}

void TuningRun::start() {
  if (thread_ != nullptr) return;
  // Only copies cross the thread: the worker never touches `this` except the sink.
  // The worker reads the members it is given, which nothing changes while it
  // runs (the destructor joins it first): no copies on the GUI thread.
  thread_ = QThread::create([outcome = outcome_, sink = sink_.get(), job = job_, &startModel = std::as_const(start_),
                             &tuned = std::as_const(tuned_), &trials = std::as_const(trials_),
                             &options = std::as_const(options_), k = weinbergK_] {
    work(job, startModel, tuned, trials, options, k, *sink, *outcome);
  });
  connect(thread_, &QThread::finished, this, &TuningRun::finished, Qt::QueuedConnection);
  thread_->start(QThread::LowPriority);  // the GUI thread keeps the upper hand
}

void TuningRun::cancel() { sink_->requestCancel(); }

bool TuningRun::isRunning() const { return thread_ != nullptr && thread_->isRunning(); }

}  // namespace stepfis::ui
