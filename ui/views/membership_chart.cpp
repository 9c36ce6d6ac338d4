#include "views/membership_chart.h"

#include "views/variable_label.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "models/term_colors.h"

namespace stepfis::ui {

namespace {
constexpr double kHandleRadius = 5.0;
constexpr double kPickRadius = 9.0;
// Drag ids are unique across all charts, so two drags never merge into one undo step.
std::atomic<int> gDragCounter{0};

// Where each parameter's handle sits on the membership axis.
std::optional<double> handleMu(const fis::Term& t, int param) {
  switch (t.shape) {
    case fis::TermShape::Triangle: return param == 1 ? 1.0 : 0.0;
    case fis::TermShape::Trapezoid: return (param == 1 || param == 2) ? 1.0 : 0.0;
    case fis::TermShape::Gaussian: return param == 1 ? 1.0 : std::exp(-0.5);
  }
  return std::nullopt;
}

double handleValue(const fis::Term& t, int param) {
  if (t.shape == fis::TermShape::Gaussian) return param == 1 ? t.params[1] : t.params[1] + t.params[0];
  return t.params[static_cast<std::size_t>(param)];
}

QString niceNumber(double v) { return QString::number(v, 'g', 4); }
}  // namespace

MembershipChart::MembershipChart(QWidget* parent) : QWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setToolTip(tr("Drag a vertex to reshape a term (one undo step per drag).\n"
                "Click a term to select it; Up/Down select, Left/Right shift the selected term."));
}

void MembershipChart::setVariable(const fis::Variable& variable) {
  const bool rangeChanged = variable.min != variable_.min || variable.max != variable_.max;
  variable_ = variable;
  if (selected_ >= variable_.termCount()) selected_ = std::max(0, variable_.termCount() - 1);
  if (rangeChanged) binSamples();
  update();
}

void MembershipChart::setSamples(std::vector<double> values, const QString& what) {
  samples_ = std::move(values);
  samplesWhat_ = what;
  binSamples();
  update();
}

void MembershipChart::binSamples() {
  histogram_.assign(samples_.empty() ? 0 : kHistogramBins, 0);
  rugTicks_ = 0;
  outside_ = 0;
  const double span = variable_.max - variable_.min;
  for (double v : samples_) {
    if (!std::isfinite(v)) continue;
    if (v < variable_.min || v > variable_.max || !(span > 0)) {
      ++outside_;
      continue;
    }
    ++rugTicks_;
    const int bin = std::min(kHistogramBins - 1, static_cast<int>((v - variable_.min) / span * kHistogramBins));
    ++histogram_[static_cast<std::size_t>(bin)];
  }
}

void MembershipChart::setSelectedTerm(int term) {
  if (term == selected_ || term < 0 || term >= variable_.termCount()) return;
  selected_ = term;
  update();
  emit termSelected(term);
}

void MembershipChart::setMarker(double x) {
  hasMarker_ = std::isfinite(x);
  marker_ = x;
  update();
}

QRectF MembershipChart::plotRect() const {
  const QFontMetrics fm(font());
  const double left = fm.horizontalAdvance(QStringLiteral("0.0")) + 12.0;
  const double top = fm.height() + 8.0;
  const double bottom = 2.0 * fm.height() + 8.0 + rugSpace();
  return QRectF(left, top, std::max(10.0, width() - left - 14.0), std::max(10.0, height() - top - bottom));
}

double MembershipChart::toX(double value) const {
  const QRectF r = plotRect();
  const double span = variable_.max - variable_.min;
  return r.left() + (span > 0 ? (value - variable_.min) / span : 0.0) * r.width();
}

double MembershipChart::toY(double mu) const {
  const QRectF r = plotRect();
  return r.bottom() - mu * r.height();
}

double MembershipChart::valueAt(double widgetX) const {
  const QRectF r = plotRect();
  return variable_.min + (widgetX - r.left()) / r.width() * (variable_.max - variable_.min);
}

