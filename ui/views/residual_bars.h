#pragma once
// A small bar chart of calibration residuals, one group per steady segment
// (static pose or rotation): |u| - reference with the estimated model (solid)
// and with the profile's model (outlined), in the reference's unit.

#include <QString>
#include <QWidget>
#include <vector>

namespace stepfis::ui {

class ResidualBars : public QWidget {
  Q_OBJECT

 public:
  explicit ResidualBars(QWidget* parent = nullptr);

  // Both vectors per segment (the second may be empty); `unit` e.g. "mg".
  void setResiduals(std::vector<double> estimated, std::vector<double> profile, const QString& unit, const QString& title);
  void clear();
  [[nodiscard]] int barCount() const noexcept { return static_cast<int>(estimated_.size()); }
  [[nodiscard]] const std::vector<double>& estimated() const noexcept { return estimated_; }
  [[nodiscard]] const std::vector<double>& profile() const noexcept { return profile_; }

  [[nodiscard]] QSize sizeHint() const override { return {520, 190}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {240, 120}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<double> estimated_, profile_;
  QString unit_, title_;
};

}  // namespace stepfis::ui
