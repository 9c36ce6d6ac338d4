#include "models/rule_table_model.h"

#include <QColor>
#include <algorithm>
#include <vector>

#include "document/model_document.h"
#include "models/term_colors.h"

namespace stepfis::ui {

namespace {
// Where no rule fires: a 61-point grid per axis plus every term's peak. The
// peaks matter: in a Ruspini partition an empty cell leaves only its peak
// uncovered, which a plain grid can miss by a rounding error.
constexpr int kCoverageGrid = 61;
// Firing below this counts as none: at a peak, the neighbours' memberships are
// zero up to rounding (1e-16), which is no estimate either.
constexpr double kNoFiring = 1e-9;

std::vector<double> samplePoints(const fis::Variable& v) {
  std::vector<double> xs;
  for (int i = 0; i < kCoverageGrid; ++i) xs.push_back(v.min + (v.max - v.min) * i / (kCoverageGrid - 1));
  for (const fis::Term& t : v.terms)
    if (t.peak() >= v.min && t.peak() <= v.max) xs.push_back(t.peak());
  return xs;
}

int strongestTerm(const fis::Variable& v, double x) {
  int best = 0;
  double bestMu = -1.0;
  for (int k = 0; k < v.termCount(); ++k) {
    const double mu = v.terms[static_cast<std::size_t>(k)].membership(x);
    if (mu > bestMu) {
      bestMu = mu;
      best = k;
    }
  }
  return best;
}
}  // namespace

RuleTableModel::RuleTableModel(ModelDocument* doc, QObject* parent) : QAbstractTableModel(parent), doc_(doc) {
  if (const auto& t = doc_->ruleTable()) {
    rows_ = t->rows();
    cols_ = t->cols();
  }
  recomputeFlags();
  connect(doc_, &ModelDocument::modelChanged, this, &RuleTableModel::refresh);
}

void RuleTableModel::recomputeFlags() {
  const auto n = static_cast<std::size_t>(rows_ * cols_);
  violation_.assign(n, 0);
  noRule_.assign(n, 0);
  weight_.clear();
  const auto& table = doc_->ruleTable();
  if (!table || n == 0) return;
  const fis::Engine& e = doc_->engine();
  weight_ = fis::cellWeights(e);
  // monotonicityViolations compares output peaks, so it needs valid output term indices,
  // which consequentTableOf guarantees.
  for (const fis::TableCell& c : fis::monotonicityViolations(e, *table))
    violation_[static_cast<std::size_t>(c.row * cols_ + c.col)] = 1;
  // The table's rules are plain AND rules (consequentTableOf guarantees it): firing = weight * min of the
  // two memberships.
  const std::vector<double> fs = samplePoints(e.inputs[0]);
  const std::vector<double> ss = samplePoints(e.inputs[1]);
  std::vector<double> muS(static_cast<std::size_t>(cols_));
  for (double s : ss) {
    for (int c = 0; c < cols_; ++c) muS[static_cast<std::size_t>(c)] = e.inputs[1].terms[static_cast<std::size_t>(c)].membership(s);
    for (double f : fs) {
      double best = 0.0;
      for (int r = 0; r < rows_ && best < kNoFiring; ++r) {
        const double muF = e.inputs[0].terms[static_cast<std::size_t>(r)].membership(f);
        if (muF < kNoFiring) continue;
        for (int c = 0; c < cols_; ++c)
          if (table->at(r, c) != fis::kNoRule)
            best = std::max(best, weight_[static_cast<std::size_t>(r * cols_ + c)] * std::min(muF, muS[static_cast<std::size_t>(c)]));
      }
      if (best < kNoFiring) noRule_[static_cast<std::size_t>(strongestTerm(e.inputs[0], f) * cols_ + strongestTerm(e.inputs[1], s))] = 1;
    }
  }
}

void RuleTableModel::refresh() {
  const auto& t = doc_->ruleTable();
  const int r = t ? t->rows() : 0;
  const int c = t ? t->cols() : 0;
  if (r != rows_ || c != cols_) {
    beginResetModel();
    rows_ = r;
    cols_ = c;
    recomputeFlags();
    endResetModel();
    return;
  }
  recomputeFlags();
  if (rows_ > 0 && cols_ > 0) {
    emit dataChanged(index(0, 0), index(rows_ - 1, cols_ - 1));
    emit headerDataChanged(Qt::Horizontal, 0, cols_ - 1);
    emit headerDataChanged(Qt::Vertical, 0, rows_ - 1);
  }
}

int RuleTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : rows_; }
int RuleTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : cols_; }

