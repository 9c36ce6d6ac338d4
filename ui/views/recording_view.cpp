#include "views/recording_view.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QShowEvent>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "tuning/walk_coverage.h"
#include "views/plot_area_aligner.h"
#include "views/time_series_chart.h"

namespace stepfis::ui {

namespace {
const QColor kX(200, 40, 40), kY(30, 140, 40), kZ(40, 80, 200);
const QColor kStatic(120, 120, 120, 55);
const QColor kStep(90, 0, 140, 150);

// The steps the view marks: the ones the fit uses for a walk, else all detected.
const std::vector<signal::StepFeatures>& shownSteps(const RecordingEntry& e) {
  return e.trial ? e.trial->steps : e.processed.steps;
}

// The static periods as [from, to) intervals of time; one still running at the end closes at the last sample.
std::vector<std::pair<double, double>> stillPeriods(const std::vector<signal::ChainSample>& traces) {
  std::vector<std::pair<double, double>> still;
  double stillFrom = -1.0;
  for (const signal::ChainSample& s : traces) {
    if (s.isStatic && stillFrom < 0) stillFrom = s.t;
    if (!s.isStatic && stillFrom >= 0) {
      still.emplace_back(stillFrom, s.t);
      stillFrom = -1.0;
    }
  }
  if (stillFrom >= 0 && !traces.empty()) still.emplace_back(stillFrom, traces.back().t);
  return still;
}
}  // namespace

// The recording chooser, Reset zoom and the recording's summary (the mounting warning below them).
QHBoxLayout* RecordingView::buildTopRow() {
  box_ = new QComboBox(this);
  box_->setMinimumContentsLength(28);
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  mountingWarning_ = new QLabel(this);
  mountingWarning_->setObjectName(QStringLiteral("mountingWarning"));
  mountingWarning_->setWordWrap(true);
  mountingWarning_->setStyleSheet(QStringLiteral("color: rgb(170, 90, 0);"));
  mountingWarning_->hide();
  coverage_ = new QLabel(this);
  coverage_->setObjectName(QStringLiteral("tuningCoverage"));
  coverage_->setWordWrap(true);
  coverage_->hide();
  auto* reset = new QPushButton(tr("Reset zoom (Home)"), this);
  connect(reset, &QPushButton::clicked, this, &RecordingView::resetZoom);
  connect(box_, &QComboBox::activated, this, [this](int i) { showRecording(box_->itemData(i).toInt()); });

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Recording:"), this));
  top->addWidget(box_);
  top->addWidget(reset);
  top->addWidget(info_, 1);
  return top;
}

// The five charts of the recording, one above the other, zoomed and panned together.
QWidget* RecordingView::buildCharts() {
  const std::array<std::pair<QString, QString>, ChartCount> titles{{
      {tr("Accelerometer (calibrated, body frame)"), tr("g")},
      {tr("Gyroscope"), tr("deg/s")},
      {tr("SVM (5 Hz low-pass)"), tr("g")},
      {tr("Roll and pitch"), tr("deg")},
      {tr("Forward velocity Vx; dashed: step boundaries; time in s"), tr("m/s")},
  }};
  auto* chartsBox = new QWidget(this);
  auto* chartsLayout = new QVBoxLayout(chartsBox);
  chartsLayout->setContentsMargins(0, 0, 0, 0);
  chartsLayout->setSpacing(0);
  for (int c = 0; c < ChartCount; ++c) {
    auto* chart = new TimeSeriesChart(titles[static_cast<std::size_t>(c)].first, QString(),
                                      titles[static_cast<std::size_t>(c)].second, chartsBox);
    charts_[static_cast<std::size_t>(c)] = chart;
    chartsLayout->addWidget(chart, 1);
    // Zoom and pan one chart: the others follow.
    connect(chart, &TimeSeriesChart::xRangeChanged, this, [this, chart](double lo, double hi) {
      if (syncing_) return;
      syncing_ = true;
      for (TimeSeriesChart* other : charts_)
        if (other != chart) other->setXRange(lo, hi);
      syncing_ = false;
    });
  }
  // Stacked over one time axis: a step boundary at the same x in every chart.
  new PlotAreaAligner(std::vector<TimeSeriesChart*>(charts_.begin(), charts_.end()), this);
  return chartsBox;
}

// The detected steps; a click zooms the charts onto one.
void RecordingView::buildStepTable() {
  steps_ = new QTableWidget(0, StepColumnCount, this);
  steps_->setHorizontalHeaderLabels(
      {tr("#"), tr("Start (s)"), tr("Freq. (Hz)"), tr("Strength (g)"), tr("Fuzzy (cm)"), tr("Weinberg (cm)"), tr("Truth (cm)")});
  steps_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  steps_->setSelectionBehavior(QAbstractItemView::SelectRows);
  steps_->verticalHeader()->setVisible(false);
  steps_->verticalHeader()->setDefaultSectionSize(steps_->fontMetrics().height() + 4);
  steps_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Selecting a step zooms the charts onto it.
  connect(steps_, &QTableWidget::cellClicked, this, [this](int row, int) {
    if (current_ < 0) return;
    const auto& steps = shownSteps(session_->entries()[static_cast<std::size_t>(current_)]);
    if (row < 0 || row >= static_cast<int>(steps.size())) return;
    const auto& s = steps[static_cast<std::size_t>(row)];
    const double pad = 2.0 * (s.tEnd - s.tStart);
    charts_[0]->setXRange(s.tStart - pad, s.tEnd + pad);
  });
}

RecordingView::RecordingView(ModelDocument* doc, SubjectSession* session, QWidget* parent)
    : QWidget(parent), doc_(doc), session_(session) {
  // Built in this order: it is the tab order.
  QHBoxLayout* top = buildTopRow();
  QWidget* chartsBox = buildCharts();
  buildStepTable();

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(chartsBox);
  split->addWidget(steps_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  split->setSizes({840, 560});

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(mountingWarning_);
  layout->addWidget(coverage_);
  layout->addWidget(split, 1);

  connect(session_, &SubjectSession::recordingsChanged, this, &RecordingView::onRecordingsChanged);
  // K or the model may change: the model-dependent columns (while shown).
  connect(session_, &SubjectSession::trialDataChanged, this, [this] {
    if (!stale_) fillStepLengths();
  });
  connect(doc_, &ModelDocument::modelChanged, this, [this] {
    if (!stale_) fillStepLengths();
  });
  rebuildList();
  showRecording(-1);
}

void RecordingView::onRecordingsChanged() {
  rebuildList();
  const int keep = current_;
  const int n = static_cast<int>(session_->entries().size());
  const int index = keep >= 0 && keep < n ? keep
                    : n > 0               ? (session_->walkEntryIndices().empty() ? 0 : session_->walkEntryIndices().front())
                                          : -1;
  if (isVisible()) {
    showRecording(index);
    return;
  }
  // Hidden: keep the choice, fill the charts when shown.
  current_ = index;
  const int boxIndex = box_->findData(current_);
  if (boxIndex >= 0) box_->setCurrentIndex(boxIndex);
  stale_ = true;
}

void RecordingView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) showRecording(current_);
}

