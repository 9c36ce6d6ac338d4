#include "views/surface_panel.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QShowEvent>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "views/error_legend.h"
#include "views/heat_map_view.h"
#include "views/surface_3d_view.h"
#include "views/variable_label.h"

namespace stepfis::ui {

SurfacePanel::SurfacePanel(ModelDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  heatMap_ = new HeatMapView(this);
  heatMap_->setObjectName(QStringLiteral("heatMap"));
  surface3d_ = new Surface3DView(this);
  surface3d_->setObjectName(QStringLiteral("surface3d"));
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(surface3d_);
  split->addWidget(heatMap_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  showSteps_ = new QCheckBox(tr("&Steps of the subject"), this);
  showSteps_->setObjectName(QStringLiteral("showSteps"));
  showSteps_->setChecked(true);
  showSteps_->setToolTip(tr("Draw the open subject's detected steps on the heat map and the 3-D surface, "
                            "coloured by the model's error against the per-step truth"));
  atTruth_ = new QCheckBox(tr("3-D: at the &true length"), this);
  atTruth_->setObjectName(QStringLiteral("stepsAtTruth"));
  atTruth_->setChecked(true);
  atTruth_->setToolTip(tr("Checked: a step floats at its true length, so its distance to the surface is the error. "
                          "Unchecked (and for steps without truth): on the surface, at the model's length."));
  legend_ = new ErrorLegend(this);
  stepsStatus_ = new QLabel(this);
  auto* stepsRow = new QHBoxLayout;
  stepsRow->addWidget(showSteps_);
  stepsRow->addWidget(atTruth_);
  stepsRow->addWidget(legend_, 1);
  stepsRow->addWidget(stepsStatus_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split, 1);
  layout->addLayout(stepsRow);
  layout->addWidget(status_);
  connect(showSteps_, &QCheckBox::toggled, this, &SurfacePanel::updateSteps);
  connect(atTruth_, &QCheckBox::toggled, this, &SurfacePanel::updateSteps);
  connect(heatMap_, &HeatMapView::pointPicked, this, &SurfacePanel::pointPicked);
  connect(doc_, &ModelDocument::modelChanged, this, &SurfacePanel::onModelChanged);
  updateSteps();  // none yet: the check boxes and legend as without a subject
  onModelChanged();
}

void SurfacePanel::onModelChanged() {
  if (!isVisible()) {
    gridStale_ = true;  // showEvent recomputes
    return;
  }
  recompute();
}

void SurfacePanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (gridStale_) recompute();     // the steps with it
  if (stepsStale_) updateSteps();  // (also when the model has no surface)
}

void SurfacePanel::setSession(SubjectSession* session) {
  if (session_ != nullptr) disconnect(session_, nullptr, this, nullptr);
  session_ = session;
  if (session_ != nullptr) connect(session_, &SubjectSession::trialDataChanged, this, &SurfacePanel::reloadTrials);
  reloadTrials();
}

void SurfacePanel::reloadTrials() {
  trials_ = session_ != nullptr && session_->isOpen() ? session_->walkTrials() : std::vector<tuning::TrialData>{};
  if (!isVisible()) {
    stepsStale_ = true;
    return;
  }
  updateSteps();
}

void SurfacePanel::updateSteps() {
  stepsStale_ = false;
  steps_ = computeStepPoints(doc_->engine(), trials_);
  const bool show = showSteps_->isChecked() && !steps_.empty();
  std::vector<HeatMapPoint> flat;
  std::vector<Surface3DPoint> solid;
  int withTruth = 0;
  double sum = 0.0, sumSq = 0.0;
  if (show) {
    flat.reserve(steps_.size());
    solid.reserve(steps_.size());
    for (const StepPoint& p : steps_) {
      const QColor c = divergingErrorColor(p.errorCm());
      flat.push_back({p.frequencyHz, p.strengthG, c});
      const bool truth = std::isfinite(p.truthCm);
      solid.push_back({p.frequencyHz, p.strengthG, truth && atTruth_->isChecked() ? p.truthCm : p.fuzzyCm, c});
    }
  }
  for (const StepPoint& p : steps_) {
    const double e = p.errorCm();
    if (!std::isfinite(e)) continue;
    ++withTruth;
    sum += e;
    sumSq += e * e;
  }
  heatMap_->setPoints(std::move(flat));
  surface3d_->setPoints(std::move(solid));
  legend_->setVisible(show);
  atTruth_->setEnabled(show);
  showSteps_->setEnabled(!steps_.empty());
  if (steps_.empty()) {
    stepsStatus_->setText(session_ != nullptr && session_->isOpen() ? tr("the subject has no usable walks")
                                                                     : tr("no subject open"));
  } else if (withTruth == 0) {
    stepsStatus_->setText(tr("%n step(s), none with per-step truth", nullptr, static_cast<int>(steps_.size())));
  } else {
    stepsStatus_->setText(tr("%1 steps, %2 with truth: mean error %3 cm, RMS %4 cm")
                              .arg(steps_.size())
                              .arg(withTruth)
                              .arg(sum / withTruth, 0, 'f', 2)
                              .arg(std::sqrt(sumSq / withTruth), 0, 'f', 2));
  }
}

void SurfacePanel::recompute() {
  gridStale_ = false;
  ++recomputes_;
  const fis::Engine& e = doc_->engine();
  grid_ = computeSurface(e, kSurfaceGridPoints);
  if (!grid_.valid()) {
    heatMap_->setGrid(grid_, {}, {}, {});
    heatMap_->setMessage(e.inputCount() != 2 ? tr("The surface needs a model with two inputs.")
                                             : tr("No surface: the model is not valid (see the Validation panel)."));
    status_->setText({});
    emit recomputed();
    return;
  }
  const QString x = variableLabel(e.inputs[0]);
  const QString y = variableLabel(e.inputs[1]);
  const QString z = variableLabel(e.output);
  heatMap_->setGrid(grid_, x, y, z);
  surface3d_->setGrid(grid_, x, y, z);
  double lo = grid_.z.front(), hi = grid_.z.front();
  int none = 0;
  for (std::size_t k = 0; k < grid_.z.size(); ++k) {
    lo = std::min(lo, grid_.z[k]);
    hi = std::max(hi, grid_.z[k]);
    none += grid_.noRule[k];
  }
  status_->setText(tr("%1 x %1 grid: step length %2 .. %3 %4; %5 grid point(s) where no rule fires (hatched). "
                      "Contours every 10 %4.")
                       .arg(grid_.n)
                       .arg(lo, 0, 'f', 1)
                       .arg(hi, 0, 'f', 1)
                       .arg(QString::fromStdString(e.output.unit))
                       .arg(none));
  updateSteps();
  emit recomputed();
}

}  // namespace stepfis::ui
