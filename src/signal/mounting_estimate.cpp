// Estimating an unknown sensor mounting from the signal (see mounting.h and
// docs/recording-format.md for the method and the measured accuracy).
//
// Body z (up): the mean specific force over the walking windows (the trunk's
// attitude the step chain works in); without walking, quiet standing; else the
// long-run mean of the accelerometer.
// Body x (forward): two cues at the step frequency f found in the vertical
// acceleration V of each 4 s walking window, both with their sign:
//  - accelerometer: the forward acceleration leads V by ~90 deg (inverted
//    pendulum: forward velocity is highest when the trunk is lowest, i.e. in
//    phase with V), so forward ~ Im(A_h(f) conj(V(f))), A_h the horizontal
//    acceleration's spectrum less what the trunk's rotation adds to it (from
//    the gyroscope): gravity leaking in as it tilts, and the sideways swing of
//    a sensor behind the yaw axis;
//  - gyroscope: the trunk's pitch rate about body +y lags V by ~90 deg (measured
//    on all 8 mobgap lab recordings), so forward ~ -(Im(G_h(f) conj(V(f))) x up).
//  - the step-frequency axis: the principal axis of the horizontal acceleration
//    at f (forward repeats every step, lateral sway every stride), unsigned.
// Cues that agree are averaged; conflicting ones never are (decideForward).
// What decides and why: docs/signal-chain.md, "The mounting estimate".

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <tuple>
#include <utility>

#include "signal/mounting.h"

namespace stepfis::signal {

namespace {

using Complex = std::complex<double>;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 scaled(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Vec3 plus(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a) {
  const double n = norm(a);
  return n > 0.0 ? scaled(a, 1.0 / n) : Vec3{};
}
Vec3 horizontal(const Vec3& a, const Vec3& up) { return minus(a, scaled(up, dot(a, up))); }

constexpr double kWindowS = 4.0;         // analysis window
constexpr double kHopS = 1.0;            // window step
constexpr double kQuietWindowS = 1.0;
constexpr double kQuietAccelStdG = 0.02; // quiet: accel spread below this...
constexpr double kQuietGyroStdDps = 5.0; // ...and gyro spread below this
constexpr double kWalkVerticalStdG = 0.05;
constexpr double kMinStepHz = 1.0;       // below this the vertical peak was transitions, not gait
constexpr double kMaxStepHz = 3.0;
constexpr double kMaxYawRateDps = 20.0;  // turning windows are left out
constexpr double kMinWalkS = 4.0;
// A sensor on the back of the waist sits behind the trunk's vertical (yaw)
// axis; the trunk's yaw acceleration swings it sideways (a = alpha x r). About
// half the pelvis' depth, 20-25 cm back to front (an anatomical figure, not
// fitted to the reference; on the 8 mobgap recordings the spread of the
// accelerometer cue's window headings is smallest at 0.05-0.1 m; see the docs).
constexpr double kYawLeverArmM = 0.10;
constexpr double kPlentyWalkS = 30.0;    // walking that counts as plenty for the forward estimate
// Cues within this angle agree and are averaged; farther apart they conflict.
constexpr double kCuesAgreeDeg = 45.0;
// The step-frequency axis decides a conflict only when it is clear (power along
// it this many times the power across) and one cue is this much nearer to it.
constexpr double kMinStepAxisPolarization = 3.0;
constexpr double kStepAxisMarginDeg = 20.0;
// The step-frequency axis is clear at this polarisation; forward within this
// angle of it is on it (the axis' own scatter on mobgap: up to 14 deg).
constexpr double kClearStepAxisPolarization = 4.0;
constexpr double kStepAxisAlignedDeg = 20.0;
// A window's rhythm is ambiguous when the vertical's power at half the step
// frequency found is at least this share of its power at it.
constexpr double kSubharmonicPowerRatio = 0.5;
// A decided conflict is worth at most this much of an agreement.
constexpr double kConflictMargin = 0.5;

struct Window {
  std::size_t start;
  Vec3 meanAccel;
  double stepHz;
  Vec3 accelCue;  // horizontal, in sensor coordinates
  Vec3 gyroCue;
  // The accelerometer cue's lateral part from the yaw lever arm, per metre of
  // the sensor's distance behind the trunk's yaw axis (g/m): see kYawLeverArmM.
  double yawLeverCue;
  std::array<double, 9> stepPower;  // Re(A_h(f) A_h(f)^H) / |V(f)|^2, sensor coordinates
  bool ambiguousRhythm;  // the vertical about as strong at f/2: f may be the step's harmonic
};

// The windowed DFT at the step-frequency search grid (0.5-3.5 Hz in 0.02 Hz),
// its kernels computed once: the estimator runs it on every 4 s window.
class Spectrum {
 public:
  static constexpr double kLowHz = 0.5, kHighHz = 3.5, kStepHz = 0.02;
  Spectrum(std::size_t n, double rate)
      : n_(n), rate_(rate), bins_(static_cast<std::size_t>(std::lround((kHighHz - kLowHz) / kStepHz)) + 1), hann_(n) {
    for (std::size_t k = 0; k < n_; ++k)
      hann_[k] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n_ - 1));
    kernel_.resize(n_ * bins_);
    for (std::size_t b = 0; b < bins_; ++b) {
      const double w = -2.0 * std::numbers::pi * frequency(b) / rate;
      for (std::size_t k = 0; k < n_; ++k) kernel_[b * n_ + k] = hann_[k] * std::polar(1.0, w * static_cast<double>(k));
    }
  }
  // At any frequency (off the grid): computed on the spot.
  template <typename Get>
  Complex atHz(Get get, double f) const {
    Complex c = 0.0;
    const double w = -2.0 * std::numbers::pi * f / rate_;
    for (std::size_t k = 0; k < n_; ++k) c += hann_[k] * get(k) * std::polar(1.0, w * static_cast<double>(k));
    return c;
  }
  [[nodiscard]] std::size_t bins() const noexcept { return bins_; }
  [[nodiscard]] double frequency(std::size_t bin) const noexcept { return kLowHz + kStepHz * static_cast<double>(bin); }
  template <typename Get>
  Complex at(Get get, std::size_t bin) const {
    const Complex* e = &kernel_[bin * n_];
    double re = 0.0, im = 0.0;
    for (std::size_t k = 0; k < n_; ++k) {
      const double x = get(k);
      re += e[k].real() * x;
      im += e[k].imag() * x;
    }
    return {re, im};
  }

