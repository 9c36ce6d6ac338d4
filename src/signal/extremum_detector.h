#pragma once
// Real-time peaks and valleys of the forward velocity Vx (section 4.1): the
// running maximum (or minimum) is the candidate; it is accepted as a peak
// (valley) once Vx has fallen (risen) by at least minDelta from it and at
// least minInterval has passed since the previous extremum was detected. Peaks
// and valleys alternate.

#include <algorithm>
#include <array>
#include <cmath>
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
  ExtremumDetector(double minDeltaMps, double minIntervalS, double swingFraction = 0.0, int swingCount = 5)
      : minDelta_(minDeltaMps),
        minInterval_(minIntervalS),
        swingFraction_(swingFraction),
        swingCount_(std::clamp(swingCount, 1, static_cast<int>(kMaxSwings))) {}

  // Starts (or restarts) the search with a valley at this sample: the next
  // extremum will be a peak.
  void startAtValley(double t, double v, std::uint64_t index) noexcept {
    active_ = true;
    seekingPeak_ = true;
    candidate_ = {t, v, true, index};
    lastDetection_ = t;
    lastValue_ = v;
    swingsSeen_ = 0;
    delta_ = minDelta_;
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
    if (away < delta_ || t - lastDetection_ < minInterval_) return std::nullopt;
    VxExtremum found = candidate_;
    noteSwing(std::abs(found.vxMps - lastValue_));
    lastValue_ = found.vxMps;
    found.isPeak = seekingPeak_;
    seekingPeak_ = !seekingPeak_;
    candidate_ = {t, v, seekingPeak_, index};
    lastDetection_ = t;
    return found;
  }

 private:
  static constexpr std::size_t kMaxSwings = 8;
  // The hysteresis for the next extremum: minDelta, or swingFraction of the
  // median of the last swingCount swings (extremum to extremum) when larger.
  void noteSwing(double swing) noexcept {
    if (!(swingFraction_ > 0.0)) return;
    swings_[swingsSeen_ % kMaxSwings] = swing;
    ++swingsSeen_;
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(swingsSeen_, static_cast<std::uint64_t>(swingCount_)));
    std::array<double, kMaxSwings> last{};
    for (std::size_t k = 0; k < n; ++k) last[k] = swings_[(swingsSeen_ - 1 - k) % kMaxSwings];
    std::nth_element(last.begin(), last.begin() + n / 2, last.begin() + n);
    delta_ = std::max(minDelta_, swingFraction_ * last[n / 2]);
  }

  double minDelta_ = 0.05;    // m/s
  double minInterval_ = 0.15; // s
  double swingFraction_ = 0.0;
  int swingCount_ = 5;
  double delta_ = 0.05;       // the hysteresis in force
  double lastValue_ = 0.0;    // Vx at the last confirmed extremum
  std::array<double, kMaxSwings> swings_{};
  std::uint64_t swingsSeen_ = 0;
  bool active_ = false;
  bool seekingPeak_ = true;
  VxExtremum candidate_;
  double lastDetection_ = 0.0;
};

}  // namespace stepfis::signal
