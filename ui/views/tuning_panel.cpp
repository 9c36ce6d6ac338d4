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
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QElapsedTimer>
#include <algorithm>
#include <cmath>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "document/tuning_run.h"
#include "subject/model_feature_span.h"
#include "tuning/algorithms.h"
#include "tuning/recommended_options.h"
#include "tuning/tune_options_check.h"
#include "tuning/walk_selection.h"
#include "tuning/weinberg.h"
#include "views/feature_span_text.h"
#include "views/limit_spin_boxes.h"
#include "views/opt_in_tuning_box.h"
#include "views/time_series_chart.h"
#include "views/tune_option_label.h"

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

QString qstring(const std::string& s) { return QString::fromStdString(s); }

// What a walk's reference is, in the walk list's words: its marker length
// (what the one-per-length choice groups by) and the truth the tuner fits to.
QString referenceText(const tuning::TrialData& t) {
  using K = tuning::TruthKind;
  QString truth;
  switch (t.truth) {
    case K::TrueSteps: truth = QObject::tr("true steps"); break;
    case K::Marker: truth = QObject::tr("marker"); break;
    case K::DistanceOnly:
      truth = t.referenceDistanceM ? QObject::tr("distance %1 m").arg(*t.referenceDistanceM, 0, 'f', 1)
                                   : QObject::tr("distance");
      break;
  }
  if (!t.markerStepLengthCm) return truth;
  const QString marker = QObject::tr("marker %1 cm").arg(*t.markerStepLengthCm, 0, 'g', 4);
  return t.truth == K::Marker ? marker : QObject::tr("%1, %2").arg(marker, truth);
}

// Signed distance error (%) of an estimate on a report row; NaN without a reference distance.
double distanceErrorPct(const tuning::ReportRow& row, const tuning::TrialEstimate& e) {
  if (!row.referenceDistanceM || *row.referenceDistanceM <= 0.0) return std::nan("");
  return 100.0 * (e.distanceM - *row.referenceDistanceM) / *row.referenceDistanceM;
}
}  // namespace

QString TuningPanel::fieldLabel(tuning::TuneOptionField field) { return tuneOptionLabel(field); }

// The free variables: which terms move, their minimum width, the rule search.
QGroupBox* TuningPanel::buildFreeBox(const tuning::TuneOptions& defaults) {
  auto* freeBox = new QGroupBox(tr("Free variables"), this);
  freeFrequency_ = new QCheckBox(tr("frequency terms"), freeBox);
  freeStrength_ = new QCheckBox(tr("strength terms"), freeBox);
  freeOutput_ = new QCheckBox(tr("step-length terms"), freeBox);
  freeFeet_ = new QCheckBox(tr("feet move too (else peaks only, Ruspini partitions)"), freeBox);
  for (QCheckBox* c : {freeFrequency_, freeStrength_, freeOutput_, freeFeet_}) c->setChecked(true);
  freeWeights_ = new QCheckBox(fieldLabel(tuning::TuneOptionField::FreeWeights), freeBox);
  freeWeights_->setObjectName(QStringLiteral("freeWeights"));
  freeWeights_->setChecked(defaults.map.freeWeights);
  freeWeights_->setToolTip(tr("Each rule's weight moves too, in [%1, 1] (stepfis tune --free-weights): 35 more "
                              "parameters. Opt-in: with 'copy of the subject's law only' it follows the law more "
                              "closely; with the search on the steps it did no better (docs/tuning.md, \"Free rule "
                              "weights\")")
                               .arg(tuning::kMinRuleWeight));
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
  freeLayout->addRow(freeWeights_);
  freeLayout->addRow(fieldLabel(tuning::TuneOptionField::MinWidth), minWidth_);
  freeLayout->addRow(rules_);
  freeLayout->addRow(monotone_);
  return freeBox;
}

// Algorithm, loss and regularisation, starts / ensemble and Recommended.
QGroupBox* TuningPanel::buildAlgorithmBox(const tuning::TuneOptions& defaults) {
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
  return algoBox;
}

