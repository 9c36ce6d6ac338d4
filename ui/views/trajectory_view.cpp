#include "views/trajectory_view.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPlainTextEdit>
#include <QSplitter>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "document/model_document.h"
#include "document/subject_session.h"
#include "models/term_colors.h"
#include "models/trajectory_model.h"
#include "views/nice_step.h"
#include "views/time_series_chart.h"

namespace stepfis::ui {

namespace {
const QColor kTrack(40, 40, 40);
const QColor kTruth(120, 120, 120);
const QColor kStart(0, 150, 60);
const QColor kEnd(200, 30, 30);
const QColor kSaturated(230, 0, 0);

QString fixed(double v, int digits) { return QString::number(v, 'f', digits); }
}  // namespace

// ---------------------------------------------------------------- TrackPlot

TrackPlot::TrackPlot(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setToolTip(
      tr("The PDR track: x along the initial heading, y to its left, equal scales. Wheel or +/- zooms, "
         "drag or the arrow keys pan, Home or double-click resets."));
  message_ = tr("No recording selected: open a subject and pick a walk.");
}

void TrackPlot::clear(const QString& message) {
  markers_.clear();
  track_.clear();
  truth_.clear();
  closedLoop_ = false;
  message_ = message;
  update();
}

void TrackPlot::setTrack(const pdr::PdrResult& r, const std::optional<TruePath>& truth) {
  markers_.clear();
  track_.clear();
  truth_.clear();
  message_.clear();
  closedLoop_ = r.closedLoop;
  track_.reserve(r.steps.size() + 1);
  track_.emplace_back(0.0, 0.0);
  for (const pdr::PdrStep& s : r.steps) {
    markers_.push_back({s.x, s.y, s.lengthCm, s.features.tEnd, s.gyroSaturated});
    track_.emplace_back(s.x, s.y);
  }
  if (truth)
    for (const TruePathPoint& p : truth->points) truth_.emplace_back(p.x, p.y);
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  for (const auto* pts : {&track_, &truth_})
    for (const QPointF& p : *pts) {
      x0 = std::min(x0, p.x());
      x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y());
      y1 = std::max(y1, p.y());
    }
  const double pad = 0.06 * std::max({x1 - x0, y1 - y0, 1.0});
  data_ = QRectF(QPointF(x0 - pad, y0 - pad), QPointF(x1 + pad, y1 + pad));
  resetView();
}

void TrackPlot::setColourBy(ColourBy by) {
  colourBy_ = by;
  update();
}

void TrackPlot::resetView() {
  centre_ = data_.center();
  zoom_ = 1.0;
  update();
}

qsizetype TrackPlot::saturatedMarkerCount() const noexcept {
  return std::count_if(markers_.begin(), markers_.end(), [](const Marker& m) { return m.saturated; });
}

std::optional<QPointF> TrackPlot::endPoint() const {
  if (track_.empty()) return std::nullopt;
  return track_.back();
}

std::pair<double, double> TrackPlot::colourRange() const noexcept {
  if (markers_.empty()) return {0.0, 1.0};
  double lo = INFINITY, hi = -INFINITY;
  for (const Marker& m : markers_) {
    const double v = colourBy_ == ColourBy::StepLength ? m.lengthCm : m.t;
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi >= lo)) return {0.0, 1.0};
  if (hi - lo < 1e-9) return {lo - 0.5, hi + 0.5};
  return {lo, hi};
}

QRectF TrackPlot::plotRect() const {
  const QFontMetrics fm(font());
  const double left = fm.horizontalAdvance(QStringLiteral("-000")) + fm.height() + 12.0;
  const double bottom = 2.0 * fm.height() + 10.0;
  const double right = 78.0;  // colour bar
  return QRectF(left, 8.0, std::max(10.0, width() - left - right), std::max(10.0, height() - 8.0 - bottom));
}

double TrackPlot::scale() const {
  const QRectF r = plotRect();
  const double w = std::max(data_.width(), 1e-6), h = std::max(data_.height(), 1e-6);
  return std::min(r.width() / w, r.height() / h) * zoom_;  // equal scales: the tighter axis decides
}

QPointF TrackPlot::toWidget(QPointF m) const {
  const QRectF r = plotRect();
  const double s = scale();
  return {r.center().x() + (m.x() - centre_.x()) * s, r.center().y() - (m.y() - centre_.y()) * s};
}

