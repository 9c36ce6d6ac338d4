#include "views/compare_view.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QUndoStack>
#include <QVBoxLayout>
#include <array>
#include <cmath>
#include <exception>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "fis/evaluator.h"
#include "fis/validation.h"
#include "io/atomic_file.h"
#include "io/fis_file.h"
#include "io/model_file.h"
#include "models/model_comparison.h"
#include "models/table4_model.h"
#include "subject/model_feature_span.h"
#include "views/compare_difference_map.h"
#include "views/feature_span_text.h"
#include "views/heat_map_view.h"
#include "views/surface_panel.h"

namespace stepfis::ui {

namespace {
// The undo text TuningPanel::applyResult gives the step that applies a tuning.
const QString kApplyTuningText = QStringLiteral("Apply tuning");
constexpr int kDebounceMs = 40;

QString fixed(double v, int digits = 2) {
  return std::isfinite(v) ? QString::number(v, 'f', digits) : QStringLiteral("-");
}

QTableView* makeTableView(Table4Model* model, QWidget* parent) {
  auto* v = new QTableView(parent);
  v->setModel(model);
  v->setEditTriggers(QAbstractItemView::NoEditTriggers);
  v->verticalHeader()->setVisible(false);
  v->verticalHeader()->setDefaultSectionSize(v->fontMetrics().height() + 4);
  v->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  v->setAlternatingRowColors(true);
  return v;
}

QWidget* titled(const QString& title, QWidget* content, QWidget* parent) {
  auto* box = new QWidget(parent);
  auto* l = new QVBoxLayout(box);
  l->setContentsMargins(0, 0, 0, 0);
  l->setSpacing(2);
  auto* label = new QLabel(title, box);
  label->setWordWrap(true);
  l->addWidget(label);
  l->addWidget(content, 1);
  return box;
}
}  // namespace

// The names of A and B, and the buttons that choose B.
QGridLayout* CompareView::buildModelRow() {
  labelA_ = new QLabel(this);
  labelBText_ = new QLabel(this);
  for (QLabel* l : {labelA_, labelBText_}) l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  load_ = new QPushButton(tr("Loa&d B..."), this);
  load_->setToolTip(tr("Model B from a file (.json or MATLAB .fis), e.g. another subject's model"));
  beforeTuningButton_ = new QPushButton(tr("B = before the last tuni&ng"), this);
  beforeTuningButton_->setToolTip(tr("Model B = the current model as it was before the last tuning you applied"));
  beforeTuningButton_->setEnabled(false);
  snapshot_ = new QPushButton(tr("B = &snapshot of A"), this);
  snapshot_->setToolTip(tr("Model B = a copy of the current model now; then edit A and watch the difference"));
  clear_ = new QPushButton(tr("Clear B"), this);
  connect(load_, &QPushButton::clicked, this, &CompareView::loadRequested);
  connect(beforeTuningButton_, &QPushButton::clicked, this, &CompareView::useModelBeforeTuning);
  connect(snapshot_, &QPushButton::clicked, this, &CompareView::snapshotAsB);
  connect(clear_, &QPushButton::clicked, this, &CompareView::clearModelB);

  auto* models = new QGridLayout;
  models->addWidget(labelA_, 0, 0);
  models->addWidget(labelBText_, 1, 0);
  models->setColumnStretch(0, 1);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {load_, beforeTuningButton_, snapshot_, clear_}) buttons->addWidget(b);
  models->addLayout(buttons, 0, 1, 2, 1);
  return models;
}

// A, B and B - A side by side; a click on any reads both models there.
QSplitter* CompareView::buildMaps() {
  heatA_ = new HeatMapView(this);
  heatB_ = new HeatMapView(this);
  diffMap_ = new CompareDifferenceMap(this);
  for (HeatMapView* h : {heatA_, heatB_}) {
    h->setToolTip(
        tr("Step length over frequency and strength (both maps on one colour scale). Click to read both models."));
    connect(h, &HeatMapView::pointPicked, this, &CompareView::showPoint);
  }
  heatB_->setMessage(tr("No model B yet: Load B..., B = before the last tuning, or B = snapshot of A."));
  connect(diffMap_, &CompareDifferenceMap::pointPicked, this, &CompareView::showPoint);
  auto* maps = new QSplitter(Qt::Horizontal, this);
  maps->addWidget(titled(tr("<b>A</b>: step length (cm)"), heatA_, maps));
  maps->addWidget(titled(tr("<b>B</b>: step length (cm)"), heatB_, maps));
  maps->addWidget(titled(tr("<b>B - A</b> (cm; red: B longer, blue: B shorter)"), diffMap_, maps));
  return maps;
}