QGroupBox* TuningPanel::buildLimitBox(const tuning::TuneOptions& defaults) {
  using F = tuning::TuneOptionField;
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
  return limitBox;
}

// The options' column: free variables, algorithm, limits and the opt-in
// options behind a disclosure button (shut: most runs need none of them),
// scrolling when the window is short, and Run / Cancel / Apply / Discard
// below, always in view.
QWidget* TuningPanel::buildOptionColumn(const tuning::TuneOptions& defaults) {
  auto* column = new QWidget;
  auto* layout = new QVBoxLayout(column);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(buildFreeBox(defaults));
  layout->addWidget(buildAlgorithmBox(defaults));
  layout->addWidget(buildLimitBox(defaults));
  auto* more = more_ = new QToolButton(column);
  more->setObjectName(QStringLiteral("moreOptions"));
  more->setText(tr("&More options (opt-in)"));
  more->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  more->setArrowType(Qt::RightArrow);
  more->setCheckable(true);
  more->setAutoRaise(true);
  optIn_ = new OptInTuningBox(defaults, column);
  optIn_->setVisible(false);
  layout->addWidget(more);
  layout->addWidget(optIn_);
  layout->addStretch();
  auto* scroll = new QScrollArea;
  scroll->setWidget(column);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Expanding);
  connect(more, &QToolButton::toggled, this, [this, more, scroll](bool open) {
    more->setArrowType(open ? Qt::DownArrow : Qt::RightArrow);
    optIn_->setVisible(open);
    // Opened: scrolled into view once the column has laid it out.
    if (open) QTimer::singleShot(0, scroll, [this, scroll] { scroll->ensureWidgetVisible(optIn_, 0, 0); });
  });
  // As wide as the column, plus the scroll bar it may need.
  scroll->setMinimumWidth(column->sizeHint().width() + scroll->verticalScrollBar()->sizeHint().width());
  // Run / Cancel / Apply / Discard stay in view below the scrolling options.
  auto* withButtons = new QWidget(this);
  auto* outer = new QVBoxLayout(withButtons);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll, 1);
  outer->addLayout(buildButtons());
  return withButtons;
}

// Run, Cancel, Apply, Discard.
QHBoxLayout* TuningPanel::buildButtons() {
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
  return buttons;
}

// Progress, status, the objective plot beside the walk list, and the before/after table.
QVBoxLayout* TuningPanel::buildResultColumn(QGroupBox* walkBox) {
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
  auto* plotAndWalks = new QHBoxLayout;
  plotAndWalks->addWidget(plot_, 1);
  plotAndWalks->addWidget(walkBox, 2);
  right->addLayout(plotAndWalks, 1);
  compareLabel_ = new QLabel(tr("Table 4 numbers on the walks tuned on, before and after:"), this);
  right->addWidget(compareLabel_);
  right->addWidget(compare_);
  return right;
}

TuningPanel::TuningPanel(ModelDocument* doc, SubjectSession* session, QWidget* parent)
    : QWidget(parent), doc_(doc), session_(session) {
  const tuning::TuneOptions defaults;
  // Built in this order: it is the tab order.
  QWidget* left = buildOptionColumn(defaults);
  QGroupBox* walkBox = buildWalkBox();
  QVBoxLayout* right = buildResultColumn(walkBox);

  auto* layout = new QHBoxLayout(this);
  layout->addWidget(left, 0);
  layout->addLayout(right, 1);

  connect(session_, &SubjectSession::subjectChanged, this, [this] { unticked_.clear(); });  // a new subject: all ticked
  connect(session_, &SubjectSession::trialDataChanged, this, &TuningPanel::fillWalkList);
  connect(doc_, &ModelDocument::modelChanged, this, &TuningPanel::updateButtons);
  // The span the session computes the steps over: the model's (MainWindow links them).
  const auto showSpan = [this] { optIn_->showModelFeatureSpan(session_->featureSpan()); };
  connect(doc_, &ModelDocument::modelChanged, this, showSpan);
  connect(session_, &SubjectSession::trialDataChanged, this, showSpan);
  showSpan();
  status_->setText(tr("Tunes the current model on the subject's walks (features extracted once). The window stays "
                      "usable while it runs."));
  fillComparison();
  fillWalkList();
}