void TrackPlot::zoomAbout(double factor, QPointF widgetPos) {
  const QRectF r = plotRect();
  const double s = scale();
  // Keep the point under the cursor where it is.
  const QPointF at(centre_.x() + (widgetPos.x() - r.center().x()) / s,
                   centre_.y() - (widgetPos.y() - r.center().y()) / s);
  zoom_ = std::clamp(zoom_ * factor, 0.2, 200.0);
  const double s2 = scale();
  centre_ = QPointF(at.x() - (widgetPos.x() - r.center().x()) / s2, at.y() + (widgetPos.y() - r.center().y()) / s2);
  update();
}

void TrackPlot::paintEvent(QPaintEvent* /*event*/) {
  QPainter g(this);
  g.fillRect(rect(), palette().color(QPalette::Window));
  if (track_.empty()) {
    g.setPen(palette().color(QPalette::Text));
    g.drawText(rect().adjusted(10, 10, -10, -10), Qt::AlignCenter | Qt::TextWordWrap, message_);
    return;
  }
  const QRectF r = plotRect();
  g.fillRect(r, Qt::white);
  g.setRenderHint(QPainter::Antialiasing);
  paintGrid(g, r);
  paintAxisTitles(g, r);

  // The data, clipped to the plot, bottom layer first.
  g.save();
  g.setClipRect(r);
  paintTruePath(g);
  paintTrackAndMarkers(g);
  paintStartAndEnd(g);
  g.restore();

  g.setRenderHint(QPainter::Antialiasing, false);
  g.setPen(palette().color(QPalette::Text));
  g.setBrush(Qt::NoBrush);
  g.drawRect(r);
  paintLegend(g, r);
  paintColourBar(g, r);
}

