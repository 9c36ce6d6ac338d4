#include "views/rule_viewer.h"

#include "views/variable_label.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPainterPath>
#include <QScrollArea>
#include <QShowEvent>
#include <QStringList>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "document/model_document.h"
#include "fis/centroid.h"
#include "models/term_colors.h"
#include "views/heat_map_view.h"

namespace stepfis::ui {

namespace {
constexpr int kRowHeight = 26;     // at least; taller rows when there is room
constexpr int kMaxRowHeight = 64;  // four firing rules would otherwise fill a tenth of the panel
constexpr int kHeaderHeight = 22;
constexpr int kLabelWidth = 104;  // "VL & VW -> MS" fits
// Firing below this is rounding noise (a neighbour's membership at a term's
// peak is 0 up to 1e-16): shown and counted as not firing.
constexpr double kFires = 1e-9;

// A membership function in `box` over [lo, hi]; `clip` (>= 0) fills it up to that level.
void drawTerm(QPainter& g, const QRectF& box, const fis::Term* term, double lo, double hi, double clip,
              const QColor& color, double marker) {
  g.setPen(QPen(QColor(0, 0, 0, 60), 1.0));
  g.setBrush(Qt::NoBrush);
  g.drawRect(box);
  if (term != nullptr) {
    constexpr int kSamples = 80;
    QPainterPath curve, fill;
    fill.moveTo(box.left(), box.bottom());
    for (int i = 0; i <= kSamples; ++i) {
      const double x = lo + (hi - lo) * i / kSamples;
      const double mu = term->membership(x);
      const QPointF p(box.left() + box.width() * i / kSamples, box.bottom() - mu * box.height());
      if (i == 0) curve.moveTo(p);
      else curve.lineTo(p);
      fill.lineTo(box.left() + box.width() * i / kSamples, box.bottom() - std::min(mu, std::max(clip, 0.0)) * box.height());
    }
    fill.lineTo(box.right(), box.bottom());
    fill.closeSubpath();
    if (clip > 0) {
      QColor f = color;
      f.setAlpha(170);
      g.fillPath(fill, f);
    }
    g.setPen(QPen(color.darker(140), 1.0));
    g.drawPath(curve);
  }
  if (std::isfinite(marker)) {
    const double x = box.left() + (marker - lo) / (hi - lo) * box.width();
    g.setPen(QPen(QColor(200, 0, 0), 1.2));
    g.drawLine(QPointF(x, box.top()), QPointF(x, box.bottom()));
  }
}
}  // namespace

RuleViewerCanvas::RuleViewerCanvas(QWidget* parent) : QWidget(parent) { setAttribute(Qt::WA_OpaquePaintEvent); }

void RuleViewerCanvas::setContent(const fis::Engine& engine, const std::optional<fis::Evaluation>& evaluation, bool onlyFiring) {
  engine_ = engine;
  eval_ = evaluation;
  onlyFiring_ = onlyFiring;
  updateGeometry();
  setMinimumHeight(sizeHint().height());
  update();
}

std::vector<int> RuleViewerCanvas::shownRules() const {
  std::vector<int> rules;
  for (int r = 0; r < static_cast<int>(engine_.rules.size()); ++r) {
    if (onlyFiring_ && eval_ && eval_->firing[static_cast<std::size_t>(r)] < kFires) continue;
    rules.push_back(r);
  }
  return rules;
}

QSize RuleViewerCanvas::sizeHint() const {
  const int rows = static_cast<int>(shownRules().size()) + 2;  // + aggregate (double height)
  return {640, kHeaderHeight + rows * kRowHeight + 24};
}

// "L & SW -> M": the rule's antecedent terms and its consequent ("-" for an
// input the rule does not test, "|" for OR, "not" for a negated term).
QString RuleViewerCanvas::ruleInWords(const fis::Rule& rule) const {
  QStringList parts;
  for (int c = 0; c < engine_.inputCount(); ++c) {
    const fis::Antecedent& a = rule.antecedents[static_cast<std::size_t>(c)];
    if (a.term < 0) {
      parts << QStringLiteral("-");
      continue;
    }
    const QString name = QString::fromStdString(engine_.inputs[static_cast<std::size_t>(c)].terms[static_cast<std::size_t>(a.term)].name);
    parts << (a.negated ? QStringLiteral("not ") + name : name);
  }
  const QString out = QString::fromStdString(engine_.output.terms[static_cast<std::size_t>(rule.outputTerm)].name);
  const QString joint = rule.connective == fis::Connective::Or ? QStringLiteral(" | ") : QStringLiteral(" & ");
  return parts.join(joint) + QStringLiteral(" \u2192 ") + out;
}

// The rows share the height the canvas is given (the scroll area stretches it
// to the viewport), between kRowHeight and kMaxRowHeight.
double RuleViewerCanvas::rowHeight() const {
  const int rows = static_cast<int>(shownRules().size()) + 2;  // + aggregate (double height)
  const double room = (height() - kHeaderHeight - 24.0) / rows;
  return std::clamp(room, static_cast<double>(kRowHeight), static_cast<double>(kMaxRowHeight));
}

void RuleViewerCanvas::paintEvent(QPaintEvent* /*event*/) {
  QPainter g(this);
  g.fillRect(rect(), palette().color(QPalette::Base));
  g.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm(font());
  if (!eval_) {
    g.setPen(palette().color(QPalette::Text));
    g.drawText(rect(), Qt::AlignCenter, tr("The model is not valid: nothing to show (see the Validation panel)."));
    return;
  }
  const int nIn = engine_.inputCount();
  const int cols = nIn + 1;
  const double gap = 8.0;
  const double rowH = rowHeight();
  const double colW = (width() - kLabelWidth - gap * (cols + 1)) / cols;
  const auto colLeft = [&](int c) { return kLabelWidth + gap + c * (colW + gap); };

  // Header: variable names and the input values.
  g.setPen(palette().color(QPalette::Text));
  for (int c = 0; c < cols; ++c) {
    const fis::Variable& v = c < nIn ? engine_.inputs[static_cast<std::size_t>(c)] : engine_.output;
    const QString value = c < nIn ? QString::number(eval_->inputsUsed[static_cast<std::size_t>(c)], 'f', 2)
                                  : QString::number(eval_->value, 'f', 1);
    g.drawText(QRectF(colLeft(c), 0, colW, kHeaderHeight), Qt::AlignCenter,
               QStringLiteral("%1 = %2 %3").arg(QString::fromStdString(v.name), value, QString::fromStdString(v.unit)));
  }

  double y = kHeaderHeight;
  const int nOut = engine_.output.termCount();
  for (int r : shownRules()) {
    const fis::Rule& rule = engine_.rules[static_cast<std::size_t>(r)];
    const double w = eval_->firing[static_cast<std::size_t>(r)];
    g.setPen(w >= kFires ? palette().color(QPalette::Text) : palette().color(QPalette::PlaceholderText));
    // Rule number and firing strength; the rule in term names below when the row has room.
    QString label = QStringLiteral("%1: %2").arg(r + 1).arg(w, 0, 'f', 2);
    if (rowH - 3 >= 2 * fm.height()) label += QLatin1Char('\n') + ruleInWords(rule);
    g.drawText(QRectF(0, y, kLabelWidth, rowH - 3), Qt::AlignLeft | Qt::AlignVCenter, label);
    for (int c = 0; c < nIn; ++c) {
      const fis::Variable& v = engine_.inputs[static_cast<std::size_t>(c)];
      const int t = rule.antecedents[static_cast<std::size_t>(c)].term;
      const fis::Term* term = t >= 0 ? &v.terms[static_cast<std::size_t>(t)] : nullptr;
      const double x = eval_->inputsUsed[static_cast<std::size_t>(c)];
      const double mu = term != nullptr ? term->membership(x) : 0.0;
      drawTerm(g, QRectF(colLeft(c), y, colW, rowH - 3), term, v.min, v.max, mu, termColor(t, v.termCount()), x);
    }
    const fis::Term& out = engine_.output.terms[static_cast<std::size_t>(rule.outputTerm)];
    drawTerm(g, QRectF(colLeft(nIn), y, colW, rowH - 3), &out, engine_.output.min, engine_.output.max, w,
             termColor(rule.outputTerm, nOut), std::nan(""));
    y += rowH;
  }

  // The aggregate: max of the clipped terms, and the centroid.
  const QRectF agg(colLeft(nIn), y + 4, colW, 2 * rowH - 6);
  g.setPen(palette().color(QPalette::Text));
  g.drawText(QRectF(colLeft(0), y + 4, colLeft(nIn) - colLeft(0) - gap, 2 * rowH - 6), Qt::AlignRight | Qt::AlignVCenter,
             eval_->noRuleFired ? tr("no rule fires: fallback %1").arg(eval_->value, 0, 'f', 1)
                                : tr("aggregate, centroid = %1 %2").arg(eval_->value, 0, 'f', 2).arg(QString::fromStdString(engine_.output.unit)));
  paintAggregate(g, agg);
}

// The aggregated output (max of the clipped terms), the centroid as a red
// line, the output range under it.
void RuleViewerCanvas::paintAggregate(QPainter& g, const QRectF& agg) const {
  const QFontMetrics fm(font());
  g.setPen(QPen(QColor(0, 0, 0, 80), 1.0));
  g.drawRect(agg);
  constexpr int kSamples = 200;
  QPainterPath fill;
  fill.moveTo(agg.left(), agg.bottom());
  for (int i = 0; i <= kSamples; ++i) {
    const double x = engine_.output.min + (engine_.output.max - engine_.output.min) * i / kSamples;
    const double mu = fis::aggregateMembership(engine_.output.terms, eval_->clipLevels, x);
    fill.lineTo(agg.left() + agg.width() * i / kSamples, agg.bottom() - mu * agg.height());
  }
  fill.lineTo(agg.right(), agg.bottom());
  fill.closeSubpath();
  g.fillPath(fill, QColor(60, 110, 200, 150));
  g.setPen(QPen(QColor(30, 60, 140), 1.2));
  g.drawPath(fill);
  const double cx = agg.left() + (eval_->value - engine_.output.min) / (engine_.output.max - engine_.output.min) * agg.width();
  g.setPen(QPen(QColor(200, 0, 0), 2.0));
  g.drawLine(QPointF(cx, agg.top()), QPointF(cx, agg.bottom()));
  g.setPen(palette().color(QPalette::Text));
  g.drawText(QRectF(agg.left(), agg.bottom() + 2, agg.width(), fm.height()), Qt::AlignLeft,
             QString::number(engine_.output.min, 'g', 4));
  g.drawText(QRectF(agg.left(), agg.bottom() + 2, agg.width(), fm.height()), Qt::AlignRight,
             QString::number(engine_.output.max, 'g', 4));
}

RuleViewer::RuleViewer(ModelDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  frequency_ = new QDoubleSpinBox(this);
  frequency_->setObjectName(QStringLiteral("viewerFrequency"));
  frequency_->setDecimals(3);
  frequency_->setSingleStep(0.05);
  strength_ = new QDoubleSpinBox(this);
  strength_->setObjectName(QStringLiteral("viewerStrength"));
  strength_->setDecimals(2);
  strength_->setSingleStep(0.5);
  onlyFiring_ = new QCheckBox(tr("Only rules that fire"), this);
  onlyFiring_->setChecked(true);  // 35 rows hide the aggregate below the fold
  onlyFiring_->setToolTip(tr("Untick to see all rules, as MATLAB's rule viewer does"));
  result_ = new QLabel(this);
  result_->setWordWrap(true);
  QFont big = result_->font();
  big.setPointSizeF(big.pointSizeF() * 1.3);
  big.setBold(true);
  result_->setFont(big);
  picker_ = new HeatMapView(this);
  picker_->setObjectName(QStringLiteral("viewerPicker"));
  picker_->setMinimumSize(260, 220);
  canvas_ = new RuleViewerCanvas(this);
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(canvas_);
  scroll->setWidgetResizable(true);

  auto* form = new QFormLayout;
  form->addRow(tr("&Frequency:"), frequency_);
  form->addRow(tr("&Strength:"), strength_);
  auto* left = new QVBoxLayout;
  left->addLayout(form);
  left->addWidget(onlyFiring_);
  left->addWidget(result_);
  left->addWidget(picker_, 1);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 2);
  layout->addWidget(scroll, 5);

