#pragma once
// The tuning options beyond the recommendation (docs/tuning.md): the start
// from the subject's own law, the start as a scaled prior, the pull towards
// the subject's law (anchor) and the smoothness grid's strength spacing, the
// grids over the model's ranges, and the pull chosen by cross-validation.
// The same TuneOptions fields as `stepfis tune --law-first / --law-only /
// --fit-scales / --scales-only / --anchor / --strength-power /
// --grid-over-model / --pull-cv / --pull-cv-folds`, and the span the walks'
// step features are taken over for the run (`--feature-span`, a chain setting).

#include <QGroupBox>
#include <optional>

#include "signal/step_feature_span.h"
#include "tuning/tuner.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;

namespace stepfis::ui {

class OptInTuningBox : public QGroupBox {
  Q_OBJECT

 public:
  OptInTuningBox(const tuning::TuneOptions& defaults, QWidget* parent = nullptr);

  // Writes this box's fields into `options` (the pull candidates only when
  // their text reads; see problem()).
  void writeTo(tuning::TuneOptions& options) const;
  // The controls to `options`' values; the span to the model's (no request).
  void setFrom(const tuning::TuneOptions& options);
  // The span asked for (`stepfis tune --feature-span`); nullopt: the model's
  // (subject::featureSpanFor decides).
  [[nodiscard]] std::optional<signal::StepFeatureSpan> requestedFeatureSpan() const;
  void setRequestedFeatureSpan(std::optional<signal::StepFeatureSpan> span);
  // The span the current model was tuned on, shown in the "the model's" item.
  void showModelFeatureSpan(signal::StepFeatureSpan span);
  // Why the options cannot be taken as typed (the pull candidates' text), if so.
  [[nodiscard]] std::optional<QString> problem() const;

 private:
  [[nodiscard]] QComboBox* buildLawChoice();
  [[nodiscard]] QComboBox* buildScalesChoice();
  void buildPullChoice();
  [[nodiscard]] QComboBox* buildFeatureSpanChoice();

  QComboBox* lawStart_;  // no, copy then tune (lawFirst), copy only (lawOnly)
  QComboBox* scales_;    // no, fit the scales then tune (fitScales), scales only (scalesOnly)
  QDoubleSpinBox* anchor_;
  QDoubleSpinBox* strengthPower_;
  QCheckBox* gridOverModel_;
  QLineEdit* pullCandidates_;
  QComboBox* pullFolds_;
  QComboBox* featureSpan_;  // data: -1 the model's, else a signal::StepFeatureSpan
};

}  // namespace stepfis::ui
