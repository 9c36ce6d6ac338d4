#include "document/subject_session.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QThread>
#include <filesystem>
#include <stdexcept>

#include "io/io_error.h"
#include "io/import/import_target.h"
#include "io/import/read_any.h"
#include "io/recording_reader.h"
#include "io/recording_writer.h"
#include "subject/model_feature_span.h"
#include "tuning/weinberg.h"

namespace stepfis::ui {

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
std::filesystem::path fsPath(const QString& p) { return std::filesystem::path(p.toStdString()); }
}  // namespace

SubjectSession::SubjectSession(QObject* parent) : QObject(parent) {}

SubjectSession::~SubjectSession() {
  if (worker_ != nullptr) {
    cancel_->store(true);  // stops after the recording it is processing
    worker_->wait();
  }
}

RecordingEntry SubjectSession::loadEntry(const QString& path, const tuning::LoadOptions& options) {
  const io::RecordingPaths rp = io::recordingPaths(fsPath(path));
  const io::Recording rec = io::readRecording(rp.json);  // throws io::IoError naming file and line/field
  RecordingEntry e;
  e.path = QFileInfo(qs(rp.json.string())).absoluteFilePath();
  e.name = qs(rec.stem());
  e.info = rec.info;
  e.sampleCount = rec.samples.size();
  if (!rec.samples.empty()) e.durationS = rec.samples.back().t - rec.samples.front().t;
  e.csvModified = QFileInfo(qs(rp.csv.string())).lastModified();
  e.jsonModified = QFileInfo(qs(rp.json.string())).lastModified();
  for (const io::RecordingWarning& w : rec.warnings) e.warnings << qs(w.where + ": " + w.message);

  // The chain once, with traces; the same steps tuning::loadTrial would give.
  if (!io::isCalibration(rec.info.kind)) {
    try {
      subject::ProcessOptions po;
      po.signal = options.signal;
      po.keepTraces = true;
      e.processed = subject::processRecording(rec, options.subject, po);
      e.processedOk = true;
      e.warnings.clear();  // processed.warnings holds the reader's too
      for (const std::string& w : e.processed.warnings) e.warnings << qs(w);
    } catch (const std::exception& ex) {
      e.processError = qs(ex.what());
    }
  }
  if (e.isWalk()) {
    if (!e.processedOk) {
      e.trialError = e.processError;
    } else {
      try {
        e.trial = tuning::trialFromProcessed(rec, e.processed, options.referenceTolerance);
      } catch (const std::exception& ex) {
        e.trialError = qs(ex.what());
      }
    }
  }
  return e;
}

bool SubjectSession::open(const QString& profilePath, QString* error) {
  try {
    const std::filesystem::path file = fsPath(profilePath);
    io::SubjectProfile profile = io::loadProfile(file);
    tuning::LoadOptions options = tuning::loadOptionsFor(profile, file);
    options.signal.featureSpan = featureSpan();  // the model's: it stays open
    std::vector<RecordingEntry> entries;
    for (const std::string& t : profile.trials) {
      const std::filesystem::path p = io::resolveProfilePath(file, t);
      entries.push_back(loadEntry(qs(p.string()), options));
    }
    // Everything read: only now replace the current subject.
    profile_ = std::move(profile);
    profilePath_ = QFileInfo(profilePath).absoluteFilePath();
    options_ = options;
    entries_ = std::move(entries);
    open_ = true;
    if (worker_ != nullptr) {
      // A calibration write of the previous subject still runs: its file holds
      // the write; its result must not land in this subject.
      cancel_->store(true);
      written_.reset();
      rerun_ = false;
    }
  } catch (const std::exception& e) {
    if (error) *error = qs(e.what());
    return false;
  }
  updateWeinberg();
  emit subjectChanged();
  emit recordingsChanged();
  emit trialDataChanged();
  return true;
}

QString SubjectSession::importIntoSubjectFolder(const QString& path) const {
  const std::filesystem::path file = fsPath(path);
  if (io::detectFormat(file) == io::VendorFormat::StepfisTrial) return path;
  io::Recording rec = io::readAnyRecording(file);  // the same readers as `stepfis import`
  const std::filesystem::path stem = io::importTarget(fsPath(QFileInfo(profilePath_).absolutePath()), rec);
  io::refuseExistingTrial(stem);
  rec.info.subject = profile_.id.empty() ? std::string("unknown") : profile_.id;
  io::writeRecording(rec, stem, io::SampleDigits::RoundTrip);
  return qs(stem.string() + ".json");
}

