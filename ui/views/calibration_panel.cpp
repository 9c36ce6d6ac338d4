#include "views/calibration_panel.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>
#include <chrono>
#include <cmath>

#include "document/subject_session.h"
#include "io/recording_reader.h"
#include "subject/calibrate_recording.h"
#include "signal/calibration_model.h"
#include "views/residual_bars.h"

namespace stepfis::ui {

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }

double norm(const signal::Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
}  // namespace

CalibrationOutcome runCalibration(const QString& recordingJson, bool accel, const signal::TriadCalibration& profileCalibration) {
  const auto start = std::chrono::steady_clock::now();
  CalibrationOutcome out;
  out.recording = recordingJson;
  out.accel = accel;
  out.profileCalibration = profileCalibration;
  try {
    // What `stepfis calibrate` runs.
    const io::Recording rec = io::readRecording(recordingJson.toStdString());
    subject::RecordingCalibration result =
        subject::calibrateRecording(rec, accel ? subject::CalibrationTriad::Accel : subject::CalibrationTriad::Gyro);
    out.sampleRateHz = result.sampleRateHz;
    out.reference = result.reference;
    out.fit = std::move(result.fit);
    // The same segments corrected with the profile's model.
    const signal::TriadCorrector corrector(profileCalibration);
    double sumSq = 0.0;
    for (const signal::SteadySegment& s : out.fit.segments) {
      const double u = norm(corrector.correct(accel ? s.meanAccel : s.meanGyro));
      const double pct = (u - out.reference) / out.reference * 100.0;
      out.profileResidualPercent.push_back(pct);
      sumSq += pct * pct;
    }
    if (!out.fit.segments.empty()) out.profileRmsPercent = std::sqrt(sumSq / static_cast<double>(out.fit.segments.size()));
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = qs(e.what());
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

CalibrationPanel::CalibrationPanel(SubjectSession* session, QWidget* parent) : QWidget(parent), session_(session) {
  recordings_ = new QComboBox(this);
  recordings_->setObjectName(QStringLiteral("calibrationRecording"));
  recordings_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  run_ = new QPushButton(tr("&Run calibration"), this);
  run_->setObjectName(QStringLiteral("runCalibration"));
  run_->setToolTip(tr("Fit the 9-parameter error model (paper Eq. 1-3) to the selected calibration recording, "
                      "as `stepfis calibrate` does, on a worker thread"));
  write_ = new QPushButton(tr("&Write into profile"), this);
  write_->setObjectName(QStringLiteral("writeCalibration"));
  write_->setToolTip(tr("Save the estimated triad into the profile file (atomically); the recordings are processed "
                        "again with it"));
  restore_ = new QPushButton(tr("Restore &previous"), this);
  restore_->setObjectName(QStringLiteral("restoreCalibration"));
  restore_->setToolTip(tr("Write back the calibration that the last write replaced"));
  write_->setEnabled(false);
  restore_->setEnabled(false);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  table_ = new QTableWidget(9, ColumnCount, this);
  table_->setObjectName(QStringLiteral("calibrationTable"));
  table_->setHorizontalHeaderLabels({tr("Parameter"), tr("Profile"), tr("Estimated"), tr("Difference")});
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 4);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  bars_ = new ResidualBars(this);
  bars_->setObjectName(QStringLiteral("residualBars"));

  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Calibration recording:"), this));
  controls->addWidget(recordings_);
  controls->addWidget(run_);
  controls->addWidget(write_);
  controls->addWidget(restore_);
  controls->addStretch();
  auto* body = new QHBoxLayout;
  body->addWidget(table_, 2);
  body->addWidget(bars_, 3);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(controls);
  layout->addWidget(summary_);
  layout->addLayout(body, 1);

  connect(run_, &QPushButton::clicked, this, [this] { startCalibration(); });
  connect(write_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!writeToProfile(&error)) summary_->setText(tr("<b>Not written:</b> %1").arg(error.toHtmlEscaped()));
  });
  connect(restore_, &QPushButton::clicked, this, [this] {
    QString error;
    if (!restorePrevious(&error)) summary_->setText(tr("<b>Not restored:</b> %1").arg(error.toHtmlEscaped()));
  });
  connect(session_, &SubjectSession::recordingsChanged, this, &CalibrationPanel::refreshRecordings);
  connect(session_, &SubjectSession::subjectChanged, this, [this] {
    outcome_.reset();
    beforeWrite_.reset();
    fillTable();
    updateButtons();
  });
  connect(session_, &SubjectSession::reprocessFinished, this, &CalibrationPanel::finishWrite);
  refreshRecordings();
  fillTable();
}

CalibrationPanel::~CalibrationPanel() {
  if (thread_ != nullptr) {
    thread_->wait();  // the fit cannot be interrupted; it takes well under a second
  }
}

void CalibrationPanel::noteHandler(const QElapsedTimer& timer) {
  longestHandlerMs_ = std::max(longestHandlerMs_, static_cast<double>(timer.nsecsElapsed()) / 1e6);
}

