#include "document/autosave.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include "document/model_document.h"
#include "io/atomic_file.h"
#include "io/model_file.h"

namespace stepfis::ui {

namespace {
QString sessionStem(const QString& dir, qint64 pid) { return QDir(dir).filePath(QStringLiteral("autosave-%1").arg(pid)); }
}  // namespace

Autosave::Autosave(ModelDocument* doc, const QString& directory, int intervalMs, QObject* parent)
    : QObject(parent), doc_(doc), dir_(directory) {
  QDir().mkpath(dir_);
  lock_ = std::make_unique<QLockFile>(sessionStem(dir_, QCoreApplication::applicationPid()) + QStringLiteral(".lock"));
  lock_->setStaleLockTime(0);  // stale only when its process is gone, never by age
  lock_->tryLock(0);
  timer_.setInterval(intervalMs);
  connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
  timer_.start();
  connect(doc_, &ModelDocument::modifiedChanged, this, [this](bool modified) {
    if (!modified) discard();
  });
}

Autosave::~Autosave() = default;

QString Autosave::defaultDirectory() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)).filePath(QStringLiteral("autosave"));
}

QString Autosave::modelPath() const {
  return sessionStem(dir_, QCoreApplication::applicationPid()) + QStringLiteral(".json");
}

bool Autosave::saveNow() {
  if (!doc_->isModified() || doc_->revision() == savedRevision_) return true;
  const QString stem = sessionStem(dir_, QCoreApplication::applicationPid());
  try {
    io::writeFileAtomically((stem + QStringLiteral(".json")).toStdString(), io::modelToJson(doc_->engine()));
    io::writeFileAtomically((stem + QStringLiteral(".origin")).toStdString(), doc_->filePath().toStdString());
  } catch (const std::exception&) {
    return false;  // the next tick tries again; the previous copy stays
  }
  savedRevision_ = doc_->revision();
  return true;
}

void Autosave::discard() {
  const QString stem = sessionStem(dir_, QCoreApplication::applicationPid());
  QFile::remove(stem + QStringLiteral(".json"));
  QFile::remove(stem + QStringLiteral(".origin"));
  savedRevision_ = 0;
}

std::vector<RecoverableSession> Autosave::recoverable() const {
  std::vector<RecoverableSession> found;
  const QDir dir(dir_);
  const auto entries = dir.entryInfoList({QStringLiteral("autosave-*.json")}, QDir::Files, QDir::Time);
  for (const QFileInfo& fi : entries) {
    const QString stem = dir.filePath(fi.completeBaseName());
    if (fi.absoluteFilePath() == QFileInfo(modelPath()).absoluteFilePath()) continue;  // ours
    const QString lockPath = stem + QStringLiteral(".lock");
    QLockFile probe(lockPath);
    probe.setStaleLockTime(0);
    if (QFile::exists(lockPath) && !probe.tryLock(0)) continue;  // that session is still running
    probe.unlock();
    RecoverableSession s;
    s.modelPath = fi.absoluteFilePath();
    s.lockPath = lockPath;
    QFile origin(stem + QStringLiteral(".origin"));
    if (origin.open(QIODevice::ReadOnly)) s.originalPath = QString::fromUtf8(origin.readAll());
    found.push_back(s);
  }
  return found;
}

void Autosave::remove(const RecoverableSession& session) {
  QFile::remove(session.modelPath);
  const QString stem = session.modelPath.chopped(5);  // ".json"
  QFile::remove(stem + QStringLiteral(".origin"));
  QFile::remove(session.lockPath);
}

}  // namespace stepfis::ui