 private:
  std::size_t n_;
  double rate_;
  std::size_t bins_;
  std::vector<double> hann_;
  std::vector<Complex> kernel_;
};

std::optional<Window> analyseWalking(std::span<const ImuSample> s, std::size_t start, std::size_t n,
                                     const Spectrum& spectrum) {
  Vec3 mu{}, gm{};
  for (std::size_t k = start; k < start + n; ++k) {
    mu = plus(mu, s[k].accel);
    gm = plus(gm, s[k].gyro);
  }
  mu = scaled(mu, 1.0 / static_cast<double>(n));
  gm = scaled(gm, 1.0 / static_cast<double>(n));
  const Vec3 up = unit(mu);
  if (norm(mu) < 0.5) return std::nullopt;
  if (std::abs(dot(gm, up)) > kMaxYawRateDps) return std::nullopt;
  std::vector<double> v(n);
  std::vector<Vec3> h(n), g(n);
  std::vector<double> yaw(n);
  double var = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 a = minus(s[start + k].accel, mu);
    v[k] = dot(a, up);
    h[k] = horizontal(a, up);
    const Vec3 dg = minus(s[start + k].gyro, gm);
    g[k] = horizontal(dg, up);
    yaw[k] = dot(dg, up);
    var += v[k] * v[k];
  }
  if (std::sqrt(var / static_cast<double>(n)) < kWalkVerticalStdG) return std::nullopt;
  const auto vertical = [&v](std::size_t k) { return v[k]; };
  std::size_t bestBin = 0;
  double bestPower = -1.0;
  for (std::size_t b = 0; b < spectrum.bins(); ++b) {
    const double p = std::norm(spectrum.at(vertical, b));
    if (p > bestPower) {
      bestPower = p;
      bestBin = b;
    }
  }
  const double bestHz = spectrum.frequency(bestBin);
  if (bestHz < kMinStepHz - 1e-9 || bestHz > kMaxStepHz + 1e-9) return std::nullopt;
  const Complex cv = spectrum.at(vertical, bestBin);
  const double scale = 1.0 / std::abs(cv);
  Window w{start, mu, bestHz, {}, {}, 0.0, {}, false};
  // Slow gait can put the vertical's peak on the step's 2nd harmonic: then the
  // vertical is as strong at half the frequency found, and the cues at f are
  // not the step's. Symmetric or not, gait's vertical at the stride frequency
  // is well below its step-frequency peak.
  w.ambiguousRhythm = std::norm(spectrum.atHz(vertical, 0.5 * bestHz)) >= kSubharmonicPowerRatio * bestPower;
  std::array<Complex, 3> ca{}, cg{};
  for (std::size_t j = 0; j < 3; ++j) {
    ca[j] = spectrum.at([&h, j](std::size_t k) { return h[k][j]; }, bestBin);
    cg[j] = spectrum.at([&g, j](std::size_t k) { return g[k][j]; }, bestBin);
  }
  // The horizontal acceleration's power at f, as a matrix (its principal axis
  // is the step-frequency axis), per unit vertical power so windows weigh alike.
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) w.stepPower[3 * i + j] = std::real(ca[i] * std::conj(ca[j])) * scale * scale;
  // Gravity leakage: as the trunk rotates, gravity's direction in sensor axes
  // moves by du/dt = u x omega, and the accelerometer (specific force a + u, in
  // g) sees that as horizontal "acceleration". At f: dU = (u x Omega) / (i 2 pi f),
  // Omega in rad/s. Taken out so the cue is the trunk's linear acceleration.
  const Complex iw(0.0, 2.0 * std::numbers::pi * bestHz);
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  Vec3 gq{};
  for (std::size_t j = 0; j < 3; ++j) {
    const std::size_t j1 = (j + 1) % 3, j2 = (j + 2) % 3;
    const Complex leak = (up[j1] * cg[j2] - up[j2] * cg[j1]) * kRadPerDeg / iw;
    w.accelCue[j] = std::imag((ca[j] - leak) * std::conj(cv)) * scale;
    gq[j] = std::imag(cg[j] * std::conj(cv)) * scale;
  }
  w.gyroCue = scaled(cross(gq, up), -1.0);
  // Yaw lever arm: the sensor at r = -d x (behind the axis) feels
  // a = i w Omega_z up x r = -i w d Omega_z y (y = left); the cue has that
  // added back along left once left is known: Im(i w d Oz conj V) = w d Re(Oz conj V).
  const Complex cz = spectrum.at([&yaw](std::size_t k) { return yaw[k]; }, bestBin);
  w.yawLeverCue = std::imag(iw) * kRadPerDeg / kStandardGravity * std::real(cz * std::conj(cv)) * scale;
  return w;
}

