#include "views/feature_span_text.h"

#include <QCoreApplication>

namespace stepfis::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("FeatureSpan", text); }
}  // namespace

QString featureSpanText(signal::StepFeatureSpan span) {
  switch (span) {
    case signal::StepFeatureSpan::PreviousPair: return tr("the step pair");
    case signal::StepFeatureSpan::CentredStride: return tr("the centred stride");
    case signal::StepFeatureSpan::Step: break;
  }
  return tr("the step");
}

QString featureSpanHelp(signal::StepFeatureSpan span) {
  switch (span) {
    case signal::StepFeatureSpan::PreviousPair:
      return tr("each step's frequency and strength are the mean over it and the step before");
    case signal::StepFeatureSpan::CentredStride:
      return tr("each step's frequency and strength are weighted 1/4, 1/2, 1/4 over the step before, the step and "
                "the step after");
    case signal::StepFeatureSpan::Step: break;
  }
  return tr("each step's own frequency and strength, as in the paper");
}

}  // namespace stepfis::ui