void RecordingView::rebuildList() {
  box_->clear();
  const auto& entries = session_->entries();
  for (int i = 0; i < static_cast<int>(entries.size()); ++i)
    box_->addItem(entries[static_cast<std::size_t>(i)].name + QStringLiteral("  [") +
                      QString::fromStdString(std::string(io::recordingKindName(entries[static_cast<std::size_t>(i)].info.kind))) + QLatin1Char(']'),
                  i);
}

void RecordingView::resetZoom() {
  syncing_ = true;
  for (TimeSeriesChart* c : charts_) c->resetZoom();
  syncing_ = false;
}

void RecordingView::showRecording(int index) {
  stale_ = false;
  current_ = index >= 0 && index < static_cast<int>(session_->entries().size()) ? index : -1;
  const int boxIndex = box_->findData(current_);
  if (boxIndex >= 0) box_->setCurrentIndex(boxIndex);
  fillCharts();
  fillStepLengths();
}

void RecordingView::fillCharts() {
  for (TimeSeriesChart* c : charts_) c->clear();
  steps_->setRowCount(0);
  mountingWarning_->hide();
  coverage_->hide();
  if (current_ < 0) {
    info_->setText(session_->isOpen() ? tr("Pick a recording.") : tr("No subject open (File > Open Subject)."));
    return;
  }
  const RecordingEntry& e = session_->entries()[static_cast<std::size_t>(current_)];
  if (!e.processedOk) {
    info_->setText(e.processError.isEmpty() ? tr("%1: a calibration recording; the step chain does not run on it.").arg(e.name)
                                            : tr("%1: the signal chain refused it: %2").arg(e.name, e.processError));
    return;
  }
  const QString lowMounting = e.lowMountingConfidenceText();
  mountingWarning_->setText(lowMounting);
  mountingWarning_->setVisible(!lowMounting.isEmpty());
  const auto& tr_ = e.processed.traces;
  const qsizetype n = static_cast<qsizetype>(tr_.size());
  addTraceSeries(tr_);
  const auto& steps = shownSteps(e);
  markStillAndSteps(stillPeriods(tr_), steps);
  fillStepTable(e, steps);
  info_->setText(tr("%1 — %2 samples at %3 Hz, %4 steps, mounting %5; grey: static").arg(e.name)
                     .arg(n)
                     .arg(e.processed.sampleRateHz(), 0, 'f', 1)
                     .arg(steps.size())
                     .arg(QString::fromStdString(std::string(signal::mountingSourceName(e.processed.mounting().source)))));
}