// The walk list with its choices, Cross-validate and the totals line.
QGroupBox* TuningPanel::buildWalkBox() {
  auto* walkBox = new QGroupBox(tr("Walks to tune on (distance errors in %)"), this);
  walks_ = new QTreeWidget(walkBox);
  walks_->setObjectName(QStringLiteral("walks"));
  walks_->setColumnCount(WalkColumnCount);
  walks_->setHeaderLabels({tr("walk"), tr("reference"), tr("steps"), tr("fuzzy\nin-sample"), tr("fuzzy\nheld out"),
                           tr("4th root\nin-sample"), tr("4th root\nheld out")});
  walks_->setRootIsDecorated(false);
  walks_->header()->setStretchLastSection(false);
  walks_->setUniformRowHeights(true);
  walks_->setToolTip(tr("Tick the walks to tune on (Space ticks the current one). The error columns are the "
                        "distance errors (%) of the last run's walks: in-sample = the model tuned on all of them; "
                        "held out = tuned leave-one-walk-out, without that walk (Cross-validate)"));
  walks_->headerItem()->setToolTip(FuzzyInSample, tr("Fuzzy model tuned on all the walks used (in-sample)"));
  walks_->headerItem()->setToolTip(FuzzyHeldOut, tr("Fuzzy model tuned on the other walks only (leave-one-walk-out)"));
  walks_->headerItem()->setToolTip(WeinbergInSample, tr("Weinberg's 4th root with the subject's K: the profile's, else fitted on all the walks used"));
  walks_->headerItem()->setToolTip(WeinbergHeldOut, tr("Weinberg's 4th root with K fitted on the other walks only"));
  connect(walks_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
    if (column != WalkName) return;
    if (item->checkState(WalkName) == Qt::Checked) unticked_.remove(item->text(WalkName));
    else unticked_.insert(item->text(WalkName));
    updateButtons();
  });
  allWalks_ = new QPushButton(tr("All &walks"), walkBox);
  allWalks_->setToolTip(tr("Tick every walk of the subject"));
  onePerLength_ = new QPushButton(tr("&3 walks: one per design length"), walkBox);
  onePerLength_->setToolTip(tr("Of the ticked walks (all when none is), keep one marker walk per marker length (3 on "
                               "design walks at 30, 60, 90 cm), the cadence rising with the length as in natural walking: "
                               "the shortest length's slowest walk, the longest's fastest, the middle one's median "
                               "(tuning::onePerLength; lengths within %1 % are one length)")
                                .arg(100.0 * tuning::kSameMarkerLengthTolerance, 0, 'f', 0));
  crossValidate_ = new QPushButton(tr("Cross-vali&date"), walkBox);
  crossValidate_->setToolTip(tr("Tune once per walk on all the others (leave-one-walk-out, same walks and options as "
                                "the run, as stepfis tune does) and show each walk's held-out error; changes nothing"));
  connect(allWalks_, &QPushButton::clicked, this, &TuningPanel::tickAllWalks);
  connect(onePerLength_, &QPushButton::clicked, this, &TuningPanel::tickOnePerLength);
  connect(crossValidate_, &QPushButton::clicked, this, &TuningPanel::startCrossValidation);
  cvSummary_ = new QLabel(walkBox);
  cvSummary_->setWordWrap(true);
  auto* walkButtons = new QHBoxLayout;
  for (QPushButton* b : {allWalks_, onePerLength_, crossValidate_}) walkButtons->addWidget(b);
  walkButtons->addStretch();
  auto* walkLayout = new QVBoxLayout(walkBox);
  walkLayout->addWidget(walks_, 1);
  walkLayout->addLayout(walkButtons);
  walkLayout->addWidget(cvSummary_);
  return walkBox;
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
  o.map.freeWeights = freeWeights_->isChecked();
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
  optIn_->writeTo(o);
  return o;
}