// The unsigned angle between two axes (0..90 deg).
double axisAngleDeg(const Vec3& a, const Vec3& b) {
  const double d = angleBetweenDeg(a, b);
  return d > 90.0 ? 180.0 - d : d;
}

// The principal axis of a symmetric 3x3 matrix restricted to the horizontal
// plane, and the ratio of its power to the power across it.
std::pair<Vec3, double> horizontalPrincipalAxis(const std::array<double, 9>& m, const Vec3& up) {
  // Two horizontal unit vectors spanning the plane.
  const Vec3 seed = std::abs(up[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = unit(horizontal(seed, up)), e2 = cross(up, e1);
  const auto quad = [&m](const Vec3& a, const Vec3& b) {
    double q = 0.0;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) q += a[i] * m[3 * i + j] * b[j];
    return q;
  };
  const double a = quad(e1, e1), c = quad(e2, e2), b = quad(e1, e2);
  const double theta = 0.5 * std::atan2(2.0 * b, a - c);
  const Vec3 axis = plus(scaled(e1, std::cos(theta)), scaled(e2, std::sin(theta)));
  const double mean = 0.5 * (a + c), radius = std::hypot(0.5 * (a - c), b);
  const double across = mean - radius;
  return {axis, across > 0.0 ? (mean + radius) / across : 1e9};
}

struct ForwardDecision {
  Vec3 forward, accelCue, gyroCue, stepAxis;
  double polarization = 0.0, cuesApartDeg = 0.0;
  ForwardRule rule = ForwardRule::NoWalking;
  double margin = 0.0;       // how clear the decision was, 0..1
  double signQuality = 0.0;  // 0..1
};

// Forward from the walking windows' cues. Conflicting cues are never
// averaged: their mean of two cues far apart lies on neither (antiparallel
// cues average to the lateral axis). Where they conflict, the step-frequency
// axis (forward acceleration repeats every step, lateral sway every stride)
// chooses the cue lying on it; where it cannot (the cues on one axis with
// opposite signs, or no clear axis) the accelerometer cue decides: the
// inverted pendulum's phase is physics of walking, the pelvis' pitch-rate
// phase is not (it varies between people; docs/recording-format.md).
ForwardDecision decideForward(const std::vector<Window>& walking, const Vec3& up) {
  ForwardDecision d;
  Vec3 accelSum{}, gyroSum{};
  std::array<double, 9> power{};
  double yawLever = 0.0;
  for (const auto& w : walking) {
    accelSum = plus(accelSum, w.accelCue);
    gyroSum = plus(gyroSum, w.gyroCue);
    yawLever += w.yawLeverCue;
    for (std::size_t i = 0; i < 9; ++i) power[i] += w.stepPower[i];
  }
  // The yaw lever arm acts along left, which needs forward: start without it;
  // it turns the accelerometer cue by a few degrees, so three passes settle it.
  const auto leverCorrected = [&up](const Vec3& cue, double lever, const Vec3& fwd) {
    return unit(horizontal(plus(cue, scaled(cross(up, fwd), kYawLeverArmM * lever)), up));
  };
  d.gyroCue = unit(horizontal(gyroSum, up));
  d.accelCue = unit(horizontal(accelSum, up));
  std::tie(d.stepAxis, d.polarization) = horizontalPrincipalAxis(power, up);
  // The lever correction needs a forward: iterate on the decision.
  for (int pass = 0; pass < 4; ++pass) {
    d.cuesApartDeg = angleBetweenDeg(d.accelCue, d.gyroCue);
    const double accelOff = axisAngleDeg(d.accelCue, d.stepAxis), gyroOff = axisAngleDeg(d.gyroCue, d.stepAxis);
    if (d.cuesApartDeg <= kCuesAgreeDeg) {
      d.rule = ForwardRule::CuesAgree;
      d.forward = unit(plus(d.accelCue, d.gyroCue));
      d.margin = 1.0 - d.cuesApartDeg / 90.0;
    } else if (d.polarization >= kMinStepAxisPolarization && std::abs(accelOff - gyroOff) >= kStepAxisMarginDeg) {
      const bool accel = accelOff < gyroOff;
      d.rule = accel ? ForwardRule::StepAxisChoseAccel : ForwardRule::StepAxisChoseGyro;
      d.forward = accel ? d.accelCue : d.gyroCue;
      // The gyroscope cue's phase is an empirical pattern of the pelvis, the
      // accelerometer's is the inverted pendulum's physics: a conflict decided
      // for the gyroscope is trusted half as much.
      d.margin = (accel ? 1.0 : 0.5) * kConflictMargin * std::min(1.0, std::abs(accelOff - gyroOff) / 45.0);
    } else {
      d.rule = ForwardRule::AccelerometerSign;
      d.forward = d.accelCue;
      d.margin = 0.0;
    }
    if (norm(d.forward) == 0.0) return d;
    d.accelCue = leverCorrected(accelSum, yawLever, d.forward);
  }
  // Sign: the share of windows whose deciding cue(s) point forward, not backward.
  std::size_t agree = 0, count = 0;
  const bool useAccel = d.rule != ForwardRule::StepAxisChoseGyro, useGyro = d.rule == ForwardRule::CuesAgree || !useAccel;
  for (const auto& w : walking) {
    if (useAccel) agree += dot(leverCorrected(w.accelCue, w.yawLeverCue, d.forward), d.forward) > 0.0 ? 1 : 0, ++count;
    if (useGyro) agree += dot(horizontal(w.gyroCue, up), d.forward) > 0.0 ? 1 : 0, ++count;
  }
  const double share = static_cast<double>(agree) / static_cast<double>(std::max<std::size_t>(1, count));
  d.signQuality = std::clamp(2.0 * share - 1.0, 0.0, 1.0);
  return d;
}

// How well the step-frequency axis supports the decided forward: half when it
// is not clear (little polarised: it says nothing), full when it is clear and
// forward lies on it, down to 0 when it is clear and forward lies across it.
double stepAxisSupport(const ForwardDecision& d) {
  const double clarity = std::clamp((d.polarization - 1.0) / (kClearStepAxisPolarization - 1.0), 0.0, 1.0);
  const double off = axisAngleDeg(d.forward, d.stepAxis);
  const double aligned = std::clamp(1.0 - (off - kStepAxisAlignedDeg) / kStepAxisAlignedDeg, 0.0, 1.0);
  return (0.5 + 0.5 * clarity) * (1.0 - clarity * (1.0 - aligned));
}

std::string fmt(const char* format, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

// Quiet standing: the 1 s windows with little motion, their mean
// accelerations summed (a gravity estimate when there is too little walking).
struct QuietStanding {
  Vec3 meanAccelSum{};
  std::size_t windows = 0;
  double seconds = 0.0;
};

QuietStanding findQuietStanding(std::span<const ImuSample> samples, double rate) {
  const auto nq = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(kQuietWindowS * rate)));
  QuietStanding quiet;
  for (std::size_t st = 0; st + nq <= samples.size(); st += nq) {
    Vec3 ma{}, mg{};
    for (std::size_t k = st; k < st + nq; ++k) ma = plus(ma, samples[k].accel), mg = plus(mg, samples[k].gyro);
    ma = scaled(ma, 1.0 / static_cast<double>(nq));
    mg = scaled(mg, 1.0 / static_cast<double>(nq));
    double va = 0.0, vg = 0.0;
    for (std::size_t k = st; k < st + nq; ++k) {
      const Vec3 da = minus(samples[k].accel, ma), dg = minus(samples[k].gyro, mg);
      va += dot(da, da);
      vg += dot(dg, dg);
    }
    if (std::sqrt(va / static_cast<double>(nq)) < kQuietAccelStdG && std::sqrt(vg / static_cast<double>(nq)) < kQuietGyroStdDps) {
      quiet.meanAccelSum = plus(quiet.meanAccelSum, ma);
      ++quiet.windows;
    }
  }
  quiet.seconds = static_cast<double>(quiet.windows * nq) / rate;
  return quiet;
}

