#include "views/rule_table_view.h"

#include <QComboBox>
#include <QContextMenuEvent>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QStyledItemDelegate>
#include <QVBoxLayout>

#include "document/model_document.h"
#include "models/rule_table_model.h"
#include "models/term_colors.h"

namespace stepfis::ui {

namespace {

// Paints the flags on top of the coloured cell and edits with a combo box.
class RuleCellDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override {
    painter->save();
    painter->fillRect(option.rect, index.data(Qt::BackgroundRole).value<QColor>());
    const bool noRule = index.data(RuleTableModel::NoRuleFiresRole).toBool();
    if (noRule) painter->fillRect(option.rect, QBrush(QColor(120, 120, 120, 110), Qt::BDiagPattern));
    QFont f = option.font;
    f.setBold(true);
    painter->setFont(f);
    painter->setPen(index.data(Qt::ForegroundRole).value<QColor>());
    painter->drawText(option.rect, Qt::AlignCenter, index.data(Qt::DisplayRole).toString());
    if (index.data(RuleTableModel::MonotonicityViolationRole).toBool()) {
      painter->setPen(QPen(QColor(220, 0, 0), 3.0));
      painter->drawRect(option.rect.adjusted(2, 2, -2, -2));
      painter->drawText(option.rect.adjusted(4, 2, -4, -2), Qt::AlignTop | Qt::AlignRight, QStringLiteral("!"));
    }
    if (option.state & QStyle::State_HasFocus) {
      painter->setPen(QPen(option.palette.color(QPalette::Highlight), 2.0, Qt::DashLine));
      painter->drawRect(option.rect.adjusted(1, 1, -2, -2));
    } else if (option.state & QStyle::State_Selected) {
      painter->setPen(QPen(option.palette.color(QPalette::Highlight), 2.0));
      painter->drawRect(option.rect.adjusted(1, 1, -2, -2));
    }
    painter->restore();
  }

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& /*option*/, const QModelIndex& index) const override {
    auto* box = new QComboBox(parent);
    const auto* model = qobject_cast<const RuleTableModel*>(index.model());
    box->addItem(tr("(no rule)"), fis::kNoRule);
    if (model != nullptr) {
      const QStringList names = model->outputTermNames();
      for (int k = 0; k < names.size(); ++k) box->addItem(QStringLiteral("%1  %2").arg(k + 1).arg(names[k]), k);
    }
    return box;
  }
  void setEditorData(QWidget* editor, const QModelIndex& index) const override {
    auto* box = static_cast<QComboBox*>(editor);
    box->setCurrentIndex(box->findData(index.data(RuleTableModel::OutputTermRole).toInt()));
    box->showPopup();
  }
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override {
    auto* box = static_cast<QComboBox*>(editor);
    model->setData(index, box->currentData().toInt(), Qt::EditRole);
  }
};

}  // namespace

RuleGridView::RuleGridView(QWidget* parent) : QTableView(parent) {
  setItemDelegate(new RuleCellDelegate(this));
  setSelectionMode(QAbstractItemView::SingleSelection);
  setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  verticalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  horizontalHeader()->setMinimumSectionSize(44);
  verticalHeader()->setMinimumSectionSize(30);
  sinceLastKey_.start();
}

RuleTableModel* RuleGridView::ruleModel() const { return qobject_cast<RuleTableModel*>(model()); }

void RuleGridView::keyPressEvent(QKeyEvent* event) {
  RuleTableModel* m = ruleModel();
  const QModelIndex cur = currentIndex();
  if (m == nullptr || !cur.isValid() || state() == EditingState) return QTableView::keyPressEvent(event);
  const int key = event->key();
  if (key == Qt::Key_Delete || key == Qt::Key_Backspace || key == Qt::Key_0) {
    m->setData(cur, fis::kNoRule, Qt::EditRole);
    typed_.clear();
    return event->accept();
  }
  if (key >= Qt::Key_1 && key <= Qt::Key_9 && !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier))) {
    const int term = key - Qt::Key_1;
    if (term < m->outputTermNames().size()) m->setData(cur, term, Qt::EditRole);
    typed_.clear();
    return event->accept();
  }
  const QString text = event->text();
  if (text.size() == 1 && text[0].isLetter() && !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier))) {
    // Typed names accumulate while keys come within a second: "M" picks M,
    // a following "S" makes it MS, "V","L" gives VL.
    if (sinceLastKey_.restart() > 1000) typed_.clear();
    QString candidate = typed_ + text;
    if (m->outputTermByName(candidate) < 0) {
      // No exact match: start over with this key alone, unless some name starts with it.
      bool prefix = false;
      for (const QString& n : m->outputTermNames()) prefix = prefix || n.startsWith(candidate, Qt::CaseInsensitive);
      if (!prefix) candidate = text;
    }
    typed_ = candidate;
    const int term = m->outputTermByName(typed_);
    if (term >= 0) m->setData(cur, term, Qt::EditRole);
    return event->accept();
  }
  typed_.clear();
  QTableView::keyPressEvent(event);
}

