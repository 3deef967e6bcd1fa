// Every sample renders in a real window: the object covers a plausible share of the
// pixels, and a click on the centre pixel selects a part.
#include <QtTest>

#include "document/object_document.h"
#include "modeler_test_util.h"
#include "views/view_scene.h"
#include "views/viewport.h"

using namespace somod;
using namespace somod::modeler;

namespace {

/// Share of pixels that differ from the background colour of the top-left corner.
double coverage(const QImage& image) {
  const QRgb background = image.pixel(2, 2);
  long long differing = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (std::abs(qRed(p) - qRed(background)) + std::abs(qGreen(p) - qGreen(background)) +
              std::abs(qBlue(p) - qBlue(background)) >
          24)
        ++differing;
    }
  return double(differing) / (double(image.width()) * image.height());
}

}  // namespace

class ViewportTest : public QObject {
  Q_OBJECT
 private slots:
  void everySampleRendersAndPicks_data() {
    QTest::addColumn<QString>("path");
    for (const QString& path : test::sampleObjectFiles())
      QTest::newRow(qPrintable(QFileInfo(path).baseName())) << path;
  }

  void everySampleRendersAndPicks() {
    QFETCH(QString, path);
    formats::Diagnostics diagnostics;
    std::unique_ptr<ObjectDocument> doc = ObjectDocument::load(path, diagnostics);
    QVERIFY2(doc, qPrintable(test::joined(diagnostics)));
    ViewScene scene(doc.get(), nullptr);
    Viewport viewport(&scene);
    viewport.resize(640, 480);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    const QImage image = viewport.grabFramebuffer();
    QVERIFY2(viewport.glProblem().isEmpty(), qPrintable(viewport.glProblem()));
    QVERIFY2(scene.meshDiagnostics().empty(), qPrintable(test::joined(scene.meshDiagnostics())));
    QVERIFY(!image.isNull());
    if (qEnvironmentVariableIsSet("SOMOD_TEST_IMAGES"))
      image.save(qEnvironmentVariable("SOMOD_TEST_IMAGES") + "/" + QFileInfo(path).baseName() +
                 ".png");
    const double share = coverage(image);
    // Framed whole, an object (with its grid, footprints and hands) fills a good part of the
    // view but not all of it.
    QVERIFY2(share > 0.05 && share < 0.95, qPrintable(QString::number(share)));

    // Aim at a part's centre and click the middle pixel: that part is selected (with the
    // hands and footprints, which are picked before parts, hidden).
    scene.setShown(ItemKind::Gesture, false);
    scene.setShown(ItemKind::Position, false);
    viewport.camera().frame(scene.bounds(ItemRef{ItemKind::Part, 0}));
    const ItemRef picked = viewport.pickAt(QPoint(viewport.width() / 2, viewport.height() / 2));
    QCOMPARE(int(picked.kind), int(ItemKind::Part));
    QCOMPARE(doc->currentItem(), picked);
  }
};

QTEST_MAIN(ViewportTest)
#include "viewport_test.moc"