bool SubjectSession::addRecording(const QString& path, QString* error) {
  RecordingEntry e;
  try {
    e = loadEntry(open_ ? importIntoSubjectFolder(path) : path, options_);
  } catch (const std::exception& ex) {
    if (error) *error = qs(ex.what());
    return false;
  }
  for (const RecordingEntry& old : entries_) {
    if (old.path == e.path) {
      if (error) *error = tr("%1 is already in the list").arg(QDir::toNativeSeparators(e.path));
      return false;
    }
  }
  e.fromProfile = false;
  const bool walk = e.trial.has_value();
  entries_.push_back(std::move(e));
  outdateRunningWrite();  // it must process this one too
  if (walk) updateWeinberg();
  emit recordingsChanged();
  if (walk) emit trialDataChanged();
  return true;
}

int SubjectSession::reloadChanged(QStringList* errors) {
  int reloaded = 0;
  for (RecordingEntry& e : entries_) {
    const io::RecordingPaths rp = io::recordingPaths(fsPath(e.path));
    const QDateTime csv = QFileInfo(qs(rp.csv.string())).lastModified();
    const QDateTime json = QFileInfo(qs(rp.json.string())).lastModified();
    if (csv == e.csvModified && json == e.jsonModified) continue;
    if (reloadEntry(e, errors)) ++reloaded;
  }
  if (reloaded > 0) {
    outdateRunningWrite();  // it must read them again
    updateWeinberg();
    emit recordingsChanged();
    emit trialDataChanged();
  }
  return reloaded;
}

bool SubjectSession::reloadEntry(RecordingEntry& e, QStringList* errors) {
  try {
    RecordingEntry fresh = loadEntry(e.path, options_);
    fresh.fromProfile = e.fromProfile;
    e = std::move(fresh);
    return true;
  } catch (const std::exception& ex) {
    if (errors) *errors << qs(ex.what());
    return false;
  }
}

void SubjectSession::outdateRunningWrite() {
  if (worker_ == nullptr) return;
  rerun_ = true;  // its result is out of date: process again when it ends
  cancel_->store(true);
}

bool SubjectSession::setFeatureSpan(signal::StepFeatureSpan span, QStringList* failed) {
  if (span == featureSpan()) return false;
  options_.signal.featureSpan = span;
  if (!open_) return true;
  for (RecordingEntry& e : entries_) (void)reloadEntry(e, failed);
  outdateRunningWrite();  // a calibration write's recordings must be processed over the span too
  updateWeinberg();
  emit recordingsChanged();
  emit trialDataChanged();
  return true;
}

QStringList SubjectSession::followModel(const fis::Engine& model) {
  signal::StepFeatureSpan span = signal::StepFeatureSpan::Step;
  try {
    span = subject::featureSpanFor(model);
  } catch (const std::invalid_argument&) {
    // an unreadable record: per-step features, and the Validation panel says why
  }
  QStringList failed;
  (void)setFeatureSpan(span, &failed);
  return failed;
}

bool SubjectSession::startCalibrationWrite(const signal::SensorCalibration& calibration, QString* error) {
  if (!open_) {
    if (error) *error = tr("no subject is open");
    return false;
  }
  // On top of a write still being processed, so that nothing it wrote is lost.
  io::SubjectProfile profile = written_ ? *written_ : profile_;
  profile.calibration = calibration;
  try {
    io::saveProfile(profile, fsPath(profilePath_));
  } catch (const std::exception& e) {
    if (error) *error = qs(e.what());
    return false;
  }
  written_ = std::move(profile);
  if (worker_ != nullptr) {
    outdateRunningWrite();  // drop its result, process this one
    return true;
  }
  emit reprocessStarted(static_cast<int>(entries_.size()));
  launchReprocess();
  return true;
}

QStringList SubjectSession::entryPaths() const {
  QStringList paths;
  for (const RecordingEntry& e : entries_) paths << e.path;
  return paths;
}

SubjectSession::Reprocessed SubjectSession::reprocess(io::SubjectProfile profile, const QStringList& paths,
                                                      const std::atomic<bool>* cancel,
                                                      const std::function<void(int)>& progress,
                                                      signal::StepFeatureSpan span) {
  QElapsedTimer clock;
  clock.start();
  Reprocessed r;
  r.profile = std::move(profile);
  r.paths = paths;
  // Only the recordings are processed: the profile's calibration and mounting
  // matter, its relative paths (model, trials) do not.
  tuning::LoadOptions options = tuning::loadOptionsFor(r.profile);
  options.signal.featureSpan = span;
  for (const QString& path : paths) {
    if (cancel != nullptr && cancel->load()) {
      r.cancelled = true;
      break;
    }
    try {
      r.entries.emplace_back(loadEntry(path, options));
    } catch (const std::exception& ex) {
      r.entries.emplace_back(std::nullopt);
      r.failed << qs(ex.what());
    }
    if (progress) progress(static_cast<int>(r.entries.size()));
  }
  r.workMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
  return r;
}

