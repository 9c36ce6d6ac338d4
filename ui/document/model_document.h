#pragma once
// The document: owns the fuzzy model (a fis::Engine value), its file path and
// the undo stack. Every edit goes through a method here and becomes one undo
// command; every change (edit, undo, redo, load) ends in modelChanged().
// Panels read engine() and call the edit methods; none keeps its own copy.

#include <QObject>
#include <QString>
#include <QUndoStack>
#include <array>
#include <memory>
#include <optional>

#include "fis/engine.h"
#include "fis/evaluator.h"
#include "fis/rule_table.h"
#include "fis/validation.h"

namespace stepfis::ui {

class ModelDocument : public QObject {
  Q_OBJECT

 public:
  explicit ModelDocument(QObject* parent = nullptr);
  ~ModelDocument() override;

  [[nodiscard]] const fis::Engine& engine() const noexcept { return engine_; }
  [[nodiscard]] const fis::ValidationReport& validation() const noexcept { return validation_; }
  // The rule table (consequents) of a two-input table-shaped model, its cells
  // weighted or not, else nullopt. setRuleCell keeps a cell's weight.
  [[nodiscard]] const std::optional<fis::RuleTable>& ruleTable() const noexcept { return table_; }
  [[nodiscard]] QUndoStack* undoStack() noexcept { return &undo_; }
  // Bumps on every change; views use it to skip redundant work.
  [[nodiscard]] quint64 revision() const noexcept { return revision_; }

  // Variables by one index: 0 .. inputCount-1 are the inputs, inputCount the output.
  [[nodiscard]] int variableCount() const noexcept { return engine_.inputCount() + 1; }
  [[nodiscard]] const fis::Variable& variable(int index) const;

  // Evaluation of the current model; nullopt / NaN while it is invalid.
  [[nodiscard]] bool canEvaluate() const noexcept { return evaluator_ != nullptr; }
  [[nodiscard]] std::optional<fis::Evaluation> evaluateAt(double frequency, double strength) const;
  [[nodiscard]] double stepLength(double frequency, double strength) const;

  // File state. An empty path is an untitled model.
  [[nodiscard]] const QString& filePath() const noexcept { return path_; }
  [[nodiscard]] QString displayName() const;
  [[nodiscard]] bool isModified() const noexcept { return dirty_ || !undo_.isClean(); }
  // Replaces the model (open, new, import, recovery): clears the undo history.
  // `modified`: the result is not what is on disk at `path` (import, recovery).
  void reset(fis::Engine engine, const QString& path, bool modified);
  // After a successful save to `path`.
  void markSaved(const QString& path);

  // Edits, each one undo step. A drag passes the same non-zero dragId for all
  // its moves, which then merge into one step.
  void setTermParams(int variableIndex, int term, const std::array<double, 4>& params, int dragId = 0);
  void renameTerm(int variableIndex, int term, const QString& name);
  void setRuleCell(int row, int col, int outputTerm);  // fis::kNoRule clears the cell
  void replaceEngine(fis::Engine engine, const QString& what);  // any other edit

  // A fresh id for one mouse drag.
  [[nodiscard]] int newDragId() noexcept { return ++lastDragId_; }

 signals:
  void modelChanged();
  void modifiedChanged(bool modified);
  void filePathChanged(const QString& path);

 private:
  friend class EngineEditCommand;
  void apply(const fis::Engine& engine);  // set + recompute derived state + signal
  void push(fis::Engine after, const QString& text, int mergeKey);
  void setDirty(bool dirty);

  fis::Engine engine_;
  fis::ValidationReport validation_;
  std::optional<fis::RuleTable> table_;
  std::unique_ptr<fis::Evaluator> evaluator_;  // null while the model is invalid
  QUndoStack undo_;
  QString path_;
  bool dirty_ = false;
  bool lastModified_ = false;
  quint64 revision_ = 0;
  int lastDragId_ = 0;
};

}  // namespace stepfis::ui
