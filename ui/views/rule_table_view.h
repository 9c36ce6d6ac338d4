#pragma once
// The rule table: a QTableView over RuleTableModel with a legend. Mouse: a
// combo box per cell (double-click) or the context menu. Keyboard: arrows
// move, a digit 1..n picks the n-th output term, 0 / Delete / Backspace
// clear the cell ("no rule"), letters type a term name (M, then S -> MS).
// Cells that break monotonicity get a red frame, cells whose region fires no
// rule a hatched grey one.

#include <QElapsedTimer>
#include <QTableView>
#include <QWidget>

class QLabel;

namespace stepfis::ui {

class ModelDocument;
class RuleTableModel;

class RuleGridView : public QTableView {
  Q_OBJECT

 public:
  explicit RuleGridView(QWidget* parent = nullptr);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  [[nodiscard]] RuleTableModel* ruleModel() const;
  QString typed_;
  QElapsedTimer sinceLastKey_;
};

class RuleTableView : public QWidget {
  Q_OBJECT

 public:
  explicit RuleTableView(ModelDocument* doc, QWidget* parent = nullptr);

  [[nodiscard]] RuleGridView* grid() const noexcept { return grid_; }
  [[nodiscard]] RuleTableModel* ruleModel() const noexcept { return model_; }

 private:
  void refreshSummary();

  ModelDocument* doc_;
  RuleTableModel* model_;
  RuleGridView* grid_;
  QLabel* axes_ = nullptr;
  QLabel* legend_;
  QLabel* summary_;
};

}  // namespace stepfis::ui