// Table 4 under A and under B, and their error summary.
QSplitter* CompareView::buildTables() {
  tableA_ = new Table4Model(this);
  tableB_ = new Table4Model(this);
  tableViewA_ = makeTableView(tableA_, this);
  tableViewB_ = makeTableView(tableB_, this);
  summary_ = new QTableWidget(4, 3, this);
  summary_->setHorizontalHeaderLabels({tr("A"), tr("B"), tr("B - A")});
  summary_->setVerticalHeaderLabels({tr("total dist. error (%)"), tr("mean trial dist. error (%)"),
                                     tr("max trial mean error (cm)"), tr("per-step RMSE (cm)")});
  summary_->verticalHeaderItem(0)->setToolTip(tr("|total fuzzy distance - reference| / reference, over the walks"));
  summary_->verticalHeaderItem(1)->setToolTip(tr("mean over the walks of |fuzzy distance - reference| / reference"));
  summary_->verticalHeaderItem(2)->setToolTip(tr("max over the walks of |fuzzy mean step - reference mean step|"));
  summary_->verticalHeaderItem(3)->setToolTip(tr("pooled over the steps with per-step truth"));
  summary_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  summary_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  summary_->setMinimumWidth(360);
  summary_->verticalHeader()->setDefaultSectionSize(summary_->fontMetrics().height() + 4);
  auto* tables = new QSplitter(Qt::Horizontal, this);
  tables->addWidget(titled(tr("Table 4 of the subject's walks under <b>A</b> (fuzzy columns)"), tableViewA_, tables));
  tables->addWidget(titled(tr("... under <b>B</b>"), tableViewB_, tables));
  tables->addWidget(titled(tr("Errors (as `stepfis report`)"), summary_, tables));
  tables->setStretchFactor(0, 2);
  tables->setStretchFactor(1, 2);
  tables->setStretchFactor(2, 1);
  tables->setSizes({520, 520, 360});
  return tables;
}

CompareView::CompareView(ModelDocument* doc, SubjectSession* session, QWidget* parent)
    : QWidget(parent), doc_(doc), session_(session), current_(doc->engine()), computing_(new ModelComparison(this)) {
  connect(computing_, &ModelComparison::finished, this, &CompareView::showResult);
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, &CompareView::recompute);

  // Built in this order: it is the tab order.
  QGridLayout* models = buildModelRow();

  diffLabel_ = new QLabel(this);
  diffLabel_->setWordWrap(true);
  diffLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  pointLabel_ = new QLabel(tr("Click a map to read A, B and B - A at that point."), this);

  QSplitter* maps = buildMaps();
  QSplitter* tables = buildTables();

  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(maps);
  split->addWidget(tables);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);

  auto* help = new QLabel(
      tr("Compare two models. <b>A</b> is the model you are editing: every edit updates this tab. <b>B</b> is "
         "loaded from a file (Alt+D), is the model before the last tuning you applied (Alt+N), or a snapshot of A "
         "(Alt+S) so that you can edit A and watch what changes. Surfaces on a 41 x 41 grid over the inputs both "
         "models cover (A and B on one colour scale); in B - A the dashed line is where they agree and the ring marks "
         "the "
         "largest |B - A|. The tables are Table 4 of the current subject's walks under each model."),
      this);
  help->setWordWrap(true);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(models);
  layout->addWidget(diffLabel_);
  layout->addWidget(pointLabel_);
  layout->addWidget(split, 1);
  layout->addWidget(help);

  connect(doc_, &ModelDocument::modelChanged, this, &CompareView::onModelChanged);
  connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &CompareView::onUndoIndexChanged);
  connect(session_, &SubjectSession::trialDataChanged, this, &CompareView::reloadTrials);
  lastUndoIndex_ = doc_->undoStack()->index();
  reloadTrials();
  updateLabels();
}

void CompareView::onModelChanged() {
  previous_ = std::move(current_);
  current_ = doc_->engine();
  // The grid's box follows A's input ranges: B's side then changes too.
  markDirty(modelB_ && commonInputBox(current_, *modelB_) != boxB_);
}

void CompareView::onUndoIndexChanged(int index) {
  // A push or a redo moves the index up by one; the step on top is then the
  // one just done. Undo moves it down (and must not count as a new tuning).
  const bool forward = index == lastUndoIndex_ + 1;
  lastUndoIndex_ = index;
  if (!forward || index <= 0 || !previous_) return;
  const QUndoCommand* top = doc_->undoStack()->command(index - 1);
  if (top == nullptr || top->text() != kApplyTuningText) return;
  beforeTuning_ = previous_;
  beforeTuningButton_->setEnabled(true);
  if (!modelB_) useModelBeforeTuning();  // the comparison one most likely wants
}

void CompareView::reloadTrials() {
  trials_ = std::make_shared<const std::vector<tuning::TrialData>>(session_->walkTrials());
  reloadTrialsB();
  markDirty(true);
}

