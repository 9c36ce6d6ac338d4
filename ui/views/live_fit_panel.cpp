#include "views/live_fit_panel.h"

#include <QHeaderView>
#include <QLabel>
#include <QShowEvent>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "models/model_comparison.h"
#include "models/surface_grid.h"
#include "views/heat_map_view.h"
#include "views/surface_panel.h"

namespace stepfis::ui {

namespace {
// As tuning::toMarkdown formats a number: two decimals, "-" for NaN.
QString fixed(double v, int digits = 2) { return std::isnan(v) ? QStringLiteral("-") : QString::number(v, 'f', digits); }
QString pct(double est, const std::optional<double>& ref) {
  if (!ref || !(*ref > 0)) return QStringLiteral("-");
  return QString::number((est - *ref) / *ref * 100.0, 'f', 1);
}
}  // namespace

QColor errorColor(double errorCm, double scaleCm) {
  if (std::isnan(errorCm)) return {150, 150, 150};
  const double t = std::clamp(std::abs(errorCm) / scaleCm, 0.0, 1.0);
  // green -> yellow -> red
  const int r = static_cast<int>(std::lround(255 * std::min(1.0, 2 * t)));
  const int g = static_cast<int>(std::lround(255 * std::min(1.0, 2 * (1 - t))));
  return {r, g, 40};
}

LiveFitPanel::LiveFitPanel(ModelDocument* doc, SubjectSession* session, QWidget* parent)
    : QWidget(parent), doc_(doc), session_(session) {
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  table_ = new QTableWidget(0, ColumnCount, this);
  table_->setHorizontalHeaderLabels({tr("Test"), tr("Ref.\nsteps"), tr("Est.\nsteps"), tr("Ref. mean\n(cm)"),
                                     tr("FL mean"), tr("FL std"), tr("4th-r\nmean"), tr("4th-r\nstd"), tr("Ref. dist\n(m)"),
                                     tr("FL dist"), tr("4th-r\ndist"), tr("FL dist\nerr (%)"), tr("4th-r dist\nerr (%)")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);

  errors_ = new QTableWidget(4, 2, this);
  errors_->setHorizontalHeaderLabels({tr("FL"), tr("4th-r")});
  errors_->setVerticalHeaderLabels({tr("total distance error (%)"), tr("mean per-trial distance error (%)"),
                                    tr("max per-trial mean step error (cm)"), tr("per-step RMSE (cm)")});
  errors_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  errors_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  errors_->verticalHeader()->setDefaultSectionSize(errors_->fontMetrics().height() + 4);
  errors_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  errors_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  errors_->setFixedHeight(4 * (errors_->fontMetrics().height() + 4) + errors_->horizontalHeader()->sizeHint().height() + 4);

  computing_ = new ModelComparison(this);
  heatMap_ = new HeatMapView(this);
  heatMap_->setToolTip(tr("The subject's steps on the model's surface; colour: |fuzzy - truth| (green 0, red >= 20 cm), "
                          "grey: no per-step truth."));

  auto* left = new QWidget(this);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(table_, 1);
  leftLayout->addWidget(errors_);
  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(new QLabel(tr("Steps on the surface (colour: error; green 0, red >= 20 cm, grey: no truth)"), right));
  rightLayout->addWidget(heatMap_, 1);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setSizes({860, 520});

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(status_);
  layout->addWidget(split, 1);

  connect(computing_, &ModelComparison::finished, this, &LiveFitPanel::showReport);
  connect(session_, &SubjectSession::trialDataChanged, this, &LiveFitPanel::reloadTrials);
  connect(doc_, &ModelDocument::modelChanged, this, &LiveFitPanel::recompute);
  reloadTrials();
}

void LiveFitPanel::reloadTrials() {
  // Features as extracted once per recording; shared with the worker, never copied per edit.
  trials_ = std::make_shared<const std::vector<tuning::TrialData>>(session_->walkTrials());
  recompute();
}

void LiveFitPanel::refreshSurface() {
  surfaceStale_ = false;
  const SurfaceGrid grid = computeSurface(doc_->engine(), kSurfaceGridPoints);
  heatMap_->setGrid(grid, tr("frequency (Hz)"), tr("strength (g)"), tr("step length (cm)"));
}

void LiveFitPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (surfaceStale_) refreshSurface();
}

void LiveFitPanel::recompute() {
  // The surface at once when shown (41 x 41 evaluations, a few ms), else when
  // shown again; the table from the worker either way.
  if (isVisible()) refreshSurface();
  else surfaceStale_ = true;
  QString why;
  if (!session_->isOpen() || trials_->empty()) {
    why = session_->isOpen() ? tr("The subject has no usable walk recordings.")
                             : tr("No subject open (File > Open Subject): the table needs its walks.");
  } else if (!doc_->canEvaluate() || doc_->engine().inputCount() != 2) {
    why = tr("The model cannot be evaluated (see the Validation panel).");
  }
  if (!why.isEmpty()) {
    awaiting_ = false;  // a result still on its way is out of date: drop it
    report_.reset();
    status_->setText(why);
    fillTable();
    fillPoints();
    emit updated();
    return;
  }
  ComparisonInput in;
  in.a = doc_->engine();
  in.aValid = true;
  in.surfaces = false;
  in.trials = trials_;
  in.weinbergK = session_->weinbergK();
  awaiting_ = true;
  computing_->request(std::move(in));  // the newest request replaces one that waits
}

void LiveFitPanel::showReport(const ComparisonResult& result) {
  if (!awaiting_) return;
  awaiting_ = false;
  report_ = result.reportA;
  if (report_) {
    ++evaluations_;
    int steps = 0;
    for (const auto& t : *trials_) steps += t.stepCount();
    status_->setText(tr("<b>%1</b>: %2 walks, %3 detected steps; model %4; Weinberg K = %5 cm/g<sup>1/4</sup> (%6). "
                        "Updated on every edit.")
                         .arg(QString::fromStdString(session_->profile().id).toHtmlEscaped())
                         .arg(trials_->size())
                         .arg(steps)
                         .arg(doc_->displayName().toHtmlEscaped())
                         .arg(session_->weinbergK(), 0, 'f', 3)
                         .arg(session_->weinbergKSource().toHtmlEscaped()));
  } else {
    status_->setText(tr("Cannot build the table: %1").arg(QString::fromStdString(result.reportErrorA)));
  }
  fillTable();
  fillPoints();
  emit updated();
}

void LiveFitPanel::fillTable() {
  if (!report_) {
    table_->setRowCount(0);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 2; ++c) errors_->setItem(r, c, new QTableWidgetItem(QStringLiteral("-")));
    return;
  }
  const tuning::Table4Report& rep = *report_;
  table_->setRowCount(static_cast<int>(rep.rows.size()) + 1);
  const auto set = [this](int row, int col, const QString& text, bool bold = false) {
    auto* item = new QTableWidgetItem(text);
    if (col != Trial) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    if (bold) {
      QFont f = item->font();
      f.setBold(true);
      item->setFont(f);
    }
    table_->setItem(row, col, item);
  };
  for (int i = 0; i < static_cast<int>(rep.rows.size()); ++i) {
    const tuning::ReportRow& row = rep.rows[static_cast<std::size_t>(i)];
    set(i, Trial, QStringLiteral("%1. %2").arg(i + 1).arg(QString::fromStdString(row.trial)));
    set(i, RefSteps, row.referenceSteps ? QString::number(*row.referenceSteps) : QStringLiteral("-"));
    set(i, EstSteps, QString::number(row.detectedSteps));
    set(i, RefMean, fixed(row.referenceMeanCm));
    set(i, FuzzyMean, fixed(row.fuzzy.meanCm));
    set(i, FuzzyStd, fixed(row.fuzzy.stdCm));
    set(i, WeinbergMean, fixed(row.weinberg.meanCm));
    set(i, WeinbergStd, fixed(row.weinberg.stdCm));
    set(i, RefDistance, row.referenceDistanceM ? fixed(*row.referenceDistanceM) : QStringLiteral("-"));
    set(i, FuzzyDistance, fixed(row.fuzzy.distanceM));
    set(i, WeinbergDistance, fixed(row.weinberg.distanceM));
    set(i, FuzzyError, pct(row.fuzzy.distanceM, row.referenceDistanceM));
    set(i, WeinbergError, pct(row.weinberg.distanceM, row.referenceDistanceM));
    // Colour the mean by how far it is from the reference.
    if (!std::isnan(row.referenceMeanCm)) {
      table_->item(i, FuzzyMean)->setBackground(errorColor(row.fuzzy.meanCm - row.referenceMeanCm, 15.0).lighter(150));
      table_->item(i, WeinbergMean)->setBackground(errorColor(row.weinberg.meanCm - row.referenceMeanCm, 15.0).lighter(150));
    }
  }
  const int t = static_cast<int>(rep.rows.size());
  for (int c = 0; c < ColumnCount; ++c) set(t, c, QString(), true);
  set(t, Trial, tr("Total"), true);
  set(t, RefSteps, QString::number(rep.referenceSteps), true);
  set(t, EstSteps, QString::number(rep.detectedSteps), true);
  set(t, RefDistance, fixed(rep.referenceDistanceM), true);
  set(t, FuzzyDistance, fixed(rep.fuzzy.distanceM), true);
  set(t, WeinbergDistance, fixed(rep.weinberg.distanceM), true);
  set(t, FuzzyError, QString::number(rep.fuzzy.distanceErrorPct, 'f', 1), true);
  set(t, WeinbergError, QString::number(rep.weinberg.distanceErrorPct, 'f', 1), true);

