#pragma once
// Where a value the chain uses came from, so that every output can say it.

#include <string_view>

namespace stepfis::subject {

enum class ValueSource {
  Option,     // typed by the user (a CLI flag, a workbench field)
  Sidecar,    // the recording's sidecar
  Profile,    // the subject profile
  Measured,   // measured from the recording's samples (the rate from t)
  Nominal,    // the sidecar's nominal value, used because nothing could be measured
  Resampled,  // the chain's 100 Hz, the recording resampled to it (its own rate was off)
  Fitted,     // fitted on the subject's referenced walks
  Default,    // the documented default (docs/subject.md)
};

// "option", "sidecar", "profile", "measured", "nominal", "resampled", "fitted", "default".
[[nodiscard]] std::string_view valueSourceName(ValueSource source) noexcept;

// A value and where it came from.
template <class T>
struct Sourced {
  T value{};
  ValueSource source = ValueSource::Default;
};

}  // namespace stepfis::subject
