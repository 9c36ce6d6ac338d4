#include "views/export_panel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "document/model_document.h"
#include "export/fnv1a.h"
#include "io/model_file.h"

namespace stepfis::ui {

ExportPanel::ExportPanel(ModelDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  variant_ = new QComboBox(this);
  variant_->addItem(tr("exact — float tables, closed-form centroid"), QStringLiteral("exact"));
  variant_->addItem(tr("lut — float surface table, bilinear"), QStringLiteral("lut"));
  variant_->addItem(tr("q15 — 16-bit table, integer arithmetic (no FPU)"), QStringLiteral("q15"));
  rows_ = new QSpinBox(this);
  cols_ = new QSpinBox(this);
  for (QSpinBox* s : {rows_, cols_}) {
    s->setRange(2, 257);
    s->setValue(33);
  }
  prefix_ = new QLineEdit(QStringLiteral("StepFis"), this);
  save_ = new QPushButton(tr("Save header..."), this);
  connect(save_, &QPushButton::clicked, this, &ExportPanel::saveRequested);
  accuracy_ = new QLabel(this);
  accuracy_->setWordWrap(true);
  preview_ = new QPlainTextEdit(this);
  preview_->setReadOnly(true);
  preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
  preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));

  auto* form = new QFormLayout;
  form->addRow(tr("Variant"), variant_);
  form->addRow(tr("Grid rows (frequency)"), rows_);
  form->addRow(tr("Grid columns (strength)"), cols_);
  form->addRow(tr("Prefix"), prefix_);
  auto* left = new QVBoxLayout;
  left->addLayout(form);
  left->addWidget(save_);
  left->addWidget(accuracy_);
  left->addStretch();
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 0);
  layout->addWidget(preview_, 1);

  debounce_ = new QTimer(this);
  debounce_->setSingleShot(true);
  debounce_->setInterval(250);
  connect(debounce_, &QTimer::timeout, this, &ExportPanel::refresh);
  const auto later = [this] { debounce_->start(); };
  connect(variant_, &QComboBox::currentIndexChanged, this, later);
  connect(rows_, &QSpinBox::valueChanged, this, later);
  connect(cols_, &QSpinBox::valueChanged, this, later);
  connect(prefix_, &QLineEdit::textChanged, this, later);
  connect(doc_, &ModelDocument::modelChanged, this, later);
  refresh();
}

cexport::CExportOptions ExportPanel::options() const {
  cexport::CExportOptions o;
  o.variant = cexport::parseVariant(variant_->currentData().toString().toStdString()).value_or(cexport::CVariant::Exact);
  o.lutRows = rows_->value();
  o.lutCols = cols_->value();
  o.prefix = prefix_->text().toStdString();
  o.sourceName = doc_->filePath().isEmpty() ? doc_->displayName().toStdString()
                                            : QFileInfo(doc_->filePath()).fileName().toStdString();
  o.sourceHash = "FNV-1a 64 " + cexport::fnv1a64Hex(io::modelToJson(doc_->engine()));
  o.exportTime = cexport::utcTimestamp();
  return o;
}

void ExportPanel::refresh() {
  debounce_->stop();
  const bool grid = variant_->currentData().toString() != QStringLiteral("exact");
  rows_->setEnabled(grid);
  cols_->setEnabled(grid);
  try {
    current_ = cexport::exportC(doc_->engine(), options());
  } catch (const std::exception& e) {
    current_.reset();
    preview_->setPlainText(QString());
    accuracy_->setText(tr("<b>Cannot export:</b> %1").arg(QString::fromStdString(e.what()).toHtmlEscaped()));
    save_->setEnabled(false);
    return;
  }
  const cexport::Accuracy& a = current_->accuracy;
  accuracy_->setText(tr("%1<br><br><b>Measured against the engine</b> on a %2 x %3 grid and %4 random points:<br>"
                        "max |error| = %5 cm (at %6 Hz, %7 g)<br>RMS error = %8 cm<br>%9 lines, %10 bytes")
                         .arg(QString::fromStdString(current_->summary).toHtmlEscaped())
                         .arg(a.gridRows)
                         .arg(a.gridCols)
                         .arg(a.randomPoints)
                         .arg(a.maxAbsError, 0, 'g', 3)
                         .arg(a.worstFrequency, 0, 'f', 3)
                         .arg(a.worstStrength, 0, 'f', 2)
                         .arg(a.rmsError, 0, 'g', 3)
                         .arg(QString::fromStdString(current_->header).count(QLatin1Char('\n')))
                         .arg(current_->header.size()));
  preview_->setPlainText(QString::fromStdString(current_->header));
  save_->setEnabled(true);
}

bool ExportPanel::saveTo(const QString& path, QString* error) {
  try {
    current_ = cexport::exportCToFile(doc_->engine(), options(), path.toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  preview_->setPlainText(QString::fromStdString(current_->header));
  return true;
}

}  // namespace stepfis::ui
