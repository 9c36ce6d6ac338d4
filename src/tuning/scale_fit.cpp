#include "tuning/scale_fit.h"

#include <cmath>
#include <stdexcept>

#include <nlopt.hpp>

namespace stepfis::tuning {

namespace {

// Scaled values on a binary grid (2^-20 of the unit): the validator's
// coverage grid, min + (max - min) * i / n, then lands exactly on max again,
// where a shoulder ends; with arbitrary products it can land one ulp beyond
// and report a hole at the range end.
double onGrid(double x) { return std::ldexp(std::round(std::ldexp(x, 20)), -20); }

void scaleVariable(fis::Variable& v, double factor) {
  v.min = onGrid(v.min * factor);
  v.max = onGrid(v.max * factor);
  for (fis::Term& t : v.terms)
    for (std::size_t i = 0; i < t.params.size(); ++i) t.params[i] = onGrid(t.params[i] * factor);
}

struct FitState {
  const fis::Engine* prior;
  Objective* objective;
};

double scaleObjective(unsigned /*n*/, const double* x, double* /*grad*/, void* data) {
  auto* state = static_cast<FitState*>(data);
  return state->objective->dataLoss(scaledModel(*state->prior, {std::exp(x[0]), std::exp(x[1])}));
}

}  // namespace

fis::Engine scaledModel(const fis::Engine& prior, Scales scales) {
  if (!(scales.length > 0.0 && scales.strength > 0.0 && std::isfinite(scales.length) && std::isfinite(scales.strength)))
    throw std::invalid_argument("the length and strength scales must be > 0");
  if (prior.inputCount() < 2) throw std::invalid_argument("scaling needs a (frequency, strength) model");
  fis::Engine out = prior;
  scaleVariable(out.output, scales.length);
  scaleVariable(out.inputs[1], scales.strength);
  return out;
}

ScaleFit fitScales(const fis::Engine& prior, const std::vector<TrialData>& trials, ObjectiveOptions options) {
  options.pullWeight = 0.0;
  Objective objective(trials, options);
  FitState state{&prior, &objective};
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({std::log(kMinLengthScale), std::log(kMinStrengthScale)});
  opt.set_upper_bounds({std::log(kMaxLengthScale), std::log(kMaxStrengthScale)});
  opt.set_initial_step({0.05, 0.1});
  opt.set_xtol_abs(1e-5);
  opt.set_maxeval(200);
  opt.set_min_objective(&scaleObjective, &state);
  std::vector<double> x{0.0, 0.0};
  ScaleFit fit;
  fit.priorObjective = objective.dataLoss(prior);
  double f = fit.priorObjective;
  try {
    (void)opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    // x holds the best point found
  }
  fit.scales = {std::exp(x[0]), std::exp(x[1])};
  fit.objective = objective.dataLoss(scaledModel(prior, fit.scales));
  if (fit.objective > fit.priorObjective) {  // never worse than the prior itself
    fit.scales = {};
    fit.objective = fit.priorObjective;
  }
  return fit;
}

}  // namespace stepfis::tuning
