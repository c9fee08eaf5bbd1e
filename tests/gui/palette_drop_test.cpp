// A network built the way a person builds it: components dragged from the palette onto the canvas
// (the palette's own drag data dropped on the view), connected port to port, a parameter set in
// the panel; then zoom and fit to view, and the saved file run by `bcf run`.
#include "bcf_cli.hpp"
#include "qt_environment.hpp"

#include "canvas_scene.hpp"
#include "canvas_view.hpp"
#include "document.hpp"
#include "main_window.hpp"
#include "node_item.hpp"
#include "palette_dock.hpp"

#include <gtest/gtest.h>
#include <QAbstractItemModel>
#include <QDropEvent>
#include <QMimeData>
#include <QTreeWidget>

#include <memory>

using bcf::studio::MainWindow;
using bcf::studio::test::test_registry;

namespace {

// The palette's drag data for plugin/shown, as its tree makes it when a drag starts.
std::unique_ptr<QMimeData> drag_data(QTreeWidget* tree, const QString& plugin, const QString& shown) {
  QAbstractItemModel* model = tree->model();
  for (int g = 0; g < model->rowCount(); ++g) {
    const QModelIndex group = model->index(g, 0);
    if (model->data(group).toString() != plugin) continue;
    for (int i = 0; i < model->rowCount(group); ++i) {
      const QModelIndex item = model->index(i, 0, group);
      if (model->data(item).toString() == shown) return std::unique_ptr<QMimeData>(model->mimeData({item}));
    }
  }
  return nullptr;
}

// Drops `data` on the canvas at a point of the view's viewport, as the end of a drag does.
void drop(MainWindow& window, const QMimeData& data, QPoint at) {
  QWidget* viewport = window.view()->viewport();
  QDragEnterEvent enter(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(viewport, &enter);
  ASSERT_TRUE(enter.isAccepted()) << "the canvas refused the palette's drag";
  QDropEvent event(at, Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(viewport, &event);
}

TEST(PaletteDrop, DraggedComponentsConnectedAndSetRunWithTheCommandLine) {
  MainWindow window(test_registry());
  window.resize(1200, 800);
  window.show();
  QApplication::processEvents();
  auto& doc = window.document();

  const auto ramp = drag_data(window.palette()->tree(), "testkit", "Ramp");
  const auto scale = drag_data(window.palette()->tree(), "testkit", "Scale");
  ASSERT_TRUE(ramp && scale);
  drop(window, *ramp, {200, 200});
  drop(window, *scale, {500, 220});
  ASSERT_EQ(doc.network().nodes.size(), 2u);
  const auto& first = doc.network().nodes[0];
  EXPECT_EQ(first.component, "testkit.Ramp");
  EXPECT_EQ(doc.network().nodes[1].component, "testkit.Scale");
  // The node lands where it was dropped (its position is the scene point under the cursor).
  ASSERT_TRUE(first.position.has_value());
  const QPointF scene_point = window.view()->mapToScene(QPoint(200, 200));
  EXPECT_NEAR((*first.position)[0], scene_point.x(), 1.0);
  EXPECT_NEAR((*first.position)[1], scene_point.y(), 1.0);

  const std::string r = first.name, s = doc.network().nodes[1].name;
  EXPECT_EQ(doc.connect_ports({r, "series"}, {s, "series"}), "");
  EXPECT_EQ(doc.set_parameter(s, "factor", "2.5"), "");

  // Zoom and fit: the view's scale changes by the factor, and fitting shows both nodes.
  const double before = window.view()->transform().m11();
  window.view()->zoom_by(1.25);
  EXPECT_NEAR(window.view()->transform().m11(), before * 1.25, 1e-9);
  window.view()->fit_all();
  QApplication::processEvents();
  const QRectF visible = window.view()->mapToScene(window.view()->viewport()->rect()).boundingRect();
  for (const auto& n : doc.network().nodes)
    EXPECT_TRUE(visible.contains(window.scene()->node_item(n.name)->sceneBoundingRect())) << n.name;

  bcf::test::TempDir dir("gui-palette-drop");
  const auto file = dir.path() / "dropped.yaml";
  ASSERT_TRUE(window.save_file(QString::fromStdString(file.string())));
  const auto run = bcf::test::run_command(bcf::test::bcf_command("run '" + file.string() + "' -q -o '" +
                                                                     (dir.path() / "out").string() + "'"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

}  // namespace