void CalibrationPanel::refreshRecordings() {
  const QString current = recordings_->currentData().toString();
  recordings_->clear();
  for (const RecordingEntry& e : session_->entries()) {
    const bool accel = e.info.kind == io::RecordingKind::AccelCalibration;
    if (!io::isCalibration(e.info.kind)) continue;
    recordings_->addItem(QStringLiteral("%1 (%2)").arg(e.name, accel ? tr("accelerometer") : tr("gyroscope")), e.path);
  }
  const int keep = recordings_->findData(current);
  if (keep >= 0) recordings_->setCurrentIndex(keep);
  run_->setEnabled(recordings_->count() > 0 && thread_ == nullptr);
  if (recordings_->count() == 0 && !outcome_)
    summary_->setText(session_->isOpen() ? tr("The subject has no calibration recordings (kind accel-calibration or "
                                              "gyro-calibration).")
                                         : tr("No subject open."));
  else if (!outcome_ && thread_ == nullptr)
    summary_->setText(tr("Choose a calibration recording and Run: the estimated parameters appear beside the "
                         "profile's, with the residuals."));
}

bool CalibrationPanel::startCalibration() {
  QElapsedTimer timer;
  timer.start();
  if (thread_ != nullptr || recordings_->currentIndex() < 0) return false;
  const QString path = recordings_->currentData().toString();
  bool accel = true;
  for (const RecordingEntry& e : session_->entries())
    if (e.path == path) accel = e.info.kind == io::RecordingKind::AccelCalibration;
  // What the profile file holds (ahead of the session's data while a write is processed).
  const signal::SensorCalibration& written = session_->writtenCalibration();
  const signal::TriadCalibration profile = accel ? written.accel : written.gyro;
  pending_ = std::make_shared<CalibrationOutcome>();
  auto result = pending_;
  thread_.reset(QThread::create([result, path, accel, profile] { *result = runCalibration(path, accel, profile); }));
  connect(thread_.get(), &QThread::finished, this, [this] {
    QElapsedTimer t;
    t.start();
    thread_.release()->deleteLater();  // inside its own finished(): Qt deletes it later
    const CalibrationOutcome outcome = *pending_;
    pending_.reset();
    finish(outcome);
    noteHandler(t);
  });
  run_->setEnabled(false);
  write_->setEnabled(false);
  summary_->setText(tr("Fitting %1 ...").arg(QFileInfo(path).completeBaseName()));
  thread_->start();
  noteHandler(timer);
  return true;
}

void CalibrationPanel::finish(const CalibrationOutcome& outcome) {
  outcome_ = outcome;
  updateButtons();
  fillTable();
  emit calibrationFinished(outcome.ok);
}