void SubjectSession::launchReprocess() {
  rerun_ = false;
  running_ = std::make_shared<Reprocessed>();
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  const QStringList paths = entryPaths();
  const int total = static_cast<int>(paths.size());
  // The worker owns copies of what it reads; it reports progress through
  // queued calls (dropped if the session is gone by then).
  worker_.reset(QThread::create([this, out = running_, cancel = cancel_, profile = *written_, paths, total,
                                  span = featureSpan()]() mutable {
    const auto progress = [this, cancel, total](int done) {
      QMetaObject::invokeMethod(
          this, [this, cancel, done, total] {
            if (cancel == cancel_) emit reprocessProgress(done, total);  // not from a dropped run
          },
          Qt::QueuedConnection);
    };
    *out = reprocess(std::move(profile), paths, cancel.get(), progress, span);
  }));
  connect(worker_.get(), &QThread::finished, this, &SubjectSession::onReprocessDone, Qt::QueuedConnection);
  worker_->start(QThread::LowPriority);
  emit reprocessProgress(0, total);
}

void SubjectSession::onReprocessDone() {
  if (worker_ == nullptr) return;
  worker_->wait();
  worker_.reset();
  Reprocessed result = std::move(*running_);
  running_.reset();
  if (!written_) {
    // Another subject was opened meanwhile: this one's file holds the write, the new subject is untouched.
    cancel_.reset();
    emit reprocessFinished(false, {}, result.workMs);
    return;
  }
  // Out of date (a newer write, or the recordings changed): process the newest instead.
  if (rerun_ || result.cancelled || result.paths != entryPaths()) {
    launchReprocess();
    return;
  }
  cancel_.reset();
  written_.reset();
  const QStringList failed = result.failed;
  const double ms = result.workMs;
  adopt(std::move(result));
  emit reprocessFinished(true, failed, ms);
}

void SubjectSession::adopt(Reprocessed result) {
  profile_ = std::move(result.profile);
  const signal::StepFeatureSpan span = featureSpan();  // the result's: a change of it meanwhile reran it
  options_ = tuning::loadOptionsFor(profile_, fsPath(profilePath_));
  options_.signal.featureSpan = span;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (!result.entries[i]) continue;  // no longer reads: the old entry stays
    RecordingEntry fresh = std::move(*result.entries[i]);
    fresh.fromProfile = entries_[i].fromProfile;
    entries_[i] = std::move(fresh);
  }
  updateWeinberg();
  emit calibrationChanged();
  emit recordingsChanged();
  emit trialDataChanged();
}

QString SubjectSession::modelPath() const {
  if (!open_ || profile_.model.empty()) return {};
  return QFileInfo(qs(io::resolveProfilePath(fsPath(profilePath_), profile_.model).string())).absoluteFilePath();
}

std::vector<tuning::TrialData> SubjectSession::walkTrials() const {
  std::vector<tuning::TrialData> out;
  for (const RecordingEntry& e : entries_)
    if (e.trial) out.push_back(*e.trial);
  return out;
}

std::vector<tuning::TrialData> SubjectSession::walkTrials(signal::StepFeatureSpan span) const {
  if (span == featureSpan()) return walkTrials();
  tuning::LoadOptions options = options_;
  options.signal.featureSpan = span;
  std::vector<tuning::TrialData> out;
  for (const RecordingEntry& e : entries_)
    if (e.trial) out.push_back(tuning::loadTrial(fsPath(e.path), options));
  return out;
}

bool SubjectSession::hasWalkTrials() const noexcept {
  for (const RecordingEntry& e : entries_)
    if (e.trial) return true;
  return false;
}

std::vector<int> SubjectSession::walkEntryIndices() const {
  std::vector<int> out;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].trial) out.push_back(static_cast<int>(i));
  return out;
}

subject::Sourced<double> SubjectSession::resolveK(const std::vector<tuning::TrialData>& walks, QString* fitProblem) const {
  return subject::resolveWeinbergK(options_.subject, [&]() -> std::optional<double> {
    try {
      return tuning::fitWeinberg(walks).k;
    } catch (const std::exception& e) {
      if (fitProblem != nullptr) *fitProblem = qs(e.what());
      return std::nullopt;
    }
  });
}

void SubjectSession::updateWeinberg() {
  QString fitProblem;
  const subject::Sourced<double> k = resolveK(walkTrials(), &fitProblem);
  weinbergK_ = k.value;
  switch (k.source) {
    case subject::ValueSource::Profile: weinbergKSource_ = tr("from the profile"); break;
    case subject::ValueSource::Fitted: weinbergKSource_ = tr("fitted on these trials (the profile has no weinberg_k)"); break;
    default:
      weinbergKSource_ = tr("the default %1 (the profile has no weinberg_k and it could not be fitted: %2)")
                             .arg(subject::kDefaultWeinbergKCm)
                             .arg(fitProblem.isEmpty() ? tr("no walks") : fitProblem);
      break;
  }
}

}  // namespace stepfis::ui
