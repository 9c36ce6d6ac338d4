#include "subject/value_source.h"

namespace stepfis::subject {

std::string_view valueSourceName(ValueSource source) noexcept {
  switch (source) {
    case ValueSource::Option: return "option";
    case ValueSource::Sidecar: return "sidecar";
    case ValueSource::Profile: return "profile";
    case ValueSource::Measured: return "measured";
    case ValueSource::Nominal: return "nominal";
    case ValueSource::Resampled: return "resampled";
    case ValueSource::Fitted: return "fitted";
    case ValueSource::Default: return "default";
  }
  return "default";
}

}  // namespace stepfis::subject
