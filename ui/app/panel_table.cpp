#include "app/panel_table.h"

#include <QCoreApplication>
#include <QKeySequence>
#include <array>

#include "views/compare_view.h"
#include "views/export_panel.h"
#include "views/live_fit_panel.h"
#include "views/membership_editor.h"
#include "views/recording_view.h"
#include "views/rule_table_view.h"
#include "views/rule_viewer.h"
#include "views/subject_panel.h"
#include "views/surface_panel.h"
#include "views/trajectory_view.h"
#include "views/tuning_panel.h"

namespace stepfis::ui {

namespace {

QWidget* membership(const PanelContext& c) {
  auto* p = new MembershipEditor(c.document, c.parent);
  p->setSession(c.session);  // the subject's steps along the charts' axes
  return p;
}
QWidget* surface(const PanelContext& c) {
  auto* p = new SurfacePanel(c.document, c.parent);
  p->setSession(c.session);  // the subject's steps on the surface and heat map
  return p;
}
QWidget* rules(const PanelContext& c) { return new RuleTableView(c.document, c.parent); }
QWidget* viewer(const PanelContext& c) { return new RuleViewer(c.document, c.parent); }
QWidget* subject(const PanelContext& c) { return new SubjectPanel(c.session, c.parent); }
QWidget* recording(const PanelContext& c) { return new RecordingView(c.document, c.session, c.parent); }
QWidget* liveFit(const PanelContext& c) { return new LiveFitPanel(c.document, c.session, c.parent); }
QWidget* tuning(const PanelContext& c) { return new TuningPanel(c.document, c.session, c.parent); }
QWidget* exportC(const PanelContext& c) { return new ExportPanel(c.document, c.parent); }
QWidget* compare(const PanelContext& c) { return new CompareView(c.document, c.session, c.parent); }
QWidget* trajectory(const PanelContext& c) { return new TrajectoryView(c.document, c.session, c.parent); }

constexpr QKeyCombination ctrl(Qt::Key key) { return QKeyCombination(Qt::ControlModifier, key); }

const std::array kPanels{
    PanelSpec{Panel::Membership, "membership", QT_TRANSLATE_NOOP("MainWindow", "&Membership functions"),
              QT_TRANSLATE_NOOP("MainWindow", "Drag vertices or type exact values"), ctrl(Qt::Key_1), membership},
    PanelSpec{Panel::Rules, "rules", QT_TRANSLATE_NOOP("MainWindow", "&Rules"),
              QT_TRANSLATE_NOOP("MainWindow", "The rule table"), ctrl(Qt::Key_2), rules},
    PanelSpec{Panel::Surface, "surface", QT_TRANSLATE_NOOP("MainWindow", "S&urface"),
              QT_TRANSLATE_NOOP("MainWindow", "Step length over frequency x strength"), ctrl(Qt::Key_3), surface},
    PanelSpec{Panel::Viewer, "viewer", QT_TRANSLATE_NOOP("MainWindow", "Rule &viewer"),
              QT_TRANSLATE_NOOP("MainWindow", "Why the model answers what it answers at one point"), ctrl(Qt::Key_4),
              viewer},
    PanelSpec{Panel::Subject, "subject", QT_TRANSLATE_NOOP("MainWindow", "Su&bject"),
              QT_TRANSLATE_NOOP("MainWindow", "The subject's profile and recordings"), ctrl(Qt::Key_5), subject},
    PanelSpec{Panel::Recording, "recording", QT_TRANSLATE_NOOP("MainWindow", "Re&cording"),
              QT_TRANSLATE_NOOP("MainWindow", "One recording's signals and steps"), ctrl(Qt::Key_6), recording},
    PanelSpec{Panel::LiveFit, "live", QT_TRANSLATE_NOOP("MainWindow", "&Live fit"),
              QT_TRANSLATE_NOOP("MainWindow", "Table 4 for the subject's walks, live"), ctrl(Qt::Key_7), liveFit},
    PanelSpec{Panel::Tuning, "tuning", QT_TRANSLATE_NOOP("MainWindow", "&Tuning"),
              QT_TRANSLATE_NOOP("MainWindow", "Tune the model on the subject's walks"), ctrl(Qt::Key_8), tuning},
    PanelSpec{Panel::Export, "export", QT_TRANSLATE_NOOP("MainWindow", "E&xport C"),
              QT_TRANSLATE_NOOP("MainWindow", "The model as a C99 header for firmware"), ctrl(Qt::Key_9), exportC},
    PanelSpec{Panel::Compare, "compare", QT_TRANSLATE_NOOP("MainWindow", "C&ompare"),
              QT_TRANSLATE_NOOP("MainWindow", "Two models side by side: surfaces, B - A, Table 4"), ctrl(Qt::Key_0),
              compare},
    PanelSpec{Panel::Trajectory, "trajectory", QT_TRANSLATE_NOOP("MainWindow", "Tr&ajectory"),
              QT_TRANSLATE_NOOP("MainWindow", "The PDR track of a walk under the current model"), ctrl(Qt::Key_T),
              trajectory},
};

QString translated(const char* text) { return QCoreApplication::translate("MainWindow", text); }

}  // namespace

std::span<const PanelSpec> panelTable() { return kPanels; }

const PanelSpec& panelSpec(Panel id) {
  for (const PanelSpec& s : kPanels)
    if (s.id == id) return s;
  return kPanels.front();  // unreachable: every Panel is in the table (tested)
}

const PanelSpec* findPanel(const QString& name) {
  for (const PanelSpec& s : kPanels)
    if (name == QLatin1String(s.name)) return &s;
  return nullptr;
}

QStringList panelNames() {
  QStringList names;
  for (const PanelSpec& s : kPanels) names << QString::fromLatin1(s.name);
  return names;
}

QString panelTitle(const PanelSpec& spec) { return translated(spec.title); }

QString panelPlainTitle(const PanelSpec& spec) {
  QString t = panelTitle(spec);
  t.remove(QLatin1Char('&'));
  return t;
}

QString panelShortcutText(const PanelSpec& spec) { return QKeySequence(spec.shortcut).toString(QKeySequence::NativeText); }

QString panelToolTip(const PanelSpec& spec) {
  return QStringLiteral("%1 (%2)").arg(translated(spec.toolTip), panelShortcutText(spec));
}

QString panelShortcutHelp() {
  QStringList parts;
  for (const PanelSpec& s : kPanels) parts << QStringLiteral("%1 %2").arg(panelShortcutText(s), panelPlainTitle(s));
  return parts.join(QStringLiteral(", "));
}

}  // namespace stepfis::ui
