#include "subject/subject.h"

#include <cmath>
#include <utility>

#include "fis/paper_model.h"
#include "io/model_file.h"

namespace stepfis::subject {

Subject loadSubject(const std::optional<std::filesystem::path>& profileFile, Overrides overrides) {
  Subject s;
  if (profileFile) {
    s.profile = io::loadProfile(*profileFile);
    s.profileFile = *profileFile;
  }
  s.overrides = std::move(overrides);
  return s;
}

Subject subjectFromProfile(io::SubjectProfile profile, std::filesystem::path profileFile) {
  Subject s;
  s.profile = std::move(profile);
  s.profileFile = std::move(profileFile);
  return s;
}

Sourced<signal::SensorCalibration> resolveCalibration(const Subject& subject) {
  if (subject.overrides.calibration) return {*subject.overrides.calibration, ValueSource::Option};
  if (subject.profile) return {subject.profile->calibration, ValueSource::Profile};
  return {signal::SensorCalibration{}, ValueSource::Default};
}

std::string ModelChoice::label() const {
  return file.empty() ? std::string("built-in paper-target-subject") : file.filename().string();
}

Sourced<std::filesystem::path> resolveModelFile(const Subject& subject) {
  if (subject.overrides.model) return {*subject.overrides.model, ValueSource::Option};
  if (subject.profile && !subject.profile->model.empty())
    return {io::resolveProfilePath(subject.profileFile, subject.profile->model), ValueSource::Profile};
  return {{}, ValueSource::Default};
}

ModelChoice resolveModel(const Subject& subject) {
  ModelChoice m;
  const Sourced<std::filesystem::path> file = resolveModelFile(subject);
  m.file = file.value;
  m.source = file.source;
  m.engine = m.file.empty() ? fis::paperTargetSubjectModel() : io::loadModel(m.file);
  return m;
}

Sourced<double> resolveWeinbergK(const Subject& subject, const std::function<std::optional<double>()>& fitOnReferencedWalks) {
  if (subject.overrides.weinbergK) return {*subject.overrides.weinbergK, ValueSource::Option};
  if (subject.profile && subject.profile->weinbergK) return {*subject.profile->weinbergK, ValueSource::Profile};
  if (fitOnReferencedWalks) {
    if (const std::optional<double> k = fitOnReferencedWalks(); k && std::isfinite(*k) && *k > 0.0)
      return {*k, ValueSource::Fitted};
  }
  return {kDefaultWeinbergKCm, ValueSource::Default};
}

}  // namespace stepfis::subject
