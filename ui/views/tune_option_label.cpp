#include "views/tune_option_label.h"

#include <QCoreApplication>

namespace stepfis::ui {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("TuningPanel", text); }
}  // namespace

QString tuneOptionLabel(tuning::TuneOptionField field) {
  using F = tuning::TuneOptionField;
  switch (field) {
    case F::Algorithm: return tr("NLopt algorithm");
    case F::MaxEvaluations: return tr("max. evaluations");
    case F::MaxTime: return tr("max. time");
    case F::Seed: return tr("seed");
    case F::MinWidth: return tr("min. peak spacing (of range)");
    case F::HuberDelta: return tr("Huber delta");
    case F::Pull: return tr("pull to start (cm²)");
    case F::TransientWeight: return tr("transient-step weight");
    case F::Smoothness: return tr("surface smoothness");
    case F::StrengthSpacing: return tr("smoothness grid's strength spacing");
    case F::Anchor: return tr("pull to the subject's law (cm²)");
    case F::SearchRules: return tr("search the rule consequents too");
    case F::Monotone: return tr("rule search keeps the table monotone");
    case F::Starts: return tr("starts");
    case F::Ensemble: return tr("ensemble members");
    case F::ScalesOnly: return tr("start as a departure from the model");
    case F::PullCandidates: return tr("pull chosen by cross-validation among");
    case F::PullFolds: return tr("cross-validation leaves out");
    case F::LawFirst:
    case F::LawOnly: return tr("start from the subject's law");
    case F::FreeWeights: return tr("rule weights (opt-in)");
    case F::Rounds:
    case F::StartSpread:
    case F::MemberSpread:
    case F::MemberEvaluations:
    case F::EnsembleTrim:
    case F::FitStarts:
    case F::DistillGrid:
    case F::Workers: break;  // not on the panel
  }
  return QString::fromStdString(tuning::tuneOptionName(field));
}

}  // namespace stepfis::ui