void TuningPanel::setRecommended() {
  const tuning::TuneOptions r = tuning::recommendedOptions();
  freeFrequency_->setChecked(r.map.freeInputs[0]);
  freeStrength_->setChecked(r.map.freeInputs[1]);
  freeOutput_->setChecked(r.map.freeOutput);
  freeFeet_->setChecked(r.map.freeFeet);
  freeWeights_->setChecked(r.map.freeWeights);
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
  optIn_->setFrom(r);
  maxEvals_->setValue(static_cast<int>(r.maxEvaluations));
  maxTime_->setValue(r.maxTimeS);
  seed_->setValue(static_cast<int>(r.seed));
}

bool TuningPanel::isRunning() const { return runner_ != nullptr; }

bool TuningPanel::startTuning() {
  if (runner_) return false;
  maxHandlerMs_ = 0.0;
  const HandlerTimer timing(maxHandlerMs_);
  if (!session_->hasWalkTrials()) {
    status_->setText(tr("Open a subject with walk recordings first."));
    return false;
  }
  std::vector<tuning::TrialData> trials = chosenWalks();
  if (trials.size() < 2) {
    status_->setText(tr("Tick at least 2 walks to tune on (%1 ticked): one walk cannot be cross-validated, and a "
                        "model tuned on it fits that walk's noise.")
                         .arg(trials.size()));
    return false;
  }
  if (!doc_->canEvaluate()) {
    status_->setText(tr("The model is not valid; fix it first (see the Validation panel)."));
    return false;
  }
  if (const auto problem = optIn_->problem()) {
    status_->setText(tr("Cannot tune: %1.").arg(*problem));
    return false;
  }
  if (!loadRunWalks(trials)) return false;
  const tuning::TuneOptions chosen = options();
  if (const auto problem = tuning::validateTuneOptions(chosen, [](tuning::TuneOptionField f) {
        return QStringLiteral("'%1'").arg(fieldLabel(f)).toStdString();
      })) {
    status_->setText(tr("Cannot tune: %1.").arg(qstring(problem->message)));
    return false;
  }
  result_.reset();
  cvReport_.reset();
  objective_.clear();
  plot_->setSeriesPoints(0, {});
  const auto walks = trials.size();
  // Weinberg's K fitted on the walks tuned on, as `stepfis tune` does: the
  // baseline a model tuned on them is compared with (the profile's K is
  // what the live fit and `stepfis report` use).
  double k = 0.0;
  try {
    k = tuning::fitWeinberg(trials).k;
  } catch (const std::exception& e) {
    status_->setText(tr("Cannot tune: %1.").arg(qstring(e.what())));
    return false;
  }
  launch(std::make_unique<TuningRun>(doc_->engine(), std::move(trials), chosen, k));
  status_->setText(tr("Running %1 on %2 walks (step features over %3)...")
                       .arg(algorithm_->currentText())
                       .arg(walks)
                       .arg(featureSpanText(runSpan_)));
  fillComparison();
  fillWalkErrors();
  updateButtons();
  return true;
}

// As `stepfis tune --feature-span` loads its trials; the span Apply records.
bool TuningPanel::loadRunWalks(std::vector<tuning::TrialData>& trials) {
  try {
    runSpan_ = subject::featureSpanFor(doc_->engine(), optIn_->requestedFeatureSpan());
    if (runSpan_ != session_->featureSpan()) trials = chosenWalks(runSpan_);
  } catch (const std::exception& e) {
    status_->setText(tr("Cannot tune: %1.").arg(qstring(e.what())));
    return false;
  }
  return true;
}

