#pragma once
// "frequency (Hz)": how every axis and title names a model variable (its
// unit in brackets, none when the model gives none).

#include <QString>

#include "fis/variable.h"

namespace stepfis::ui {

[[nodiscard]] inline QString variableLabel(const fis::Variable& v) {
  return QString::fromStdString(v.name) +
         (v.unit.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(v.unit)));
}

}  // namespace stepfis::ui