// Grid and tick labels, the same step on both axes (equal scales).
void TrackPlot::paintGrid(QPainter& g, const QRectF& r) const {
  const QFontMetrics fm(font());
  const double s = scale();
  const double spanX = r.width() / s, spanY = r.height() / s;
  const double step = niceTickStep(std::max(spanX, spanY), 8.0);
  const double xLo = centre_.x() - spanX / 2, xHi = centre_.x() + spanX / 2;
  const double yLo = centre_.y() - spanY / 2, yHi = centre_.y() + spanY / 2;
  const int digits = step < 1.0 ? 1 : 0;
  g.setPen(QPen(QColor(225, 225, 225), 1.0));
  for (double x = std::ceil(xLo / step) * step; x <= xHi; x += step) {
    const double px = toWidget({x, 0}).x();
    g.setPen(QPen(QColor(225, 225, 225), 1.0));
    g.drawLine(QPointF(px, r.top()), QPointF(px, r.bottom()));
    g.setPen(palette().color(QPalette::Text));
    g.drawText(QRectF(px - 30, r.bottom() + 4, 60, fm.height()), Qt::AlignCenter, fixed(x, digits));
  }
  for (double y = std::ceil(yLo / step) * step; y <= yHi; y += step) {
    const double py = toWidget({0, y}).y();
    g.setPen(QPen(QColor(225, 225, 225), 1.0));
    g.drawLine(QPointF(r.left(), py), QPointF(r.right(), py));
    g.setPen(palette().color(QPalette::Text));
    g.drawText(QRectF(0, py - fm.height() / 2.0, r.left() - 6, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               fixed(y, digits));
  }
}

void TrackPlot::paintAxisTitles(QPainter& g, const QRectF& r) const {
  const QFontMetrics fm(font());
  g.setPen(palette().color(QPalette::Text));
  g.drawText(QRectF(r.left(), r.bottom() + fm.height() + 6, r.width(), fm.height()), Qt::AlignCenter,
             tr("x along the initial heading (m)"));
  g.save();
  g.translate(fm.height() / 2.0 + 2, r.center().y());
  g.rotate(-90);
  g.drawText(QRectF(-r.height() / 2, -fm.height() / 2.0, r.height(), fm.height()), Qt::AlignCenter,
             tr("y, to the left (m)"));
  g.restore();
}

// The true path under everything.
void TrackPlot::paintTruePath(QPainter& g) const {
  if (truth_.size() <= 1) return;
  QPainterPath p(toWidget(truth_.front()));
  for (std::size_t k = 1; k < truth_.size(); ++k) p.lineTo(toWidget(truth_[k]));
  g.setPen(QPen(kTruth, 2.2, Qt::DashLine));
  g.setBrush(Qt::NoBrush);
  g.drawPath(p);
}

// The loop-closure gap, the track and one marker per step.
void TrackPlot::paintTrackAndMarkers(QPainter& g) const {
  // The loop-closure gap: where the track should have come back to.
  if (closedLoop_ && track_.size() > 1) {
    g.setPen(QPen(kEnd, 1.2, Qt::DotLine));
    g.drawLine(toWidget(track_.back()), toWidget(track_.front()));
  }
  {
    QPainterPath p(toWidget(track_.front()));
    for (std::size_t k = 1; k < track_.size(); ++k) p.lineTo(toWidget(track_[k]));
    g.setPen(QPen(kTrack, 1.1));
    g.drawPath(p);
  }
  const auto [lo, hi] = colourRange();
  const double radius = std::clamp(0.25 * scale(), 2.5, 5.0);  // about a quarter metre, within limits
  for (const Marker& m : markers_) {
    const double v = colourBy_ == ColourBy::StepLength ? m.lengthCm : m.t;
    g.setBrush(scaleColor((v - lo) / (hi - lo)));
    g.setPen(m.saturated ? QPen(kSaturated, 2.0) : QPen(QColor(30, 30, 30), 0.6));
    g.drawEllipse(toWidget({m.x, m.y}), radius, radius);
  }
}

// Start (square) and end (diamond), drawn last so they stay visible.
void TrackPlot::paintStartAndEnd(QPainter& g) const {
  const QPointF start = toWidget(track_.front());
  const QPointF end = toWidget(track_.back());
  g.setPen(QPen(Qt::black, 1.0));
  g.setBrush(kStart);
  g.drawRect(QRectF(start - QPointF(6, 6), QSizeF(12, 12)));
  g.setBrush(kEnd);
  const QPointF diamond[4] = {end + QPointF(0, -8), end + QPointF(8, 0), end + QPointF(0, 8), end + QPointF(-8, 0)};
  g.drawPolygon(diamond, 4);
  g.setPen(palette().color(QPalette::Text));
  g.drawText(start + QPointF(9, 16), tr("start"));
  g.drawText(end + QPointF(10, -8), tr("end"));
}

// Legend, top left inside the plot.
void TrackPlot::paintLegend(QPainter& g, const QRectF& r) const {
  const QFontMetrics fm(font());
  QStringList lines{tr("PDR track, one dot per step")};
  if (!truth_.empty()) lines << tr("true path (simulator)");
  if (closedLoop_) lines << tr("loop-closure gap (end to start)");
  if (saturatedMarkerCount() > 0) lines << tr("gyro saturated during the step");
  const double w = 14 + 22 + [&] {
    int m = 0;
    for (const QString& l : lines) m = std::max(m, fm.horizontalAdvance(l));
    return m;
  }();
  const QRectF box(r.left() + 6, r.top() + 6, w, static_cast<double>(lines.size()) * (fm.height() + 2) + 6);
  g.fillRect(box, QColor(255, 255, 255, 220));
  g.setPen(QColor(160, 160, 160));
  g.drawRect(box);
  g.setRenderHint(QPainter::Antialiasing);
  double y = box.top() + 3 + fm.height() / 2.0;
  const double x0 = box.left() + 6, x1 = x0 + 22;
  int k = 0;
  const auto entry = [&](const QPen& pen, bool dot) {
    g.setPen(pen);
    g.drawLine(QPointF(x0, y), QPointF(x1, y));
    if (dot) {
      g.setBrush(scaleColor(0.6));
      g.setPen(QPen(QColor(30, 30, 30), 0.6));
      g.drawEllipse(QPointF((x0 + x1) / 2, y), 3.5, 3.5);
    }
    g.setPen(palette().color(QPalette::Text));
    g.drawText(QPointF(x1 + 6, y + fm.ascent() / 2.0 - 1), lines[k++]);
    y += fm.height() + 2;
  };
  entry(QPen(kTrack, 1.1), true);
  if (!truth_.empty()) entry(QPen(kTruth, 2.2, Qt::DashLine), false);
  if (closedLoop_) entry(QPen(kEnd, 1.2, Qt::DotLine), false);
  if (saturatedMarkerCount() > 0) {
    g.setPen(QPen(kSaturated, 2.0));
    g.setBrush(Qt::NoBrush);
    g.drawEllipse(QPointF((x0 + x1) / 2, y), 4, 4);
    g.setPen(palette().color(QPalette::Text));
    g.drawText(QPointF(x1 + 6, y + fm.ascent() / 2.0 - 1), lines[k++]);
  }
  g.setRenderHint(QPainter::Antialiasing, false);
}

// Colour bar right of the plot, with its range and what it shows.
void TrackPlot::paintColourBar(QPainter& g, const QRectF& r) const {
  const QFontMetrics fm(font());
  const auto [lo, hi] = colourRange();
  const QRectF bar(r.right() + 12, r.top(), 14, r.height());
  for (int k = 0; k < static_cast<int>(bar.height()); ++k) {
    g.setPen(scaleColor(1.0 - k / bar.height()));
    g.drawLine(QPointF(bar.left(), bar.top() + k), QPointF(bar.right(), bar.top() + k));
  }
  g.setPen(palette().color(QPalette::Text));
  g.setBrush(Qt::NoBrush);
  g.drawRect(bar);
  const int barDigits = colourBy_ == ColourBy::StepLength ? 1 : 0;
  g.drawText(QRectF(bar.right() + 3, bar.top() - 2, 60, fm.height()), Qt::AlignLeft, fixed(hi, barDigits));
  g.drawText(QRectF(bar.right() + 3, bar.bottom() - fm.height() + 2, 60, fm.height()), Qt::AlignLeft,
             fixed(lo, barDigits));
  g.save();
  g.translate(bar.right() + 14 + fm.height() / 2.0, bar.center().y());
  g.rotate(90);
  g.drawText(QRectF(-bar.height() / 2, -fm.height() / 2.0, bar.height(), fm.height()), Qt::AlignCenter,
             colourBy_ == ColourBy::StepLength ? tr("step length (cm)") : tr("time at the step's end (s)"));
  g.restore();
}

void TrackPlot::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0 || track_.empty()) return;
  zoomAbout(std::pow(1.25, steps), event->position());
  event->accept();
}

