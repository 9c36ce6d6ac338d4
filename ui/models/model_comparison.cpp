#include "models/model_comparison.h"

#include <QElapsedTimer>
#include <QThread>
#include <exception>
#include <utility>

namespace stepfis::ui {

namespace {
std::optional<tuning::Table4Report> reportOf(const fis::Engine& e, double k,
                                             const std::vector<tuning::TrialData>& trials, std::string& error) {
  try {
    return tuning::buildReport(e, k, trials);
  } catch (const std::exception& ex) {
    error = ex.what();
    return std::nullopt;  // the table stays empty, the summary says "-"
  }
}
}  // namespace

ComparisonResult compareModels(const ComparisonInput& in) {
  QElapsedTimer clock;
  clock.start();
  ComparisonResult r;
  r.box = in.box;
  const bool tables = in.trials && !in.trials->empty();
  if (in.aValid) {
    if (in.surfaces) r.gridA = computeSurfaceOver(in.a, in.gridPoints, in.gridBox);
    if (tables) r.reportA = reportOf(in.a, in.weinbergK, *in.trials, r.reportErrorA);
  }
  if (in.computeB) {
    if (in.b && in.box && in.surfaces) r.gridB = computeSurfaceOver(*in.b, in.gridPoints, *in.box);
    if (in.b && tables) r.reportB = reportOf(*in.b, in.weinbergK, in.trialsB ? *in.trialsB : *in.trials, r.reportErrorB);
  } else {
    r.gridB = in.gridB;
    r.reportB = in.reportB;
  }
  r.difference = surfaceDifference(r.gridA, r.gridB);
  r.workMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
  return r;
}

ModelComparison::ModelComparison(QObject* parent) : QObject(parent) {}

ModelComparison::~ModelComparison() {
  if (worker_ != nullptr) {
    worker_->wait();
  }
}

void ModelComparison::request(ComparisonInput input) {
  if (worker_ != nullptr) {
    // A waiting request that would have recomputed B still must.
    if (waiting_ && waiting_->computeB) input.computeB = true;
    waiting_ = std::move(input);
    return;
  }
  start(std::move(input));
}

void ModelComparison::start(ComparisonInput input) {
  out_ = std::make_shared<ComparisonResult>();
  // The worker owns its input: the document may change meanwhile.
  worker_.reset(QThread::create([out = out_, in = std::move(input)] { *out = compareModels(in); }));
  connect(worker_.get(), &QThread::finished, this, &ModelComparison::onWorkerFinished, Qt::QueuedConnection);
  worker_->start(QThread::LowPriority);
}

void ModelComparison::onWorkerFinished() {
  if (worker_ == nullptr) return;
  worker_->wait();
  worker_.reset();
  std::shared_ptr<ComparisonResult> done = std::move(out_);
  if (waiting_) {
    // Out of date already: run the newest request instead of showing this.
    ComparisonInput next = std::move(*waiting_);
    waiting_.reset();
    // B's side may have been computed by the run just finished.
    if (!next.computeB && done) {
      next.gridB = done->gridB;
      next.reportB = done->reportB;
    }
    start(std::move(next));
    return;
  }
  if (done) emit finished(*done);
}

}  // namespace stepfis::ui
