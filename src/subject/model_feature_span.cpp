#include "subject/model_feature_span.h"

#include <stdexcept>

namespace stepfis::subject {

void recordFeatureSpan(fis::Engine& model, signal::StepFeatureSpan span) {
  if (span == signal::StepFeatureSpan::Step)
    model.metadata.extra.erase(kFeatureSpanKey);
  else
    model.metadata.extra[kFeatureSpanKey] = signal::stepFeatureSpanName(span);
}

signal::StepFeatureSpan featureSpanFor(const fis::Engine& model, std::optional<signal::StepFeatureSpan> requested) {
  if (requested) return *requested;
  const auto it = model.metadata.extra.find(kFeatureSpanKey);
  if (it == model.metadata.extra.end()) return signal::StepFeatureSpan::Step;  // the paper's per-step features
  if (const auto span = signal::parseStepFeatureSpan(it->second)) return *span;
  throw std::invalid_argument(std::string("model metadata '") + kFeatureSpanKey + "': '" + it->second + "' is not one of " +
                              signal::kStepFeatureSpanList);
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
