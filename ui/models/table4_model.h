#pragma once
// The fuzzy model's half of the paper's Table 4 as an item model (the compare
// view shows one per model; the 4th-root columns do not depend on the model):
// one row per walk and a Total row; numbers formatted as `stepfis report`
// prints them (two decimals, one for percentages, "-" where unknown).
// Qt::UserRole gives the unformatted number (NaN where unknown).

#include <QAbstractTableModel>
#include <optional>

#include "tuning/table_report.h"

namespace stepfis::ui {

class Table4Model : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    Trial = 0,
    RefSteps,
    EstSteps,
    RefMean,
    FuzzyMean,
    FuzzyStd,
    RefDistance,
    FuzzyDistance,
    FuzzyError,
    Coverage,  // where the trial lies against the model's tuning walks (tuning::walkCoverage)
    ColumnCount
  };

  explicit Table4Model(QObject* parent = nullptr);

  void setReport(std::optional<tuning::Table4Report> report);
  [[nodiscard]] const std::optional<tuning::Table4Report>& report() const noexcept { return report_; }

  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  [[nodiscard]] double value(int row, int column) const;  // NaN where unknown
  [[nodiscard]] QVariant coverageData(int row, int role) const;

  std::optional<tuning::Table4Report> report_;
};

}  // namespace stepfis::ui