QVariant RuleTableModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid)) return {};
  const auto& table = doc_->ruleTable();
  if (!table) return {};
  const fis::Engine& e = doc_->engine();
  const int out = table->at(index.row(), index.column());
  const auto k = static_cast<std::size_t>(index.row() * cols_ + index.column());
  const double weight = k < weight_.size() ? weight_[k] : 1.0;
  switch (role) {
    case Qt::DisplayRole: {
      if (out == fis::kNoRule) return QStringLiteral("-");
      const QString term = QString::fromStdString(e.output.terms[static_cast<std::size_t>(out)].name);
      if (weight == 1.0) return term;
      QString w = QString::number(weight, 'f', 2);
      if (w == QLatin1String("1.00")) w = QString::number(weight, 'f', 3);  // below 1, but not by 0.005
      return tr("%1 ×%2").arg(term, w);
    }
    case WeightRole:
      return weight;
    case Qt::EditRole:
    case OutputTermRole:
      return out;
    case Qt::BackgroundRole:
      return termColor(out, e.output.termCount());
    case Qt::ForegroundRole:
      return textColorOn(termColor(out, e.output.termCount()));
    case Qt::TextAlignmentRole:
      return QVariant(Qt::AlignCenter);
    case MonotonicityViolationRole:
      return violation_[k] != 0;
    case NoRuleFiresRole:
      return noRule_[k] != 0;
    case Qt::ToolTipRole: {
      QString tip = tr("IF %1 is %2 AND %3 is %4 THEN %5")
                        .arg(QString::fromStdString(e.inputs[0].name),
                             QString::fromStdString(e.inputs[0].terms[static_cast<std::size_t>(index.row())].name),
                             QString::fromStdString(e.inputs[1].name),
                             QString::fromStdString(e.inputs[1].terms[static_cast<std::size_t>(index.column())].name),
                             out == fis::kNoRule ? tr("(no rule)")
                                                 : QString::fromStdString(e.output.name) + tr(" is ") +
                                                       QString::fromStdString(e.output.terms[static_cast<std::size_t>(out)].name));
      if (out != fis::kNoRule && weight != 1.0)
        tip += tr("\nWeight %1: the rule's firing strength is scaled by it (a tuning with free rule weights); a new "
                  "consequent keeps it.")
                   .arg(weight, 0, 'f', 3);
      if (violation_[k] != 0) tip += tr("\nBreaks monotonicity: a neighbour to the right is shorter or the one below is longer.");
      if (noRule_[k] != 0) tip += tr("\nNo rule fires in part of this cell's region (the output falls back to mid-range).");
      tip += tr("\nKeys: 1..%1 or the term name; 0 or Delete = no rule").arg(e.output.termCount());
      return tip;
    }
    default:
      return {};
  }
}

QVariant RuleTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  const fis::Engine& e = doc_->engine();
  if (e.inputCount() != 2) return {};
  const fis::Variable& v = orientation == Qt::Vertical ? e.inputs[0] : e.inputs[1];
  if (section < 0 || section >= v.termCount()) return {};
  const QString name = QString::fromStdString(v.terms[static_cast<std::size_t>(section)].name);
  if (role == Qt::ToolTipRole) return QString::fromStdString(v.name) + tr(" is ") + name;
  return name;
}

Qt::ItemFlags RuleTableModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable;
}

int RuleTableModel::outputTermByName(const QString& text) const {
  const QString t = text.trimmed();
  if (t.isEmpty() || t == QLatin1String("-")) return fis::kNoRule;
  const fis::Variable& out = doc_->engine().output;
  for (int k = 0; k < out.termCount(); ++k) {
    if (QString::fromStdString(out.terms[static_cast<std::size_t>(k)].name).compare(t, Qt::CaseInsensitive) == 0) return k;
  }
  return -2;
}

QStringList RuleTableModel::outputTermNames() const {
  QStringList names;
  for (const fis::Term& t : doc_->engine().output.terms) names << QString::fromStdString(t.name);
  return names;
}

bool RuleTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !checkIndex(index, CheckIndexOption::IndexIsValid) || !doc_->ruleTable()) return false;
  int term = -2;
  if (value.typeId() == QMetaType::Int || value.typeId() == QMetaType::LongLong) {
    term = value.toInt();
  } else {
    term = outputTermByName(value.toString());
  }
  if (term != fis::kNoRule && (term < 0 || term >= doc_->engine().output.termCount())) return false;
  doc_->setRuleCell(index.row(), index.column(), term);
  return true;
}

}  // namespace stepfis::ui
