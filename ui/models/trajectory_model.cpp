#include "models/trajectory_model.h"

#include <QElapsedTimer>
#include <QThread>
#include <exception>
#include <utility>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "io/recording_reader.h"
#include "signal/mounting.h"

namespace stepfis::ui {

namespace {
constexpr int kDebounceMs = 150;  // edits closer than this are one run
}

TrajectoryModel::TrajectoryModel(ModelDocument* doc, SubjectSession* session, QObject* parent)
    : QObject(parent), doc_(doc), session_(session) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, &TrajectoryModel::launch);
  connect(doc_, &ModelDocument::modelChanged, this, &TrajectoryModel::onModelChanged);
  connect(session_, &SubjectSession::recordingsChanged, this, &TrajectoryModel::onRecordingsChanged);
  connect(session_, &SubjectSession::subjectChanged, this, &TrajectoryModel::onSubjectChanged);
  // A new calibration changes the track although no file changed: run again
  // (the recording's samples, cached, are still the file's).
  connect(session_, &SubjectSession::calibrationChanged, this, [this] {
    if (entry_ < 0) return;
    debounce_.stop();
    launch();
  });
}

TrajectoryModel::~TrajectoryModel() {
  if (worker_ != nullptr) {
    worker_->wait();  // the worker touches only its own copies: it just finishes
  }
}

bool TrajectoryModel::isBusy() const noexcept { return debounce_.isActive() || worker_ != nullptr; }

void TrajectoryModel::setRecording(int entryIndex) {
  const auto n = static_cast<int>(session_->entries().size());
  entry_ = entryIndex >= 0 && entryIndex < n ? entryIndex : -1;
  debounce_.stop();
  launch();
}

void TrajectoryModel::onModelChanged() {
  if (entry_ < 0) return;
  const bool wasBusy = isBusy();
  debounce_.start();
  if (!wasBusy) emit busyChanged(true);
}

TrajectoryModel::FileKey TrajectoryModel::keyOf(int entry) const {
  if (entry < 0 || entry >= static_cast<int>(session_->entries().size())) return {};
  const RecordingEntry& e = session_->entries()[static_cast<std::size_t>(entry)];
  return {e.path, e.csvModified, e.jsonModified};
}

void TrajectoryModel::onSubjectChanged() {
  // Other entries: the old index means nothing now.
  cached_.reset();
  cachedKey_ = {};
  entry_ = -1;
  debounce_.stop();
  launch();
}

void TrajectoryModel::onRecordingsChanged() {
  if (entry_ >= static_cast<int>(session_->entries().size())) entry_ = -1;
  // Only a reloaded (changed) file needs a new run; added recordings don't.
  const FileKey key = keyOf(entry_);
  if (entry_ >= 0 &&
      ((worker_ != nullptr && key == runningKey_) || (worker_ == nullptr && key == cachedKey_ && result_)))
    return;
  debounce_.stop();
  launch();
}

void TrajectoryModel::launch() {
  if (worker_ != nullptr) {
    pending_ = true;  // run again when this one is done
    return;
  }
  if (entry_ < 0) {
    if (result_) {
      result_.reset();
      emit resultChanged();
    }
    emit busyChanged(false);
    return;
  }
  const RecordingEntry& entry = session_->entries()[static_cast<std::size_t>(entry_)];
  auto out = std::make_shared<TrajectoryResult>();
  out->path = entry.path;
  out->name = entry.name;
  out->modelRevision = doc_->revision();
  if (!doc_->canEvaluate() || doc_->engine().inputCount() != 2) {
    out->error = tr("The model cannot be evaluated (see the Validation panel): no step lengths, no track.");
    result_ = std::move(*out);
    emit resultChanged();
    emit busyChanged(false);
    return;
  }

  runningKey_ = keyOf(entry_);
  std::shared_ptr<const io::Recording> cached;
  if (cached_ && cachedKey_ == runningKey_) cached = cached_;
  loaded_ = std::make_shared<std::shared_ptr<const io::Recording>>();
  running_ = out;
  ++runs_;
  // Everything the worker reads is a copy made here.
  worker_.reset(QThread::create([out, loaded = loaded_, cached, engine = doc_->engine(), options = session_->loadOptions(),
                             label = doc_->displayName().toStdString()]() mutable {
    QElapsedTimer clock;
    clock.start();
    try {
      std::shared_ptr<const io::Recording> rec =
          cached ? cached : std::make_shared<const io::Recording>(io::readRecording(out->path.toStdString()));
      *loaded = rec;
      pdr::PdrOptions po;
      po.signal = options.signal;
      // The subject layer's setup, as `stepfis pdr --profile` resolves it.
      out->pdr = pdr::runPdr(*rec, options.subject, pdr::StepLengthModel::fuzzy(std::move(engine), "fuzzy: " + label), po);
      try {
        out->truth = simulatedTruePath(rec->info);
        if (out->truth)
          out->truthNote =
              QObject::tr("true path: the simulator's course %1 walked for the true steps' %2 m%3")
                  .arg(QString::fromStdString(out->truth->course))
                  .arg(out->truth->lengthM, 0, 'f', 2)
                  .arg(out->truth->turnRadiusAssumed ? QObject::tr(" (turn radius 0.75 m assumed)") : QString());
        else
          out->truthNote = QObject::tr("no true path: not a simulated recording (or no true_steps)");
      } catch (const std::exception& e) {
        out->truthNote = QObject::tr("no true path: %1").arg(QString::fromStdString(e.what()));
      }
    } catch (const std::exception& e) {
      out->error = QString::fromStdString(e.what());
    }
    out->runMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
  }));
  connect(worker_.get(), &QThread::finished, this, &TrajectoryModel::onWorkerFinished, Qt::QueuedConnection);
  worker_->start(QThread::LowPriority);
  emit busyChanged(true);
}

void TrajectoryModel::onWorkerFinished() {
  if (worker_ == nullptr) return;
  worker_->wait();
  worker_.reset();
  if (loaded_ && *loaded_) {
    cached_ = *loaded_;
    cachedKey_ = runningKey_;
  }
  std::shared_ptr<TrajectoryResult> done = std::move(running_);
  if (pending_) {
    pending_ = false;  // out of date: the newer run replaces it
    if (!debounce_.isActive()) launch();
    return;
  }
  if (done) result_ = std::move(*done);
  emit resultChanged();
  if (!isBusy()) emit busyChanged(false);
}

}  // namespace stepfis::ui
