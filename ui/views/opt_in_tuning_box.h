#pragma once
// The tuning options beyond the recommendation (docs/tuning.md): the start
// from the subject's own law, the start as a scaled prior, the pull towards
// the subject's law (anchor) and the smoothness grid's strength spacing, the
// grids over the model's ranges, and the pull chosen by cross-validation.
// The same TuneOptions fields as `stepfis tune --law-first / --law-only /
// --fit-scales / --scales-only / --anchor / --strength-power /
// --grid-over-model / --pull-cv / --pull-cv-folds`.

#include <QGroupBox>
#include <optional>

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
  // The controls to `options`' values.
  void setFrom(const tuning::TuneOptions& options);
  // Why the options cannot be taken as typed (the pull candidates' text), if so.
  [[nodiscard]] std::optional<QString> problem() const;

 private:
  [[nodiscard]] QComboBox* buildLawChoice();
  [[nodiscard]] QComboBox* buildScalesChoice();
  void buildPullChoice();

  QComboBox* lawStart_;  // no, copy then tune (lawFirst), copy only (lawOnly)
  QComboBox* scales_;    // no, fit the scales then tune (fitScales), scales only (scalesOnly)
  QDoubleSpinBox* anchor_;
  QDoubleSpinBox* strengthPower_;
  QCheckBox* gridOverModel_;
  QLineEdit* pullCandidates_;
  QComboBox* pullFolds_;
};

}  // namespace stepfis::ui
