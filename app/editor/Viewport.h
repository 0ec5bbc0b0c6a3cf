#pragma once
// The editor's 3D view of the running simulation.
//
// It draws the controller's latest ClothFrame — never the live cloth — whenever a frame is
// published and at 60 Hz. Mouse: left-drag orbits, middle-drag or Shift+left-drag pans, the
// wheel zooms; a left press on a particle grabs it and drags it on the plane through it
// that faces the camera (pulled by the drag spring, DragSpring.h); Ctrl+click pins or unpins
// a particle (undoable). A click that takes the focus from a text field only takes the focus.
// The camera frames the cloth and the colliders for each new scene. Keys: F frames the
// cloth, Home resets the view, P releases every pin, M selects the next pin, then the arrows move
// it in the camera's right/up plane and Page Up/Down towards or away from the viewer.

#include "ClothFrame.h"
#include "GlShaders.h"
#include "OrbitCamera.h"
#include "Picking.h"
#include "ViewOptions.h"

#include <QImage>
#include <QOpenGLWidget>
#include <QPointF>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

namespace weft {
class Component;
}

namespace weft::editor {

class ClothRenderer;
class HeatMapLegend;
class OverlayRenderer;
class SurfaceRenderer;
class EditorDocument;

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit Viewport(EditorDocument& document, QWidget* parent = nullptr);
    ~Viewport() override;

    // Read at every paint; call update() after changing them to see it at once.
    ViewOptions& options() { return options_; }
    OrbitCamera& camera() { return camera_; }
    // Aims the camera at the cloth's current bounding box (at the next frame while the
    // scene has none yet).
    void frameCloth();
    // A fresh camera: the default angles, framing the cloth and the colliders' solids (as for
    // a new scene). Home; View > Reset View.
    void resetView();
    // The point the dragged particle is pulled towards, while one is dragged.
    std::optional<Vec3> dragTarget() const {
        return gesture_ == Gesture::Drag ? std::optional<Vec3>(dragTarget_) : std::nullopt;
    }
    HeatMapLegend* heatMapLegend() const { return legend_; }
    // Reads the scene's cloth texture again, after the cloth's description changed. Done by
    // itself for every new scene.
    void reloadTexture();

    std::optional<Index> selectedPin() const { return selectedPin_; }
    // The report's keys, also in the Simulation menu: P releases every pin, M selects the
    // next pin for the arrows and Page Up/Down.
    void releaseAllPins();
    void selectNextPin();
    std::optional<Index> draggedParticle() const;

    // How far a pin moves for one arrow or Page Up/Down press, m.
    static constexpr float kPinStep = 0.05f;
    // A press within this many pixels of a particle's projection grabs it.
    static constexpr float kPickRadius = 10.0f;

    QSize sizeHint() const override { return {800, 600}; }
    QSize minimumSizeHint() const override { return {160, 120}; }

Q_SIGNALS:
    // A hint for the status bar: what a click did, what a key expects.
    void statusMessage(const QString& message);

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    enum class Gesture { None, Orbit, Pan, Drag };

    void releaseGl();
    void updateLegend();
    void onSceneReplaced();
    void updateAspect();
    Vec2 viewportSize() const;
    std::optional<Index> particleAt(const QPointF& position, const ClothFrame& frame) const;

    void grab(Index particle, const QPointF& position, const ClothFrame& frame);
    void dragTo(const QPointF& position);
    void finishDrag();
    void togglePin(Index particle, const ClothFrame& frame);
    // The world direction an arrow or Page key moves the selected pin; zero for other keys.
    Vec3 pinDirection(int key) const;
    void moveSelectedPin(const Vec3& offset);
    // The scene's `pins` constraints, those listing the particle first. Locks.

    EditorDocument& document_;
    ViewOptions options_;
    OrbitCamera camera_;
    QTimer repaintTimer_;

    GlFunctions gl_;
    bool glReady_ = false;
    std::unique_ptr<ClothRenderer> clothRenderer_;
    std::unique_ptr<SurfaceRenderer> surfaceRenderer_;
    std::unique_ptr<OverlayRenderer> overlayRenderer_;

    QImage texture_;             // the scene's cloth texture; null when it has none
    bool textureDirty_ = false;  // not yet on the GPU
    bool frameOnNextPaint_ = false;

    Gesture gesture_ = Gesture::None;
    QPointF lastMouse_;
    Index dragged_ = -1;
    bool draggedWasPinned_ = false;
    Plane dragPlane_;
    Vec3 grabOffset_ = Vec3::Zero();  // particle minus the point under the cursor
    Vec3 dragTarget_ = Vec3::Zero();
    HeatMapLegend* legend_ = nullptr;

    std::optional<Index> selectedPin_;
};

}  // namespace weft::editor