  const auto spin = QOverload<double>::of(&QDoubleSpinBox::valueChanged);
  connect(frequency_, spin, this, &RuleViewer::reevaluate);
  connect(strength_, spin, this, &RuleViewer::reevaluate);
  connect(onlyFiring_, &QCheckBox::toggled, this, &RuleViewer::reevaluate);
  connect(picker_, &HeatMapView::pointPicked, this, &RuleViewer::setPoint);
  connect(doc_, &ModelDocument::modelChanged, this, [this] {
    refreshPicker();
    reevaluate();
  });
  refreshPicker();
  const fis::Engine& e = doc_->engine();
  // Start a little off the middle, where several rules fire at once.
  if (e.inputCount() == 2)
    setPoint(e.inputs[0].min + 0.44 * (e.inputs[0].max - e.inputs[0].min), e.inputs[1].min + 0.45 * (e.inputs[1].max - e.inputs[1].min));
  reevaluate();
}

double RuleViewer::frequency() const { return frequency_->value(); }
double RuleViewer::strength() const { return strength_->value(); }

void RuleViewer::setPoint(double frequency, double strength) {
  const QSignalBlocker b1(frequency_), b2(strength_);
  frequency_->setValue(frequency);
  strength_->setValue(strength);
  reevaluate();
}

