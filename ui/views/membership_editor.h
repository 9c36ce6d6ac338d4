#pragma once
// The membership editor: one VariableEditor (chart + table) per variable,
// inputs first, the output last. With a subject open, each chart also shows
// the subject's data along its axis (rug + histogram): step frequencies on
// the first input, strengths on the second, true step lengths on the output.

#include <QWidget>
#include <vector>

#include "tuning/trial_data.h"

class QCheckBox;
class QLabel;

namespace stepfis::ui {

class ModelDocument;
class SubjectSession;
class VariableEditor;

class MembershipEditor : public QWidget {
  Q_OBJECT

 public:
  explicit MembershipEditor(ModelDocument* doc, QWidget* parent = nullptr);

  [[nodiscard]] int editorCount() const noexcept { return static_cast<int>(editors_.size()); }
  [[nodiscard]] VariableEditor* editor(int variableIndex) const;

  // The subject whose steps are drawn along the axes (null: none).
  void setSession(SubjectSession* session);
  [[nodiscard]] QCheckBox* stepsCheck() const noexcept { return showSteps_; }

 private:
  void rebuildIfShapeChanged();
  void reloadTrials();
  void applySamples();

  ModelDocument* doc_;
  SubjectSession* session_ = nullptr;
  QCheckBox* showSteps_;
  QLabel* stepsStatus_;
  std::vector<VariableEditor*> editors_;  // owned by Qt's parent tree
  std::vector<tuning::TrialData> trials_;
};

}  // namespace stepfis::ui
