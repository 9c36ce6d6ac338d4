#include "models/table4_model.h"

#include <QColor>
#include <QFont>
#include <cmath>
#include <limits>

namespace stepfis::ui {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double pct(double est, const std::optional<double>& ref) {
  return ref && *ref > 0 ? (est - *ref) / *ref * 100.0 : kNaN;
}
}  // namespace

Table4Model::Table4Model(QObject* parent) : QAbstractTableModel(parent) {}

void Table4Model::setReport(std::optional<tuning::Table4Report> report) {
  const bool sameShape = report_ && report && report_->rows.size() == report->rows.size();
  if (sameShape) {
    // Only the numbers moved (a model edit): keep views' selection and scroll.
    report_ = std::move(report);
    emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
    return;
  }
  beginResetModel();
  report_ = std::move(report);
  endResetModel();
}

int Table4Model::rowCount(const QModelIndex& parent) const {
  if (parent.isValid() || !report_) return 0;
  return static_cast<int>(report_->rows.size()) + 1;  // + Total
}

int Table4Model::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

double Table4Model::value(int row, int column) const {
  const tuning::Table4Report& rep = *report_;
  if (row == static_cast<int>(rep.rows.size())) {
    switch (column) {
      case RefSteps:
        return rep.referenceSteps;
      case EstSteps:
        return rep.detectedSteps;
      case RefDistance:
        return rep.referenceDistanceM;
      case FuzzyDistance:
        return rep.fuzzy.distanceM;
      case FuzzyError:
        return rep.fuzzy.distanceErrorPct;
      default:
        return kNaN;
    }
  }
  const tuning::ReportRow& r = rep.rows[static_cast<std::size_t>(row)];
  switch (column) {
    case RefSteps:
      return r.referenceSteps ? *r.referenceSteps : kNaN;
    case EstSteps:
      return r.detectedSteps;
    case RefMean:
      return r.referenceMeanCm;
    case FuzzyMean:
      return r.fuzzy.meanCm;
    case FuzzyStd:
      return r.fuzzy.stdCm;
    case RefDistance:
      return r.referenceDistanceM.value_or(kNaN);
    case FuzzyDistance:
      return r.fuzzy.distanceM;
    case FuzzyError:
      return pct(r.fuzzy.distanceM, r.referenceDistanceM);
    default:
      return kNaN;
  }
}

// "on 60 cm", "60-90 cm (38 %)", ... with the whole sentence as its tooltip;
// "-" when the model records no tuning walks.
QVariant Table4Model::coverageData(int row, int role) const {
  if (row >= static_cast<int>(report_->rows.size())) return {};
  const auto& coverage = report_->rows[static_cast<std::size_t>(row)].coverage;
  if (role == Qt::DisplayRole) return coverage ? QString::fromStdString(tuning::coverageLabel(*coverage)) : QStringLiteral("-");
  if (role == Qt::ToolTipRole)
    return coverage ? QString::fromStdString(tuning::coverageText(*coverage))
                    : tr("The model records no tuning walks (not tuned by this version of stepfis).");
  if (role == Qt::ForegroundRole && coverage && !coverage->heldByTuningWalks()) return QColor(170, 90, 0);
  return {};
}

QVariant Table4Model::data(const QModelIndex& index, int role) const {
  if (!report_ || !index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount) return {};
  const bool total = index.row() == static_cast<int>(report_->rows.size());
  if (role == Qt::FontRole && total) {
    QFont f;
    f.setBold(true);
    return f;
  }
  if (role == Qt::TextAlignmentRole)
    return index.column() == Trial || index.column() == Coverage ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                   : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  if (index.column() == Coverage) return coverageData(index.row(), role);
  if (index.column() == Trial) {
    if (role != Qt::DisplayRole) return {};
    return total ? tr("Total")
                 : QStringLiteral("%1. %2")
                       .arg(index.row() + 1)
                       .arg(QString::fromStdString(report_->rows[static_cast<std::size_t>(index.row())].trial));
  }
  const double v = value(index.row(), index.column());
  if (role == Qt::UserRole) return v;
  if (role != Qt::DisplayRole) return {};
  if (std::isnan(v)) return total ? QString() : QStringLiteral("-");
  switch (index.column()) {
    case RefSteps:
    case EstSteps:
      return QString::number(static_cast<int>(std::lround(v)));
    case FuzzyError:
      return QString::number(v, 'f', 1);
    default:
      return QString::number(v, 'f', 2);
  }
}

QVariant Table4Model::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case Trial:
      return tr("Test");
    case RefSteps:
      return tr("Ref.\nsteps");
    case EstSteps:
      return tr("Est.\nsteps");
    case RefMean:
      return tr("Ref. mean\n(cm)");
    case FuzzyMean:
      return tr("FL mean\n(cm)");
    case FuzzyStd:
      return tr("FL std\n(cm)");
    case RefDistance:
      return tr("Ref. dist\n(m)");
    case FuzzyDistance:
      return tr("FL dist\n(m)");
    case FuzzyError:
      return tr("FL dist\nerr (%)");
    case Coverage:
      return tr("Tuning\nwalks");
    default:
      return {};
  }
}

}  // namespace stepfis::ui
