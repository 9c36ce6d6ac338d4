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
// The two unit directions are averaged; their disagreement sets the quality.

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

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
constexpr double kStandardGravity = 9.80665;  // m/s^2 per g

struct Window {
  std::size_t start;
  Vec3 meanAccel;
  double stepHz;
  Vec3 accelCue;  // horizontal, in sensor coordinates
  Vec3 gyroCue;
  // The accelerometer cue's lateral part from the yaw lever arm, per metre of
  // the sensor's distance behind the trunk's yaw axis (g/m): see kYawLeverArmM.
  double yawLeverCue;
};

class Spectrum {
 public:
  Spectrum(std::size_t n, double rate) : rate_(rate), hann_(n) {
    for (std::size_t k = 0; k < n; ++k)
      hann_[k] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n - 1));
  }
  template <typename Get>
  Complex at(Get get, double f) const {
    Complex c = 0.0;
    const double w = -2.0 * std::numbers::pi * f / rate_;
    for (std::size_t k = 0; k < hann_.size(); ++k) c += hann_[k] * get(k) * std::polar(1.0, w * static_cast<double>(k));
    return c;
  }

 private:
  double rate_;
  std::vector<double> hann_;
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
  double bestHz = 0.0, bestPower = -1.0;
  for (double f = 0.5; f <= 3.5 + 1e-9; f += 0.02) {
    const double p = std::norm(spectrum.at(vertical, f));
    if (p > bestPower) {
      bestPower = p;
      bestHz = f;
    }
  }
  if (bestHz < kMinStepHz || bestHz > kMaxStepHz) return std::nullopt;
  const Complex cv = spectrum.at(vertical, bestHz);
  const double scale = 1.0 / std::abs(cv);
  Window w{start, mu, bestHz, {}, {}, 0.0};
  std::array<Complex, 3> ca{}, cg{};
  for (std::size_t j = 0; j < 3; ++j) {
    ca[j] = spectrum.at([&h, j](std::size_t k) { return h[k][j]; }, bestHz);
    cg[j] = spectrum.at([&g, j](std::size_t k) { return g[k][j]; }, bestHz);
  }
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
  const Complex cz = spectrum.at([&yaw](std::size_t k) { return yaw[k]; }, bestHz);
  w.yawLeverCue = std::imag(iw) * kRadPerDeg / kStandardGravity * std::real(cz * std::conj(cv)) * scale;
  return w;
}

std::string fmt(const char* format, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, format, a);
  return buf;
}

}  // namespace