void TrackPlot::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) dragFrom_ = event->position();
}

void TrackPlot::mouseMoveEvent(QMouseEvent* event) {
  if (!dragFrom_ || !(event->buttons() & Qt::LeftButton)) return;
  const QPointF d = event->position() - *dragFrom_;
  dragFrom_ = event->position();
  const double s = scale();
  centre_ -= QPointF(d.x() / s, -d.y() / s);
  update();
}

void TrackPlot::mouseDoubleClickEvent(QMouseEvent* /*event*/) { resetView(); }

void TrackPlot::keyPressEvent(QKeyEvent* event) {
  const QRectF r = plotRect();
  const double panM = 0.1 * r.width() / scale();
  switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      zoomAbout(1.25, r.center());
      break;
    case Qt::Key_Minus:
      zoomAbout(0.8, r.center());
      break;
    case Qt::Key_Left:
      centre_ -= QPointF(panM, 0);
      update();
      break;
    case Qt::Key_Right:
      centre_ += QPointF(panM, 0);
      update();
      break;
    case Qt::Key_Up:
      centre_ += QPointF(0, panM);
      update();
      break;
    case Qt::Key_Down:
      centre_ -= QPointF(0, panM);
      update();
      break;
    case Qt::Key_Home:
      resetView();
      break;
    default:
      QWidget::keyPressEvent(event);
      return;
  }
  event->accept();
}

// ----------------------------------------------------------- TrajectoryView