bool TuningPanel::startCrossValidation() {
  if (runner_) return false;
  maxHandlerMs_ = 0.0;
  const HandlerTimer timing(maxHandlerMs_);
  if (!result_) {
    status_->setText(tr("Run a tuning first: Cross-validate repeats it leave-one-walk-out on the same walks."));
    return false;
  }
  cvReport_.reset();
  const auto walks = result_->trials().size();
  launch(TuningRun::crossValidation(*result_));
  status_->setText(tr("Cross-validating: %1 tunings, each without one of the %1 walks...").arg(walks));
  fillWalkErrors();
  updateButtons();
  return true;
}

void TuningPanel::launch(std::unique_ptr<TuningRun> run) {
  progress_->setValue(0);
  reports_ = 0;
  runner_ = std::move(run);
  connect(runner_.get(), &TuningRun::progress, this, &TuningPanel::onProgress);
  connect(runner_.get(), &TuningRun::finished, this, &TuningPanel::onFinished);
  runner_->start();
}

void TuningPanel::cancelTuning() {
  const HandlerTimer timing(maxHandlerMs_);
  if (runner_) {
    runner_->cancel();
    status_->setText(runner_->job() == TuningJob::CrossValidate ? tr("Cancelling after the running fold...")
                                                                : tr("Cancelling..."));
  }
}

void TuningPanel::onProgress(double fraction, const QString& message, double objective, double elapsedS) {
  const HandlerTimer timing(maxHandlerMs_);
  ++reports_;
  progress_->setValue(static_cast<int>(std::lround(1000.0 * std::clamp(fraction, 0.0, 1.0))));
  // The plot is the tuning's; cross-validation's folds each start again.
  if (std::isfinite(objective) && runner_ && runner_->job() == TuningJob::Tune) {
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
  if (run->job() == TuningJob::CrossValidate) onCrossValidationDone(std::move(run));
  else onTuningDone(std::move(run));
}

void TuningPanel::onTuningDone(std::unique_ptr<TuningRun> run) {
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
    status_->setText(tr("Done on %1 walks: J %2 -> %3 cm² in %4 evaluations, %5 s (%6).%7 Apply, Discard or "
                        "Cross-validate.")
                         .arg(run->trials().size())
                         .arg(fixed(r.startObjective, 3), fixed(r.finalObjective, 3))
                         .arg(r.evaluations)
                         .arg(r.seconds, 0, 'f', 1)
                         .arg(QString::fromStdString(r.stopReason), ensemble));
    result_ = std::move(run);
  }
  fillComparison();
  fillWalkErrors();
  updateButtons();
  emit tuningFinished(completed);
}

void TuningPanel::onCrossValidationDone(std::unique_ptr<TuningRun> run) {
  const TuningOutcome& out = run->outcome();
  const bool completed = out.error.isEmpty() && !out.cancelled && out.after.has_value();
  if (!out.error.isEmpty()) {
    status_->setText(tr("Cross-validation failed: %1").arg(out.error));
  } else if (!completed) {
    status_->setText(tr("Cross-validation cancelled after %1 of %2 folds; nothing shown, the tuned model still "
                        "awaits Apply or Discard.")
                         .arg(out.folds.size())
                         .arg(run->trials().size()));
  } else {
    progress_->setValue(1000);
    cvReport_ = out.after;
    QString status = tr("Cross-validated on %1 walks: 'held out' is each walk's error when tuned without it. Apply "
                        "or Discard the tuned model.")
                         .arg(run->trials().size());
    for (const tuning::FoldResult& f : out.folds)
      if (!f.tuned())
        status += tr(" Without %1 the other walks could not be tuned on (%2): it has no held-out error, and the "
                     "held-out totals leave it out.")
                      .arg(qstring(f.trial), qstring(f.failure));
    status_->setText(status);
  }
  fillWalkErrors();
  updateButtons();
  emit crossValidationFinished(completed);
}

bool TuningPanel::applyResult() {
  if (!result_ || !result_->outcome().result) return false;
  fis::Engine tuned = result_->outcome().result->model;
  subject::recordFeatureSpan(tuned, runSpan_);  // as stepfis tune records it: the panels then compute over it
  doc_->replaceEngine(std::move(tuned), tr("Apply tuning"));
  status_->setText(tr("Applied the tuned model, tuned on step features over %1 (Ctrl+Z undoes it).")
                       .arg(featureSpanText(runSpan_)));
  result_.reset();
  cvReport_.reset();
  fillWalkErrors();
  updateButtons();
  return true;
}

