#pragma once
// The numbers of the compare view, computed off the GUI thread: both models'
// surfaces on their common grid, the difference B - A and Table 4 of the
// subject's walks under each model (tuning::buildReport takes ~40 ms on the
// demo subject: too long for the GUI thread). compareModels() is the pure
// computation; ModelComparison runs it on a worker, one run at a time, the
// newest request replacing any that waits.

#include <QObject>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fis/engine.h"
#include "models/surface_difference.h"
#include "tuning/table_report.h"
#include "tuning/trial_data.h"

class QThread;

namespace stepfis::ui {

struct ComparisonInput {
  fis::Engine a;
  bool aValid = false;  // A can be evaluated
  std::optional<fis::Engine> b;
  std::optional<InputBox> box;  // the common grid box (commonInputBox), else A's own
  InputBox gridBox;             // what the grid spans
  int gridPoints = 41;
  bool surfaces = true;  // false: the tables only (the live fit draws its own grid at once)
  std::shared_ptr<const std::vector<tuning::TrialData>> trials;  // empty: no tables
  // B's walks when B was tuned on another step-feature span than the one the
  // trials are computed over (subject::featureSpanFor); empty: `trials`.
  std::shared_ptr<const std::vector<tuning::TrialData>> trialsB;
  double weinbergK = 0.0;
  // B's side is recomputed only when asked; otherwise these come back as given.
  bool computeB = true;
  SurfaceGrid gridB;
  std::optional<tuning::Table4Report> reportB;
};

struct ComparisonResult {
  SurfaceGrid gridA, gridB;
  std::optional<InputBox> box;
  SurfaceDifference difference;  // valid() when both grids are
  std::optional<tuning::Table4Report> reportA, reportB;
  std::string reportErrorA, reportErrorB;  // why a report is missing (buildReport's message)
  double workMs = 0.0;  // worker time
};

[[nodiscard]] ComparisonResult compareModels(const ComparisonInput& input);

class ModelComparison : public QObject {
  Q_OBJECT

 public:
  explicit ModelComparison(QObject* parent = nullptr);
  ~ModelComparison() override;  // waits for a running worker

  // Starts at once, or after the running one (then only the newest waits).
  void request(ComparisonInput input);
  [[nodiscard]] bool isBusy() const noexcept { return worker_ != nullptr; }

 signals:
  void finished(const stepfis::ui::ComparisonResult& result);

 private:
  void start(ComparisonInput input);
  void onWorkerFinished();

  std::unique_ptr<QThread> worker_;  // waited for before it is released
  std::shared_ptr<ComparisonResult> out_;
  std::optional<ComparisonInput> waiting_;
};

}  // namespace stepfis::ui
