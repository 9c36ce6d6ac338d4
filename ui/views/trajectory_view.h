#pragma once
// The trajectory view: for the selected recording of the subject,
// the PDR track (pdr::runPdr under the current model) in the plane with equal
// scales — the path, one marker per step coloured by step length or by time,
// the start and the end, steps whose gyro saturated ringed in red, the
// loop-closure gap of a closed course — and, for simulated recordings, the
// true path (the simulator's course). Beside it the heading against time
// (per sample and per step; quiet standing shaded). The track follows the
// recording selection and model edits (TrajectoryModel: debounced, on a
// worker thread).
//
// TrackPlot is painted with QPainter (no Qt Charts): testable offscreen and
// cheap to repaint. Wheel or +/- zoom, drag or arrows pan, Home or
// double-click resets.

#include <QPointF>
#include <QWidget>
#include <optional>
#include <vector>

#include "models/true_path.h"
#include "pdr/run_pdr.h"

class QComboBox;
class QPainter;
class QLabel;
class QPlainTextEdit;

namespace stepfis::ui {

class ModelDocument;
class SubjectSession;
class TimeSeriesChart;
class TrajectoryModel;
struct TrajectoryResult;

class TrackPlot : public QWidget {
  Q_OBJECT

 public:
  enum class ColourBy { StepLength = 0, Time };

  explicit TrackPlot(QWidget* parent = nullptr);

  void setTrack(const pdr::PdrResult& result, const std::optional<TruePath>& truth);
  void clear(const QString& message);
  void setColourBy(ColourBy by);
  [[nodiscard]] ColourBy colourBy() const noexcept { return colourBy_; }
  void resetView();

  // What is drawn, for tests: one marker per step, the track line (start +
  // one point per step), its end, the true path's points.
  [[nodiscard]] qsizetype markerCount() const noexcept { return static_cast<qsizetype>(markers_.size()); }
  [[nodiscard]] qsizetype saturatedMarkerCount() const noexcept;
  [[nodiscard]] const std::vector<QPointF>& trackPoints() const noexcept { return track_; }
  [[nodiscard]] std::optional<QPointF> endPoint() const;
  [[nodiscard]] qsizetype truePathPointCount() const noexcept { return static_cast<qsizetype>(truth_.size()); }
  // The colour scale's ends (cm or s).
  [[nodiscard]] std::pair<double, double> colourRange() const noexcept;
  [[nodiscard]] QPointF toWidget(QPointF metres) const;

  [[nodiscard]] QSize sizeHint() const override { return {560, 520}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {240, 200}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct Marker {
    double x = 0.0, y = 0.0;
    double lengthCm = 0.0;
    double t = 0.0;  // end of the step, s
    bool saturated = false;
  };
  [[nodiscard]] QRectF plotRect() const;
  [[nodiscard]] double scale() const;  // pixels per metre
  void zoomAbout(double factor, QPointF widgetPos);
  // The layers of paintEvent, in drawing order.
  void paintGrid(QPainter& g, const QRectF& plot) const;
  void paintAxisTitles(QPainter& g, const QRectF& plot) const;
  void paintTruePath(QPainter& g) const;
  void paintTrackAndMarkers(QPainter& g) const;
  void paintStartAndEnd(QPainter& g) const;
  void paintLegend(QPainter& g, const QRectF& plot) const;
  void paintColourBar(QPainter& g, const QRectF& plot) const;

  std::vector<Marker> markers_;
  std::vector<QPointF> track_;
  std::vector<QPointF> truth_;
  bool closedLoop_ = false;
  QString message_;
  ColourBy colourBy_ = ColourBy::StepLength;
  QRectF data_;     // metres, what resetView() shows
  QPointF centre_;  // metres at the plot's centre
  double zoom_ = 1.0;
  std::optional<QPointF> dragFrom_;
};

class TrajectoryView : public QWidget {
  Q_OBJECT

 public:
  TrajectoryView(ModelDocument* doc, SubjectSession* session, QWidget* parent = nullptr);

  // Index into the session's entries (a walk); -1 clears.
  void showRecording(int entryIndex);
  [[nodiscard]] int currentRecording() const noexcept;
  [[nodiscard]] TrajectoryModel* model() const noexcept { return model_; }
  [[nodiscard]] TrackPlot* trackPlot() const noexcept { return plot_; }
  [[nodiscard]] TimeSeriesChart* headingChart() const noexcept { return heading_; }
  [[nodiscard]] QComboBox* recordingBox() const noexcept { return box_; }
  [[nodiscard]] QComboBox* colourBox() const noexcept { return colour_; }
  [[nodiscard]] QLabel* summaryLabel() const noexcept { return summary_; }
  // How long the last GUI-thread update (drawing a new result) took, ms.
  [[nodiscard]] double lastUpdateMs() const noexcept { return lastUpdateMs_; }

 private:
  void rebuildList();
  void showResult();
  // The pieces of showResult for a result with a track.
  void showSummary(const TrajectoryResult& res);
  void showHeading(const pdr::PdrResult& r);
  void showWarnings(const pdr::PdrResult& r);

  ModelDocument* doc_;
  SubjectSession* session_;
  TrajectoryModel* model_;
  QComboBox* box_;
  QComboBox* colour_;
  QLabel* state_;
  QLabel* summary_;
  TrackPlot* plot_;
  TimeSeriesChart* heading_;
  QPlainTextEdit* warnings_;
  double lastUpdateMs_ = 0.0;
};

}  // namespace stepfis::ui