// The walking windows (n samples each, one per hop) and the seconds they cover.
struct Walking {
  std::vector<Window> windows;
  double seconds = 0.0;
};

Walking findWalking(std::span<const ImuSample> samples, double rate, std::size_t n) {
  Walking walking;
  if (samples.size() >= n) {
    const Spectrum spectrum(n, rate);
    const auto hop = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kHopS * rate)));
    for (std::size_t st = 0; st + n <= samples.size(); st += hop)
      if (auto w = analyseWalking(samples, st, n, spectrum)) walking.windows.push_back(*w);
  }
  // Windows overlap: count the seconds they cover.
  const std::vector<Window>& windows = walking.windows;
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const double end = static_cast<double>(windows[i].start + n) / rate;
    const double begin = static_cast<double>(windows[i].start) / rate;
    const double prevEnd = i > 0 ? static_cast<double>(windows[i - 1].start + n) / rate : -1e300;
    walking.seconds += end - std::max(begin, prevEnd);
  }
  return walking;
}

// Gravity / body z: the mean during walking when there is enough of it, else
// quiet standing, else the long-run mean. Sets the estimate's up, gravity
// source and quality; returns up.
Vec3 estimateUp(std::span<const ImuSample> samples, const QuietStanding& quiet, const Walking& walking,
                MountingEstimate& est) {
  Vec3 gravity{};
  Vec3 longRun{};
  for (const auto& s : samples) longRun = plus(longRun, s.accel);
  longRun = scaled(longRun, 1.0 / static_cast<double>(samples.size()));
  if (walking.seconds >= kMinWalkS) {
    for (const auto& w : walking.windows) gravity = plus(gravity, w.meanAccel);
    gravity = scaled(gravity, 1.0 / static_cast<double>(walking.windows.size()));
    est.gravitySource = "mean during walking (" + fmt("%.0f", walking.seconds) + " s)";
  } else if (quiet.seconds >= 2.0) {
    gravity = scaled(quiet.meanAccelSum, 1.0 / static_cast<double>(quiet.windows));
    est.gravitySource = "quiet standing (" + fmt("%.0f", quiet.seconds) + " s)";
  } else {
    gravity = longRun;
    est.gravitySource = "long-run mean";
  }
  const double g = norm(gravity);
  if (g < 0.5)  // moving or shaking throughout, or the accelerometer is not in g
    throw std::invalid_argument("no usable gravity: the mean specific force is " + fmt("%.3f", g) + " g, not about 1 g");
  const Vec3 up = scaled(gravity, 1.0 / g);
  est.upInSensor = up;
  est.gravityQuality = std::exp(-std::pow((g - 1.0) / 0.1, 2) / 2.0);  // uncalibrated accelerometers read 0.9-1.1 g
  if (quiet.windows > 0 && walking.seconds >= kMinWalkS) {
    const double tilt = angleBetweenDeg(quiet.meanAccelSum, gravity);
    est.notes.push_back("quiet periods (" + fmt("%.0f", quiet.seconds) + " s, standing or sitting) are " +
                        fmt("%.1f", tilt) + " deg off the walking attitude");
  }
  return up;
}

