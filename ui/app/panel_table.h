#pragma once
// The main window's panels, declared once: the tabs (in this order), the View
// menu entries, the shortcuts, the shortcut help and the --screenshot-panel
// names all come from panelTable().

#include <QKeyCombination>
#include <QString>
#include <QStringList>
#include <span>

class QWidget;

namespace stepfis::ui {

class ModelDocument;
class SubjectSession;

enum class Panel { Membership, Rules, Surface, Viewer, Subject, Recording, LiveFit, Tuning, Export, Compare, Trajectory };

// What a panel is built from.
struct PanelContext {
  ModelDocument* document;
  SubjectSession* session;
  QWidget* parent;
};

struct PanelSpec {
  Panel id;
  const char* name;     // --screenshot-panel NAME and MainWindow::showPanel(NAME)
  const char* title;    // tab title and View menu entry, with its & mnemonic (translated in the "MainWindow" context)
  const char* toolTip;  // the tab's tooltip, before the shortcut (translated likewise)
  QKeyCombination shortcut;
  QWidget* (*create)(const PanelContext&);
};

// Every panel, in tab order.
[[nodiscard]] std::span<const PanelSpec> panelTable();
[[nodiscard]] const PanelSpec& panelSpec(Panel id);
// nullptr for a name no panel has.
[[nodiscard]] const PanelSpec* findPanel(const QString& name);
// The names, in tab order ("membership", "rules", ...).
[[nodiscard]] QStringList panelNames();

// Translated title, with and without its mnemonic; the shortcut as text.
[[nodiscard]] QString panelTitle(const PanelSpec& spec);
[[nodiscard]] QString panelPlainTitle(const PanelSpec& spec);
[[nodiscard]] QString panelToolTip(const PanelSpec& spec);  // "... (Ctrl+1)"
[[nodiscard]] QString panelShortcutText(const PanelSpec& spec);
// "Ctrl+1 Membership functions, Ctrl+2 Rules, ...", for the shortcut help.
[[nodiscard]] QString panelShortcutHelp();

}  // namespace stepfis::ui
