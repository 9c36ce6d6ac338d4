#include "views/validation_panel.h"

#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QStyle>
#include <QVBoxLayout>

#include "document/model_document.h"
#include "subject/model_feature_span.h"
#include "tuning/walk_coverage.h"
#include "views/feature_span_text.h"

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

// The span the subject's steps are computed over for this model (the
// session follows subject::featureSpanFor): a line when it is not the
// paper's per-step one, a warning when the record does not read. Returns the
// warnings added.
int ValidationPanel::addFeatureSpanLine() {
  try {
    const signal::StepFeatureSpan span = subject::featureSpanFor(doc_->engine());
    if (span == signal::StepFeatureSpan::Step) return 0;
    auto* item = new QListWidgetItem(
        style()->standardIcon(QStyle::SP_MessageBoxInformation),
        tr("features: the model was tuned on step features over %1; the panels compute the subject's steps so")
            .arg(featureSpanText(span)));
    item->setToolTip(tr("Recorded in the model file (metadata feature_span = '%1'), as stepfis tune --feature-span "
                        "writes it; stepfis steps and pdr use it too")
                         .arg(QString::fromUtf8(signal::stepFeatureSpanName(span))));
    list_->addItem(item);
    return 0;
  } catch (const std::invalid_argument& e) {
    auto* item = new QListWidgetItem(style()->standardIcon(QStyle::SP_MessageBoxWarning),
                                     tr("features: %1; the panels compute them per step").arg(QString::fromUtf8(e.what())));
    list_->addItem(item);
    return 1;
  }
}

// What the model was tuned on (its tuning_walks), as information: the
// Recording tab and `stepfis pdr` place a walk against these lengths.
void ValidationPanel::addTuningWalksLine() {
  const auto& walks = doc_->engine().metadata.tuningWalks;
  if (walks.empty()) return;
  const QString count = walks.size() == 1 ? tr("1 walk") : tr("%1 walks").arg(walks.size());
  auto* item = new QListWidgetItem(style()->standardIcon(QStyle::SP_MessageBoxInformation),
                                   tr("tuning walks: tuned on %1 at %2; between these lengths the model "
                                      "interpolates (the Recording tab says where a walk lies)")
                                       .arg(count, QString::fromStdString(tuning::tuningLengthsText(walks))));
  item->setToolTip(tr("Recorded in the model file (tuning_walks), as stepfis tune writes it"));
  list_->addItem(item);
}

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
  warnings += addFeatureSpanLine();
  addTuningWalksLine();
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
