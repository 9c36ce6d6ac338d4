#include "views/tuning_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QElapsedTimer>
#include <algorithm>
#include <cmath>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "document/tuning_run.h"
#include "tuning/algorithms.h"
#include "tuning/recommended_options.h"
#include "tuning/tune_options_check.h"
#include "views/time_series_chart.h"

namespace stepfis::ui {

namespace {
constexpr int kMaxPlotPoints = 2000;

// Times a GUI-thread handler into a running maximum.
class HandlerTimer {
 public:
  explicit HandlerTimer(double& maxMs) : max_(maxMs) { clock_.start(); }
  ~HandlerTimer() { max_ = std::max(max_, static_cast<double>(clock_.nsecsElapsed()) / 1e6); }
  HandlerTimer(const HandlerTimer&) = delete;
  HandlerTimer& operator=(const HandlerTimer&) = delete;

 private:
  double& max_;
  QElapsedTimer clock_;
};
QString fixed(double v, int digits = 2) { return std::isnan(v) ? QStringLiteral("-") : QString::number(v, 'f', digits); }

void setLimits(QSpinBox* box, tuning::IntegerLimits limits) {
  box->setRange(static_cast<int>(limits.min), static_cast<int>(limits.max));
}

// An excluded end moves in by the box's last decimal.
void setLimits(QDoubleSpinBox* box, tuning::NumberLimits limits, int decimals) {
  box->setDecimals(decimals);
  const double step = std::pow(10.0, -decimals);
  box->setRange(limits.minIncluded ? limits.min : limits.min + step, limits.maxIncluded ? limits.max : limits.max - step);
}

QString qstring(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

QString TuningPanel::fieldLabel(tuning::TuneOptionField field) {
  using F = tuning::TuneOptionField;
  switch (field) {
    case F::Algorithm: return tr("NLopt algorithm");
    case F::MaxEvaluations: return tr("max. evaluations");
    case F::MaxTime: return tr("max. time");
    case F::Seed: return tr("seed");
    case F::MinWidth: return tr("min. peak spacing (of range)");
    case F::HuberDelta: return tr("Huber delta");
    case F::Pull: return tr("pull to start (cm²)");
    case F::TransientWeight: return tr("transient-step weight");
    case F::Smoothness: return tr("surface smoothness");
    case F::SearchRules: return tr("search the rule consequents too");
    case F::Monotone: return tr("rule search keeps the table monotone");
    case F::Starts: return tr("starts");
    case F::Ensemble: return tr("ensemble members");
    case F::Rounds:
    case F::StartSpread:
    case F::MemberSpread:
    case F::DistillGrid:
    case F::Workers:
    case F::ScalesOnly:
    case F::PullCandidates:
    case F::StrengthSpacing:
    case F::Anchor: break;  // not on the panel
  }
  return qstring(tuning::tuneOptionName(field));
}

TuningPanel::TuningPanel(ModelDocument* doc, SubjectSession* session, QWidget* parent)
    : QWidget(parent), doc_(doc), session_(session) {
  const tuning::TuneOptions defaults;

  auto* freeBox = new QGroupBox(tr("Free variables"), this);
  freeFrequency_ = new QCheckBox(tr("frequency terms"), freeBox);
  freeStrength_ = new QCheckBox(tr("strength terms"), freeBox);
  freeOutput_ = new QCheckBox(tr("step-length terms"), freeBox);
  freeFeet_ = new QCheckBox(tr("feet move too (else peaks only, Ruspini partitions)"), freeBox);
  for (QCheckBox* c : {freeFrequency_, freeStrength_, freeOutput_, freeFeet_}) c->setChecked(true);
  minWidth_ = new QDoubleSpinBox(freeBox);
  setLimits(minWidth_, tuning::kMinWidthLimits, 3);
  minWidth_->setSingleStep(0.01);
  minWidth_->setValue(defaults.map.minWidth);
  rules_ = new QCheckBox(fieldLabel(tuning::TuneOptionField::SearchRules), freeBox);
  monotone_ = new QCheckBox(fieldLabel(tuning::TuneOptionField::Monotone), freeBox);
  rules_->setObjectName(QStringLiteral("rules"));
  monotone_->setObjectName(QStringLiteral("monotone"));
  minWidth_->setObjectName(QStringLiteral("minWidth"));
  auto* freeLayout = new QFormLayout(freeBox);
  freeLayout->addRow(freeFrequency_);
  freeLayout->addRow(freeStrength_);
  freeLayout->addRow(freeOutput_);
  freeLayout->addRow(freeFeet_);
  freeLayout->addRow(fieldLabel(tuning::TuneOptionField::MinWidth), minWidth_);
  freeLayout->addRow(rules_);
  freeLayout->addRow(monotone_);

  auto* algoBox = new QGroupBox(tr("Algorithm and objective"), this);
  algorithm_ = new QComboBox(algoBox);
  for (const tuning::AlgorithmInfo& a : tuning::availableAlgorithms()) {
    algorithm_->addItem(QString::fromUtf8(a.name.data(), static_cast<qsizetype>(a.name.size())));
    algorithm_->setItemData(algorithm_->count() - 1,
                            QString::fromUtf8(a.description.data(), static_cast<qsizetype>(a.description.size())),
                            Qt::ToolTipRole);
  }
  algorithm_->setCurrentText(QString::fromStdString(defaults.algorithm));
  huber_ = new QDoubleSpinBox(algoBox);
  // 0 stands for "no Huber delta" (kHuberDeltaLimitsCm excludes it).
  huber_->setRange(0.0, tuning::kHuberDeltaLimitsCm.max);
  huber_->setSuffix(tr(" cm"));
  huber_->setSpecialValueText(tr("off (squared error)"));
  pull_ = new QDoubleSpinBox(algoBox);
  setLimits(pull_, tuning::kPullLimits, 1);
  pull_->setValue(defaults.objective.pullWeight);
  transientWeight_ = new QDoubleSpinBox(algoBox);
  setLimits(transientWeight_, tuning::kTransientWeightLimits, 2);
  transientWeight_->setSingleStep(0.1);
  transientWeight_->setValue(defaults.objective.transientWeight);
  transientWeight_->setToolTip(tr("Weight of each walk's first 2 and last detected step (gait initiation and "
                                  "termination) in the per-step loss; 1: like any step"));
  smoothness_ = new QDoubleSpinBox(algoBox);
  setLimits(smoothness_, tuning::kSmoothnessLimits, 1);
  smoothness_->setSpecialValueText(tr("off"));
  smoothness_->setValue(defaults.objective.smoothnessWeight);
  smoothness_->setToolTip(tr("Weight of the surface's roughness (mean squared second difference on a 12 x 12 grid "
                             "over the steps' inputs): between the design walks the surface bends least "
                             "(docs/tuning.md)"));
  starts_ = new QSpinBox(algoBox);
  setLimits(starts_, tuning::kStartsLimits);
  starts_->setValue(defaults.starts);
  starts_->setToolTip(tr("Multi-start: the whole search from the start and from N-1 random moves of it; the lowest "
                         "objective wins (limits are per start)"));
  ensemble_ = new QSpinBox(algoBox);
  setLimits(ensemble_, tuning::kEnsembleLimits);
  ensemble_->setSpecialValueText(tr("off"));
  ensemble_->setValue(defaults.ensemble);
  ensemble_->setToolTip(tr("Ensemble: tune N members from the start and from small random moves of it, take their "
                           "median surface and fit one model to it; one run's result moves with tiny changes, the "
                           "median hardly does (limits are per member)"));
  ensemble_->setObjectName(QStringLiteral("ensemble"));
  // Multi-start keeps the best member, the ensemble their median: one or the other.
  connect(ensemble_, &QSpinBox::valueChanged, this, [this](int n) { starts_->setEnabled(n == 1); });
  connect(starts_, &QSpinBox::valueChanged, this, [this](int n) { ensemble_->setEnabled(n == 1); });
  transientWeight_->setObjectName(QStringLiteral("transientWeight"));
  smoothness_->setObjectName(QStringLiteral("smoothness"));
  starts_->setObjectName(QStringLiteral("starts"));
  recommended_ = new QPushButton(tr("Recommended"), algoBox);
  recommended_->setObjectName(QStringLiteral("recommended"));
  recommended_->setToolTip(
      tr("The options recommended for design walks: %1 (stepfis tune --recommended)")
          .arg(qstring(tuning::joinSettings(tuning::recommendedSettings(), tuning::tuneOptionName, ", "))));
  connect(recommended_, &QPushButton::clicked, this, &TuningPanel::setRecommended);
  auto* algoLayout = new QFormLayout(algoBox);
  using F = tuning::TuneOptionField;
  algoLayout->addRow(fieldLabel(F::Algorithm), algorithm_);
  algoLayout->addRow(fieldLabel(F::HuberDelta), huber_);
  algoLayout->addRow(fieldLabel(F::Pull), pull_);
  algoLayout->addRow(fieldLabel(F::TransientWeight), transientWeight_);
  algoLayout->addRow(fieldLabel(F::Smoothness), smoothness_);
  algoLayout->addRow(fieldLabel(F::Starts), starts_);
  algoLayout->addRow(fieldLabel(F::Ensemble), ensemble_);
  algoLayout->addRow(recommended_);

  auto* limitBox = new QGroupBox(tr("Limits"), this);
  maxEvals_ = new QSpinBox(limitBox);
  setLimits(maxEvals_, tuning::kMaxEvaluationsLimits);
  maxEvals_->setValue(static_cast<int>(defaults.maxEvaluations));
  maxTime_ = new QDoubleSpinBox(limitBox);
  setLimits(maxTime_, tuning::kMaxTimeLimitsS, 2);
  maxTime_->setSuffix(tr(" s"));
  maxTime_->setSpecialValueText(tr("none"));
  seed_ = new QSpinBox(limitBox);
  setLimits(seed_, tuning::kSeedLimits);
  seed_->setValue(static_cast<int>(defaults.seed));
  auto* limitLayout = new QFormLayout(limitBox);
  limitLayout->addRow(fieldLabel(F::MaxEvaluations), maxEvals_);
  limitLayout->addRow(fieldLabel(F::MaxTime), maxTime_);
  limitLayout->addRow(fieldLabel(F::Seed), seed_);

  run_ = new QPushButton(tr("Run"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  apply_ = new QPushButton(tr("Apply"), this);
  discard_ = new QPushButton(tr("Discard"), this);
  apply_->setToolTip(tr("Replace the model by the tuned one (one undo step)"));
  connect(run_, &QPushButton::clicked, this, &TuningPanel::startTuning);
  connect(cancel_, &QPushButton::clicked, this, &TuningPanel::cancelTuning);
  connect(apply_, &QPushButton::clicked, this, &TuningPanel::applyResult);
  connect(discard_, &QPushButton::clicked, this, &TuningPanel::discardResult);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {run_, cancel_, apply_, discard_}) buttons->addWidget(b);

  auto* left = new QVBoxLayout;
  left->addWidget(freeBox);
  left->addWidget(algoBox);
  left->addWidget(limitBox);
  left->addLayout(buttons);
  left->addStretch();

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setFormat(QStringLiteral("%p%"));
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  plot_ = new TimeSeriesChart(tr("Objective J (best so far)"), tr("time (s)"), tr("J (cm²)"), this);
  plot_->addSeries(tr("J"), {}, QColor(40, 80, 200));
  compare_ = new QTableWidget(6, 3, this);
  compare_->setHorizontalHeaderLabels({tr("Before"), tr("After"), tr("Change")});
  compare_->setVerticalHeaderLabels({tr("objective J (cm²)"), tr("FL total distance error (%)"),
                                     tr("FL mean per-trial distance error (%)"), tr("FL max per-trial mean error (cm)"),
                                     tr("FL per-step RMSE (cm)"), tr("4th-root total distance error (%)")});
  compare_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  compare_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  compare_->verticalHeader()->setDefaultSectionSize(compare_->fontMetrics().height() + 4);
  compare_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  compare_->setFixedHeight(6 * (compare_->fontMetrics().height() + 4) + compare_->horizontalHeader()->sizeHint().height() + 4);

  auto* right = new QVBoxLayout;
  right->addWidget(progress_);
  right->addWidget(status_);
  right->addWidget(plot_, 1);
  right->addWidget(new QLabel(tr("Table 4 numbers on the subject's walks, before and after:"), this));
  right->addWidget(compare_);

  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 0);
  layout->addLayout(right, 1);

  connect(session_, &SubjectSession::trialDataChanged, this, &TuningPanel::updateButtons);
  connect(doc_, &ModelDocument::modelChanged, this, &TuningPanel::updateButtons);
  status_->setText(tr("Tunes the current model on the subject's walks (features extracted once). The window stays "
                      "usable while it runs."));
  fillComparison();
  updateButtons();
}

TuningPanel::~TuningPanel() = default;  // ~TuningRun cancels and joins

tuning::TuneOptions TuningPanel::options() const {
  tuning::TuneOptions o;
  o.algorithm = algorithm_->currentText().toStdString();
  o.maxEvaluations = maxEvals_->value();
  o.maxTimeS = maxTime_->value();
  o.seed = static_cast<unsigned>(seed_->value());
  o.map.freeInputs = {freeFrequency_->isChecked(), freeStrength_->isChecked()};
  o.map.freeOutput = freeOutput_->isChecked();
  o.map.freeFeet = freeFeet_->isChecked();
  o.map.minWidth = minWidth_->value();
  if (huber_->value() > 0) o.objective.huberDeltaCm = huber_->value();
  o.objective.pullWeight = pull_->value();
  o.objective.transientWeight = transientWeight_->value();
  o.objective.smoothnessWeight = smoothness_->value();
  o.starts = starts_->value();
  o.ensemble = o.starts > 1 ? 1 : ensemble_->value();
  o.objective.threads = 1;  // the other core stays with the window (and the rest of the machine)
  o.searchRules = rules_->isChecked();
  o.monotone = monotone_->isChecked();
  return o;
}

void TuningPanel::setRecommended() {
  const tuning::TuneOptions r = tuning::recommendedOptions();
  freeFrequency_->setChecked(r.map.freeInputs[0]);
  freeStrength_->setChecked(r.map.freeInputs[1]);
  freeOutput_->setChecked(r.map.freeOutput);
  freeFeet_->setChecked(r.map.freeFeet);
  minWidth_->setValue(r.map.minWidth);
  algorithm_->setCurrentText(QString::fromStdString(r.algorithm));
  huber_->setValue(r.objective.huberDeltaCm.value_or(0.0));
  pull_->setValue(r.objective.pullWeight);
  transientWeight_->setValue(r.objective.transientWeight);
  smoothness_->setValue(r.objective.smoothnessWeight);
  starts_->setValue(r.starts);
  ensemble_->setValue(r.ensemble);
  rules_->setChecked(r.searchRules);
  monotone_->setChecked(r.monotone);
  maxEvals_->setValue(static_cast<int>(r.maxEvaluations));
  maxTime_->setValue(r.maxTimeS);
  seed_->setValue(static_cast<int>(r.seed));
}

bool TuningPanel::isRunning() const { return runner_ != nullptr; }

bool TuningPanel::startTuning() {
  if (runner_) return false;
  maxHandlerMs_ = 0.0;
  const HandlerTimer timing(maxHandlerMs_);
  std::vector<tuning::TrialData> trials = session_->walkTrials();
  if (trials.empty()) {
    status_->setText(tr("Open a subject with walk recordings first."));
    return false;
  }
  if (!doc_->canEvaluate()) {
    status_->setText(tr("The model is not valid; fix it first (see the Validation panel)."));
    return false;
  }
  const tuning::TuneOptions chosen = options();
  if (const auto problem = tuning::validateTuneOptions(chosen, [](tuning::TuneOptionField f) {
        return QStringLiteral("'%1'").arg(fieldLabel(f)).toStdString();
      })) {
    status_->setText(tr("Cannot tune: %1.").arg(qstring(problem->message)));
    return false;
  }
  result_.reset();
  objective_.clear();
  plot_->setSeriesPoints(0, {});
  progress_->setValue(0);
  reports_ = 0;
  const auto walks = trials.size();
  runner_ = std::make_unique<TuningRun>(doc_->engine(), std::move(trials), chosen, session_->weinbergK());
  connect(runner_.get(), &TuningRun::progress, this, &TuningPanel::onProgress);
  connect(runner_.get(), &TuningRun::finished, this, &TuningPanel::onFinished);
  runner_->start();
  status_->setText(tr("Running %1 on %2 walks...").arg(algorithm_->currentText()).arg(walks));
  fillComparison();
  updateButtons();
  return true;
}

void TuningPanel::cancelTuning() {
  const HandlerTimer timing(maxHandlerMs_);
  if (runner_) {
    runner_->cancel();
    status_->setText(tr("Cancelling..."));
  }
}

void TuningPanel::onProgress(double fraction, const QString& message, double objective, double elapsedS) {
  const HandlerTimer timing(maxHandlerMs_);
  ++reports_;
  progress_->setValue(static_cast<int>(std::lround(1000.0 * std::clamp(fraction, 0.0, 1.0))));
  if (std::isfinite(objective)) {
    objective_.append(QPointF(elapsedS, objective));
    if (objective_.size() > kMaxPlotPoints) {  // keep every other point: the plot stays cheap
      QList<QPointF> thin;
      for (qsizetype i = 0; i < objective_.size(); i += 2) thin.append(objective_[i]);
      objective_ = thin;
    }
    plot_->setSeriesPoints(0, objective_);
    plot_->resetZoom();
  }
  status_->setText(tr("%1 — J = %2 cm², %3 s").arg(message, fixed(objective, 3)).arg(elapsedS, 0, 'f', 1));
  emit progressReported(reports_);
}

void TuningPanel::onFinished() {
  const HandlerTimer timing(maxHandlerMs_);
  std::unique_ptr<TuningRun> run = std::move(runner_);
  const TuningOutcome& out = run->outcome();
  bool completed = false;
  if (!out.result) {
    status_->setText(tr("Tuning failed: %1").arg(out.error));
  } else if (out.result->cancelled) {
    status_->setText(tr("Cancelled after %1 evaluations (%2 s); the model is unchanged.")
                         .arg(out.result->evaluations)
                         .arg(out.result->seconds, 0, 'f', 1));
  } else {
    completed = true;
    progress_->setValue(1000);
    const tuning::TuneResult& r = *out.result;
    const QString ensemble = r.ensembleSpreadCm > 0.0
                                 ? tr(" Members differ from their median by %1 cm RMS, the model by %2 cm.")
                                       .arg(fixed(r.ensembleSpreadCm, 2), fixed(r.distillationErrorCm, 2))
                                 : QString();
    status_->setText(tr("Done: J %1 -> %2 cm² in %3 evaluations, %4 s (%5).%6 Apply or Discard.")
                         .arg(fixed(r.startObjective, 3), fixed(r.finalObjective, 3))
                         .arg(r.evaluations)
                         .arg(r.seconds, 0, 'f', 1)
                         .arg(QString::fromStdString(r.stopReason), ensemble));
    result_ = std::move(run);
  }
  fillComparison();
  updateButtons();
  emit tuningFinished(completed);
}

bool TuningPanel::applyResult() {
  if (!result_ || !result_->outcome().result) return false;
  doc_->replaceEngine(result_->outcome().result->model, tr("Apply tuning"));
  status_->setText(tr("Applied the tuned model (Ctrl+Z undoes it)."));
  result_.reset();
  updateButtons();
  return true;
}

void TuningPanel::discardResult() {
  result_.reset();
  status_->setText(tr("Discarded; the model is unchanged."));
  fillComparison();
  updateButtons();
}

void TuningPanel::updateButtons() {
  const bool running = runner_ != nullptr;
  run_->setEnabled(!running && session_->isOpen() && session_->hasWalkTrials() && doc_->canEvaluate());
  cancel_->setEnabled(running);
  apply_->setEnabled(!running && result_ != nullptr);
  discard_->setEnabled(!running && result_ != nullptr);
}

void TuningPanel::fillComparison() {
  for (int r = 0; r < compare_->rowCount(); ++r)
    for (int c = 0; c < 3; ++c) compare_->setItem(r, c, new QTableWidgetItem(QString()));
  const TuningRun* run = result_ ? result_.get() : nullptr;
  if (run == nullptr || !run->outcome().result || !run->outcome().before || !run->outcome().after) return;
  const TuningOutcome& o = run->outcome();
  const std::array<std::pair<double, double>, 6> rows{{
      {o.result->startObjective, o.result->finalObjective},
      {o.before->fuzzy.distanceErrorPct, o.after->fuzzy.distanceErrorPct},
      {o.before->fuzzy.meanAbsTrialDistanceErrorPct, o.after->fuzzy.meanAbsTrialDistanceErrorPct},
      {o.before->fuzzy.maxMeanErrorCm, o.after->fuzzy.maxMeanErrorCm},
      {o.before->fuzzy.perStepRmseCm, o.after->fuzzy.perStepRmseCm},
      {o.before->weinberg.distanceErrorPct, o.after->weinberg.distanceErrorPct},
  }};
  for (int r = 0; r < 6; ++r) {
    const auto [b, a] = rows[static_cast<std::size_t>(r)];
    const auto cell = [&](int c, const QString& t) {
      auto* item = new QTableWidgetItem(t);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      compare_->setItem(r, c, item);
    };
    cell(0, fixed(b, 3));
    cell(1, fixed(a, 3));
    cell(2, fixed(a - b, 3));
    if (std::abs(a) < std::abs(b)) compare_->item(r, 1)->setForeground(QColor(0, 130, 0));
    else if (std::abs(a) > std::abs(b)) compare_->item(r, 1)->setForeground(QColor(180, 0, 0));
  }
}

}  // namespace stepfis::ui
