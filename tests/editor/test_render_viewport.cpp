// The viewport drawn for real (OpenGL under a virtual X display): the cloth where its
// particles project and the background elsewhere, wireframe, heat map, two-sided lighting,
// the scene's texture the right way up and a missing one tolerated; and the mouse and keys
// that grab particles and move pins. The pins and the colliders are those of the standard
// plugins and those of a third-party plugin (tests/fakeplugins/fake_third_party.cpp) that
// takes the same roles under other names: both are pinned, dragged, moved and drawn alike.
//
// Setting WEFT_RENDER_DUMP_DIR saves every grabbed image there, to look at.

#include "ClothRenderer.h"
#include "EditorDocument.h"
#include "GLDriverResidency.h"
#include "TestSupport.h"
#include "Viewport.h"

#include <weft/Pinning.h>
#include <weft/Roles.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <memory>

using namespace weft;
using namespace weft::editor;

namespace {

// tests/data/scenes/cli_small.yaml: a 6 x 5 grid, 1 m x 1 m in the xy plane, top row at
// y = 0 from x = -0.5 to 0.5, pinned at its top corners 0 and 4. Vertex (r, c) = 5 r + c
// lies at (-0.5 + c / 4, -r / 5, 0).
const char* const kSmallScene = R"(weft: 1
name: Small curtain
cloth:
  grid: {rows: 6, cols: 5, width: 1.0, height: 1.0, origin: [-0.5, 0, 0], plane: xy}
  mass: 0.1
%1
  springs:
    structural: {stiffness: 200, damping: 0.1}
    shear: {stiffness: 100, damping: 0.1}
    bend: {stiffness: 10, damping: 0.05}
integrator: {type: semi_implicit_euler, dt: 0.001, viscosity: 0.999}
forces:
  - {type: springs}
  - {type: gravity, g: [0, -9.81, 0]}
constraints:
  - {type: pins, vertices: [0, 4]}
)";

Vec3 gridPoint(float row, float col) { return Vec3(-0.5f + col / 4, -row / 5, 0); }

QColor toColor(const Vec3& rgb) { return QColor::fromRgbF(rgb.x(), rgb.y(), rgb.z()); }

int colorDistance(const QColor& a, const QColor& b) {
    return std::max({std::abs(a.red() - b.red()), std::abs(a.green() - b.green()),
                     std::abs(a.blue() - b.blue())});
}

QByteArray describe(const QColor& c) {
    return QByteArray::number(c.red()) + "," + QByteArray::number(c.green()) + "," +
           QByteArray::number(c.blue());
}

void send(QWidget& widget, QEvent::Type type, const QPointF& position, Qt::MouseButton button,
          Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QMouseEvent event(type, position, widget.mapToGlobal(position), button, buttons, modifiers);
    QCoreApplication::sendEvent(&widget, &event);
}

// A document with a scene and a viewport of 400 x 300 pixels showing it, framed.
struct Fixture {
    EditorDocument document{test::plugins()};
    std::unique_ptr<Viewport> view;

    bool open(const QString& path) {
        QString error;
        if (!document.open(path, &error)) {
            qWarning("%s", qPrintable(error));
            return false;
        }
        view = std::make_unique<Viewport>(document);
        view->resize(400, 300);
        view->show();
        if (!QTest::qWaitForWindowExposed(view.get())) return false;
        view->frameCloth();
        return true;
    }

    QImage grab(const char* name) {
        QImage image = view->grabFramebuffer();
        const QString dir = qEnvironmentVariable("WEFT_RENDER_DUMP_DIR");
        if (!dir.isEmpty()) image.save(QDir(dir).filePath(QString(name) + ".png"));
        return image;
    }

    // Where a world point appears, in widget pixels.
    QPointF pixelOf(const Vec3& p) const {
        const auto pixel =
            projectToPixel(view->camera().viewProjection(), Vec2(view->width(), view->height()), p);
        return pixel ? QPointF(pixel->x(), pixel->y()) : QPointF(-1, -1);
    }

