#include "cli/subject_args.h"

#include <cmath>
#include <string>

#include "signal/mounting.h"

namespace stepfis::cli {

subject::Subject subjectFromArgs(const Args& args) {
  subject::Overrides o;
  if (auto s = args.get("sensor-to-body")) {
    try {
      o.sensorToBody = signal::parseSensorToBody(*s);
    } catch (const signal::MountingError& e) {
      throw UsageError(std::string("--sensor-to-body: ") + e.what());
    }
  }
  if (auto m = args.get("model")) o.model = *m;
  if (auto k = args.optionalNumber("weinberg-k")) {
    if (!(*k > 0.0) || !std::isfinite(*k)) throw UsageError("--weinberg-k must be a positive number");
    o.weinbergK = *k;
  }
  std::optional<std::filesystem::path> profile;
  if (auto p = args.get("profile")) profile = *p;
  return subject::loadSubject(profile, std::move(o));
}

}  // namespace stepfis::cli
