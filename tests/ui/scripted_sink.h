#pragma once
// A MessageSink for GUI tests: it records errors and information messages,
// answers "discard" to unsaved-changes prompts and "no" to questions, and
// returns the file names the test scripted for the open / save dialogs.

#include <QString>
#include <QStringList>

#include "app/message_sink.h"

namespace stepfis::ui::test {

struct SinkLog {
  QStringList errors;
  QStringList infos;
  QString openAnswer;  // what the next open-file dialog "returns"
  QString saveAnswer;  // what the next save-file dialog "returns"
};

class ScriptedSink final : public MessageSink {
 public:
  explicit ScriptedSink(SinkLog& log) : log_(log) {}
  void error(QWidget*, const QString& title, const QString& text) override { log_.errors << title + ": " + text; }
  void information(QWidget*, const QString& title, const QString& text) override { log_.infos << title + ": " + text; }
  SaveChoice askSaveChanges(QWidget*, const QString&) override { return SaveChoice::Discard; }
  bool askYesNo(QWidget*, const QString&, const QString&) override { return false; }
  QString openFileName(QWidget*, const QString&, const QString&) override { return log_.openAnswer; }
  QString saveFileName(QWidget*, const QString&, const QString&, const QString&) override { return log_.saveAnswer; }

 private:
  SinkLog& log_;
};

}  // namespace stepfis::ui::test