// B is scored on the step features it was tuned on, as the CLI runs it
// (subject::featureSpanFor): when they are not the session's (A's), its walks
// are loaded again over B's span.
void CompareView::reloadTrialsB() {
  trialsB_.reset();
  spanNoteB_.clear();
  if (!modelB_ || !session_->isOpen()) return;
  try {
    const signal::StepFeatureSpan span = subject::featureSpanFor(*modelB_);
    if (span == session_->featureSpan()) return;
    trialsB_ = std::make_shared<const std::vector<tuning::TrialData>>(session_->walkTrials(span));
    spanNoteB_ = tr(" (scored on step features over %1, the span it was tuned on)").arg(featureSpanText(span));
  } catch (const std::exception& e) {
    spanNoteB_ = tr(" (its walks could not be loaded over its span: %1)").arg(QString::fromStdString(e.what()));
  }
}

bool CompareView::isBusy() const noexcept { return debounce_.isActive() || computing_->isBusy(); }

void CompareView::markDirty(bool bToo) {
  dirtyA_ = true;
  dirtyB_ = dirtyB_ || bToo;
  if (isVisible()) debounce_.start();  // hidden: showEvent does it
}

void CompareView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (dirtyA_ || dirtyB_) recompute();
}

void CompareView::refresh() {
  debounce_.stop();
  if (dirtyA_ || dirtyB_) recompute();
}

bool CompareView::loadModelB(const QString& path, QString* error) {
  try {
    const std::string p = path.toStdString();
    QString note;
    fis::Engine e;
    if (path.endsWith(QStringLiteral(".fis"), Qt::CaseInsensitive)) {
      io::FisImport imported = io::parseFis(io::readTextFile(p), p);
      if (!imported.unsupported.empty())
        note = tr(", imported with %n unsupported feature(s)", nullptr, static_cast<int>(imported.unsupported.size()));
      e = std::move(imported.engine);
    } else {
      e = io::loadModel(p);
    }
    const fis::ValidationReport v = fis::validate(e);
    if (!v.ok()) throw std::invalid_argument("the model is not valid: " + v.errors().front().message);
    setModelB(std::move(e), QFileInfo(path).fileName() + note);
  } catch (const std::exception& ex) {
    if (error) *error = QString::fromStdString(ex.what());
    return false;
  }
  return true;
}

void CompareView::setModelB(fis::Engine engine, const QString& label) {
  modelB_ = std::move(engine);
  labelB_ = label;
  reloadTrialsB();
  updateLabels();
  markDirty(true);
}

void CompareView::clearModelB() {
  modelB_.reset();
  labelB_.clear();
  reloadTrialsB();
  updateLabels();
  markDirty(true);
}

bool CompareView::useModelBeforeTuning() {
  if (!beforeTuning_) return false;
  setModelB(*beforeTuning_, tr("the model before the last tuning"));
  return true;
}

void CompareView::snapshotAsB() { setModelB(doc_->engine(), tr("snapshot of %1").arg(doc_->displayName())); }

void CompareView::updateLabels() {
  labelA_->setText(
      tr("<b>A</b>: the current model, %1%2 (every edit updates this tab)")
          .arg(doc_->displayName().toHtmlEscaped(), doc_->isModified() ? tr(" with unsaved changes") : QString()));
  labelBText_->setText(modelB_ ? tr("<b>B</b>: %1%2").arg(labelB_.toHtmlEscaped(), spanNoteB_.toHtmlEscaped()) : tr("<b>B</b>: none"));
  clear_->setEnabled(modelB_.has_value());
}

void CompareView::recompute() {
  debounce_.stop();
  updateLabels();
  const fis::Engine& a = doc_->engine();
  ComparisonInput in;
  in.a = a;
  in.aValid = doc_->canEvaluate() && a.inputCount() == 2;
  in.b = modelB_;
  in.box = modelB_ && in.aValid ? commonInputBox(a, *modelB_) : std::nullopt;
  in.gridBox = in.box.value_or(
      a.inputCount() == 2 ? InputBox{a.inputs[0].min, a.inputs[0].max, a.inputs[1].min, a.inputs[1].max} : InputBox{});
  in.gridPoints = kSurfaceGridPoints;
  if (session_->isOpen()) {
    in.trials = trials_;
    in.trialsB = trialsB_;
  }
  in.weinbergK = session_->weinbergK();
  in.computeB = dirtyB_ || in.box != boxB_;
  if (!in.computeB) {
    in.gridB = gridB_;
    in.reportB = reportB_;
  }
  boxB_ = in.box;
  dirtyA_ = dirtyB_ = false;
  computing_->request(std::move(in));
}