std::optional<QPointF> MembershipChart::handlePosition(int term, int param) const {
  if (term < 0 || term >= variable_.termCount()) return std::nullopt;
  const fis::Term& t = variable_.terms[static_cast<std::size_t>(term)];
  if (param < 0 || param >= t.parameterCount()) return std::nullopt;
  const auto mu = handleMu(t, param);
  if (!mu) return std::nullopt;
  return QPointF(toX(handleValue(t, param)), toY(*mu));
}

std::optional<MembershipChart::Handle> MembershipChart::handleAt(QPointF pos) const {
  std::optional<Handle> best;
  double bestDist = kPickRadius;
  // The selected term first, so its handles win where terms share a vertex.
  std::vector<int> order;
  if (selected_ < variable_.termCount()) order.push_back(selected_);
  for (int k = 0; k < variable_.termCount(); ++k)
    if (k != selected_) order.push_back(k);
  for (int k : order) {
    const fis::Term& t = variable_.terms[static_cast<std::size_t>(k)];
    for (int p = 0; p < t.parameterCount(); ++p) {
      const auto h = handlePosition(k, p);
      if (!h) continue;
      const double d = std::hypot(h->x() - pos.x(), h->y() - pos.y());
      if (d < bestDist - 0.5) {
        bestDist = d;
        best = Handle{k, p};
      }
    }
  }
  return best;
}

std::array<double, 4> MembershipChart::constrained(const fis::Term& t, int param, double value) const {
  auto p = t.params;
  if (snap_ > 0.0) value = std::round(value / snap_) * snap_;
  if (t.shape == fis::TermShape::Gaussian) {
    if (param == 1) {
      p[1] = std::clamp(value, dragLo_, dragHi_);
    } else {
      const double minSigma = (variable_.max - variable_.min) * 1e-3;
      p[0] = std::max(minSigma, value - p[1]);
    }
    return p;
  }
  p[static_cast<std::size_t>(param)] = std::clamp(value, dragLo_, dragHi_);
  return p;
}

void MembershipChart::paintEvent(QPaintEvent* /*event*/) {
  QPainter g(this);
  g.fillRect(rect(), palette().color(QPalette::Base));
  g.setRenderHint(QPainter::Antialiasing);
  const QRectF r = plotRect();
  paintGrid(g, r);
  paintTitle(g, r);
  paintSamples(g, r);
  paintTerms(g, r);
  paintTermNames(g, r);
  paintMarker(g, r);
  paintDragReadout(g, r);
  if (hasFocus()) {
    g.setPen(QPen(palette().color(QPalette::Highlight), 1.0, Qt::DashLine));
    g.drawRect(rect().adjusted(0, 0, -1, -1));
  }
}

// The frame, the dotted grid and the numbers on both axes; leaves the pen at the text colour.
void MembershipChart::paintGrid(QPainter& g, const QRectF& r) const {
  const QFontMetrics fm(font());
  g.setPen(QPen(palette().color(QPalette::Mid), 1.0));
  g.drawRect(r);
  g.setPen(palette().color(QPalette::Text));
  for (double mu : {0.0, 0.5, 1.0}) {
    const double y = toY(mu);
    g.setPen(QPen(QColor(0, 0, 0, 30), 1.0, Qt::DotLine));
    g.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
    g.setPen(palette().color(QPalette::Text));
    g.drawText(QRectF(0, y - fm.height() / 2.0, r.left() - 4, fm.height()), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(mu, 'f', 1));
  }
  const int ticks = 6;
  for (int i = 0; i <= ticks; ++i) {
    const double v = variable_.min + (variable_.max - variable_.min) * i / ticks;
    const double x = toX(v);
    g.setPen(QPen(QColor(0, 0, 0, 30), 1.0, Qt::DotLine));
    g.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
    g.setPen(palette().color(QPalette::Text));
    g.drawText(QRectF(x - 40, r.bottom() + 2 + rugSpace(), 80, fm.height()), Qt::AlignCenter, niceNumber(v));
  }
}