void TuningPanel::discardResult() {
  result_.reset();
  cvReport_.reset();
  fillWalkErrors();
  status_->setText(tr("Discarded; the model is unchanged."));
  fillComparison();
  updateButtons();
}

void TuningPanel::updateButtons() {
  const bool running = runner_ != nullptr;
  // Run stays enabled with fewer than 2 walks ticked: a click says why it refuses.
  run_->setEnabled(!running && session_->isOpen() && session_->hasWalkTrials() && doc_->canEvaluate());
  cancel_->setEnabled(running);
  apply_->setEnabled(!running && result_ != nullptr);
  discard_->setEnabled(!running && result_ != nullptr);
  crossValidate_->setEnabled(!running && result_ != nullptr);
  // The ticks may change during a run: it tuned a copy of the walks ticked at Run.
  allWalks_->setEnabled(walks_->topLevelItemCount() > 0);
  onePerLength_->setEnabled(walks_->topLevelItemCount() > 0);
  run_->setToolTip(tr("Tune on the %1 ticked walks").arg(tickedRows().size()));
}

// Rows are walkTrials() indices (fillWalkList rebuilds the list whenever they change).
std::vector<int> TuningPanel::tickedRows() const {
  std::vector<int> rows;
  for (int i = 0; i < walks_->topLevelItemCount(); ++i)
    if (walks_->topLevelItem(i)->checkState(WalkName) == Qt::Checked) rows.push_back(i);
  return rows;
}

std::vector<tuning::TrialData> TuningPanel::chosenWalks() const { return chosenWalks(session_->featureSpan()); }

std::vector<tuning::TrialData> TuningPanel::chosenWalks(signal::StepFeatureSpan span) const {
  std::vector<tuning::TrialData> all = session_->walkTrials(span);
  std::vector<tuning::TrialData> out;
  for (int i : tickedRows())
    if (i < static_cast<int>(all.size())) out.push_back(std::move(all[static_cast<std::size_t>(i)]));
  return out;
}

void TuningPanel::tickAllWalks() {
  for (int i = 0; i < walks_->topLevelItemCount(); ++i) walks_->topLevelItem(i)->setCheckState(WalkName, Qt::Checked);
}

// Among the ticked walks (all of them when none is ticked), so that unticking
// some first (the validation walks, say) narrows the choice.
void TuningPanel::tickOnePerLength() {
  std::vector<tuning::TrialData> all = session_->walkTrials();
  std::vector<int> pool = tickedRows();
  if (pool.empty())
    for (int i = 0; i < walks_->topLevelItemCount(); ++i) pool.push_back(i);
  std::erase_if(pool, [&](int i) { return i >= static_cast<int>(all.size()); });
  std::vector<tuning::TrialData> candidates;
  for (int i : pool) candidates.push_back(std::move(all[static_cast<std::size_t>(i)]));
  std::vector<int> chosen;
  for (std::size_t k : tuning::onePerLength(candidates)) chosen.push_back(pool[k]);
  if (chosen.empty()) {
    status_->setText(tr("No marker walks among them: the one-per-length choice needs walks with a marker length; "
                        "the ticks are as they were."));
    return;
  }
  for (int i = 0; i < walks_->topLevelItemCount(); ++i) {
    const bool tick = std::find(chosen.begin(), chosen.end(), i) != chosen.end();
    walks_->topLevelItem(i)->setCheckState(WalkName, tick ? Qt::Checked : Qt::Unchecked);
  }
  walks_->scrollToItem(walks_->topLevelItem(chosen.front()));
  status_->setText(tr("Ticked %1 walks, one per marker length.").arg(chosen.size()));
}