void CompareView::showResult(const ComparisonResult& r) {
  QElapsedTimer clock;
  clock.start();
  updateLabels();
  gridB_ = r.gridB;
  reportB_ = r.reportB;
  tableA_->setReport(r.reportA);
  tableB_->setReport(r.reportB);

  // Both maps on one colour scale: the union of the output ranges.
  SurfaceGrid gridA = r.gridA;
  SurfaceGrid shownB = r.gridB;
  if (gridA.valid() && shownB.valid()) {
    const double lo = std::min(gridA.zMin, shownB.zMin), hi = std::max(gridA.zMax, shownB.zMax);
    gridA.zMin = shownB.zMin = lo;
    gridA.zMax = shownB.zMax = hi;
  }
  const QString fx = tr("frequency (Hz)"), sy = tr("strength (g)"), zl = tr("step length (cm)");
  const bool aOk = gridA.valid();
  heatA_->setGrid(std::move(gridA), fx, sy, zl);
  if (!aOk) heatA_->setMessage(tr("Model A cannot be evaluated (see the Validation panel)."));
  if (modelB_) {
    heatB_->setGrid(std::move(shownB), fx, sy, zl);
    if (!r.box) heatB_->setMessage(tr("Models A and B share no input region (or A is not valid): nothing to compare."));
  } else {
    heatB_->setGrid(SurfaceGrid{}, fx, sy, zl);
    heatB_->setMessage(tr("No model B yet: Load B..., B = before the last tuning, or B = snapshot of A."));
  }

  diff_ = r.difference;
  if (diff_.valid()) {
    diffMap_->setDifference(diff_, fx, sy);
    const fis::Engine& a = doc_->engine();
    const bool sameBox =
        modelB_ && a.inputCount() == 2 && commonInputBox(a, a) == r.box && commonInputBox(*modelB_, *modelB_) == r.box;
    diffLabel_->setText(
        diff_.maxAbs == 0.0
            ? tr("<b>max |B - A| = 0.00 cm</b>: the two models give the same step length everywhere on the grid.")
            : tr("<b>max |B - A| = %1 cm</b> (B %2 there) at f = %3 Hz, s = %4 g; RMS %5 cm over %6 x %6 points%7.")
                  .arg(fixed(diff_.maxAbs))
                  .arg(diff_.maxSigned > 0 ? tr("longer") : tr("shorter"))
                  .arg(fixed(diff_.maxX))
                  .arg(fixed(diff_.maxY))
                  .arg(fixed(diff_.rms))
                  .arg(diff_.n)
                  .arg(sameBox ? QString() : tr(" (the inputs both models cover)")));
  } else {
    diffMap_->setMessage(modelB_ ? tr("No difference map: one of the models cannot be evaluated on a common grid.")
                                 : tr("Load a model B to compare with the current model A."));
    diffLabel_->setText(modelB_ ? tr("No difference: see the maps.") : tr("No model B: nothing to compare yet."));
  }
  fillSummary();
  ++updates_;
  lastWorkMs_ = r.workMs;
  lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

void CompareView::fillSummary() {
  const auto& a = tableA_->report();
  const auto& b = tableB_->report();
  const auto pick = [](const std::optional<tuning::Table4Report>& r, int row) -> double {
    if (!r) return NAN;
    const tuning::MethodSummary& s = r->fuzzy;
    switch (row) {
      case 0:
        return s.distanceErrorPct;
      case 1:
        return s.meanAbsTrialDistanceErrorPct;
      case 2:
        return s.maxMeanErrorCm;
      default:
        return s.perStepCount > 0 ? s.perStepRmseCm : NAN;
    }
  };
  for (int row = 0; row < 4; ++row) {
    const double va = pick(a, row), vb = pick(b, row);
    const std::array<double, 3> v{va, vb, vb - va};
    for (int c = 0; c < 3; ++c) {
      auto* item = new QTableWidgetItem(fixed(v[static_cast<std::size_t>(c)]));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      summary_->setItem(row, c, item);
    }
  }
}

void CompareView::showPoint(double f, double s) {
  const double a = doc_->stepLength(f, s);
  double b = NAN;
  if (modelB_) {
    try {
      fis::Evaluator ev(*modelB_);
      b = ev.stepLength(f, s);
    } catch (const std::exception&) {
      b = NAN;
    }
  }
  pointLabel_->setText(tr("At f = %1 Hz, s = %2 g: A = %3 cm, B = %4 cm, B - A = %5 cm")
                           .arg(fixed(f))
                           .arg(fixed(s))
                           .arg(fixed(a))
                           .arg(fixed(b))
                           .arg(fixed(b - a)));
  heatA_->setMarker(f, s);
  heatB_->setMarker(f, s);
  diffMap_->setMarker(f, s);
}

}  // namespace stepfis::ui