    QColor colorAt(const QImage& image, const Vec3& p) const {
        const QPointF pixel = pixelOf(p) * view->devicePixelRatioF();
        return image.pixelColor(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
    }

    Vec3 position(Index p) { return document.controller().frame().positions[p]; }
    bool isPinned(Index p) {
        return document.controller().locked([&] {
            return document.controller().simulation().cloth().isPinned(p);
        });
    }
};

QString smallScene() { return QString::fromStdString(test::dataPath("scenes/cli_small.yaml")); }

// cli_small.yaml with its own text replaced (`from` by `to`), written to `dir`.
QString variantOf(const QString& scene, const QTemporaryDir& dir, const QString& from,
                  const QString& to) {
    QFile source(scene);
    if (!source.open(QIODevice::ReadOnly)) return {};
    QString text = QString::fromUtf8(source.readAll());
    if (!text.contains(from)) return {};
    text.replace(from, to);
    const QString path = dir.filePath("variant.yaml");
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly)) return {};
    out.write(text.toUtf8());
    return path;
}

// The pins of the small scene: the standard `pins`, or the third-party `clamps`.
void pinsRows() {
    QTest::addColumn<QString>("pins");
    QTest::newRow("standard pins") << QString("{type: pins, vertices: [0, 4]}");
    QTest::newRow("third-party clamps") << QString("{type: clamps, held: [0, 4]}");
}

// The small scene with those pins; empty on failure.
QString sceneWithPins(const QTemporaryDir& dir, const QString& pins) {
    return variantOf(smallScene(), dir, "{type: pins, vertices: [0, 4]}", pins);
}

// The constraint that holds vertex p, through its role.
bool pinsHold(EditorDocument& document, Index p) {
    for (const WithRole<Pinning>& pins : document.pinningComponents())
        if (document.controller().locked([&] { return pins.role->holds(p); })) return true;
    return false;
}

// Points inside quads of the grid, away from its edges and its pinned corners.
std::vector<Vec3> interiorPoints() {
    return {gridPoint(1.5f, 1.5f), gridPoint(2.5f, 2.0f), gridPoint(3.5f, 2.5f),
            gridPoint(2.5f, 0.5f), gridPoint(4.5f, 3.5f)};
}

}  // namespace

