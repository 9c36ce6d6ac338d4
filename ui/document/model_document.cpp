#include "document/model_document.h"

#include <QFileInfo>
#include <QUndoCommand>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace stepfis::ui {

// Whole-model before/after snapshots: an Engine is a few small vectors, and
// snapshots make undo exact by construction (no inverse operations to get wrong).
class EngineEditCommand : public QUndoCommand {
 public:
  EngineEditCommand(ModelDocument* doc, fis::Engine before, fis::Engine after, const QString& text, int mergeKey)
      : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), mergeKey_(mergeKey) {}

  void redo() override { doc_->apply(after_); }
  void undo() override { doc_->apply(before_); }
  [[nodiscard]] int id() const override { return mergeKey_ != 0 ? 1 : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const EngineEditCommand*>(other);
    if (o == nullptr || o->mergeKey_ != mergeKey_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  ModelDocument* doc_;
  fis::Engine before_;
  fis::Engine after_;
  int mergeKey_;
};

ModelDocument::ModelDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { setDirty(dirty_); });
  apply(engine_);
}

ModelDocument::~ModelDocument() = default;

const fis::Variable& ModelDocument::variable(int index) const {
  if (index >= 0 && index < engine_.inputCount()) return engine_.inputs[static_cast<std::size_t>(index)];
  if (index == engine_.inputCount()) return engine_.output;
  throw std::out_of_range("ModelDocument::variable: no variable " + std::to_string(index));
}

std::optional<fis::Evaluation> ModelDocument::evaluateAt(double frequency, double strength) const {
  if (!evaluator_ || engine_.inputCount() != 2) return std::nullopt;
  const double in[2] = {frequency, strength};
  return evaluator_->evaluateDetailed(in);
}

double ModelDocument::stepLength(double frequency, double strength) const {
  if (!evaluator_ || engine_.inputCount() != 2) return std::numeric_limits<double>::quiet_NaN();
  return evaluator_->stepLength(frequency, strength);
}

QString ModelDocument::displayName() const {
  if (path_.isEmpty()) {
    return engine_.metadata.name.empty() ? tr("Untitled") : QString::fromStdString(engine_.metadata.name);
  }
  return QFileInfo(path_).fileName();
}

void ModelDocument::reset(fis::Engine engine, const QString& path, bool modified) {
  undo_.clear();
  const bool pathChanged = path != path_;
  path_ = path;
  apply(engine);
  setDirty(modified);
  if (pathChanged) emit filePathChanged(path_);
}

void ModelDocument::markSaved(const QString& path) {
  const bool pathChanged = path != path_;
  path_ = path;
  undo_.setClean();
  setDirty(false);
  if (pathChanged) emit filePathChanged(path_);
}

void ModelDocument::setDirty(bool dirty) {
  dirty_ = dirty;
  const bool now = isModified();
  if (now != lastModified_) {
    lastModified_ = now;
    emit modifiedChanged(now);
  }
}

void ModelDocument::apply(const fis::Engine& engine) {
  engine_ = engine;
  validation_ = fis::validate(engine_);
  table_ = fis::consequentTableOf(engine_);  // weighted tables too (stepfis tune --free-weights)
  evaluator_.reset();
  if (validation_.ok()) evaluator_ = std::make_unique<fis::Evaluator>(engine_);
  ++revision_;
  emit modelChanged();
}

void ModelDocument::push(fis::Engine after, const QString& text, int mergeKey) {
  if (after == engine_) return;  // nothing changed: no empty undo step
  undo_.push(new EngineEditCommand(this, engine_, std::move(after), text, mergeKey));  // the stack owns commands
}

namespace {
fis::Variable& mutableVariable(fis::Engine& e, int index) {
  if (index >= 0 && index < e.inputCount()) return e.inputs[static_cast<std::size_t>(index)];
  if (index == e.inputCount()) return e.output;
  throw std::out_of_range("no variable " + std::to_string(index));
}
}  // namespace

void ModelDocument::setTermParams(int variableIndex, int term, const std::array<double, 4>& params, int dragId) {
  fis::Engine e = engine_;
  fis::Variable& v = mutableVariable(e, variableIndex);
  fis::Term& t = v.terms.at(static_cast<std::size_t>(term));
  t.params = params;
  push(std::move(e), tr("Move %1 '%2'").arg(QString::fromStdString(v.name), QString::fromStdString(t.name)), dragId);
}

void ModelDocument::renameTerm(int variableIndex, int term, const QString& name) {
  fis::Engine e = engine_;
  fis::Variable& v = mutableVariable(e, variableIndex);
  fis::Term& t = v.terms.at(static_cast<std::size_t>(term));
  const QString old = QString::fromStdString(t.name);
  t.name = name.trimmed().toStdString();
  push(std::move(e), tr("Rename '%1' to '%2'").arg(old, name.trimmed()), 0);
}

void ModelDocument::setRuleCell(int row, int col, int outputTerm) {
  if (!table_) return;
  if (outputTerm != fis::kNoRule && (outputTerm < 0 || outputTerm >= engine_.output.termCount())) return;
  fis::Engine e = engine_;
  if (fis::ruleTableOf(engine_)) {  // weight 1 everywhere: the table form, rules row-major
    fis::RuleTable table = *table_;
    table.set(row, col, outputTerm);
    fis::setRuleTable(e, table);
  } else {  // weighted cells: edit the one rule in place, the weights stay
    fis::setTableCell(e, row, col, outputTerm);
  }
  const QString rowName = QString::fromStdString(engine_.inputs[0].terms.at(static_cast<std::size_t>(row)).name);
  const QString colName = QString::fromStdString(engine_.inputs[1].terms.at(static_cast<std::size_t>(col)).name);
  const QString out = outputTerm == fis::kNoRule
                          ? tr("no rule")
                          : QString::fromStdString(engine_.output.terms[static_cast<std::size_t>(outputTerm)].name);
  push(std::move(e), tr("Rule %1 x %2 -> %3").arg(rowName, colName, out), 0);
}

void ModelDocument::replaceEngine(fis::Engine engine, const QString& what) { push(std::move(engine), what, 0); }

}  // namespace stepfis::ui
