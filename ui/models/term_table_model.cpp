#include "models/term_table_model.h"

#include <QColor>
#include <algorithm>
#include <cmath>

#include "document/model_document.h"
#include "models/term_colors.h"

namespace stepfis::ui {

TermTableModel::TermTableModel(ModelDocument* doc, int variableIndex, QObject* parent)
    : QAbstractTableModel(parent), doc_(doc), variable_(variableIndex) {
  rows_ = doc_->variable(variable_).termCount();
  connect(doc_, &ModelDocument::modelChanged, this, &TermTableModel::refresh);
}

void TermTableModel::refresh() {
  const int now = variable_ < doc_->variableCount() ? doc_->variable(variable_).termCount() : 0;
  if (now != rows_) {
    beginResetModel();
    rows_ = now;
    endResetModel();
  } else if (rows_ > 0) {
    emit dataChanged(index(0, 0), index(rows_ - 1, ColumnCount - 1));
  }
}

int TermTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : rows_; }
int TermTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

bool TermTableModel::isParamCell(const QModelIndex& index) const {
  if (index.column() < ParamA) return false;
  const fis::Term& t = doc_->variable(variable_).terms.at(static_cast<std::size_t>(index.row()));
  return index.column() - ParamA < t.parameterCount();
}

QVariant TermTableModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid)) return {};
  const fis::Variable& v = doc_->variable(variable_);
  const fis::Term& t = v.terms.at(static_cast<std::size_t>(index.row()));
  const int col = index.column();
  switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
      if (col == Name) return QString::fromStdString(t.name);
      if (col == Shape) return QString::fromUtf8(fis::toString(t.shape).data(), static_cast<int>(fis::toString(t.shape).size()));
      if (isParamCell(index)) {
        const double p = t.params[static_cast<std::size_t>(col - ParamA)];
        return role == Qt::EditRole ? QVariant(p) : QVariant(QString::number(p, 'g', 6));
      }
      return {};
    case Qt::DecorationRole:
      if (col == Name) return termColor(index.row(), v.termCount());
      return {};
    case Qt::TextAlignmentRole:
      if (col >= ParamA) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
      return {};
    case Qt::ToolTipRole:
      if (col == Name) return tr("Double-click or F2 to rename");
      if (isParamCell(index)) return tr("Exact value; parameters must stay ordered (a <= b <= c <= d)");
      return {};
    default:
      return {};
  }
}

QVariant TermTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case Name: return tr("Term");
    case Shape: return tr("Shape");
    case ParamA: return QStringLiteral("a");
    case ParamB: return QStringLiteral("b");
    case ParamC: return QStringLiteral("c");
    case ParamD: return QStringLiteral("d");
    default: return {};
  }
}

Qt::ItemFlags TermTableModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (index.column() == Name || isParamCell(index)) f |= Qt::ItemIsEditable;
  return f;
}

bool TermTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !checkIndex(index, CheckIndexOption::IndexIsValid)) return false;
  const fis::Term& t = doc_->variable(variable_).terms.at(static_cast<std::size_t>(index.row()));
  if (index.column() == Name) {
    const QString name = value.toString().trimmed();
    if (name.isEmpty()) return false;
    doc_->renameTerm(variable_, index.row(), name);
    return true;
  }
  if (!isParamCell(index)) return false;
  bool ok = false;
  const double x = value.toDouble(&ok);
  if (!ok || !std::isfinite(x)) return false;
  auto params = t.params;
  params[static_cast<std::size_t>(index.column() - ParamA)] = x;
  // A typed number is taken as typed; validate() reports a broken order in the
  // validation panel rather than the table silently changing the value.
  doc_->setTermParams(variable_, index.row(), params);
  return true;
}

}  // namespace stepfis::ui
