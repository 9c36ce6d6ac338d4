#pragma once
// Real-time peaks and valleys of the forward velocity Vx (section 4.1): the
// running maximum (or minimum) is the candidate; it is accepted as a peak
// (valley) once Vx has fallen (risen) by at least minDelta from it and at
// least minInterval has passed since the previous extremum was detected. Peaks
// and valleys alternate.

#include <cstdint>
#include <optional>

namespace stepfis::signal {

struct VxExtremum {
  double t = 0.0;          // s, time of the extremum (not of its detection)
  double vxMps = 0.0;      // m/s
  bool isPeak = false;     // false: valley
  std::uint64_t index = 0; // sample index in the stream
};

class ExtremumDetector {
 public:
  ExtremumDetector() = default;
  ExtremumDetector(double minDeltaMps, double minIntervalS) : minDelta_(minDeltaMps), minInterval_(minIntervalS) {}

  // Starts (or restarts) the search with a valley at this sample: the next
  // extremum will be a peak.
  void startAtValley(double t, double v, std::uint64_t index) noexcept {
    active_ = true;
    seekingPeak_ = true;
    candidate_ = {t, v, true, index};
    lastDetection_ = t;
  }
  // Stops the search (static, gap) until the next startAtValley().
  void stop() noexcept { active_ = false; }
  [[nodiscard]] bool active() const noexcept { return active_; }

  // One sample; returns the extremum confirmed by it, if any.
  std::optional<VxExtremum> update(double t, double v, std::uint64_t index) noexcept {
    if (!active_) return std::nullopt;
    const bool further = seekingPeak_ ? v > candidate_.vxMps : v < candidate_.vxMps;
    if (further) {
      candidate_.t = t;
      candidate_.vxMps = v;
      candidate_.index = index;
      return std::nullopt;
    }
    const double away = seekingPeak_ ? candidate_.vxMps - v : v - candidate_.vxMps;
    if (away < minDelta_ || t - lastDetection_ < minInterval_) return std::nullopt;
    VxExtremum found = candidate_;
    found.isPeak = seekingPeak_;
    seekingPeak_ = !seekingPeak_;
    candidate_ = {t, v, seekingPeak_, index};
    lastDetection_ = t;
    return found;
  }

 private:
  double minDelta_ = 0.05;    // m/s
  double minInterval_ = 0.15; // s
  bool active_ = false;
  bool seekingPeak_ = true;
  VxExtremum candidate_;
  double lastDetection_ = 0.0;
};

}  // namespace stepfis::signal
