#pragma once
// What the coupling-group tests of bcf-studio share: the `bcf` command line of the build tree,
// clicks and right-clicks on the canvas scene, typing into the panel, and the coupled-oscillators
// network of the user guide built as a person builds it.
#include "bcf_cli.hpp"
#include "qt_environment.hpp"

#include "canvas_scene.hpp"
#include "main_window.hpp"
#include "node_item.hpp"
#include "parameter_dock.hpp"

#include <gtest/gtest.h>
#include <QAction>
#include <QApplication>
#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneMouseEvent>
#include <QLineEdit>
#include <QMenu>
#include <QTimer>
#include <map>
#include <string>
#include <vector>

namespace bcf::studio::test {

using bcf::test::bcf_cli;

// `bcf run FILE` in `dir`: what a person would run on the saved file.
inline bcf::test::CommandResult bcf_run(const std::filesystem::path& file, const std::filesystem::path& out) {
  return bcf::test::run_command(bcf_cli() + " run " + file.string() + " -q -o " + out.string());
}

inline void click(CanvasScene& scene, QPointF at) {
  for (auto type : {QEvent::GraphicsSceneMousePress, QEvent::GraphicsSceneMouseRelease}) {
    QGraphicsSceneMouseEvent e(type);
    e.setScenePos(at);
    e.setButton(Qt::LeftButton);
    e.setButtons(type == QEvent::GraphicsSceneMouseRelease ? Qt::NoButton : Qt::LeftButton);
    QApplication::sendEvent(&scene, &e);
  }
}

// A right-click on the scene at `at`: the context menu opens (modal, as on screen), its actions
// are recorded (object name -> enabled) and the one named `pick` is triggered as a click on it
// would, then the menu closes. `pick` empty: the menu is closed without a choice.
struct MenuSeen {
  bool opened = false;
  std::map<std::string, bool> enabled;  // object name -> enabled
  std::map<std::string, std::string> text;
};
inline MenuSeen right_click(CanvasScene& scene, QPointF at, const std::string& pick) {
  MenuSeen seen;
  QTimer::singleShot(0, [&] {
    auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    if (!menu) return;
    seen.opened = true;
    for (QAction* a : menu->actions()) {
      seen.enabled[a->objectName().toStdString()] = a->isEnabled();
      seen.text[a->objectName().toStdString()] = a->text().toStdString();
    }
    if (!pick.empty())
      if (auto* a = menu->findChild<QAction*>(QString::fromStdString(pick))) a->trigger();  // nothing if disabled
    menu->close();
  });
  // Should the popup not open modally, nothing may stay open past the test.
  QTimer::singleShot(3000, [] {
    if (QWidget* popup = QApplication::activePopupWidget()) popup->close();
  });
  QGraphicsSceneContextMenuEvent e(QEvent::GraphicsSceneContextMenu);
  e.setScenePos(at);
  e.setScreenPos(QPoint(200, 200));
  e.setReason(QGraphicsSceneContextMenuEvent::Mouse);
  QApplication::sendEvent(&scene, &e);
  return seen;
}

// Typing into a line edit of the panel and leaving it (a parameter, or a group's setting).
inline void type_into(ParameterPanel* panel, const std::string& key, const QString& text) {
  auto* line = qobject_cast<QLineEdit*>(panel->editor(key));
  ASSERT_TRUE(line) << key;
  ASSERT_TRUE(line->isEnabled()) << key;
  line->setText(text);
  emit line->textEdited(text);
  emit line->editingFinished();
}

inline void set_parameter(MainWindow& window, const std::string& node, const std::string& parameter,
                          const QString& text) {
  window.scene()->select_node(node);
  ASSERT_EQ(window.parameters()->node().toStdString(), node);
  type_into(window.parameters(), parameter, text);
  ASSERT_EQ(window.parameters()->problem(parameter), "") << node << "." << parameter;
}

inline bool mentions(const std::vector<bcf::Diagnostic>& ds, const std::string& text) {
  for (const auto& d : ds)
    if (d.message.find(text) != std::string::npos) return true;
  return false;
}

// Two equal oscillators joined by a coupling spring (docs/user-guide.md), oscillator at x = 100
// and oscillator_2 at x = 420, each feeding the other's partner input; not coupled yet.
inline void build_oscillators(MainWindow& window) {
  auto& doc = window.document();
  ASSERT_EQ(doc.add_node("testkit.Oscillator", {100, 100}), "");
  ASSERT_EQ(doc.add_node("testkit.Oscillator", {420, 100}), "");  // named oscillator_2
  for (const std::string n : {"oscillator", "oscillator_2"}) {
    set_parameter(window, n, "mass", "1 kg");
    set_parameter(window, n, "stiffness", "100 N/m");
    set_parameter(window, n, "coupling_stiffness", "20 N/m");
    set_parameter(window, n, "max_step", "5 ms");
  }
  set_parameter(window, "oscillator", "x0", "10 cm");
  ASSERT_EQ(doc.connect_ports({"oscillator", "motion"}, {"oscillator_2", "partner"}), "");
  ASSERT_EQ(doc.connect_ports({"oscillator_2", "motion"}, {"oscillator", "partner"}), "");
}

// The centre of a node's header, where a person clicks it.
inline QPointF on_node(CanvasScene& scene, const std::string& node) {
  auto* item = scene.node_item(node);
  return item->mapToScene(QPointF(60, 12));
}

}  // namespace bcf::studio::test
