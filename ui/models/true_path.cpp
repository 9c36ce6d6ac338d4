#include "models/true_path.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string_view>

#include "sim/course.h"

namespace stepfis::ui {

namespace {
// "loop:58.255 x2" -> ("loop:58.255", 2): the simulator appends " xN" for laps.
std::pair<std::string, int> splitLaps(const std::string& description) {
  const auto at = description.rfind(" x");
  if (at == std::string::npos || at + 2 >= description.size()) return {description, 1};
  const std::string_view digits = std::string_view(description).substr(at + 2);
  if (!std::all_of(digits.begin(), digits.end(),
                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }))
    return {description, 1};
  return {description.substr(0, at), std::stoi(std::string(digits))};
}
}  // namespace

std::optional<TruePath> simulatedTruePath(const io::TrialInfo& info, double spacingM) {
  const nlohmann::json& raw = info.raw;
  if (!raw.is_object() || !raw.contains("simulator") || !raw["simulator"].is_object()) return std::nullopt;
  const nlohmann::json& sim = raw["simulator"];
  if (!sim.contains("course") || !sim["course"].is_string() || info.trueSteps.empty()) return std::nullopt;
  if (!(spacingM > 0.0)) throw std::invalid_argument("spacingM must be positive");

  TruePath path;
  path.course = sim["course"].get<std::string>();
  if (sim.contains("turn_radius_m") && sim["turn_radius_m"].is_number()) {
    path.turnRadiusM = sim["turn_radius_m"].get<double>();
    path.turnRadiusAssumed = false;
  }
  const auto [spec, laps] = splitLaps(path.course);
  const sim::Course course = sim::Course::parse(spec, laps, path.turnRadiusM);

  std::vector<io::TrueStep> steps = info.trueSteps;
  std::sort(steps.begin(), steps.end(),
            [](const io::TrueStep& a, const io::TrueStep& b) { return a.tStart < b.tStart; });
  double s = 0.0;
  for (const io::TrueStep& st : steps) {
    s += st.lengthCm / 100.0;
    const sim::CoursePose p = course.at(s);
    path.stepEnds.push_back({p.x, p.y});
  }
  path.lengthM = s;
  for (double d = 0.0; d < s; d += spacingM) {
    const sim::CoursePose p = course.at(d);
    path.points.push_back({p.x, p.y});
  }
  path.points.push_back(path.stepEnds.back());
  return path;
}

}  // namespace stepfis::ui