void RuleViewer::refreshPicker() {
  const fis::Engine& e = doc_->engine();
  if (e.inputCount() == 2) {
    frequency_->setRange(e.inputs[0].min, e.inputs[0].max);
    strength_->setRange(e.inputs[1].min, e.inputs[1].max);
    frequency_->setSuffix(QStringLiteral(" ") + QString::fromStdString(e.inputs[0].unit));
    strength_->setSuffix(QStringLiteral(" ") + QString::fromStdString(e.inputs[1].unit));
  }
  // The picker is a smaller heat map of the same surface (coarser: it only
  // aims clicks); hidden, it waits for showEvent (31 x 31 evaluations per edit).
  if (!isVisible()) {
    pickerStale_ = true;
    return;
  }
  pickerStale_ = false;
  picker_->setGrid(computeSurface(e, 31), e.inputs.empty() ? QString() : variableLabel(e.inputs[0]),
                   e.inputs.size() < 2 ? QString() : variableLabel(e.inputs[1]), {});
}

void RuleViewer::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (pickerStale_) refreshPicker();
}

void RuleViewer::reevaluate() {
  eval_ = doc_->evaluateAt(frequency_->value(), strength_->value());
  picker_->setMarker(frequency_->value(), strength_->value());
  canvas_->setContent(doc_->engine(), eval_, onlyFiring_->isChecked());
  if (!eval_) {
    result_->setText(tr("Model not valid"));
    return;
  }
  const fis::Engine& e = doc_->engine();
  int fired = 0;
  for (double w : eval_->firing) fired += w >= kFires ? 1 : 0;
  result_->setText(eval_->noRuleFired ? tr("No rule fires here (fallback %1 %2)").arg(eval_->value, 0, 'f', 1).arg(QString::fromStdString(e.output.unit))
                                      : tr("%1 = %2 %3\n%4 of %5 rules fire")
                                            .arg(QString::fromStdString(e.output.name))
                                            .arg(eval_->value, 0, 'f', 2)
                                            .arg(QString::fromStdString(e.output.unit))
                                            .arg(fired)
                                            .arg(e.rules.size()));
}

}  // namespace stepfis::ui
