#pragma once
// The output surface: the rotatable 3-D view beside the 2-D heat map with
// contours, both recomputed (41 x 41) whenever the model changes while the
// panel is shown; while it is hidden (another tab) a change only marks it
// stale and the recomputation waits until it is shown again (it costs ~15 ms,
// most of an edit's GUI-thread time). With a
// subject open, its detected steps are drawn on both (toggle "Steps"),
// coloured by the model's error (diverging scale, legend below): on the heat
// map at their (frequency, strength), in 3-D at their true length (or on the
// surface), so the gap to the surface is the error.

#include <QWidget>
#include <vector>

#include "models/step_points.h"
#include "models/surface_grid.h"
#include "tuning/trial_data.h"

class QCheckBox;
class QLabel;

namespace stepfis::ui {

class ErrorLegend;
class HeatMapView;
class ModelDocument;
class SubjectSession;
class Surface3DView;

inline constexpr int kSurfaceGridPoints = 41;

class SurfacePanel : public QWidget {
  Q_OBJECT

 public:
  explicit SurfacePanel(ModelDocument* doc, QWidget* parent = nullptr);

  [[nodiscard]] HeatMapView* heatMap() const noexcept { return heatMap_; }
  [[nodiscard]] Surface3DView* surface3d() const noexcept { return surface3d_; }
  // As last computed: out of date while isStale() (hidden since a change).
  [[nodiscard]] const SurfaceGrid& grid() const noexcept { return grid_; }
  [[nodiscard]] bool isStale() const noexcept { return gridStale_ || stepsStale_; }
  // How many times the surface (grid, 3-D view, heat map) was recomputed.
  [[nodiscard]] int recomputeCount() const noexcept { return recomputes_; }

  // The subject whose steps are drawn (null: none); follows its changes.
  void setSession(SubjectSession* session);
  [[nodiscard]] QCheckBox* stepsCheck() const noexcept { return showSteps_; }
  [[nodiscard]] QCheckBox* truthHeightCheck() const noexcept { return atTruth_; }
  [[nodiscard]] ErrorLegend* legend() const noexcept { return legend_; }
  // The steps as last computed, in the session's walk order (out of date while isStale()).
  [[nodiscard]] const std::vector<StepPoint>& stepPoints() const noexcept { return steps_; }

 signals:
  void pointPicked(double frequency, double strength);
  void recomputed();  // the grid (and the steps on it) follow the model again

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void onModelChanged();   // recompute, or mark stale while hidden
  void recompute();
  void reloadTrials();
  void updateSteps();  // the points from the current model and trials

  ModelDocument* doc_;
  SubjectSession* session_ = nullptr;
  HeatMapView* heatMap_;
  Surface3DView* surface3d_;
  QLabel* status_;
  QLabel* stepsStatus_;
  QCheckBox* showSteps_;
  QCheckBox* atTruth_;
  ErrorLegend* legend_;
  SurfaceGrid grid_;
  std::vector<tuning::TrialData> trials_;
  std::vector<StepPoint> steps_;
  bool gridStale_ = false;   // the model changed while hidden
  bool stepsStale_ = false;  // the subject's walks changed while hidden
  int recomputes_ = 0;
};

}  // namespace stepfis::ui
