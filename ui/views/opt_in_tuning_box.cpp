#include "views/opt_in_tuning_box.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <stdexcept>

#include "tuning/tune_options_check.h"
#include "views/feature_span_text.h"
#include "views/limit_spin_boxes.h"
#include "views/tune_option_label.h"

namespace stepfis::ui {

OptInTuningBox::OptInTuningBox(const tuning::TuneOptions& defaults, QWidget* parent)
    : QGroupBox(tr("Opt-in (beyond the recommendation)"), parent) {
  using F = tuning::TuneOptionField;
  setObjectName(QStringLiteral("optInTuning"));
  anchor_ = new QDoubleSpinBox(this);
  anchor_->setObjectName(QStringLiteral("anchor"));
  setLimits(anchor_, tuning::kAnchorLimits, 1);
  anchor_->setSpecialValueText(tr("off"));
  anchor_->setToolTip(tr("Weight of the surface's mean squared departure from the subject's own 2-4-number law of "
                         "step length (fitted on the same walks), on the smoothness grid (stepfis tune --anchor)"));
  strengthPower_ = new QDoubleSpinBox(this);
  strengthPower_->setObjectName(QStringLiteral("strengthPower"));
  setLimits(strengthPower_, tuning::kStrengthSpacingLimits, 2);
  strengthPower_->setSingleStep(0.05);
  strengthPower_->setSpecialValueText(tr("logarithmic"));
  strengthPower_->setPrefix(tr("g^"));
  strengthPower_->setToolTip(tr("The smoothness and anchor grid's strengths evenly in g^P (0: evenly in log g) "
                                "(stepfis tune --strength-power)"));
  gridOverModel_ = new QCheckBox(tr("grids cover the model's ranges too"), this);
  gridOverModel_->setObjectName(QStringLiteral("gridOverModel"));
  gridOverModel_->setToolTip(tr("The smoothness, anchor and ensemble grids cover the starting model's input ranges, "
                                "not only the walks' steps: where no tuning step lies the anchor holds the surface "
                                "(stepfis tune --grid-over-model)"));
  auto* layout = new QFormLayout(this);
  layout->setRowWrapPolicy(QFormLayout::WrapAllRows);  // labels above: the long ones would widen the column
  layout->addRow(tuneOptionLabel(F::LawFirst), buildLawChoice());
  layout->addRow(tuneOptionLabel(F::ScalesOnly), buildScalesChoice());
  layout->addRow(tuneOptionLabel(F::Anchor), anchor_);
  layout->addRow(tuneOptionLabel(F::StrengthSpacing), strengthPower_);
  layout->addRow(gridOverModel_);
  buildPullChoice();
  layout->addRow(tuneOptionLabel(F::PullCandidates), pullCandidates_);
  layout->addRow(tuneOptionLabel(F::PullFolds), pullFolds_);
  layout->addRow(tr("Step features over"), buildFeatureSpanChoice());
  setFrom(defaults);
}

// stepfis tune --law-first / --law-only (docs/tuning.md, "Can the fuzzy structure follow the law?").
QComboBox* OptInTuningBox::buildLawChoice() {
  lawStart_ = new QComboBox(this);
  lawStart_->setObjectName(QStringLiteral("lawStart"));
  lawStart_->addItems({tr("no"), tr("copy of it, then tune"), tr("copy of it only")});
  lawStart_->setToolTip(tr("Fit the subject's own 2-4-number law of step length (in frequency and strength^0.25) on "
                           "the walks, make the model a copy of it over the region the steps cover, then tune from "
                           "that copy (or keep the copy). Opt-in: on the simulated population it lowers the free-walk "
                           "error, but misses the demo's Table 4 as a copy only (docs/tuning.md)"));
  return lawStart_;
}

// stepfis tune --fit-scales / --scales-only: the model as a prior (e.g. fis_models/population-prior.json).
QComboBox* OptInTuningBox::buildScalesChoice() {
  scales_ = new QComboBox(this);
  scales_->setObjectName(QStringLiteral("scales"));
  scales_->addItems({tr("no"), tr("fit its scales, then tune"), tr("fit its scales only")});
  scales_->setToolTip(tr("Treat the current model as a prior (a population model): first fit a step-length scale "
                         "and a strength scale to the walks, then tune from the scaled model pulled towards it (or "
                         "keep the scaled model: for very few walks)"));
  return scales_;
}

// stepfis tune --pull-cv LIST --pull-cv-folds trials|lengths.
void OptInTuningBox::buildPullChoice() {
  pullCandidates_ = new QLineEdit(this);
  pullCandidates_->setObjectName(QStringLiteral("pullCandidates"));
  pullCandidates_->setPlaceholderText(tr("off (e.g. 5,1000,100000)"));
  pullCandidates_->setToolTip(tr("Comma-separated pull weights (cm²): each is scored by cross-validation on the "
                                 "walks and the best one replaces 'pull to start'. Costs one tuning per walk (or "
                                 "per design length) and weight"));
  connect(pullCandidates_, &QLineEdit::textChanged, this, [this] {
    pullCandidates_->setStyleSheet(problem() ? QStringLiteral("QLineEdit { color: #b00020; }") : QString());
  });
  pullFolds_ = new QComboBox(this);
  pullFolds_->setObjectName(QStringLiteral("pullFolds"));
  pullFolds_->addItem(tr("one walk at a time"), static_cast<int>(tuning::PullFolds::Trials));
  pullFolds_->addItem(tr("one design length at a time"), static_cast<int>(tuning::PullFolds::Lengths));
  pullFolds_->setToolTip(tr("What the pull's cross-validation leaves out: a walk, or every walk of one marker "
                            "length (a free walk's steps lie between the design lengths; leaving a length out asks "
                            "for that interpolation)"));
}

// stepfis tune --feature-span: a setting of the chain the walks are loaded with, not of the tuner.
QComboBox* OptInTuningBox::buildFeatureSpanChoice() {
  using S = signal::StepFeatureSpan;
  featureSpan_ = new QComboBox(this);
  featureSpan_->setObjectName(QStringLiteral("featureSpan"));
  featureSpan_->addItem(QString(), -1);
  for (S span : {S::Step, S::PreviousPair, S::CentredStride}) {
    featureSpan_->addItem(featureSpanText(span), static_cast<int>(span));
    featureSpan_->setItemData(featureSpan_->count() - 1, featureSpanHelp(span), Qt::ToolTipRole);
  }
  featureSpan_->setToolTip(
      tr("Which steps each walk step's frequency and strength are taken over for this run: the step alone (the "
         "paper), the step and the one before, or the centred stride (stepfis tune --feature-span). A valley that "
         "comes late makes one step long and the next short; over two steps that cancels. Apply records the span "
         "in the model, and the panels then compute the subject's steps over it. Not a default: on mobgap-lab's "
         "real steps, chosen leave-one-person-out, it helped 1 of 3 people (docs/signal-chain.md)"));
  showModelFeatureSpan(S::Step);
  return featureSpan_;
}

std::optional<signal::StepFeatureSpan> OptInTuningBox::requestedFeatureSpan() const {
  const int chosen = featureSpan_->currentData().toInt();
  if (chosen < 0) return std::nullopt;
  return static_cast<signal::StepFeatureSpan>(chosen);
}

void OptInTuningBox::setRequestedFeatureSpan(std::optional<signal::StepFeatureSpan> span) {
  featureSpan_->setCurrentIndex(featureSpan_->findData(span ? static_cast<int>(*span) : -1));
}

void OptInTuningBox::showModelFeatureSpan(signal::StepFeatureSpan span) {
  featureSpan_->setItemText(0, tr("as the model was tuned (%1)").arg(featureSpanText(span)));
  featureSpan_->setItemData(0, tr("The span the current model records (else the step): %1").arg(featureSpanHelp(span)),
                            Qt::ToolTipRole);
}

void OptInTuningBox::writeTo(tuning::TuneOptions& o) const {
  o.lawFirst = lawStart_->currentIndex() > 0;
  o.lawOnly = lawStart_->currentIndex() == 2;
  o.fitScales = scales_->currentIndex() > 0;
  o.scalesOnly = scales_->currentIndex() == 2;
  o.objective.anchorWeight = anchor_->value();
  o.objective.smoothnessStrengthPower = strengthPower_->value();
  o.gridOverModel = gridOverModel_->isChecked();
  o.pullFolds = static_cast<tuning::PullFolds>(pullFolds_->currentData().toInt());
  o.pullCandidates.clear();
  if (!problem()) o.pullCandidates = tuning::parseWeightList(pullCandidates_->text().toStdString());
}

void OptInTuningBox::setFrom(const tuning::TuneOptions& o) {
  lawStart_->setCurrentIndex(o.lawOnly ? 2 : o.lawFirst ? 1 : 0);
  scales_->setCurrentIndex(o.scalesOnly ? 2 : o.fitScales ? 1 : 0);
  anchor_->setValue(o.objective.anchorWeight);
  strengthPower_->setValue(o.objective.smoothnessStrengthPower);
  gridOverModel_->setChecked(o.gridOverModel);
  pullCandidates_->setText(QString::fromStdString(tuning::weightListText(o.pullCandidates)));
  pullFolds_->setCurrentIndex(pullFolds_->findData(static_cast<int>(o.pullFolds)));
  setRequestedFeatureSpan(std::nullopt);
}

std::optional<QString> OptInTuningBox::problem() const {
  try {
    (void)tuning::parseWeightList(pullCandidates_->text().toStdString());
  } catch (const std::invalid_argument& e) {
    return tr("'%1': %2").arg(tuneOptionLabel(tuning::TuneOptionField::PullCandidates), QString::fromUtf8(e.what()));
  }
  return std::nullopt;
}

}  // namespace stepfis::ui
