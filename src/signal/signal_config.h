#pragma once
// Every parameter of the step-detection chain, with the paper's values as
// defaults (section 3.4 and 4.1). Where the paper says nothing (hold time,
// velocity drift control, step-time limits) the choice is ours and is
// explained here and in docs/signal-chain.md.

#include "signal/step_feature_span.h"

namespace stepfis::signal {

struct SignalConfig {
  // Section 3.4: low-pass on the accelerometer, 5 Hz, causal 2nd-order
  // Butterworth (coefficients from the actual sample rate).
  double accelCutoffHz = 5.0;
  // Section 3.4: second-order complementary filter for roll and pitch, 0.1 Hz
  // crossover. Damping of the filter's characteristic polynomial
  // s^2 + 2 zeta w s + w^2 (1/sqrt(2): the flattest response, no overshoot peak).
  double attitudeCrossoverHz = 0.1;
  double attitudeDamping = 0.70710678118654752;

  // Eq. 4 / section 4.1: moving when |SVM - 1 g| > 0.1 g (SVM of the
  // low-passed accel). Per sample the SVM of a walker crosses 1 g twice a
  // step, so the flag is held: static only after staticHoldS with no moving
  // sample. 1.7 s: longer than the slowest step the model covers (0.6 Hz ->
  // 1.67 s, one heel strike per step), so the flag does not drop inside a slow
  // walk; a stop still resets the velocity within 2 s.
  double staticThresholdG = 0.1;
  double staticHoldS = 1.7;
  // Which SVM the static test reads. The paper does not say; we use the
  // unfiltered (calibrated) one: heel strikes put well over 0.1 g into it even
  // for short slow steps whose 5 Hz-filtered motion stays within +-0.05 g
  // (30 cm steps at 1 Hz), while standing still it deviates by a few mg.
  bool staticUsesFilteredSvm = false;
  // Our addition to Eq. 4: a body turning faster than this is not static
  // either. Slow and turning steps (daily-life walking, patients) can keep
  // the SVM within 0.1 g for over a second; the pelvis then still turns at
  // 30-90 deg/s, while a standing person's gyro reads a few deg/s (sway plus
  // an uncalibrated bias). <= 0 disables it (the paper's Eq. 4 alone).
  double staticGyroThresholdDps = 15.0;

  // Drift control of the forward velocity Vx (section 4.1 integrates it; the
  // paper does not say how it keeps it bounded). Two mechanisms:
  //  - reset to 0 whenever the static flag is set;
  //  - a leaky integrator v <- exp(-dt/tau) v + a dt, i.e. an integrator
  //    followed by a first-order high-pass at 1/(2 pi tau) = 0.32 Hz for
  //    0.5 s. A residual tilt error or bias then gives a bounded offset
  //    (bias * tau) instead of a ramp, and the offset does not move the
  //    extrema; posture changes and the attitude filter's lag (< 0.3 Hz) are
  //    attenuated. The step oscillation passes: gain 0.88 / lead 28 deg at
  //    0.6 Hz, 0.95 / 18 deg at 1 Hz, 0.99 / 9 deg at 2 Hz. One multiply-add
  //    per sample, which a firmware can afford; a higher-order high-pass
  //    would add phase at the step frequency for no gain in counting.
  bool resetVelocityWhenStatic = true;
  double velocityLeakTimeConstantS = 0.5;

  // Section 4.1: an extremum of Vx is accepted when Vx has moved away from it
  // by at least extremumMinDeltaMps and at least extremumMinIntervalS have
  // passed since the previous extremum was detected.
  double extremumMinDeltaMps = 0.05;
  double extremumMinIntervalS = 0.15;

  // A valley-to-valley interval longer than this is not a step (standing
  // sway, a pause): 2.5 s is 0.4 Hz, below the model's 0.6 Hz range.
  double maxStepTimeS = 2.5;