// The notes on the forward decision: how far apart the cues are, the rule a
// conflict was settled by, and too little walking.
void noteForwardCues(const ForwardDecision& d, double walkSeconds, MountingEstimate& est) {
  est.notes.push_back("forward cues: accelerometer and gyroscope disagree by " + fmt("%.1f", d.cuesApartDeg) + " deg");
  if (d.rule != ForwardRule::CuesAgree)
    est.notes.push_back(std::string("forward cues conflict: ") + forwardRuleName(d.rule) + " (the step-frequency axis is " +
                        fmt("%.0f", axisAngleDeg(d.stepAxis, d.accelCue)) + " deg from the accelerometer cue's axis, " +
                        fmt("%.0f", axisAngleDeg(d.stepAxis, d.gyroCue)) + " deg from the gyroscope's; polarised " +
                        fmt("%.1f", d.polarization) + ":1)");
  if (walkSeconds < 10.0) est.notes.push_back("little walking found (" + fmt("%.0f", walkSeconds) + " s): forward is uncertain");
}

// Forward / body x from the walking windows (not empty). Sets the estimate's
// cues, rule, forward and sign quality and step frequency; returns forward
// (zero when the cues give none).
Vec3 estimateForward(const Walking& walking, const Vec3& up, MountingEstimate& est) {
  const ForwardDecision d = decideForward(walking.windows, up);
  est.accelForwardInSensor = d.accelCue;
  est.gyroForwardInSensor = d.gyroCue;
  est.stepAxisInSensor = d.stepAxis;
  est.stepAxisPolarization = d.polarization;
  est.cuesApartDeg = d.cuesApartDeg;
  est.forwardRule = d.rule;
  std::size_t ambiguous = 0;
  for (const auto& w : walking.windows) ambiguous += w.ambiguousRhythm ? 1 : 0;
  const double clearRhythm = 1.0 - static_cast<double>(ambiguous) / static_cast<double>(walking.windows.size());
  est.forwardQuality = d.margin * stepAxisSupport(d) * clearRhythm * std::min(1.0, walking.seconds / kPlentyWalkS);
  if (ambiguous > 0)
    est.notes.push_back(fmt("%.0f %% of the walking windows", 100.0 * (1.0 - clearRhythm)) +
                        " have as strong a vertical rhythm at half the step frequency found (slow gait: the step's "
                        "harmonic may have been taken for it)");
  est.signQuality = d.signQuality;
  double stepHz = 0.0;
  for (const auto& w : walking.windows) stepHz += w.stepHz;
  est.stepFrequencyHz = stepHz / static_cast<double>(walking.windows.size());
  noteForwardCues(d, walking.seconds, est);
  return d.forward;
}