// The variable's name and unit under the axis, with a count of the samples when there are any.
void MembershipChart::paintTitle(QPainter& g, const QRectF& r) const {
  const QFontMetrics fm(font());
  QString title = variableLabel(variable_);
  if (!samples_.empty()) {
    const int peak = histogram_.empty() ? 0 : *std::max_element(histogram_.begin(), histogram_.end());
    title += tr("   |   %1 %2 (rug, histogram: tallest bar %3)").arg(rugTicks_).arg(samplesWhat_).arg(peak);
    if (outside_ > 0) title += tr(", %1 outside the range").arg(outside_);
  }
  g.drawText(QRectF(r.left(), r.bottom() + fm.height() + 4 + rugSpace(), r.width(), fm.height()), Qt::AlignCenter, title);
}

// The data along the axis: the histogram behind the terms (tallest bar at
// 40 % of the plot height), the rug under the axis.
void MembershipChart::paintSamples(QPainter& g, const QRectF& r) const {
  if (samples_.empty() || histogram_.empty()) return;
  const int peak = *std::max_element(histogram_.begin(), histogram_.end());
  if (peak > 0) {
    const double binW = r.width() / kHistogramBins;
    g.setPen(Qt::NoPen);
    g.setBrush(QColor(90, 110, 140, 60));
    for (int b = 0; b < kHistogramBins; ++b) {
      const int count = histogram_[static_cast<std::size_t>(b)];
      if (count == 0) continue;
      const double h = 0.4 * r.height() * count / peak;
      g.drawRect(QRectF(r.left() + b * binW, r.bottom() - h, binW, h));
    }
    g.setBrush(Qt::NoBrush);
  }
  g.setPen(QPen(QColor(40, 40, 60, 90), 1.0));
  for (double v : samples_) {
    if (!std::isfinite(v) || v < variable_.min || v > variable_.max) continue;
    const double x = toX(v);
    g.drawLine(QPointF(x, r.bottom() + 1.5), QPointF(x, r.bottom() + rugSpace() - 1.0));
  }
}

// Every term clipped to the plot (with room for the handles at mu = 1):
// the unselected ones first, the selected one on top.
void MembershipChart::paintTerms(QPainter& g, const QRectF& r) const {
  g.save();
  g.setClipRect(r.adjusted(-1, -kHandleRadius, 1, 1));
  const int n = variable_.termCount();
  for (int pass = 0; pass < 2; ++pass) {
    for (int k = 0; k < n; ++k) {
      if ((k == selected_) != (pass == 1)) continue;
      paintTerm(g, k);
    }
  }
  g.restore();
}

// Terms are drawn as sampled curves (exact for every shape), the vertices
// added so corners stay sharp.
std::vector<double> MembershipChart::curveAbscissae(const fis::Term& t) const {
  std::vector<double> xs;
  constexpr int kSamples = 240;
  for (int i = 0; i <= kSamples; ++i) xs.push_back(variable_.min + (variable_.max - variable_.min) * i / kSamples);
  if (t.isPiecewiseLinear()) {
    const double eps = (variable_.max - variable_.min) * 1e-9;
    for (int p = 0; p < t.parameterCount(); ++p) {
      xs.push_back(t.params[static_cast<std::size_t>(p)] - eps);
      xs.push_back(t.params[static_cast<std::size_t>(p)] + eps);
    }
  }
  std::sort(xs.begin(), xs.end());
  return xs;
}

// The curve only where the membership is not zero, so the zero line stays the axis.
QPainterPath MembershipChart::termCurve(const fis::Term& t, const std::vector<double>& xs) const {
  QPainterPath path;
  bool started = false;
  double lastMu = 0.0;
  QPointF last;
  for (double x : xs) {
    if (x < variable_.min || x > variable_.max) continue;
    const double mu = t.membership(x);
    const QPointF pt(toX(x), toY(mu));
    if (!started) {
      path.moveTo(pt);
      started = true;
    } else if (mu > 0.0 || lastMu > 0.0) {
      if (path.currentPosition() != last) path.moveTo(last);
      path.lineTo(pt);
    }
    last = pt;
    lastMu = mu;
  }
  return path;
}

