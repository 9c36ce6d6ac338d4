#pragma once
// Autosave and crash recovery. While the model has unsaved changes, a copy is
// written every `intervalMs` (60 s by default) to
//   <dir>/autosave-<pid>.json   (the model, stepfis-fis/1)
//   <dir>/autosave-<pid>.origin (the file it came from, if any)
// where <dir> is QStandardPaths::AppLocalDataLocation/autosave. A lock file
// marks the session as alive. On a clean exit or a save the copy is removed,
// so a copy whose session is dead at the next start is a crash to recover.

#include <QLockFile>
#include <QObject>
#include <QString>
#include <QTimer>
#include <memory>
#include <vector>

namespace stepfis::ui {

class ModelDocument;

struct RecoverableSession {
  QString modelPath;     // the autosaved model
  QString originalPath;  // where the user's file was (empty: untitled)
  QString lockPath;
};

class Autosave : public QObject {
  Q_OBJECT

 public:
  Autosave(ModelDocument* doc, const QString& directory, int intervalMs = 60000, QObject* parent = nullptr);
  ~Autosave() override;

  [[nodiscard]] static QString defaultDirectory();
  [[nodiscard]] const QString& directory() const noexcept { return dir_; }
  [[nodiscard]] QString modelPath() const;

  // Writes the copy now if the model has unsaved changes (the timer calls this).
  // Returns false and leaves the old copy if writing failed.
  bool saveNow();
  // Removes this session's copy (after a save, on a clean exit).
  void discard();

  // Copies left by sessions that are no longer running (crashes), newest first.
  [[nodiscard]] std::vector<RecoverableSession> recoverable() const;
  // Forget a recovered or declined copy.
  static void remove(const RecoverableSession& session);

 private:
  ModelDocument* doc_;
  QString dir_;
  QTimer timer_;
  std::unique_ptr<QLockFile> lock_;
  quint64 savedRevision_ = 0;
};

}  // namespace stepfis::ui
