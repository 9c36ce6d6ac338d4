#pragma once
// The difference B - A of two models' surfaces as a heat map with a
// diverging colour scale (blue: B shorter, white: equal, red: B longer),
// symmetric about 0 and spanning the largest |difference| (at least
// minScale, so that rounding noise does not look like a change), with its
// colour bar in cm, a zero contour and a ring where |B - A| is largest.
// Painted on a QImage like HeatMapView (no GL). A click reports the inputs.

#include <QImage>
#include <QWidget>
#include <optional>

#include "models/surface_difference.h"

namespace stepfis::ui {

// -1 .. 1 -> blue .. white .. red (NaN: grey).
[[nodiscard]] QColor divergingColor(double t);

class CompareDifferenceMap : public QWidget {
  Q_OBJECT

 public:
  explicit CompareDifferenceMap(QWidget* parent = nullptr);

  void setDifference(SurfaceDifference difference, const QString& xLabel, const QString& yLabel);
  [[nodiscard]] const SurfaceDifference& difference() const noexcept { return diff_; }
  void setMessage(const QString& text);  // shown instead of the map
  void setMarker(double x, double y);
  // The colour scale spans [-scale, +scale] cm.
  [[nodiscard]] double colourScale() const noexcept;
  static constexpr double kMinScaleCm = 0.5;

  [[nodiscard]] QPointF toWidget(double x, double y) const;
  [[nodiscard]] std::optional<QPointF> toInputs(QPointF widgetPos) const;

  [[nodiscard]] QSize sizeHint() const override { return {420, 360}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {200, 160}; }

 signals:
  void pointPicked(double x, double y);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  [[nodiscard]] QRectF plotRect() const;
  void renderImage();

  SurfaceDifference diff_;
  QImage image_;
  QString xLabel_, yLabel_, message_;
  std::optional<QPointF> marker_;
};

}  // namespace stepfis::ui
