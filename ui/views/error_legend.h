#pragma once
// The legend of the step points' colours (models/step_points.h): a diverging
// bar from -scale (model too short, blue) through 0 (white) to +scale (too
// long, red), and the grey swatch of steps without truth.

#include <QWidget>

namespace stepfis::ui {

class ErrorLegend : public QWidget {
  Q_OBJECT

 public:
  explicit ErrorLegend(QWidget* parent = nullptr);

  void setScale(double scaleCm);
  [[nodiscard]] double scale() const noexcept { return scale_; }

  [[nodiscard]] QSize sizeHint() const override;
  [[nodiscard]] QSize minimumSizeHint() const override { return sizeHint(); }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  double scale_;
};

}  // namespace stepfis::ui
