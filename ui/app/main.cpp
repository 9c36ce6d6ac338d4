// stepfis-workbench: the Qt workbench. All logic lives in the stepfis_ui_* libraries.

#include <QApplication>

#include "app/startup.h"

int main(int argc, char** argv) {
  if (const auto cannotStart = stepfis::ui::chooseDisplayPlatform(argc, argv)) return *cannotStart;
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("stepfis"));
  QApplication::setApplicationName(QStringLiteral("stepfis-workbench"));
  QApplication::setApplicationVersion(QStringLiteral(STEPFIS_VERSION));

  int exitCode = 0;
  const auto options = stepfis::ui::parseStartupOptions(QApplication::arguments(), exitCode);
  if (!options) return exitCode;
  return stepfis::ui::runWorkbench(*options);
}