// The area under the selected term, in its colour made translucent.
void MembershipChart::paintSelectedFill(QPainter& g, const fis::Term& t, const std::vector<double>& xs,
                                        const QColor& c) const {
  QPainterPath fill;
  fill.moveTo(toX(variable_.min), toY(0));
  for (double x : xs)
    if (x >= variable_.min && x <= variable_.max) fill.lineTo(toX(x), toY(t.membership(x)));
  fill.lineTo(toX(variable_.max), toY(0));
  fill.closeSubpath();
  QColor f = c;
  f.setAlpha(60);
  g.fillPath(fill, f);
}

// One term: the fill if it is selected, its curve, then its handles.
void MembershipChart::paintTerm(QPainter& g, int k) const {
  const fis::Term& t = variable_.terms[static_cast<std::size_t>(k)];
  const std::vector<double> xs = curveAbscissae(t);
  const QPainterPath path = termCurve(t, xs);
  QColor c = termColor(k, variable_.termCount());
  const bool sel = k == selected_;
  if (sel) paintSelectedFill(g, t, xs, c);
  g.setPen(QPen(sel ? c.darker(130) : c, sel ? 3.0 : 1.6));
  g.drawPath(path);
  paintHandles(g, k, c, sel);
  g.setBrush(Qt::NoBrush);
}

// A term's vertices: the one being dragged in red, the selected term's larger and white.
void MembershipChart::paintHandles(QPainter& g, int k, const QColor& c, bool sel) const {
  const fis::Term& t = variable_.terms[static_cast<std::size_t>(k)];
  for (int p = 0; p < t.parameterCount(); ++p) {
    const auto h = handlePosition(k, p);
    if (!h) continue;
    const bool dragged = drag_ && drag_->term == k && drag_->param == p;
    g.setPen(QPen(c.darker(160), 1.2));
    g.setBrush(dragged ? QColor(Qt::red) : (sel ? QColor(Qt::white) : c));
    const double rad = sel ? kHandleRadius : kHandleRadius - 1.5;
    g.drawEllipse(*h, rad, rad);
  }
}

// Term names above their peaks (outside the plot's clip), the selected one in bold.
void MembershipChart::paintTermNames(QPainter& g, const QRectF& r) const {
  const QFontMetrics fm(font());
  const int n = variable_.termCount();
  for (int k = 0; k < n; ++k) {
    const fis::Term& t = variable_.terms[static_cast<std::size_t>(k)];
    const double peak = std::clamp(t.peak(), variable_.min, variable_.max);
    const bool sel = k == selected_;
    QFont f = font();
    f.setBold(sel);
    g.setFont(f);
    g.setPen(sel ? palette().color(QPalette::Text) : termColor(k, n).darker(150));
    g.drawText(QRectF(toX(peak) - 40, r.top() - fm.height() - 2, 80, fm.height()), Qt::AlignCenter,
               QString::fromStdString(t.name));
  }
  g.setFont(font());
}

void MembershipChart::paintMarker(QPainter& g, const QRectF& r) const {
  if (!hasMarker_) return;
  const double x = toX(variable_.clamp(marker_));
  g.setPen(QPen(QColor(200, 0, 0), 1.5, Qt::DashLine));
  g.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()));
}

