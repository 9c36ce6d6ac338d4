// RecordingEntry's questions about its processed data (the struct is in
// subject_session.h).
#include <QCoreApplication>

#include "document/subject_session.h"
#include "signal/mounting.h"

namespace stepfis::ui {

const signal::MountingEstimate* RecordingEntry::mountingEstimate() const {
  const auto& estimate = processed.mounting().estimate;
  return estimate ? &*estimate : nullptr;
}

QString RecordingEntry::lowMountingConfidenceText() const {
  const signal::MountingEstimate* estimate = mountingEstimate();
  if (estimate == nullptr || !signal::isLowMountingConfidence(*estimate)) return {};
  return QCoreApplication::translate("RecordingEntry",
                                     "Mounting estimated with low confidence %1 (below %2; gravity %3, forward %4, "
                                     "sign %5): the steps may be wrong. Give sensor_to_body in the sidecar or the "
                                     "profile.")
      .arg(estimate->confidence, 0, 'f', 2)
      .arg(signal::kLowMountingConfidence, 0, 'f', 2)
      .arg(estimate->gravityQuality, 0, 'f', 2)
      .arg(estimate->forwardQuality, 0, 'f', 2)
      .arg(estimate->signQuality, 0, 'f', 2);
}

}  // namespace stepfis::ui
