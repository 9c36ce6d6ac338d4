#pragma once
// What fis::validate() says about the current model, refreshed on every change,
// and the step-feature span the model was tuned on (feature_span) when it is not
// the paper's per-step one.

#include <QWidget>

class QLabel;
class QListWidget;

namespace stepfis::ui {

class ModelDocument;

class ValidationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ValidationPanel(ModelDocument* doc, QWidget* parent = nullptr);
  [[nodiscard]] QListWidget* list() const noexcept { return list_; }
  [[nodiscard]] QString statusText() const;
  // A few lines tall: the editing panels above need the room.
  [[nodiscard]] QSize sizeHint() const override { return {600, 110}; }

 private:
  void refresh();
  int addFeatureSpanLine();
  void addTuningWalksLine();
  ModelDocument* doc_;
  QLabel* status_;
  QListWidget* list_;
};

}  // namespace stepfis::ui