// One series per trace and axis: accelerometer and gyroscope x, y, z, SVM, roll and pitch, Vx.
void RecordingView::addTraceSeries(const std::vector<signal::ChainSample>& traces) {
  const qsizetype n = static_cast<qsizetype>(traces.size());
  std::array<QList<QPointF>, 3> acc, gyr;
  QList<QPointF> svm, roll, pitch, vx;
  for (auto* l : {&svm, &roll, &pitch, &vx}) l->reserve(n);
  for (int k = 0; k < 3; ++k) {
    acc[static_cast<std::size_t>(k)].reserve(n);
    gyr[static_cast<std::size_t>(k)].reserve(n);
  }
  for (const signal::ChainSample& s : traces) {
    for (std::size_t k = 0; k < 3; ++k) {
      acc[k].append(QPointF(s.t, s.accel[k]));
      gyr[k].append(QPointF(s.t, s.gyro[k]));
    }
    svm.append(QPointF(s.t, s.svmG));
    roll.append(QPointF(s.t, s.rollDeg));
    pitch.append(QPointF(s.t, s.pitchDeg));
    vx.append(QPointF(s.t, s.vxMps));
  }
  const std::array<QString, 3> axes{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
  for (std::size_t k = 0; k < 3; ++k) {
    const QColor col = k == 0 ? kX : k == 1 ? kY : kZ;
    chart(Accel)->addSeries(axes[k], acc[k], col);
    chart(Gyro)->addSeries(axes[k], gyr[k], col);
  }
  chart(Svm)->addSeries(tr("SVM"), svm, kZ);
  chart(Attitude)->addSeries(tr("roll"), roll, kX);
  chart(Attitude)->addSeries(tr("pitch"), pitch, kY);
  chart(Velocity)->addSeries(tr("Vx"), vx, kZ);
}

// Every chart: the static periods shaded, the step boundaries marked; then the zoom reset.
void RecordingView::markStillAndSteps(const std::vector<std::pair<double, double>>& still,
                                      const std::vector<signal::StepFeatures>& steps) {
  std::vector<double> bounds;
  for (const auto& s : steps) bounds.push_back(s.tStart);
  if (!steps.empty()) bounds.push_back(steps.back().tEnd);
  for (TimeSeriesChart* c : charts_) {
    c->setShading(still, kStatic);
    c->setMarkers(bounds, kStep);
  }
  resetZoom();
}

// The model-independent columns of the step table (fillStepLengths adds the others).
void RecordingView::fillStepTable(const RecordingEntry& e, const std::vector<signal::StepFeatures>& steps) {
  steps_->setRowCount(static_cast<int>(steps.size()));
  for (int r = 0; r < static_cast<int>(steps.size()); ++r) {
    const auto& s = steps[static_cast<std::size_t>(r)];
    const auto set = [&](int col, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      steps_->setItem(r, col, item);
    };
    set(Index, QString::number(r + 1));
    set(Start, QString::number(s.tStart, 'f', 2));
    set(Frequency, QString::number(s.frequencyHz, 'f', 3));
    set(Strength, QString::number(s.strengthG, 'f', 2));
    double truth = NAN;
    if (e.trial) truth = e.trial->targetCm[static_cast<std::size_t>(r)];
    set(Truth, std::isnan(truth) ? QStringLiteral("-") : QString::number(truth, 'f', 1));
  }
}

// The same sentence `stepfis steps`, `pdr` and `report` give (tuning::coverageText).
void RecordingView::fillCoverage(const RecordingEntry& e) {
  const auto& walks = doc_->engine().metadata.tuningWalks;
  if (walks.empty() || !e.isWalk() || !e.processedOk) {
    coverage_->hide();
    return;
  }
  const tuning::WalkCoverage c = tuning::walkCoverage(walks, shownSteps(e));
  coverage_->setText(tr("Against the model's tuning walks: %1.").arg(QString::fromStdString(tuning::coverageText(c))));
  coverage_->setStyleSheet(c.heldByTuningWalks() ? QString() : QStringLiteral("color: rgb(170, 90, 0);"));
  coverage_->setVisible(true);
}

void RecordingView::fillStepLengths() {
  if (current_ < 0 || current_ >= static_cast<int>(session_->entries().size())) return;
  const RecordingEntry& e = session_->entries()[static_cast<std::size_t>(current_)];
  fillCoverage(e);
  const auto& steps = shownSteps(e);
  const double k = session_->weinbergK();
  for (int r = 0; r < steps_->rowCount() && r < static_cast<int>(steps.size()); ++r) {
    const auto& s = steps[static_cast<std::size_t>(r)];
    const double fuzzy = doc_->stepLength(s.frequencyHz, s.strengthG);
    const auto set = [&](int col, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      steps_->setItem(r, col, item);
    };
    set(Fuzzy, std::isnan(fuzzy) ? QStringLiteral("-") : QString::number(fuzzy, 'f', 1));
    set(Weinberg, k > 0 ? QString::number(k * s.weinbergFeature(), 'f', 1) : QStringLiteral("-"));
  }
}

}  // namespace stepfis::ui