// While dragging: the dragged parameter and its value in the plot's top right corner.
void MembershipChart::paintDragReadout(QPainter& g, const QRectF& r) const {
  if (!drag_) return;
  const fis::Term& t = variable_.terms[static_cast<std::size_t>(drag_->term)];
  static const char* const kNames[] = {"a", "b", "c", "d"};
  const QString param = t.shape == fis::TermShape::Gaussian
                            ? (drag_->param == 0 ? QStringLiteral("sigma") : QStringLiteral("mean"))
                            : QString::fromLatin1(kNames[drag_->param]);
  const QString text = QStringLiteral("%1.%2 = %3")
                           .arg(QString::fromStdString(t.name), param, niceNumber(handleValue(t, drag_->param)));
  g.setPen(palette().color(QPalette::Text));
  g.drawText(r.adjusted(6, 4, -6, -4), Qt::AlignTop | Qt::AlignRight, text);
}

void MembershipChart::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  const QPointF pos = event->position();
  if (const auto h = handleAt(pos)) {
    drag_ = h;
    dragId_ = ++gDragCounter;
    const fis::Term& t = variable_.terms[static_cast<std::size_t>(h->term)];
    // The allowed interval: between the neighbouring parameters of the same
    // term and within the range (widened if the term already lies beyond it).
    const double cur = handleValue(t, h->param);
    dragLo_ = std::min(variable_.min, cur);
    dragHi_ = std::max(variable_.max, cur);
    if (t.shape != fis::TermShape::Gaussian) {
      if (h->param > 0) dragLo_ = std::max(dragLo_, t.params[static_cast<std::size_t>(h->param - 1)]);
      if (h->param + 1 < t.parameterCount()) dragHi_ = std::min(dragHi_, t.params[static_cast<std::size_t>(h->param + 1)]);
    }
    setSelectedTerm(h->term);
    update();
    return;
  }
  // A click on a curve (or under it) selects the term with the largest membership there.
  const double x = valueAt(pos.x());
  int best = -1;
  double bestMu = 0.0;
  for (int k = 0; k < variable_.termCount(); ++k) {
    const double mu = variable_.terms[static_cast<std::size_t>(k)].membership(x);
    if (mu > bestMu) {
      bestMu = mu;
      best = k;
    }
  }
  if (best >= 0) setSelectedTerm(best);
}

void MembershipChart::mouseMoveEvent(QMouseEvent* event) {
  if (!drag_) {
    setCursor(handleAt(event->position()) ? Qt::OpenHandCursor : Qt::ArrowCursor);
    return;
  }
  const fis::Term& t = variable_.terms[static_cast<std::size_t>(drag_->term)];
  const auto params = constrained(t, drag_->param, valueAt(event->position().x()));
  if (params == t.params) return;
  // Shown at once; the owner applies it to the model and sends the variable back.
  variable_.terms[static_cast<std::size_t>(drag_->term)].params = params;
  update();
  emit termParamsDragged(drag_->term, params, dragId_);
}

void MembershipChart::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !drag_) return QWidget::mouseReleaseEvent(event);
  const int term = drag_->term;
  drag_.reset();
  update();
  emit dragFinished(term);
}

void MembershipChart::nudgeSelected(double delta) {
  if (selected_ < 0 || selected_ >= variable_.termCount()) return;
  const fis::Term& t = variable_.terms[static_cast<std::size_t>(selected_)];
  auto p = t.params;
  if (t.shape == fis::TermShape::Gaussian) {
    p[1] += delta;
  } else {
    for (int i = 0; i < t.parameterCount(); ++i) p[static_cast<std::size_t>(i)] += delta;
  }
  emit termParamsDragged(selected_, p, 0);
}

void MembershipChart::keyPressEvent(QKeyEvent* event) {
  const double step = (variable_.max - variable_.min) * (event->modifiers() & Qt::ShiftModifier ? 0.1 : 0.01);
  switch (event->key()) {
    case Qt::Key_Up: setSelectedTerm(std::min(selected_ + 1, variable_.termCount() - 1)); break;
    case Qt::Key_Down: setSelectedTerm(std::max(selected_ - 1, 0)); break;
    case Qt::Key_Left: nudgeSelected(-step); break;
    case Qt::Key_Right: nudgeSelected(step); break;
    default: QWidget::keyPressEvent(event); return;
  }
  event->accept();
}

}  // namespace stepfis::ui