  const auto errorCell = [this](int r, int c, const QString& text) { errors_->setItem(r, c, new QTableWidgetItem(text)); };
  const std::array<const tuning::MethodSummary*, 2> methods{&rep.fuzzy, &rep.weinberg};
  for (int c = 0; c < 2; ++c) {
    const tuning::MethodSummary& s = *methods[static_cast<std::size_t>(c)];
    errorCell(0, c, fixed(s.distanceErrorPct));
    errorCell(1, c, fixed(s.meanAbsTrialDistanceErrorPct));
    errorCell(2, c, fixed(s.maxMeanErrorCm) + (s.maxMeanErrorTrial.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(s.maxMeanErrorTrial))));
    errorCell(3, c, QStringLiteral("%1 (%2 steps)").arg(fixed(s.perStepRmseCm)).arg(s.perStepCount));
  }
}

void LiveFitPanel::fillPoints() {
  std::vector<HeatMapPoint> points;
  for (std::size_t i = 0; i < trials_->size(); ++i) {
    const tuning::TrialData& t = (*trials_)[i];
    const std::vector<double>* lengths = report_ && i < report_->rows.size() ? &report_->rows[i].fuzzy.lengthsCm : nullptr;
    for (std::size_t k = 0; k < t.steps.size(); ++k) {
      double err = NAN;
      if (lengths && k < lengths->size() && k < t.targetCm.size()) err = (*lengths)[k] - t.targetCm[k];
      points.push_back({t.steps[k].frequencyHz, t.steps[k].strengthG, errorColor(err)});
    }
  }
  heatMap_->setPoints(std::move(points));
}

}  // namespace stepfis::ui