void RuleGridView::contextMenuEvent(QContextMenuEvent* event) {
  RuleTableModel* m = ruleModel();
  const QModelIndex idx = indexAt(event->pos());
  if (m == nullptr || !idx.isValid()) return;
  QMenu menu(this);
  menu.addAction(tr("(no rule)\t0"), this, [m, idx] { m->setData(idx, fis::kNoRule, Qt::EditRole); });
  const QStringList names = m->outputTermNames();
  for (int k = 0; k < names.size(); ++k)
    menu.addAction(QStringLiteral("%1\t%2").arg(names[k]).arg(k + 1), this, [m, idx, k] { m->setData(idx, k, Qt::EditRole); });
  menu.exec(event->globalPos());
}

RuleTableView::RuleTableView(ModelDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  model_ = new RuleTableModel(doc, this);
  grid_ = new RuleGridView(this);
  grid_->setObjectName(QStringLiteral("ruleGrid"));
  grid_->setModel(model_);
  grid_->setToolTip(tr("Rows: frequency terms; columns: strength terms; cell: the step-length term.\n"
                       "Keys: 1..7 or type the term name; 0/Delete = no rule; Enter/F2 or double-click for a list."));
  // The grid's headers are term names only: say which input is which.
  axes_ = new QLabel(this);
  axes_->setTextFormat(Qt::RichText);
  axes_->setWordWrap(true);
  legend_ = new QLabel(this);
  legend_->setTextFormat(Qt::RichText);
  legend_->setWordWrap(true);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(axes_);
  layout->addWidget(grid_, 1);
  layout->addWidget(legend_);
  layout->addWidget(summary_);
  connect(doc_, &ModelDocument::modelChanged, this, &RuleTableView::refreshSummary);
  refreshSummary();
}

void RuleTableView::refreshSummary() {
  const fis::Engine& e = doc_->engine();
  QString legend = tr("<b>%1</b> terms: ").arg(QString::fromStdString(e.output.name).toHtmlEscaped());
  for (int k = 0; k < e.output.termCount(); ++k) {
    const QColor c = termColor(k, e.output.termCount());
    legend += QStringLiteral("<span style='background:%1;color:%2'>&nbsp;%3 %4&nbsp;</span> ")
                  .arg(c.name(), textColorOn(c).name())
                  .arg(k + 1)
                  .arg(QString::fromStdString(e.output.terms[static_cast<std::size_t>(k)].name).toHtmlEscaped());
  }
  legend_->setText(legend);
  const auto name = [](const fis::Variable& v) { return QString::fromStdString(v.name).toHtmlEscaped(); };
  axes_->setText(e.inputCount() == 2 ? tr("Rows: <b>%1</b> terms &nbsp;&middot;&nbsp; columns: <b>%2</b> terms "
                                          "&nbsp;&middot;&nbsp; each cell: the <b>%3</b> term of that rule")
                                           .arg(name(e.inputs[0]), name(e.inputs[1]), name(e.output))
                                     : QString());
  if (!doc_->ruleTable()) {
    summary_->setText(tr("The rules of this model cannot be shown as a table (they need two inputs, AND, no "
                         "negation, at most one rule per cell). Its %1 rules are kept as they are.")
                          .arg(e.rules.size()));
    return;
  }
  int bad = 0, holes = 0, weighted = 0;
  for (int r = 0; r < model_->rowCount(); ++r) {
    for (int c = 0; c < model_->columnCount(); ++c) {
      const QModelIndex i = model_->index(r, c);
      bad += i.data(RuleTableModel::MonotonicityViolationRole).toBool() ? 1 : 0;
      holes += i.data(RuleTableModel::NoRuleFiresRole).toBool() ? 1 : 0;
      weighted += i.data(RuleTableModel::OutputTermRole).toInt() != fis::kNoRule &&
                          i.data(RuleTableModel::WeightRole).toDouble() != 1.0
                      ? 1
                      : 0;
    }
  }
  QString summary = tr("%1 rules. %2 cell(s) break monotonicity (red frame: step length should rise with strength "
                       "and fall with frequency). %3 cell(s) contain inputs where no rule fires (hatched).")
                        .arg(doc_->ruleTable()->ruleCount())
                        .arg(bad)
                        .arg(holes);
  if (weighted > 0)
    summary += tr(" %1 rule(s) have a weight below 1 (×w after the term: the firing strength is scaled by it; the "
                  "check compares the terms only).")
                   .arg(weighted);
  summary_->setText(summary);
}

}  // namespace stepfis::ui