  // Ours (the paper says nothing): an interval that lasts much longer than
  // the gait's rhythm holds more than one step. 0 disables both rules (the
  // paper's one step per valley-to-valley interval).
  //  - Gait initiation: the first interval after the start of motion runs
  //    from the start (standing, weight shift) to the mid-stance of the second
  //    step, so it holds the initiation step and one more. When it lasts at
  //    least splitLongStepRatio times the interval that follows it, it ends
  //    in m = floor(T / next + 0.3) - 1 steps as long as that next interval (a
  //    valley lost in the first slow steps makes m > 1) and the rest, at
  //    least half a step, is the initiation step. This delays only the first
  //    step of a walk, until the second is known.
  //  - Within a walk: an interval lasting at least splitLongStepRatio times
  //    the previous one-step interval (a valley lost in a turn, a shuffle or
  //    a slow step) is split into max(2, floor(T / previous + 0.3)) steps,
  //    at most maxStepsPerInterval (where they end: see below). Split pieces
  //    never become the reference, so one wrong split cannot cascade.
  //  Counts round down from 0.7, not 0.5: the last interval of a walk runs on
  //  to the stop (half a step longer than the steps it holds) and a slow step
  //  is longer than the rhythm, so the count errs towards fewer steps.
  // 1.5: halfway between one and two steps, so it splits as soon as a second
  // step is more likely than a slow one.
  double splitLongStepRatio = 1.5;
  int maxStepsPerInterval = 4;
  // Within a walk, a long interval is judged against the same foot's
  // previous interval (the one before the last) when the last three strides
  // each held a long interval followed by a short one, both as found and at
  // least limpingAlternationRatio apart: an asymmetric (hemiparetic) gait
  // alternates short and long steps, and its long step is one step. Measured
  // on movingreality-lumbar (docs/signal-chain.md); false: the last one-step
  // interval always.
  bool splitJudgedByBothFeet = true;
  double limpingAlternationRatio = 1.05;
  // A rhythm that no longer fits is dropped: when three intervals in a row
  // were split and this one is about as long as the last (within
  // splitLongStepRatio either way), it is one step and the new rhythm.
  // Otherwise one short interval (a noise valley) makes every later step
  // look like two (movingreality-lumbar, docs/signal-chain.md).
  bool splitRhythmRecovers = true;
  // The rhythm a long interval is judged by (outside a limping pattern): the
  // mean of the last two one-step intervals, not the last one alone. An
  // irregular gait (stroke, treadmill) puts a short step before a long one
  // now and then without the three-stride pattern above; against the short
  // one alone the long one looked like two (movingreality-lumbar: 218 of the
  // 235 splits inside the reference held one heel strike). false: the last
  // one-step interval.
  bool splitJudgedByTwoSteps = true;
  // ... but an interval that holds a weak valley (see
  // weakValleyMinSwingMps: the step oscillation went on under the extremum
  // threshold, the trace of a lost valley) is still judged against the last
  // one-step interval alone: after a turn the gait speeds up and the mean of
  // two lags the new rhythm (mobgap test11: 113 instead of 116 matched
  // without this).
  bool splitWeakValleyJudgedByLastStep = true;
  // Extra valleys: an interval shorter than mergeShortIntervalRatio x the
  // rhythm is held until the next valley. The two are one step when together
  // they are shorter than splitLongStepRatio x the rhythm (as one interval
  // they would not be split) and the valley between them is shallow: Vx
  // rises out of it, or falls into it, by less than mergeValleyDepthRatio of
  // the larger of the pair's outer swings (a small bump of Vx inside a step;
  // the valley of a real step is as deep as its neighbours'). Chosen
  // leave-one-person-out on movingreality-lumbar with mobgap-lab as a
  // constraint (docs/signal-chain.md). 0 disables the merge.
  double mergeShortIntervalRatio = 0.8;
  double mergeValleyDepthRatio = 0.3;
  // The gait's own rhythm against extra valleys: the stride from the
  // autocorrelation of the vertical acceleration over about the last
  // strideWindowS (signal/stride_autocorrelation.h; the trunk's vertical
  // motion repeats every stride even in an asymmetric gait), trusted when
  // its peak's coefficient is at least strideMinCoefficient. A very slow
  // gait dips in Vx within a step (the vertical's second harmonic: mr-pp01,
  // 0.94 steps/s, dips 0.32-0.45 of the swing deep, too deep for the depth
  // test); its stride rhythm is slow, while the real short steps after a
  // turn (mobgap test11) come with a fast one.
  //  - mergeStrideStepRatio: an interval shorter than this x half the
  //    stride is held like a short one; a held pair whose two intervals are
  //    both that short is one step, whatever the depth of the valley between
  //    (still together shorter than splitLongStepRatio x the rhythm).
  //  - splitStrideStepRatio: an interval the split rules would split is one
  //    step when it is shorter than this x half the stride (a rhythm gone
  //    short after extra valleys, not a lost valley).
  // Chosen leave-one-person-out on movingreality-lumbar with mobgap-lab and
  // the demo subject as constraints (docs/signal-chain.md). 0 disables each.
  double mergeStrideStepRatio = 0.8;
  double splitStrideStepRatio = 1.3;
  double strideMinCoefficient = 0.35;
  double strideWindowS = 4.0;
  // Where the pieces of a split interval (within a walk) end. true: always
  // at the rhythm: every piece but the last is as long as the
  // previous one-step interval (the rhythm), counted from the opening valley,
  // and the last takes the rest (never less than the others): the interval
  // that ends a walk runs on to the stop (its valley comes late because the
  // body decelerates), so the slow-down goes to the last step. Measured
  // (docs/signal-chain.md): mobgap test11 116 of 122 true steps matched
  // against 114 with equal pieces, the demo subject 1016 of 1016 either way;
  // but it moves one split boundary in the design trials (the end of the
  // 30 cm / 1 Hz walk), and the model tuned on those trials then misses the
  // Table 4 and PDR distance targets (PDR free walks 5.96 / 5.13 % instead of
  // 1.87 / 1.05 %), so it is off; false: decided per interval by
  // splitAtRhythmWithoutWeakValley.
  bool splitPiecesAtRhythm = false;
  // The same rhythm pieces, decided per interval by the data (on by default;
  // splitPiecesAtRhythm = true forces them everywhere). An interval is long
  // for one of two reasons, and Vx inside it tells which:
  //  - the step oscillation went on but a valley's swing stayed under
  //    extremumMinDeltaMps (slow or weak steps): Vx still falls and rises
  //    again inside the interval, by at least weakValleyMinSwingMps each way.
  //    The steps share the interval: equal pieces.
  //  - the oscillation stopped: Vx rises once and falls once over several
  //    step times, with no dip between. That is a walk's stop (the body
  //    decelerates after the last heel strike, its last valley comes late):
  //    the steps before keep the rhythm and the last piece takes the
  //    slow-down, as with splitPiecesAtRhythm.
  // Measured (docs/signal-chain.md): mobgap test11 116 of 122 matched (114
  // with equal pieces); on the demo subject the one interval where the two
  // placements differ (the end of the 30 cm / 1 Hz design walk) holds a
  // weak valley (Vx falls by 0.076 and rises by 0.049 m/s), so it keeps its
  // equal pieces and all 1016 steps are unchanged. 0.02 m/s: the size of
  // Vx's noise-level dips on mobgap.
  bool splitAtRhythmWithoutWeakValley = true;
  double weakValleyMinSwingMps = 0.02;
  // With splitting on, an interval longer than maxStepTimeS is still taken
  // (and split) up to this long: the first of a walk (slow walks start with a
  // long one), or one within maxStepsPerInterval previous steps; anything
  // longer is a pause. 5 s: two of the slowest steps (2 x maxStepTimeS).
  double maxSplitIntervalS = 5.0;

  // Eq. 7 is a sum over samples, so its value scales with the sample rate; we
  // express it at this reference rate (multiply by referenceRate / fs) so a
  // model made at 100 Hz works at any rate.
  double strengthReferenceRateHz = 100.0;

  // Over how many steps frequency and strength are taken
  // (signal/step_feature_span.h). Step: the paper's per-step Eq. 6 and 7.
  // The others average each step with its neighbours, against the
  // step-to-step shift of the valleys at mid-stance (docs/signal-chain.md,
  // "Step features over the stride"); opt-in.
  StepFeatureSpan featureSpan = StepFeatureSpan::Step;

  // A time step longer than this many nominal periods is a gap: the velocity
  // and the extremum search restart (integrating across a gap is meaningless).
  double gapPeriods = 5.0;
};

}  // namespace stepfis::signal