void CalibrationPanel::fillTable() {
  static const char* const kNames[] = {"scale x", "scale y", "scale z", "bias x", "bias y", "bias z",
                                       "alpha_x (deg)", "alpha_y (deg)", "alpha_z (deg)"};
  const bool have = outcome_ && outcome_->ok;
  const bool accel = !outcome_ || outcome_->accel;
  const signal::TriadCalibration profile =
      outcome_ ? outcome_->profileCalibration
               : (session_->isOpen() ? session_->writtenCalibration().accel : signal::TriadCalibration{});
  const QString biasUnit = accel ? QStringLiteral(" (g)") : QStringLiteral(" (deg/s)");
  // The column widths once, not after every setItem (ResizeToContents).
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
  for (int row = 0; row < 9; ++row) {
    const int axis = row % 3;
    const auto pick = [&](const signal::TriadCalibration& c) {
      return row < 3 ? c.scale[static_cast<std::size_t>(axis)]
                     : row < 6 ? c.bias[static_cast<std::size_t>(axis)] : c.nonorthogonalDeg[static_cast<std::size_t>(axis)];
    };
    const int digits = row < 3 ? 6 : row < 6 ? 6 : 4;
    const QString name = QString::fromLatin1(kNames[row]) + (row >= 3 && row < 6 ? biasUnit : QString());
    const auto set = [&](int col, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      if (col != Parameter) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(row, col, item);
    };
    set(Parameter, name);
    set(Profile, QString::number(pick(profile), 'f', digits));
    set(Estimated, have ? QString::number(pick(outcome_->fit.calibration), 'f', digits) : QStringLiteral("-"));
    set(Difference, have ? QString::number(pick(outcome_->fit.calibration) - pick(profile), 'f', digits) : QStringLiteral("-"));
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  if (!outcome_) {
    bars_->clear();
    return;
  }
  const CalibrationOutcome& o = *outcome_;
  const QString name = QFileInfo(o.recording).completeBaseName().toHtmlEscaped();
  if (!o.ok) {
    bars_->clear();
    summary_->setText(tr("<b>%1: the calibration failed.</b> %2").arg(name, o.error.toHtmlEscaped()));
    return;
  }
  const signal::CalibrationFit& f = o.fit;
  const QString segments = o.accel ? tr("%1 static poses (%2 distinct orientations), reference 1 g")
                                         .arg(f.segments.size())
                                         .arg(f.distinct)
                                   : tr("%1 static period(s) for the biases, %2 rotations (%3 distinct axes), reference "
                                        "%4 deg/s")
                                         .arg(f.staticSegments.size())
                                         .arg(f.segments.size())
                                         .arg(f.distinct)
                                         .arg(o.reference, 0, 'f', 3);
  // The residual figures as `stepfis calibrate` prints them (rms %.4f %, max %.4f %, raw %.3f %).
  summary_->setText(tr("<b>%1</b> (%2 Hz): %3.<br>Residual |u| - reference: estimated rms <b>%4 %</b>, max %5 %; "
                       "with the profile's calibration rms %6 %; raw data rms %7 %; %8 iterations, %9 ms on the worker.")
                        .arg(name)
                        .arg(o.sampleRateHz, 0, 'f', 1)
                        .arg(segments)
                        .arg(f.rmsPercent, 0, 'f', 4)
                        .arg(f.maxAbsPercent, 0, 'f', 4)
                        .arg(o.profileRmsPercent, 0, 'f', 4)
                        .arg(f.rmsPercentBefore, 0, 'f', 3)
                        .arg(f.iterations)
                        .arg(o.seconds * 1000.0, 0, 'f', 1));
  // Per segment in the reference's unit: mg for the accelerometer, deg/s for the gyro.
  const double toUnit = o.accel ? 10.0 * o.reference : o.reference / 100.0;
  std::vector<double> est, prof;
  for (double p : f.residualPercent) est.push_back(p * toUnit);
  for (double p : o.profileResidualPercent) prof.push_back(p * toUnit);
  bars_->setResiduals(std::move(est), std::move(prof), o.accel ? tr("mg") : tr("deg/s"),
                      o.accel ? tr("|u| - 1 g per static pose (mg)") : tr("|u| - rate per rotation (deg/s)"));
}

bool CalibrationPanel::writeToProfile(QString* error) {
  if (!outcome_ || !outcome_->ok) {
    if (error) *error = tr("there is no estimated calibration to write");
    return false;
  }
  signal::SensorCalibration next = session_->writtenCalibration();  // keeps a write still being processed
  (outcome_->accel ? next.accel : next.gyro) = outcome_->fit.calibration;
  return startWrite(next, false, error);
}

bool CalibrationPanel::restorePrevious(QString* error) {
  if (!beforeWrite_) {
    if (error) *error = tr("nothing was written in this session");
    return false;
  }
  return startWrite(*beforeWrite_, true, error);
}

bool CalibrationPanel::startWrite(const signal::SensorCalibration& next, bool restoring, QString* error) {
  QElapsedTimer timer;
  timer.start();
  if (thread_ != nullptr) {
    if (error) *error = tr("a calibration fit is running");
    return false;
  }
  const signal::SensorCalibration before = session_->writtenCalibration();
  if (next == before) {
    if (error) *error = tr("the profile already holds this calibration");
    return false;
  }
  if (!session_->startCalibrationWrite(next, error)) return false;  // the file is unchanged
  // Restore undoes the newest write.
  if (restoring) beforeWrite_.reset();
  else beforeWrite_ = before;
  writing_ = restoring;
  if (outcome_) outcome_->profileCalibration = outcome_->accel ? next.accel : next.gyro;
  fillTable();
  summary_->setText(summary_->text() + tr("<br>Written into %1; processing the recordings again (on a worker) ...")
                                           .arg(QFileInfo(session_->profilePath()).fileName().toHtmlEscaped()));
  updateButtons();
  noteHandler(timer);
  return true;
}

void CalibrationPanel::updateButtons() {
  run_->setEnabled(recordings_->count() > 0 && thread_ == nullptr);
  // Writing what the profile already holds would only process everything again.
  const signal::SensorCalibration& written = session_->writtenCalibration();
  write_->setEnabled(thread_ == nullptr && outcome_ && outcome_->ok &&
                     !((outcome_->accel ? written.accel : written.gyro) == outcome_->fit.calibration));
  restore_->setEnabled(thread_ == nullptr && beforeWrite_.has_value());
}

void CalibrationPanel::finishWrite(bool adopted, const QStringList& failed, double workMs) {
  QElapsedTimer timer;
  timer.start();
  if (!writing_) return;  // not this panel's write
  const bool restoring = *writing_;
  writing_.reset();
  QString note;
  if (!adopted) {
    note = tr("<br>The subject was closed before its recordings were processed again; its profile file holds the "
              "calibration.");
  } else {
    note = restoring ? tr("<br><b>Restored</b> the previous calibration in %1; the recordings were processed again "
                          "(%2 ms on the worker).")
                     : tr("<br><b>Written</b> into %1; the recordings were processed again with it (%2 ms on the "
                          "worker).");
    note = note.arg(QFileInfo(session_->profilePath()).fileName().toHtmlEscaped()).arg(workMs, 0, 'f', 0);
    if (!failed.isEmpty())
      note += tr(" %n recording(s) no longer read and keep their old data.", nullptr, static_cast<int>(failed.size()));
  }
  updateButtons();
  summary_->setText(summary_->text() + note);
  if (adopted) emit profileWritten(restoring);
  noteHandler(timer);
}

}  // namespace stepfis::ui