TrajectoryView::TrajectoryView(ModelDocument* doc, SubjectSession* session, QWidget* parent)
    : QWidget(parent), doc_(doc), session_(session), model_(new TrajectoryModel(doc, session, this)) {
  box_ = new QComboBox(this);
  box_->setMinimumContentsLength(24);
  box_->setToolTip(tr("The walk whose track is drawn (follows the subject panel and the recording view)"));
  colour_ = new QComboBox(this);
  colour_->addItems({tr("step length"), tr("time")});
  colour_->setToolTip(tr("What the step markers' colour shows"));
  state_ = new QLabel(this);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* top = new QHBoxLayout;
  auto* recLabel = new QLabel(tr("Wal&k:"), this);
  recLabel->setBuddy(box_);
  auto* colLabel = new QLabel(tr("Colour b&y:"), this);
  colLabel->setBuddy(colour_);
  top->addWidget(recLabel);
  top->addWidget(box_);
  top->addWidget(colLabel);
  top->addWidget(colour_);
  top->addWidget(state_, 1);

  plot_ = new TrackPlot(this);
  heading_ = new TimeSeriesChart(tr("Heading (deg, left positive; shaded: standing)"), tr("time (s)"), tr("deg"), this);
  heading_->setLegendAlignment(Qt::AlignBottom);  // beside it, its long names take half the plot's width
  warnings_ = new QPlainTextEdit(this);
  warnings_->setReadOnly(true);
  warnings_->setMaximumBlockCount(200);
  warnings_->setMaximumHeight(6 * warnings_->fontMetrics().height());
  warnings_->setPlaceholderText(
      tr("The PDR's warnings (bias, saturation, a start that was not straight) appear here."));
  auto* help =
      new QLabel(tr("The PDR of the paper (section 4.3): gyro bias from the standing before the walk, heading from the "
                    "level-frame yaw rate (Eq. 8), one heading per step, each step's length from the current model. "
                    "It reruns after every edit. x is along the mean heading of the first 4 steps. Same numbers as "
                    "<tt>stepfis pdr RECORDING --profile P --model M</tt>."),
                 this);
  help->setWordWrap(true);

  auto* right = new QWidget(this);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(heading_, 1);
  rightLayout->addWidget(new QLabel(tr("Warnings:"), right));
  rightLayout->addWidget(warnings_);
  rightLayout->addWidget(help);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(plot_);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setSizes({760, 560});

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(summary_);
  layout->addWidget(split, 1);

  connect(box_, &QComboBox::activated, this, [this](int i) { model_->setRecording(box_->itemData(i).toInt()); });
  connect(colour_, &QComboBox::currentIndexChanged, this,
          [this](int i) { plot_->setColourBy(i == 1 ? TrackPlot::ColourBy::Time : TrackPlot::ColourBy::StepLength); });
  connect(model_, &TrajectoryModel::resultChanged, this, &TrajectoryView::showResult);
  connect(model_, &TrajectoryModel::busyChanged, this,
          [this](bool busy) { state_->setText(busy ? tr("<i>updating...</i>") : QString()); });
  connect(session_, &SubjectSession::recordingsChanged, this, &TrajectoryView::rebuildList);
  connect(session_, &SubjectSession::subjectChanged, this, &TrajectoryView::rebuildList);
  rebuildList();
  showResult();
}

int TrajectoryView::currentRecording() const noexcept { return model_->recording(); }

void TrajectoryView::rebuildList() {
  const int keep = model_->recording();
  box_->clear();
  int firstWalk = -1;
  const auto& entries = session_->entries();
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (!entries[k].isWalk()) continue;
    box_->addItem(entries[k].name, static_cast<int>(k));
    // A closed course shows the most; prefer it as the first view.
    if (firstWalk < 0 || (entries[k].info.closedLoop && !entries[static_cast<std::size_t>(firstWalk)].info.closedLoop))
      firstWalk = static_cast<int>(k);
  }
  const int want =
      keep >= 0 && keep < static_cast<int>(entries.size()) && entries[static_cast<std::size_t>(keep)].isWalk()
          ? keep
          : firstWalk;
  const int row = box_->findData(want);
  if (row >= 0) box_->setCurrentIndex(row);
  if (want != model_->recording()) model_->setRecording(want);
}

void TrajectoryView::showRecording(int entryIndex) {
  const auto& entries = session_->entries();
  if (entryIndex >= 0 &&
      (entryIndex >= static_cast<int>(entries.size()) || !entries[static_cast<std::size_t>(entryIndex)].isWalk()))
    return;  // calibration and static recordings have no track
  const int row = box_->findData(entryIndex);
  if (row >= 0) box_->setCurrentIndex(row);
  if (entryIndex != model_->recording()) model_->setRecording(entryIndex);
}

void TrajectoryView::showResult() {
  QElapsedTimer clock;
  clock.start();
  const auto& res = model_->result();
  warnings_->clear();
  heading_->clear();
  if (!res) {
    plot_->clear(session_->isOpen() ? tr("The subject has no walk recordings.")
                                    : tr("No subject open (File > Open Subject): the track needs a walk recording."));
    summary_->setText(QString());
    lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    return;
  }
  if (!res->pdr) {
    plot_->clear(tr("%1: no track.\n%2").arg(res->name, res->error));
    summary_->setText(tr("<b>%1</b>: %2").arg(res->name.toHtmlEscaped(), res->error.toHtmlEscaped()));
    lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    return;
  }
  const pdr::PdrResult& r = *res->pdr;
  plot_->setTrack(r, res->truth);
  showSummary(*res);
  showHeading(r);
  showWarnings(r);
  lastUpdateMs_ = static_cast<double>(clock.nsecsElapsed()) / 1e6;
}

