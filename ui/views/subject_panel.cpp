#include "views/subject_panel.h"

#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMimeData>
#include <QPushButton>
#include <QGroupBox>
#include <QScrollBar>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "document/subject_session.h"
#include "views/calibration_panel.h"

namespace stepfis::ui {

namespace {
QString num(const std::optional<double>& v, int digits) { return v ? QString::number(*v, 'f', digits) : QStringLiteral("-"); }

// "170.0 cm", or "not given" (a bare "- cm" reads like a value).
QString withUnit(const std::optional<double>& v, int digits, const char* unit) {
  return v ? QString::number(*v, 'f', digits) + QLatin1Char(' ') + QLatin1String(unit) : QObject::tr("not given");
}
QString qs(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

SubjectPanel::SubjectPanel(SubjectSession* session, QWidget* parent) : QWidget(parent), session_(session) {
  setAcceptDrops(true);
  profile_ = new QLabel(this);
  profile_->setTextFormat(Qt::RichText);
  profile_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  profile_->setWordWrap(true);

  table_ = new QTableWidget(0, ColumnCount, this);
  table_->setHorizontalHeaderLabels({tr("Recording"), tr("Kind"), tr("Marker (cm)"), tr("Cadence (Hz)"), tr("Ref. steps"),
                                     tr("Detected"), tr("Distance (m)"), tr("Duration (s)"), tr("Warnings")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->setVisible(false);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setWordWrap(false);  // one line per recording; the tooltip has all the warnings
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) { emit recordingActivated(row); });
  connect(table_, &QTableWidget::itemActivated, this, [this](QTableWidgetItem* item) { emit recordingActivated(item->row()); });

  auto* open = new QPushButton(tr("Open subject..."), this);
  auto* add = new QPushButton(tr("Add recordings..."), this);
  auto* reload = new QPushButton(tr("Reload changed (F5)"), this);
  connect(open, &QPushButton::clicked, this, &SubjectPanel::openRequested);
  connect(add, &QPushButton::clicked, this, &SubjectPanel::addRequested);
  connect(reload, &QPushButton::clicked, this, &SubjectPanel::reloadRequested);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(open);
  buttons->addWidget(add);
  buttons->addWidget(reload);
  buttons->addStretch();
  auto* hint = new QLabel(tr("Drop recordings or vendor files here to add them. Double-click one to plot it."), this);
  hint->setToolTip(tr("A stepfis recording (.csv + .json) is added as it is. A vendor file (Xsens, Movella DOT, APDM, "
                      "Axivity, Shimmer, Sensor Logger, phyphox) is first imported into the subject's folder, as "
                      "'stepfis import' does; an existing recording is never overwritten."));
  buttons->addWidget(hint);

  calibration_ = new CalibrationPanel(session_, this);
  auto* calibrationBox = new QGroupBox(tr("Sensor calibration from the calibration recordings"), this);
  auto* calibrationLayout = new QVBoxLayout(calibrationBox);
  calibrationLayout->addWidget(calibration_);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(table_);
  split->addWidget(calibrationBox);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(profile_);
  layout->addLayout(buttons);
  layout->addWidget(split, 1);

  connect(session_, &SubjectSession::subjectChanged, this, &SubjectPanel::refreshProfile);
  connect(session_, &SubjectSession::trialDataChanged, this, &SubjectPanel::refreshProfile);  // K may be refitted
  connect(session_, &SubjectSession::recordingsChanged, this, &SubjectPanel::refreshRecordings);
  refreshProfile();
  refreshRecordings();
}

void SubjectPanel::refreshProfile() {
  if (!session_->isOpen()) {
    profile_->setText(tr("<b>No subject.</b> File &gt; Open Subject (Ctrl+Shift+O) or <tt>--profile P</tt> opens a "
                         "subject profile (stepfis-profile/1)."));
    return;
  }
  const io::SubjectProfile& p = session_->profile();
  const auto& c = p.calibration;
  const QString cal = tr("accel bias %1/%2/%3 g, scale %4/%5/%6; gyro bias %7/%8/%9 deg/s")
                          .arg(c.accel.bias[0], 0, 'f', 3)
                          .arg(c.accel.bias[1], 0, 'f', 3)
                          .arg(c.accel.bias[2], 0, 'f', 3)
                          .arg(c.accel.scale[0], 0, 'f', 4)
                          .arg(c.accel.scale[1], 0, 'f', 4)
                          .arg(c.accel.scale[2], 0, 'f', 4)
                          .arg(c.gyro.bias[0], 0, 'f', 3)
                          .arg(c.gyro.bias[1], 0, 'f', 3)
                          .arg(c.gyro.bias[2], 0, 'f', 3);
  profile_->setText(
      tr("<b>Subject %1</b> &nbsp; (%2)<br>height %3, mass %4, leg length %5, sample rate %6, mounting %7<br>"
         "model %8<br>calibration: %9<br>Weinberg K = %10 cm/g<sup>1/4</sup>, %11")
          .arg(qs(p.id).toHtmlEscaped(), QDir::toNativeSeparators(session_->profilePath()).toHtmlEscaped(),
               withUnit(p.heightCm, 1, "cm"), withUnit(p.massKg, 1, "kg"), withUnit(p.legLengthCm, 1, "cm"),
               withUnit(p.sampleRateHz, 1, "Hz"),
               p.sensorToBody ? qs(signal::formatSensorToBody(*p.sensorToBody).value_or("?")) : tr("per recording / estimated"),
               p.model.empty() ? tr("(none)") : qs(p.model).toHtmlEscaped(), cal)
          .arg(session_->weinbergK(), 0, 'f', 3)
          .arg(session_->weinbergKSource().toHtmlEscaped()));
}

void SubjectPanel::refreshRecordings() {
  // Keep the selection and scroll position across a reload.
  const QString selected = selectedRecording() >= 0 ? table_->item(selectedRecording(), Name)->text() : QString();
  const int scroll = table_->verticalScrollBar() ? table_->verticalScrollBar()->value() : 0;
  const auto& entries = session_->entries();
  // The column widths once for the whole fill: while ResizeToContents is on,
  // every setItem measures its column again (~100 ms for 24 rows when shown).
  QHeaderView* header = table_->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::Interactive);
  table_->setRowCount(static_cast<int>(entries.size()));
  int reselect = -1;
  for (int r = 0; r < static_cast<int>(entries.size()); ++r) {
    const RecordingEntry& e = entries[static_cast<std::size_t>(r)];
    const auto set = [&](int col, const QString& text, const QString& tip = {}) {
      auto* item = new QTableWidgetItem(text);
      if (col != Name && col != Kind && col != Warnings) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (!tip.isEmpty()) item->setToolTip(tip);
      table_->setItem(r, col, item);
    };
    set(Name, e.name + (e.fromProfile ? QString() : tr(" (added)")), QDir::toNativeSeparators(e.path));
    if (const QString lowMounting = e.lowMountingConfidenceText(); !lowMounting.isEmpty()) {
      QTableWidgetItem* name = table_->item(r, Name);
      name->setIcon(style()->standardIcon(QStyle::SP_MessageBoxWarning));
      name->setToolTip(name->toolTip() + QLatin1Char('\n') + lowMounting);
    }
    set(Kind, qs(std::string(io::recordingKindName(e.info.kind))));
    set(Marker, num(e.info.markerStepLengthCm, 1));
    set(Cadence, num(e.info.cadenceHz, 2));
    QString ref = e.info.referenceStepCount ? QString::number(*e.info.referenceStepCount) : QStringLiteral("-");
    if (e.trial && e.trial->referenceStepCount) ref = QString::number(*e.trial->referenceStepCount);
    set(RefSteps, ref);
    set(Detected, e.trial ? QString::number(e.trial->stepCount())
                          : (e.processedOk ? QString::number(e.processed.steps.size()) : QStringLiteral("-")));
    std::optional<double> dist = e.info.referenceDistanceM;
    if (e.trial && e.trial->referenceDistanceM) dist = e.trial->referenceDistanceM;
    set(Distance, num(dist, 2));
    set(Duration, QString::number(e.durationS, 'f', 1));
    QStringList problems = e.warnings;
    if (!e.trialError.isEmpty()) problems.prepend(tr("not used for fitting: %1").arg(e.trialError));
    else if (!e.processError.isEmpty()) problems.prepend(e.processError);
    set(Warnings, problems.isEmpty() ? QString() : (problems.size() == 1 ? problems.front() : tr("%1: %2").arg(problems.size()).arg(problems.front())),
        problems.join(QLatin1Char('\n')));
    if (!problems.isEmpty()) table_->item(r, Warnings)->setForeground(QColor(170, 90, 0));
    if (e.name == selected || e.name + tr(" (added)") == selected) reselect = r;
  }
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  if (reselect >= 0) table_->selectRow(reselect);
  if (table_->verticalScrollBar()) table_->verticalScrollBar()->setValue(scroll);
}

int SubjectPanel::selectedRecording() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void SubjectPanel::selectRecording(int index) { table_->selectRow(index); }

void SubjectPanel::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void SubjectPanel::dropEvent(QDropEvent* event) {
  QStringList paths;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) paths << url.toLocalFile();
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  emit filesDropped(paths);
}

}  // namespace stepfis::ui