// No walking: the sensor axis most perpendicular to up, made horizontal: a
// placeholder with zero quality.
Vec3 placeholderForward(const Vec3& up, MountingEstimate& est) {
  est.notes.push_back("no walking found: forward is unknown; a sensor axis perpendicular to gravity is used");
  std::size_t best = 0;
  for (std::size_t j = 1; j < 3; ++j)
    if (std::abs(up[j]) < std::abs(up[best])) best = j;
  Vec3 axis{};
  axis[best] = 1.0;
  est.forwardRule = ForwardRule::NoWalking;
  est.forwardQuality = 0.0;
  est.signQuality = 0.0;
  return unit(horizontal(axis, up));
}

}  // namespace

MountingEstimate estimateMounting(std::span<const ImuSample> samples, double rate) {
  if (!(rate > 0.0)) throw std::invalid_argument("estimateMounting: the sample rate must be > 0");
  const auto n = static_cast<std::size_t>(std::lround(kWindowS * rate));
  if (samples.size() < static_cast<std::size_t>(2.0 * rate) || samples.size() < 8)
    throw std::invalid_argument("too few samples (" + std::to_string(samples.size()) + "); at least 2 s are needed");
  MountingEstimate est;
  const QuietStanding quiet = findQuietStanding(samples, rate);
  est.quietSeconds = quiet.seconds;
  const Walking walking = findWalking(samples, rate, n);
  est.walkingSeconds = walking.seconds;
  const Vec3 up = estimateUp(samples, quiet, walking, est);

  Vec3 forward{};
  if (!walking.windows.empty()) forward = estimateForward(walking, up, est);
  if (norm(forward) == 0.0) forward = placeholderForward(up, est);
  est.forwardInSensor = forward;
  const Vec3 left = cross(up, forward);
  est.sensorToBody = Rotation::fromRows(forward, left, up);
  est.eulerDeg = eulerZyxDeg(est.sensorToBody);
  est.confidence = est.gravityQuality * est.forwardQuality * est.signQuality;
  est.nearest = nearestAxisAligned(est.sensorToBody);
  return est;
}

const char* forwardRuleName(ForwardRule rule) noexcept {
  switch (rule) {
    case ForwardRule::NoWalking: return "no walking found";
    case ForwardRule::CuesAgree: return "the accelerometer and gyroscope cues agree";
    case ForwardRule::StepAxisChoseAccel: return "the accelerometer cue, which lies on the step-frequency axis";
    case ForwardRule::StepAxisChoseGyro: return "the gyroscope cue, which lies on the step-frequency axis";
    case ForwardRule::AccelerometerSign: return "the accelerometer cue (the step-frequency axis cannot tell)";
  }
  return "?";
}

bool isLowMountingConfidence(const MountingEstimate& estimate) noexcept {
  return !(estimate.confidence >= kLowMountingConfidence);
}

std::string lowMountingConfidenceWarning(const MountingEstimate& estimate) {
  return "the estimated mounting has low confidence (" + fmt("%.2f", estimate.confidence) + " < " +
         fmt("%.2f", kLowMountingConfidence) +
         "): forward may be wrong by 90 or 180 deg; give the mounting: sensor_to_body in the recording's sidecar or "
         "the subject profile, or --sensor-to-body AXES (e.g. +z,-y,+x: body x, y, z as signed sensor axes)";
}

}  // namespace stepfis::signal
