#include "views/variable_editor.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QTableView>
#include <QVBoxLayout>
#include <cmath>

#include "document/model_document.h"
#include "models/term_table_model.h"
#include "views/nice_step.h"
#include "views/membership_chart.h"

namespace stepfis::ui {


VariableEditor::VariableEditor(ModelDocument* doc, int variableIndex, QWidget* parent)
    : QWidget(parent), doc_(doc), variable_(variableIndex) {
  chart_ = new MembershipChart(this);
  chart_->setObjectName(QStringLiteral("membershipChart%1").arg(variableIndex));
  model_ = new TermTableModel(doc, variableIndex, this);
  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("termTable%1").arg(variableIndex));
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                          QAbstractItemView::AnyKeyPressed);
  table_->setToolTip(tr("Exact term parameters. Double-click, F2 or start typing to edit; the name column renames."));
  snap_ = new QCheckBox(tr("Snap"), this);
  snap_->setToolTip(tr("Snap dragged vertices to round values"));

  auto* side = new QVBoxLayout;
  side->addWidget(table_, 1);
  side->addWidget(snap_);
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(2, 2, 2, 2);
  row->addWidget(chart_, 3);
  row->addLayout(side, 2);

  connect(chart_, &MembershipChart::termParamsDragged, this,
          [this](int term, const std::array<double, 4>& params, int dragId) {
            doc_->setTermParams(variable_, term, params, dragId);
          });
  connect(chart_, &MembershipChart::termSelected, this, [this](int term) {
    table_->selectionModel()->setCurrentIndex(model_->index(term, 0),
                                              QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  });
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (current.isValid()) chart_->setSelectedTerm(current.row());
          });
  connect(snap_, &QCheckBox::toggled, this, [this](bool on) {
    const auto& v = doc_->variable(variable_);
    chart_->setSnapStep(on ? niceStepAtLeast((v.max - v.min) / 100.0) : 0.0);  // about 1/100 of the range
  });
  connect(doc_, &ModelDocument::modelChanged, this, &VariableEditor::syncFromDocument);
  syncFromDocument();
}

void VariableEditor::syncFromDocument() {
  if (variable_ < doc_->variableCount()) chart_->setVariable(doc_->variable(variable_));
}

}  // namespace stepfis::ui
