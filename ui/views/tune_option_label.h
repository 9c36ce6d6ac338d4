#pragma once
// The words the workbench shows for a tuning option: its control's label, and
// the name a problem with it is reported by (validateTuneOptions' namer).
// Options that have no control on the panel get tuning::tuneOptionName's words.

#include <QString>

#include "tuning/tune_options_check.h"

namespace stepfis::ui {

[[nodiscard]] QString tuneOptionLabel(tuning::TuneOptionField field);

}  // namespace stepfis::ui