// One row per walk of the subject (walkTrials() order), ticked unless the user unticked it.
void TuningPanel::fillWalkList() {
  {
    const QSignalBlocker block(walks_);
    walks_->clear();
    for (const tuning::TrialData& t : session_->walkTrials()) {
      auto* item = new QTreeWidgetItem(walks_);
      const QString name = qstring(t.name);
      item->setText(WalkName, name);
      item->setText(WalkReference, referenceText(t));
      item->setText(WalkSteps, QString::number(t.stepCount()));
      item->setTextAlignment(WalkSteps, Qt::AlignRight | Qt::AlignVCenter);
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(WalkName, unticked_.contains(name) ? Qt::Unchecked : Qt::Checked);
    }
  }
  fillWalkErrors();
  for (int c = 0; c < WalkColumnCount; ++c) walks_->resizeColumnToContents(c);
  updateButtons();
}

// The error columns: the pending result's in-sample report, and the held-out
// figures once cross-validated; empty for walks the run did not use.
void TuningPanel::fillWalkErrors() {
  const tuning::Table4Report* inSample = result_ && result_->outcome().after ? &*result_->outcome().after : nullptr;
  const tuning::Table4Report* heldOut = cvReport_ ? &*cvReport_ : nullptr;
  const tuning::Table4Report* shown = heldOut != nullptr ? heldOut : inSample;
  {
    const QSignalBlocker block(walks_);
    for (int i = 0; i < walks_->topLevelItemCount(); ++i) {
      QTreeWidgetItem* item = walks_->topLevelItem(i);
      for (int c = FuzzyInSample; c < WalkColumnCount; ++c) item->setText(c, QString());
      if (shown == nullptr) continue;
      const std::string name = item->text(WalkName).toStdString();
      const auto row = std::find_if(shown->rows.begin(), shown->rows.end(),
                                    [&](const tuning::ReportRow& r) { return r.trial == name; });
      if (row == shown->rows.end()) continue;
      const auto cell = [&](int c, double pct) {
        item->setText(c, fixed(pct, 2));
        item->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
      };
      cell(FuzzyInSample, distanceErrorPct(*row, row->fuzzy));
      cell(WeinbergInSample, distanceErrorPct(*row, row->weinberg));
      if (row->cvFuzzy) cell(FuzzyHeldOut, distanceErrorPct(*row, *row->cvFuzzy));
      if (row->cvWeinberg) cell(WeinbergHeldOut, distanceErrorPct(*row, *row->cvWeinberg));
    }
  }
  for (int c = FuzzyInSample; c < WalkColumnCount; ++c) walks_->resizeColumnToContents(c);
  QString summary;
  if (inSample != nullptr)
    summary = tr("Total distance error over the %1 walks used: fuzzy %2 %, 4th root %3 % in-sample (tuned on all walks)")
                  .arg(inSample->rows.size())
                  .arg(fixed(inSample->fuzzy.distanceErrorPct), fixed(inSample->weinberg.distanceErrorPct));
  if (heldOut != nullptr && heldOut->cvFuzzy && heldOut->cvWeinberg)
    summary += tr("; fuzzy %1 %, 4th root %2 % held out (leave-one-walk-out)")
                   .arg(fixed(heldOut->cvFuzzy->distanceErrorPct), fixed(heldOut->cvWeinberg->distanceErrorPct));
  else if (inSample != nullptr)
    summary += tr("; Cross-validate for the held-out figures");
  cvSummary_->setText(summary.isEmpty() ? tr("Per walk, after a run: signed distance error (%), in-sample and held out.")
                                        : summary + QLatin1Char('.'));
}

void TuningPanel::fillComparison() {
  for (int r = 0; r < compare_->rowCount(); ++r)
    for (int c = 0; c < 3; ++c) compare_->setItem(r, c, new QTableWidgetItem(QString()));
  const TuningRun* run = result_ ? result_.get() : nullptr;
  compareLabel_->setText(run != nullptr ? tr("Table 4 numbers on the %1 walks tuned on, before and after:")
                                              .arg(run->trials().size())
                                        : tr("Table 4 numbers on the walks tuned on, before and after:"));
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