class TestRenderViewport : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() {
        test::plugins().loadDirectories({std::string(WEFT_TEST_PLUGIN_DIR) + "/third_party"});
        QVERIFY(test::plugins().find("clamps") && test::plugins().find("disc"));
    }
    void cleanupTestCase() { test::keepGLDriverLoaded(); }

    void smoothNormalsAreAreaWeighted() {
        // Triangle A (0, 1, 2) lies in z = 0 with area 1/2: (1,0,0) x (0,1,0) = (0, 0, 1).
        // Triangle B (0, 3, 1) lies in y = 0 with area 1: (0,0,2) x (1,0,0) = (0, 2, 0).
        // Vertices 0 and 1 share both: (0, 2, 1) / sqrt 5. Vertex 4 has no triangle but a
        // degenerate one: +z. The triangle naming vertex 9 does not exist and is skipped.
        const std::vector<Vec3> positions{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
                                          Vec3(0, 0, 2), Vec3(5, 5, 5)};
        const std::vector<std::array<Index, 3>> triangles{{0, 1, 2},
                                                          {0, 3, 1},
                                                          {4, 4, 4},
                                                          {0, 1, 9}};
        const std::vector<Vec3> n = smoothVertexNormals(positions, triangles);
        QCOMPARE(n.size(), std::size_t(5));
        const Vec3 shared = Vec3(0, 2, 1) / std::sqrt(5.0f);
        QVERIFY((n[0] - shared).norm() < 1e-6f);
        QVERIFY((n[1] - shared).norm() < 1e-6f);
        QVERIFY((n[2] - Vec3::UnitZ()).norm() < 1e-6f);
        QVERIFY((n[3] - Vec3::UnitY()).norm() < 1e-6f);
        QVERIFY((n[4] - Vec3::UnitZ()).norm() < 1e-6f);
    }

    void theClothIsDrawnWhereItProjects() {
        Fixture f;
        QVERIFY(f.open(smallScene()));
        // A green cloth: whatever the lighting, green dominates where it is drawn.
        f.view->options().clothColor = Vec3(0.1f, 0.75f, 0.15f);
        const QImage image = f.grab("cloth");
        QCOMPARE(image.size(), QSize(400, 300) * f.view->devicePixelRatioF());
        const QColor background = toColor(f.view->options().backgroundColor);
        for (const Vec3& p : interiorPoints()) {
            const QColor c = f.colorAt(image, p);
            QVERIFY2(colorDistance(c, background) > 60, describe(c));
            QVERIFY2(c.green() > c.red() + 60 && c.green() > c.blue() + 60, describe(c));
        }
        // The framed cloth covers the middle, not the corners.
        for (const QPoint corner : {QPoint(2, 2), QPoint(image.width() - 3, image.height() - 3)}) {
            const QColor c = image.pixelColor(corner);
            QVERIFY2(colorDistance(c, background) <= 2, describe(c));
        }
        // And the whole cloth is in view: its four corners project inside the image.
        for (const Vec3& p : {gridPoint(0, 0), gridPoint(0, 4), gridPoint(5, 0), gridPoint(5, 4)}) {
            const QPointF pixel = f.pixelOf(p);
            QVERIFY(pixel.x() > 0 && pixel.x() < 400 && pixel.y() > 0 && pixel.y() < 300);
        }
    }

    void wireframeChangesTheImage() {
        Fixture f;
        QVERIFY(f.open(smallScene()));
        const QImage shaded = f.grab("shaded");
        f.view->options().wireframe = true;
        const QImage wire = f.grab("wireframe");
        QCOMPARE(wire.size(), shaded.size());
        // The 20 quads' edges and diagonals are each some 30 to 60 pixels long.
        int changed = 0;
        for (int y = 0; y < shaded.height(); ++y) {
            for (int x = 0; x < shaded.width(); ++x) {
                if (colorDistance(shaded.pixelColor(x, y), wire.pixelColor(x, y)) > 40) ++changed;
            }
        }
        QVERIFY2(changed > 400, QByteArray::number(changed));
        // Off the cloth nothing changed.
        QCOMPARE(wire.pixelColor(2, 2), shaded.pixelColor(2, 2));
        f.view->options().wireframe = false;
        QCOMPARE(f.grab("shaded-again"), shaded);
    }

    void theHeatMapShowsAClothAtRestCold() {
        // At time 0 every spring has its rest length: strain 0, the cold (blue) end.
        Fixture f;
        QVERIFY(f.open(smallScene()));
        f.view->options().strainHeatMap = true;
        const QImage image = f.grab("heatmap");
        for (const Vec3& p : interiorPoints()) {
            const QColor c = f.colorAt(image, p);
            QVERIFY2(c.blue() > c.red() + 40 && c.blue() > c.green() + 40, describe(c));
        }
    }

    void theBackIsLitLikeTheFront() {
        // Seen from behind (yaw 180 degrees) the back faces get their normal flipped: lit as
        // brightly as the front. One-sided, they would get the ambient term alone (a quarter).
        Fixture f;
        QVERIFY(f.open(smallScene()));
        const Vec3 centre = gridPoint(2.5f, 2);
        f.view->camera().setAngles(0, 0);
        const QColor a = f.colorAt(f.grab("front"), centre);
        f.view->camera().setAngles(3.14159265f, 0);
        const QColor b = f.colorAt(f.grab("back"), centre);
        QVERIFY2(b.value() > 0.8 * a.value(), describe(a) + " / " + describe(b));
    }

    void theTextureIsDrawnTheRightWayUp() {
        // An image in four quadrants: red top left, green top right, blue bottom left, white
        // bottom right. Seen from the front (+z), the cloth's top left is its vertex 0.
        QTemporaryDir dir;
        QImage texture(64, 64, QImage::Format_RGB32);
        {
            QPainter painter(&texture);
            painter.fillRect(0, 0, 32, 32, Qt::red);
            painter.fillRect(32, 0, 32, 32, Qt::green);
            painter.fillRect(0, 32, 32, 32, Qt::blue);
            painter.fillRect(32, 32, 32, 32, Qt::white);
        }
        QVERIFY(texture.save(dir.filePath("quadrants.png")));
        const QString path = dir.filePath("textured.yaml");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QString(kSmallScene).arg("  texture: quadrants.png").toUtf8());
        file.close();

        Fixture f;
        QVERIFY(f.open(path));
        const QImage image = f.grab("textured");
        const QColor topLeft = f.colorAt(image, gridPoint(1.25f, 1));
        const QColor topRight = f.colorAt(image, gridPoint(1.25f, 3));
        const QColor bottomLeft = f.colorAt(image, gridPoint(3.75f, 1));
        const QColor bottomRight = f.colorAt(image, gridPoint(3.75f, 3));
        QVERIFY2(topLeft.red() > topLeft.green() + 80 && topLeft.red() > topLeft.blue() + 80,
                 describe(topLeft));
        QVERIFY2(topRight.green() > topRight.red() + 80 && topRight.green() > topRight.blue() + 80,
                 describe(topRight));
        QVERIFY2(bottomLeft.blue() > bottomLeft.red() + 80 &&
                     bottomLeft.blue() > bottomLeft.green() + 80,
                 describe(bottomLeft));
        QVERIFY2(std::min({bottomRight.red(), bottomRight.green(), bottomRight.blue()}) > 150,
                 describe(bottomRight));
    }

    void aMissingTextureDrawsTheClothColour() {
        QTemporaryDir dir;
        const QString path = dir.filePath("missing.yaml");
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QString(kSmallScene).arg("  texture: no-such-image.png").toUtf8());
        file.close();

        Fixture plain;
        QVERIFY(plain.open(smallScene()));
        const QImage expected = plain.grab("plain");
        Fixture missing;
        QVERIFY(missing.open(path));
        QCOMPARE(missing.grab("missing-texture"), expected);
    }

    void ctrlClickTogglesAPin_data() { pinsRows(); }
    void ctrlClickTogglesAPin() {
        QFETCH(QString, pins);
        QTemporaryDir dir;
        Fixture f;
        QVERIFY(f.open(sceneWithPins(dir, pins)));
        f.grab("before-pin");
        const Index p = 12;  // row 2, column 2
        const QPointF at = f.pixelOf(f.position(p));
        QVERIFY(!f.isPinned(p));
        const int commands = f.document.undoStack().count();
        send(*f.view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton,
             Qt::ControlModifier);
        send(*f.view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton,
             Qt::ControlModifier);
        QVERIFY(f.isPinned(p));
        QVERIFY(pinsHold(f.document, p));
        QCOMPARE(f.document.undoStack().count(), commands + 1);
        f.document.undoStack().undo();
        QVERIFY(!f.isPinned(p));
        QVERIFY(!pinsHold(f.document, p));
        f.document.undoStack().redo();
        QVERIFY(f.isPinned(p));
        // Ctrl+click on a pin frees it through the component that holds it, undoably.
        send(*f.view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton,
             Qt::ControlModifier);
        send(*f.view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton,
             Qt::ControlModifier);
        QVERIFY(!f.isPinned(p));
        f.document.undoStack().undo();
        QVERIFY(f.isPinned(p));
        // A click 20 pixels from every particle pins nothing more. The particles are some
        // 45 pixels apart: the middle of a quad is that far from its corners.
        const QPointF between = f.pixelOf(gridPoint(2.5f, 2.5f));
        const int after = f.document.undoStack().count();
        send(*f.view, QEvent::MouseButtonPress, between, Qt::LeftButton, Qt::LeftButton,
             Qt::ControlModifier);
        send(*f.view, QEvent::MouseButtonRelease, between, Qt::LeftButton, Qt::NoButton,
             Qt::ControlModifier);
        QCOMPARE(f.document.undoStack().count(), after);
    }

    // A collider is drawn from its render mesh wherever it projects, whichever plugin it
    // comes from (the standard sphere, the third-party disc), and hidden with the colliders'
    // toggle; an overlay (the disc's normal) is drawn over the scene in its colour.
    void collidersAreDrawnFromTheirRenderMeshes_data() {
        QTest::addColumn<QString>("collider");
        QTest::addColumn<bool>("overlay");
        QTest::newRow("standard sphere")
            << QString("{type: sphere, center: [0, -1.4, 0], radius: 0.25}") << false;
        QTest::newRow("third-party disc")
            << QString("{type: disc, centre: [0, -1.4, 0], radius: 0.25}") << true;
    }
    void collidersAreDrawnFromTheirRenderMeshes() {
        QFETCH(QString, collider);
        QFETCH(bool, overlay);
        QTemporaryDir dir;
        Fixture f;
        QVERIFY(f.open(variantOf(smallScene(), dir, "constraints:",
                                 "colliders:\n  - " + collider + "\nconstraints:")));
        // Seen from above and in front, so that the disc's top faces the eye.
        f.view->camera().setAngles(0, 0.5f);
        f.view->camera().setTarget(Vec3(0, -0.9f, 0));
        f.view->camera().setDistance(3);
        f.view->update();
        const Vec3 centre(0, -1.4f, 0);
        const QImage drawn = f.grab("collider");
        const QColor background = toColor(f.view->options().backgroundColor);
        QVERIFY2(colorDistance(f.colorAt(drawn, centre), background) > 30,
                 describe(f.colorAt(drawn, centre)));
        // Beside it, the background.
        QVERIFY2(colorDistance(f.colorAt(drawn, centre + Vec3(0.6f, 0, 0)), background) < 8,
                 describe(f.colorAt(drawn, centre + Vec3(0.6f, 0, 0))));
        f.view->options().colliders = false;
        f.view->options().overlays = false;
        f.view->update();
        const QImage hidden = f.grab("collider-hidden");
        QVERIFY2(colorDistance(f.colorAt(hidden, centre), background) < 8,
                 describe(f.colorAt(hidden, centre)));
        if (!overlay) return;
        // The arrow from the centre up by the radius, green: look for its colour around the
        // middle of its shaft (a one-pixel line).
        f.view->options().overlays = true;
        f.view->update();
        const QImage arrow = f.grab("overlay");
        const QPointF middle = f.pixelOf(centre + Vec3(0, 0.12f, 0)) * f.view->devicePixelRatioF();
        int green = 0;
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx) {
                const QColor c = arrow.pixelColor(int(middle.x()) + dx, int(middle.y()) + dy);
                if (c.green() > c.red() + 60 && c.green() > c.blue() + 60) ++green;
            }
        QVERIFY2(green > 0, "no green overlay pixel near the arrow");
    }

    void aDraggedParticleFollowsTheMouseOnTheCameraPlane_data() { pinsRows(); }
    void aDraggedParticleFollowsTheMouseOnTheCameraPlane() {
        QFETCH(QString, pins);
        QTemporaryDir dir;
        Fixture f;
        QVERIFY(f.open(sceneWithPins(dir, pins)));
        f.grab("before-drag");
        DragSpringSettings strong;  // well beyond the 200 N/m springs of this 0.1 kg cloth
        strong.maxForce = 20;
        f.document.controller().setDragSpring(strong);
        QSignalSpy status(f.view.get(), &Viewport::statusMessage);
        const Index p = 27;  // bottom row, middle
        const Vec3 start = f.position(p);
        const QPointF at = f.pixelOf(start);
        send(*f.view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
        QCOMPARE(f.view->draggedParticle(), std::optional<Index>(p));
        QVERIFY(!status.isEmpty());
        QCOMPARE(status.last().at(0).toString(), QString("Grabbed particle 27"));
        const QPointF to = at + QPointF(40, -25);
        send(*f.view, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
        // The particle is pulled towards the point under the cursor, at the depth it was
        // grabbed at; paused, it waits for the simulation to pull it.
        QCOMPARE(f.position(p), start);
        QVERIFY(f.view->dragTarget());
        const Vec3 target = *f.view->dragTarget();
        const QPointF seen = f.pixelOf(target);
        QVERIFY2(std::abs(seen.x() - to.x()) < 0.5 && std::abs(seen.y() - to.y()) < 0.5,
                 QByteArray::number(seen.x()) + ", " + QByteArray::number(seen.y()));
        QVERIFY(std::abs((target - start).dot(f.view->camera().forward())) < 1e-4f);
        for (int step = 0; step < 300; ++step) f.document.controller().stepOnce();
        const Vec3 moved = f.position(p);
        QVERIFY((moved - target).norm() < (start - target).norm() / 2);
        f.grab("dragging");
        send(*f.view, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(f.view->draggedParticle(), std::nullopt);
        QVERIFY(!f.isPinned(p));  // released: free again

        // Keep pinned: the particle stays pinned where it was let go, through the pins.
        f.view->options().keepPinnedAfterDrag = true;
        const Index q = 22;
        const QPointF from = f.pixelOf(f.position(q));
        send(*f.view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
        send(*f.view, QEvent::MouseMove, from + QPointF(-30, 0), Qt::NoButton, Qt::LeftButton);
        send(*f.view, QEvent::MouseButtonRelease, from + QPointF(-30, 0), Qt::LeftButton,
             Qt::NoButton);
        QVERIFY(f.isPinned(q));
        QVERIFY(pinsHold(f.document, q));
    }

    void leftDragOnEmptySpaceOrbits() {
        Fixture f;
        QVERIFY(f.open(smallScene()));
        f.grab("before-orbit");
        const float yaw = f.view->camera().yaw(), distance = f.view->camera().distance();
        send(*f.view, QEvent::MouseButtonPress, QPointF(5, 5), Qt::LeftButton, Qt::LeftButton);
        QCOMPARE(f.view->draggedParticle(), std::nullopt);
        send(*f.view, QEvent::MouseMove, QPointF(55, 5), Qt::NoButton, Qt::LeftButton);
        send(*f.view, QEvent::MouseButtonRelease, QPointF(55, 5), Qt::LeftButton, Qt::NoButton);
        QVERIFY(std::abs(f.view->camera().yaw() - yaw) > 0.1f);
        QCOMPARE(f.view->camera().distance(), distance);
    }

    void theReportsKeysMoveAndReleaseThePins_data() { pinsRows(); }
    void theReportsKeysMoveAndReleaseThePins() {
        QFETCH(QString, pins);
        QTemporaryDir dir;
        Fixture f;
        QVERIFY(f.open(sceneWithPins(dir, pins)));
        f.grab("before-keys");
        const Vec3 x0 = f.position(0), x4 = f.position(4);
        // M cycles through the pins in index order.
        QTest::keyClick(f.view.get(), Qt::Key_M);
        QCOMPARE(f.view->selectedPin(), std::optional<Index>(0));
        QTest::keyClick(f.view.get(), Qt::Key_M);
        QCOMPARE(f.view->selectedPin(), std::optional<Index>(4));
        QTest::keyClick(f.view.get(), Qt::Key_M);
        QCOMPARE(f.view->selectedPin(), std::optional<Index>(0));
        f.grab("pin-selected");

        // Right moves pin 0 5 cm along the camera's right; Page Up moves pin 4 5 cm towards
        // the viewer, both over 0.1 s of simulated time.
        QTest::keyClick(f.view.get(), Qt::Key_Right);
        QTest::keyClick(f.view.get(), Qt::Key_M);
        QTest::keyClick(f.view.get(), Qt::Key_PageUp);
        for (int step = 0; step < 150; ++step) f.document.controller().stepOnce();
        const Vec3 right = f.view->camera().right(), forward = f.view->camera().forward();
        QVERIFY((f.position(0) - (x0 + 0.05f * right)).norm() < 1e-5f);
        QVERIFY((f.position(4) - (x4 - 0.05f * forward)).norm() < 1e-5f);
        QTest::keyClick(f.view.get(), Qt::Key_Up);
        for (int step = 0; step < 150; ++step) f.document.controller().stepOnce();
        QVERIFY((f.position(4) - (x4 - 0.05f * forward + Vec3(0, 0.05f, 0))).norm() < 1e-5f);

        // P releases every pin.
        QVERIFY(f.isPinned(0) && f.isPinned(4));
        QTest::keyClick(f.view.get(), Qt::Key_P);
        QVERIFY(!f.isPinned(0) && !f.isPinned(4));
    }
};

QTEST_MAIN(TestRenderViewport)
#include "test_render_viewport.moc"
