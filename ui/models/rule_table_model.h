#pragma once
// The two-input rule table as an item model: rows are the terms of input 0
// (frequency), columns those of input 1 (strength), each cell an output term
// or none. Cells are coloured by output term; cells that break monotonicity
// and cells whose region fires no rule carry flags the view draws.

#include <QAbstractTableModel>
#include <vector>

namespace stepfis::ui {

class ModelDocument;

class RuleTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Role {
    OutputTermRole = Qt::UserRole + 1,  // int: output term index, -1 = no rule
    MonotonicityViolationRole,          // bool
    NoRuleFiresRole,                    // bool: part of this cell's region fires no rule
    WeightRole,                         // double: the cell's rule weight (1 without a rule)
  };

  explicit RuleTableModel(ModelDocument* doc, QObject* parent = nullptr);

  // False when the rule list cannot be shown as a table (then the model is empty).
  [[nodiscard]] bool isTable() const noexcept { return rows_ > 0; }

  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
  // EditRole: an int (output term index, -1 = no rule) or a term name ("" = no rule).
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  // Output term named `text` (case-insensitive), -1 for none; nullopt-like -2 if unknown.
  [[nodiscard]] int outputTermByName(const QString& text) const;
  [[nodiscard]] QStringList outputTermNames() const;

 private:
  void refresh();
  void recomputeFlags();

  ModelDocument* doc_;
  int rows_ = 0;
  int cols_ = 0;
  std::vector<char> violation_;
  std::vector<char> noRule_;
  std::vector<double> weight_;  // per cell, row-major (fis::cellWeights)
};

}  // namespace stepfis::ui
