#include "views/membership_editor.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "views/membership_chart.h"
#include "views/variable_editor.h"

namespace stepfis::ui {

MembershipEditor::MembershipEditor(ModelDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  showSteps_ = new QCheckBox(tr("&Steps of the subject along the axes (rug + histogram)"), this);
  showSteps_->setObjectName(QStringLiteral("showAxisSteps"));
  showSteps_->setChecked(true);
  showSteps_->setToolTip(tr("Ticks under each axis (one per detected step) and a histogram behind the terms: step "
                            "frequencies on the frequency chart, strengths on the strength chart, true step lengths "
                            "on the output chart"));
  stepsStatus_ = new QLabel(this);
  auto* top = new QHBoxLayout;
  top->addWidget(showSteps_);
  top->addStretch();
  top->addWidget(stepsStatus_);
  layout->addLayout(top);
  connect(showSteps_, &QCheckBox::toggled, this, &MembershipEditor::applySamples);
  rebuildIfShapeChanged();
  connect(doc_, &ModelDocument::modelChanged, this, &MembershipEditor::rebuildIfShapeChanged);
  applySamples();
}

VariableEditor* MembershipEditor::editor(int variableIndex) const {
  if (variableIndex < 0 || variableIndex >= editorCount()) return nullptr;
  return editors_[static_cast<std::size_t>(variableIndex)];
}

void MembershipEditor::setSession(SubjectSession* session) {
  if (session_ != nullptr) disconnect(session_, nullptr, this, nullptr);
  session_ = session;
  if (session_ != nullptr) connect(session_, &SubjectSession::trialDataChanged, this, &MembershipEditor::reloadTrials);
  reloadTrials();
}

void MembershipEditor::reloadTrials() {
  trials_ = session_ != nullptr && session_->isOpen() ? session_->walkTrials() : std::vector<tuning::TrialData>{};
  applySamples();
}

void MembershipEditor::applySamples() {
  const bool show = showSteps_->isChecked() && !trials_.empty();
  // The step features are the model's inputs in this order (frequency, strength).
  std::vector<double> frequency, strength, truth;
  if (show) {
    for (const tuning::TrialData& t : trials_) {
      for (const auto& s : t.steps) {
        frequency.push_back(s.frequencyHz);
        strength.push_back(s.strengthG);
      }
      for (double c : t.targetCm)
        if (std::isfinite(c)) truth.push_back(c);
    }
  }
  const int inputs = doc_->engine().inputCount();
  for (int v = 0; v < editorCount(); ++v) {
    MembershipChart* chart = editor(v)->chart();
    if (!show || (v >= 2 && v < inputs)) {
      chart->setSamples({}, {});
    } else if (v == inputs) {
      chart->setSamples(truth, tr("true step lengths"));
    } else if (v == 0) {
      chart->setSamples(frequency, tr("step frequencies"));
    } else {
      chart->setSamples(strength, tr("step strengths"));
    }
  }
  showSteps_->setEnabled(!trials_.empty());
  stepsStatus_->setText(trials_.empty() ? (session_ != nullptr && session_->isOpen() ? tr("the subject has no usable walks")
                                                                                     : tr("no subject open"))
                                        : tr("%1 detected steps, %2 with a true length").arg(frequency.size()).arg(truth.size()));
  if (!show && !trials_.empty()) {
    int steps = 0;
    for (const tuning::TrialData& t : trials_) steps += t.stepCount();
    stepsStatus_->setText(tr("%1 detected steps (hidden)").arg(steps));
  }
}

void MembershipEditor::rebuildIfShapeChanged() {
  // Editors are bound to a variable index; a model with another number of
  // inputs (a new file) gets fresh editors.
  if (editorCount() == doc_->variableCount()) return;
  for (VariableEditor* e : editors_) e->deleteLater();
  editors_.clear();
  for (int v = 0; v < doc_->variableCount(); ++v) {
    auto* e = new VariableEditor(doc_, v, this);
    layout()->addWidget(e);
    editors_.push_back(e);
  }
  applySamples();
}

}  // namespace stepfis::ui
