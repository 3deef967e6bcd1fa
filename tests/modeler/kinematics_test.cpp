// Part placements from actions (T then M(q) · T in the parent frame), command playback,
// and gizmo drags computed by the view scene.
#include <QtTest>

#include <cmath>

#include "document/kinematics.h"
#include "document/object_document.h"
#include "modeler_test_util.h"
#include "views/view_scene.h"

using namespace somod;
using namespace somod::modeler;

namespace {

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).norm() < 1e-9;
}

}  // namespace

class KinematicsTest : public QObject {
  Q_OBJECT
 private slots:
  void rotationMovesThePartAndItsChildren() {
    auto doc = test::openSample("door.smobj");
    const formats::SmartObject& o = doc->object();
    const auto rest = partPlacements(o, initialActionValues(o));
    const auto open = partPlacements(o, {M_PI / 2});
    const int leaf = indexOfName(o, ItemKind::Part, "leaf");
    const int handle = indexOfName(o, ItemKind::Part, "handle");
    // The swing turns about -z through the hinge at the origin: +x goes to -y.
    QVERIFY(near(open[std::size_t(leaf)] * Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0)));
    QVERIFY(
        near(open[std::size_t(handle)] * Eigen::Vector3d(0.8, 0, 1), Eigen::Vector3d(0, -0.8, 1)));
    QVERIFY(rest[std::size_t(leaf)].isApprox(Eigen::Isometry3d::Identity()));
  }

  void translationMovesAlongTheAxisInTheParentFrame() {
    auto doc = test::openSample("drawer.smobj");
    const formats::SmartObject& o = doc->object();
    const formats::Action& slide = o.actions.front();
    const int drawer = indexOfName(o, ItemKind::Part, slide.part);
    std::vector<double> values = initialActionValues(o);
    const Eigen::Vector3d at0 = partPlacements(o, values)[std::size_t(drawer)].translation();
    values[0] = slide.initial + 0.2;
    const Eigen::Vector3d at1 = partPlacements(o, values)[std::size_t(drawer)].translation();
    QVERIFY(near(at1 - at0, 0.2 * slide.axis.normalized()));
  }

  void commandsPlayAtTheirSpeed() {
    auto doc = test::openSample("door.smobj");
    const formats::SmartObject& o = doc->object();
    const formats::Command* ajar = o.findCommand("ajar");  // to 0.5 rad at 0.5 rad/s
    QVERIFY(ajar);
    const std::vector<double> start = initialActionValues(o);
    QCOMPARE(commandDuration(o, *ajar, start), 1.0);
    QCOMPARE(commandValuesAt(o, *ajar, start, 0.5)[0], 0.25);
    QCOMPARE(commandValuesAt(o, *ajar, start, 5.0)[0], 0.5);  // stops at the target
  }

  void dragsChangeTheRightFields() {
    auto doc = test::openSample("door.smobj");
    ViewScene scene(doc.get(), nullptr);
    const ItemRef frame{ItemKind::Part, indexOfName(doc->object(), ItemKind::Part, "frame")};
    const AnyItem start = itemAt(doc->object(), ItemKind::Part, frame.index);
    const auto turned =
        std::get<formats::Part>(scene.dragged(frame, start, GizmoHandle::RotateZ, 0.5));
    QVERIFY(near(turned.transform.rpy, Eigen::Vector3d(0, 0, 0.5)));
    const auto moved =
        std::get<formats::Part>(scene.dragged(frame, start, GizmoHandle::MoveY, 0.25));
    QVERIFY(near(moved.transform.translation, Eigen::Vector3d(0, 0.25, 0)));
    const ItemRef grasp{ItemKind::Gesture, 0};
    const auto g = std::get<formats::Gesture>(
        scene.dragged(grasp, itemAt(doc->object(), ItemKind::Gesture, 0), GizmoHandle::MoveZ, 0.1));
    QVERIFY(near(g.site, doc->object().gestures[0].site + Eigen::Vector3d(0, 0, 0.1)));
    const ItemRef front{ItemKind::Position, 0};
    QVERIFY(!scene.gizmoFor(front)->rotate[0]);  // agents only turn about z
  }

  void rpyRoundTrips() {
    for (const Eigen::Vector3d& rpy :
         {Eigen::Vector3d(0.1, -0.4, 2.0), Eigen::Vector3d(-1.2, 0.3, -3.0),
          Eigen::Vector3d(0, 0, 0)}) {
      formats::Transform t;
      t.rpy = rpy;
      QVERIFY(near(rpyOf(t.isometry().linear()), rpy));
    }
  }
};

QTEST_GUILESS_MAIN(KinematicsTest)
#include "kinematics_test.moc"