MountingEstimate estimateMounting(std::span<const ImuSample> samples, double rate) {
  if (!(rate > 0.0)) throw std::invalid_argument("estimateMounting: the sample rate must be > 0");
  const auto n = static_cast<std::size_t>(std::lround(kWindowS * rate));
  if (samples.size() < static_cast<std::size_t>(2.0 * rate) || samples.size() < 8)
    throw std::invalid_argument("estimateMounting: too few samples (" + std::to_string(samples.size()) +
                                "); at least 2 s are needed");
  MountingEstimate est;

  // Quiet standing (1 s windows with little motion).
  const auto nq = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(kQuietWindowS * rate)));
  Vec3 quietSum{};
  std::size_t quietWindows = 0;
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
      quietSum = plus(quietSum, ma);
      ++quietWindows;
    }
  }
  est.quietSeconds = static_cast<double>(quietWindows * nq) / rate;

  // Walking windows.
  std::vector<Window> walking;
  if (samples.size() >= n) {
    const Spectrum spectrum(n, rate);
    const auto hop = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kHopS * rate)));
    for (std::size_t st = 0; st + n <= samples.size(); st += hop)
      if (auto w = analyseWalking(samples, st, n, spectrum)) walking.push_back(*w);
  }
  // Windows overlap: count the seconds they cover.
  double walkSeconds = 0.0;
  for (std::size_t i = 0; i < walking.size(); ++i) {
    const double end = static_cast<double>(walking[i].start + n) / rate;
    const double begin = static_cast<double>(walking[i].start) / rate;
    const double prevEnd = i > 0 ? static_cast<double>(walking[i - 1].start + n) / rate : -1e300;
    walkSeconds += end - std::max(begin, prevEnd);
  }
  est.walkingSeconds = walkSeconds;

  // Gravity / body z.
  Vec3 gravity{};
  Vec3 longRun{};
  for (const auto& s : samples) longRun = plus(longRun, s.accel);
  longRun = scaled(longRun, 1.0 / static_cast<double>(samples.size()));
  if (walkSeconds >= kMinWalkS) {
    for (const auto& w : walking) gravity = plus(gravity, w.meanAccel);
    gravity = scaled(gravity, 1.0 / static_cast<double>(walking.size()));
    est.gravitySource = "mean during walking (" + fmt("%.0f", walkSeconds) + " s)";
  } else if (est.quietSeconds >= 2.0) {
    gravity = scaled(quietSum, 1.0 / static_cast<double>(quietWindows));
    est.gravitySource = "quiet standing (" + fmt("%.0f", est.quietSeconds) + " s)";
  } else {
    gravity = longRun;
    est.gravitySource = "long-run mean";
  }
  const double g = norm(gravity);
  if (g < 0.5) throw std::invalid_argument("estimateMounting: no usable gravity (mean specific force " + fmt("%.3f", g) + " g)");
  const Vec3 up = scaled(gravity, 1.0 / g);
  est.upInSensor = up;
  est.gravityQuality = std::exp(-std::pow((g - 1.0) / 0.1, 2) / 2.0);  // uncalibrated accelerometers read 0.9-1.1 g
  if (quietWindows > 0 && walkSeconds >= kMinWalkS) {
    const double tilt = angleBetweenDeg(quietSum, gravity);
    est.notes.push_back("quiet periods (" + fmt("%.0f", est.quietSeconds) + " s, standing or sitting) are " +
                        fmt("%.1f", tilt) + " deg off the walking attitude");
  }

  // Forward / body x.
  Vec3 accelCue{}, gyroCue{};
  double stepHz = 0.0, yawLever = 0.0;
  for (const auto& w : walking) {
    accelCue = plus(accelCue, w.accelCue);
    gyroCue = plus(gyroCue, w.gyroCue);
    yawLever += w.yawLeverCue;
    stepHz += w.stepHz;
  }
  // The yaw lever arm acts along left, which needs forward: start without it;
  // it turns the accelerometer cue by a few degrees, so three passes settle it.
  const auto leverCorrected = [&up](const Vec3& cue, double lever, const Vec3& fwd) {
    return plus(cue, scaled(cross(up, fwd), kYawLeverArmM * lever));
  };
  const Vec3 ug = unit(horizontal(gyroCue, up));
  Vec3 ua = unit(horizontal(accelCue, up));
  Vec3 forward = unit(plus(ua, ug));
  for (int pass = 0; pass < 3 && norm(forward) > 0.0; ++pass) {
    ua = unit(horizontal(leverCorrected(accelCue, yawLever, forward), up));
    forward = unit(plus(ua, ug));
  }
  est.accelForwardInSensor = ua;
  est.gyroForwardInSensor = ug;
  if (walking.empty() || norm(forward) == 0.0) {
    est.notes.push_back("no walking found: forward is unknown; a sensor axis perpendicular to gravity is used");
    // The sensor axis most perpendicular to up, made horizontal: a placeholder with zero quality.
    std::size_t best = 0;
    for (std::size_t j = 1; j < 3; ++j)
      if (std::abs(up[j]) < std::abs(up[best])) best = j;
    Vec3 axis{};
    axis[best] = 1.0;
    forward = unit(horizontal(axis, up));
    est.forwardQuality = 0.0;
    est.signQuality = 0.0;
  } else {
    stepHz /= static_cast<double>(walking.size());
    est.stepFrequencyHz = stepHz;
    const double disagreement = angleBetweenDeg(ua, ug);
    est.notes.push_back("forward cues: accelerometer and gyroscope disagree by " + fmt("%.1f", disagreement) + " deg");
    // Quality: agreement of the two cues, and enough walking (30 s counts as plenty).
    est.forwardQuality = std::clamp(1.0 - disagreement / 45.0, 0.0, 1.0) * std::min(1.0, walkSeconds / 30.0);
    // Sign: the share of windows whose cues point forward, not backward.
    std::size_t agree = 0;
    for (const auto& w : walking) {
      agree += dot(horizontal(leverCorrected(w.accelCue, w.yawLeverCue, forward), up), forward) > 0.0 ? 1 : 0;
      agree += dot(horizontal(w.gyroCue, up), forward) > 0.0 ? 1 : 0;
    }
    const double share = static_cast<double>(agree) / (2.0 * static_cast<double>(walking.size()));
    est.signQuality = std::clamp(2.0 * share - 1.0, 0.0, 1.0);
    if (walkSeconds < 10.0) est.notes.push_back("little walking found (" + fmt("%.0f", walkSeconds) + " s): forward is uncertain");
  }
  est.forwardInSensor = forward;
  const Vec3 left = cross(up, forward);
  est.sensorToBody = Rotation::fromRows(forward, left, up);
  est.eulerDeg = eulerZyxDeg(est.sensorToBody);
  est.confidence = est.gravityQuality * est.forwardQuality * est.signQuality;
  est.nearest = nearestAxisAligned(est.sensorToBody);
  return est;
}

}  // namespace stepfis::signal