void TrajectoryView::showSummary(const TrajectoryResult& res) {
  const pdr::PdrResult& r = *res.pdr;
  QStringList parts;
  parts << tr("<b>%1</b>: %2 steps").arg(res.name.toHtmlEscaped()).arg(r.steps.size());
  if (r.referenceStepCount) parts.back() += tr(" (reference %1)").arg(*r.referenceStepCount);
  parts << tr("distance %1 m").arg(r.distanceM, 0, 'f', 2);
  if (r.distanceErrorPercent && r.referenceDistanceM)
    parts.back() += tr(" (reference %1 m, error %2 %)")
                        .arg(*r.referenceDistanceM, 0, 'f', 2)
                        .arg(*r.distanceErrorPercent, 0, 'f', 2);
  parts << tr("end (%1, %2) m").arg(r.endX, 0, 'f', 2).arg(r.endY, 0, 'f', 2);
  if (r.loopClosureM)
    parts << tr("loop closure %1 m (%2 %)")
                 .arg(*r.loopClosureM, 0, 'f', 2)
                 .arg(r.loopClosurePercent.value_or(0.0), 0, 'f', 2);
  parts << tr("heading change %1 deg").arg(r.headingChangeDeg, 0, 'f', 1);
  if (res.truth && !res.truth->stepEnds.empty()) {
    const TruePathPoint& e = res.truth->stepEnds.back();
    parts << tr("true end (%1, %2) m, PDR end off by %3 m")
                 .arg(e.x, 0, 'f', 2)
                 .arg(e.y, 0, 'f', 2)
                 .arg(std::hypot(r.endX - e.x, r.endY - e.y), 0, 'f', 2);
  }
  summary_->setText(parts.join(QStringLiteral("; ")) + QStringLiteral("<br><small>") +
                    tr("%1; gyro bias: %2; %3; computed in %4 ms off the GUI thread")
                        .arg(QString::fromStdString(r.lengthModel).toHtmlEscaped(),
                             r.biasSource == pdr::BiasSource::StaticStart ? tr("from the standing before the walk")
                                                                          : tr("not estimated (see the warnings)"),
                             res.truthNote.toHtmlEscaped())
                        .arg(res.runMs, 0, 'f', 0) +
                    QStringLiteral("</small>"));
}

// Heading against time: the per-sample trace (thinned to ~1500 points) and the per-step means.
void TrajectoryView::showHeading(const pdr::PdrResult& r) {
  QList<QPointF> trace, steps;
  const std::size_t every = std::max<std::size_t>(1, r.headingTrace.size() / 1500);
  std::vector<std::pair<double, double>> standing;
  double standStart = -1.0;
  for (std::size_t k = 0; k < r.headingTrace.size(); ++k) {
    const pdr::HeadingSample& h = r.headingTrace[k];
    if (k % every == 0) trace << QPointF(h.t, h.headingDeg);
    if (h.isStatic && standStart < 0) standStart = h.t;
    if (!h.isStatic && standStart >= 0) {
      standing.emplace_back(standStart, h.t);
      standStart = -1.0;
    }
  }
  if (standStart >= 0 && !r.headingTrace.empty()) standing.emplace_back(standStart, r.headingTrace.back().t);
  std::vector<double> saturated;
  for (const pdr::PdrStep& s : r.steps) {
    steps << QPointF(0.5 * (s.features.tStart + s.features.tEnd), s.headingDeg);
    if (s.gyroSaturated) saturated.push_back(s.features.tEnd);
  }
  heading_->addSeries(tr("heading (per sample)"), trace, QColor(40, 80, 200));
  heading_->addSeries(tr("step heading (mean over the step)"), steps, QColor(200, 90, 0));
  heading_->setShading(std::move(standing), QColor(120, 120, 120, 55));
  heading_->setMarkers(std::move(saturated), kSaturated);
  heading_->resetZoom();
}

void TrajectoryView::showWarnings(const pdr::PdrResult& r) {
  QStringList w;
  for (const std::string& s : r.warnings) w << QString::fromStdString(s);
  warnings_->setPlainText(w.isEmpty() ? tr("(none)") : w.join(QLatin1Char('\n')));
}

}  // namespace stepfis::ui
