#include "views/validation_panel.h"

#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QStyle>
#include <QVBoxLayout>

#include "document/model_document.h"
#include "signal/signal_config.h"
#include "subject/model_feature_span.h"

namespace stepfis::ui {

ValidationPanel::ValidationPanel(ModelDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  status_ = new QLabel(this);
  list_ = new QListWidget(this);
  list_->setObjectName(QStringLiteral("validationList"));
  list_->setToolTip(tr("Errors stop evaluation (the surface and rule viewer go blank); warnings do not."));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(status_);
  layout->addWidget(list_, 1);
  connect(doc_, &ModelDocument::modelChanged, this, &ValidationPanel::refresh);
  refresh();
}

QString ValidationPanel::statusText() const { return status_->text(); }

void ValidationPanel::refresh() {
  const fis::ValidationReport& report = doc_->validation();
  list_->clear();
  int errors = 0, warnings = 0;
  for (const fis::ValidationIssue& issue : report.issues) {
    const bool error = issue.severity == fis::Severity::Error;
    (error ? errors : warnings)++;
    auto* item = new QListWidgetItem(
        style()->standardIcon(error ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning),
        QStringLiteral("%1: %2").arg(QString::fromStdString(issue.where), QString::fromStdString(issue.message)));
    item->setToolTip(QString::fromStdString(issue.toString()));
    list_->addItem(item);  // the list owns its items
  }
  // The workbench computes the paper's per-step features (the default chain).
  if (const auto why = subject::featureSpanMismatch(doc_->engine(), signal::SignalConfig{}.featureSpan)) {
    ++warnings;
    auto* item = new QListWidgetItem(style()->standardIcon(QStyle::SP_MessageBoxWarning),
                                     tr("features: tuned on step features over several steps; the workbench's panels "
                                        "compute them per step, so their lengths are not the ones it was tuned to give"));
    item->setToolTip(QString::fromStdString(*why));
    list_->addItem(item);
  }
  if (errors + warnings == 0) {
    status_->setText(tr("The model is valid: no errors, no warnings."));
  } else {
    status_->setText(tr("%1 error(s), %2 warning(s)%3")
                         .arg(errors)
                         .arg(warnings)
                         .arg(errors > 0 ? tr(" - the model cannot be evaluated until the errors are fixed") : QString()));
  }
}

}  // namespace stepfis::ui
