#include "subject/model_feature_span.h"

namespace stepfis::subject {

void recordFeatureSpan(fis::Engine& model, signal::StepFeatureSpan span) {
  if (span == signal::StepFeatureSpan::Step)
    model.metadata.extra.erase(kFeatureSpanKey);
  else
    model.metadata.extra[kFeatureSpanKey] = signal::stepFeatureSpanName(span);
}

std::optional<std::string> featureSpanMismatch(const fis::Engine& model, signal::StepFeatureSpan used) {
  const auto it = model.metadata.extra.find(kFeatureSpanKey);
  const bool recorded = it != model.metadata.extra.end();
  const std::string madeFor = recorded ? it->second : signal::stepFeatureSpanName(signal::StepFeatureSpan::Step);
  const std::string usedName = signal::stepFeatureSpanName(used);
  if (madeFor == usedName) return std::nullopt;
  return "the model is for step features over '" + madeFor + "' (" +
         (recorded ? "recorded when it was tuned" : "its file records no span: the paper's") + "), these are over '" +
         usedName + "': with features over '" + madeFor + "' (--feature-span " + madeFor +
         ") it gives the lengths it was made to give";
}

}  // namespace stepfis::subject
