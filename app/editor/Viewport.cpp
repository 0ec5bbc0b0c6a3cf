#include "Viewport.h"

#include "CameraFraming.h"
#include "ClothRenderer.h"
#include "EditorDocument.h"
#include "HeatMapLegend.h"
#include "OverlayRenderer.h"
#include "ShortcutFilter.h"
#include "SurfaceRenderer.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace weft::editor {

namespace {

constexpr float kOrbitRadiansPerPixel = 0.008f;
constexpr float kZoomPerWheelUnit = 0.999f;  // one notch (120 units) comes 11 % closer
constexpr int kRepaintMs = 16;               // 60 Hz
constexpr double kPinMoveSeconds = 0.1;

Vec2 toVec2(const QPointF& p) { return Vec2(static_cast<Real>(p.x()), static_cast<Real>(p.y())); }

}  // namespace

Viewport::Viewport(EditorDocument& document, QWidget* parent)
    : QOpenGLWidget(parent), document_(document) {
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    setFormat(format);
    setFocusPolicy(Qt::StrongFocus);

    // Pitched a little above the horizon, so that a ground under the cloth is seen.
    camera_.setAngles(OrbitCamera::kDefaultYaw, OrbitCamera::kDefaultPitch);
    legend_ = new HeatMapLegend(this);
    legend_->hide();

    connect(
        &document_.controller(), &SimulationController::frameReady, this, [this] { update(); },
        Qt::QueuedConnection);
    connect(&document_, &EditorDocument::sceneReplaced, this, &Viewport::onSceneReplaced);
    connect(&repaintTimer_, &QTimer::timeout, this, [this] { update(); });
    repaintTimer_.start(kRepaintMs);

    if (document_.hasScene()) onSceneReplaced();
}

Viewport::~Viewport() {
    if (gesture_ == Gesture::Drag) document_.controller().endDrag();
    // QOpenGLWidget's destructor, which runs after this one, destroys the context, whose
    // aboutToBeDestroyed would then call releaseGl() on a Viewport that no longer exists.
    if (QOpenGLContext* gl = context()) disconnect(gl, nullptr, this, nullptr);
    releaseGl();
}

std::optional<Index> Viewport::draggedParticle() const {
    if (gesture_ != Gesture::Drag) return std::nullopt;
    return dragged_;
}

void Viewport::initializeGL() {
    glReady_ = false;
    // A widget moved to another window gets a new context: let go of this one's objects
    // while it is still current.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGl);
    if (!gl_.initializeOpenGLFunctions()) {
        const QSurfaceFormat f = context()->format();
        Q_EMIT statusMessage(tr("The viewport needs OpenGL 3.3 core; this display offers %1.%2")
                                 .arg(f.majorVersion())
                                 .arg(f.minorVersion()));
        return;
    }
    try {
        clothRenderer_ = std::make_unique<ClothRenderer>(gl_);
        surfaceRenderer_ = std::make_unique<SurfaceRenderer>(gl_);
        overlayRenderer_ = std::make_unique<OverlayRenderer>(gl_);
    } catch (const std::exception& e) {
        clothRenderer_.reset();
        surfaceRenderer_.reset();
        overlayRenderer_.reset();
        Q_EMIT statusMessage(QString::fromStdString(e.what()));
        return;
    }
    textureDirty_ = true;  // a new context holds no texture yet
    glReady_ = true;
}

void Viewport::releaseGl() {
    if (!clothRenderer_ && !surfaceRenderer_ && !overlayRenderer_) return;
    makeCurrent();
    clothRenderer_.reset();
    surfaceRenderer_.reset();
    overlayRenderer_.reset();
    doneCurrent();
    glReady_ = false;
}

void Viewport::resizeGL(int, int) { updateAspect(); }

void Viewport::updateAspect() {
    if (width() > 0 && height() > 0) {
        camera_.setAspect(static_cast<float>(width()) / static_cast<float>(height()));
    }
}

Vec2 Viewport::viewportSize() const {
    return Vec2(static_cast<Real>(std::max(width(), 1)), static_cast<Real>(std::max(height(), 1)));
}

void Viewport::paintGL() {
    const Vec3& background = options_.backgroundColor;
    if (!glReady_) {
        // Without the 3.3 functions, the context's basic ones still clear the view.
        QOpenGLFunctions* basic = context()->functions();
        basic->glClearColor(background.x(), background.y(), background.z(), 1.0f);
        basic->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        return;
    }
    gl_.glClearColor(background.x(), background.y(), background.z(), 1.0f);
    gl_.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const ClothFrame frame = document_.controller().frame();
    if (textureDirty_) {
        clothRenderer_->setTexture(texture_);
        textureDirty_ = false;
    }
    updateAspect();
    const Bounds bounds = clothBounds(frame);
    if (frameOnNextPaint_ && frameScene(camera_, frame)) frameOnNextPaint_ = false;
    camera_.setGround(groundHeight(frame));
    if (options_.followCloth && gesture_ != Gesture::Pan) followCloth(camera_, frame);
    updateLegend();
    // A pin released, unpinned or torn away behind the selection's back.
    if (selectedPin_ && (static_cast<std::size_t>(*selectedPin_) >= frame.pinned.size() ||
                         !frame.pinned[*selectedPin_])) {
        selectedPin_.reset();
    }

    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(GL_LESS);
    gl_.glDisable(GL_CULL_FACE);
    gl_.glEnable(GL_MULTISAMPLE);
    const CameraMatrices matrices = camera_.matrices();
    if (options_.colliders) {
        const Vec3 focus = bounds.valid() ? Vec3((bounds.min + bounds.max) / 2) : camera_.target();
        const float extent = bounds.valid() ? (bounds.max - bounds.min).norm() : 1.0f;
        surfaceRenderer_->draw(frame.surfaces, focus, extent, matrices, background);
    }
    ParticleHighlights highlights;
    highlights.selected = selectedPin_;
    highlights.dragged = draggedParticle();
    clothRenderer_->draw(frame, options_, matrices, highlights,
                         static_cast<float>(devicePixelRatioF()));
    OverlayShapes overlay = options_.overlays ? frame.overlay : OverlayShapes{};
    // The drag spring, from the particle to the point it is pulled towards.
    if (gesture_ == Gesture::Drag && std::size_t(dragged_) < frame.positions.size())
        overlay.lines.push_back({frame.positions[dragged_], dragTarget_, Vec3(0.2f, 0.8f, 1.0f)});
    if (!overlay.empty())
        overlayRenderer_->draw(overlay, matrices, static_cast<float>(devicePixelRatioF()));
}

void Viewport::updateLegend() {
    legend_->setRange(options_.strainRange);
    legend_->setVisible(options_.strainHeatMap);
    if (options_.strainHeatMap) legend_->place(size());
}

void Viewport::resetView() {
    updateAspect();
    frameOnNextPaint_ = !frameScene(camera_, document_.controller().frame());
    update();
}

void Viewport::frameCloth() {
    updateAspect();
    const Bounds bounds = clothBounds(document_.controller().frame());
    if (!bounds.valid()) {
        frameOnNextPaint_ = true;
        return;
    }
    camera_.frame(bounds.min, bounds.max);
    update();
}

void Viewport::reloadTexture() {
    std::string texture;
    std::filesystem::path base;
    if (document_.hasScene()) {
        document_.controller().locked([&] {
            texture = document_.scene().cloth.texture;
            base = document_.scene().baseDirectory();
        });
    }
    QImage image;
    if (!texture.empty()) {
        std::filesystem::path path(texture);
        if (path.is_relative()) path = base / path;
        const QString file = QString::fromStdString(path.string());
        if (!image.load(file)) {
            Q_EMIT statusMessage(
                tr("Cloth texture %1 could not be read; the cloth is drawn in its colour")
                    .arg(file));
        }
    }
    texture_ = image;
    textureDirty_ = true;
    update();
}

void Viewport::onSceneReplaced() {
    // The controller dropped any drag along with the old simulation.
    if (gesture_ == Gesture::Drag) gesture_ = Gesture::None;
    dragged_ = -1;
    selectedPin_.reset();
    // A fresh camera, framing the new scene at the next paint, when the widget has its final
    // size and the new frame is out.
    camera_ = OrbitCamera();
    camera_.setAngles(OrbitCamera::kDefaultYaw, OrbitCamera::kDefaultPitch);
    frameOnNextPaint_ = true;
    reloadTexture();
}

std::optional<Index> Viewport::particleAt(const QPointF& position, const ClothFrame& frame) const {
    return nearestParticle(frame.positions, camera_.viewProjection(), viewportSize(),
                           toVec2(position), kPickRadius);
}

// ---- Mouse -------------------------------------------------------------------------------

void Viewport::mousePressEvent(QMouseEvent* event) {
    // A click that takes the focus from a text field being edited only takes the focus (and
    // may orbit): it never grabs or pins a particle by accident.
    const bool focusClick = !hasFocus() && isTextField(QApplication::focusWidget());
    setFocus(Qt::MouseFocusReason);
    if (gesture_ != Gesture::None) {
        // One gesture at a time, unless the button of the current one is up already: its
        // release went elsewhere (a popup, another window) and the gesture is over.
        const Qt::MouseButtons others = event->buttons() & ~event->button();
        const Qt::MouseButtons ownButtons =
            gesture_ == Gesture::Pan ? (Qt::LeftButton | Qt::MiddleButton) : Qt::LeftButton;
        if (others & ownButtons) return;
        if (gesture_ == Gesture::Drag) {
            finishDrag();
        } else {
            gesture_ = Gesture::None;
        }
    }
    lastMouse_ = event->position();
    updateAspect();
    const bool left = event->button() == Qt::LeftButton;
    const Qt::KeyboardModifiers modifiers = event->modifiers();
    if (event->button() == Qt::MiddleButton || (left && (modifiers & Qt::ShiftModifier))) {
        gesture_ = Gesture::Pan;
        return;
    }
    if (!left) return;
    if (focusClick) {
        gesture_ = Gesture::Orbit;
        return;
    }

    const ClothFrame frame = document_.controller().frame();
    const std::optional<Index> particle = particleAt(event->position(), frame);
    if (modifiers & Qt::ControlModifier) {
        if (particle) togglePin(*particle, frame);
        return;
    }
    if (particle) {
        grab(*particle, event->position(), frame);
        return;
    }
    gesture_ = Gesture::Orbit;
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    const QPointF delta = event->position() - lastMouse_;
    lastMouse_ = event->position();
    switch (gesture_) {
    case Gesture::None: return;
    case Gesture::Orbit:
        // The scene turns the way the mouse goes: dragging right brings the camera left.
        camera_.orbit(-static_cast<float>(delta.x()) * kOrbitRadiansPerPixel,
                      static_cast<float>(delta.y()) * kOrbitRadiansPerPixel);
        break;
    case Gesture::Pan:
        camera_.pan(static_cast<float>(delta.x()), static_cast<float>(delta.y()),
                    static_cast<float>(viewportSize().y()));
        break;
    case Gesture::Drag: dragTo(event->position()); break;
    }
    update();
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    const Qt::MouseButton button = event->button();
    switch (gesture_) {
    case Gesture::None: return;
    case Gesture::Orbit:
        if (button == Qt::LeftButton) gesture_ = Gesture::None;
        break;
    case Gesture::Pan:
        if (button == Qt::LeftButton || button == Qt::MiddleButton) gesture_ = Gesture::None;
        break;
    case Gesture::Drag:
        if (button == Qt::LeftButton) finishDrag();
        break;
    }
    update();
}

void Viewport::wheelEvent(QWheelEvent* event) {
    const int units = event->angleDelta().y();
    if (units == 0) return;
    camera_.zoom(std::pow(kZoomPerWheelUnit, static_cast<float>(units)));
    event->accept();
    update();
}

void Viewport::grab(Index particle, const QPointF& position, const ClothFrame& frame) {
    const Vec3 x = frame.positions[particle];
    dragPlane_ = dragPlane(x, camera_.forward());
    const Ray ray = rayThroughPixel(camera_.viewProjection(), viewportSize(), toVec2(position));
    // The cursor is within a few pixels of the particle, not on it: keep that offset so the
    // particle does not jump to the cursor.
    const std::optional<Vec3> hit = intersect(ray, dragPlane_);
    grabOffset_ = hit ? Vec3(x - *hit) : Vec3(Vec3::Zero());
    draggedWasPinned_ =
        static_cast<std::size_t>(particle) < frame.pinned.size() && frame.pinned[particle];
    dragged_ = particle;
    dragTarget_ = x;
    gesture_ = Gesture::Drag;
    document_.controller().beginDrag(particle);
    Q_EMIT statusMessage(tr("Grabbed particle %1").arg(particle));
}

void Viewport::dragTo(const QPointF& position) {
    const Ray ray = rayThroughPixel(camera_.viewProjection(), viewportSize(), toVec2(position));
    if (const std::optional<Vec3> hit = intersect(ray, dragPlane_)) {
        dragTarget_ = *hit + grabOffset_;
        document_.controller().dragTo(dragTarget_);
    }
}

void Viewport::finishDrag() {
    const Index particle = dragged_;
    gesture_ = Gesture::None;
    dragged_ = -1;
    document_.controller().endDrag();
    if (options_.keepPinnedAfterDrag && !draggedWasPinned_) {
        QString error;
        if (document_.setVertexPinned(particle, true, &error)) {
            Q_EMIT statusMessage(tr("Particle %1 pinned where it was let go").arg(particle));
        } else {
            Q_EMIT statusMessage(error);
        }
        return;
    }
    Q_EMIT statusMessage(tr("Let go of particle %1").arg(particle));
}

void Viewport::togglePin(Index particle, const ClothFrame& frame) {
    const bool pinned =
        static_cast<std::size_t>(particle) < frame.pinned.size() && frame.pinned[particle];
    QString error;
    if (!document_.setVertexPinned(particle, !pinned, &error)) {
        Q_EMIT statusMessage(error);
        return;
    }
    if (pinned && selectedPin_ == particle) selectedPin_.reset();
    Q_EMIT statusMessage(pinned ? tr("Unpinned particle %1").arg(particle)
                                : tr("Pinned particle %1").arg(particle));
    update();
}

// ---- Keys --------------------------------------------------------------------------------

void Viewport::keyPressEvent(QKeyEvent* event) {
    const int key = event->key();
    switch (key) {
    case Qt::Key_F:
        frameCloth();
        Q_EMIT statusMessage(tr("Framed the cloth"));
        break;
    case Qt::Key_Home:
        resetView();
        Q_EMIT statusMessage(tr("View reset"));
        break;
    case Qt::Key_P: releaseAllPins(); break;
    case Qt::Key_M: selectNextPin(); break;
    case Qt::Key_Escape:
        if (!selectedPin_) {
            QOpenGLWidget::keyPressEvent(event);
            return;
        }
        selectedPin_.reset();
        Q_EMIT statusMessage(tr("No pin selected"));
        break;
    case Qt::Key_Left:
    case Qt::Key_Right:
    case Qt::Key_Up:
    case Qt::Key_Down:
    case Qt::Key_PageUp:
    case Qt::Key_PageDown:
        if (!selectedPin_) {
            Q_EMIT statusMessage(tr("Press M to select a pin, then the arrows move it"));
            break;
        }
        moveSelectedPin(kPinStep * pinDirection(key));
        break;
    default: QOpenGLWidget::keyPressEvent(event); return;
    }
    event->accept();
    update();
}

Vec3 Viewport::pinDirection(int key) const {
    const Vec3 right = camera_.right();
    const Vec3 forward = camera_.forward();
    // Up is the world's up, as the report's keys had it, unless the camera looks almost
    // straight down or up: then world up points at the viewer and "up the screen" is the
    // horizontal direction the camera faces.
    Vec3 up = Vec3::UnitY();
    if (std::abs(forward.y()) > 0.85f) {
        up = camera_.up();
        up.y() = 0;
        up.normalize();
    }
    switch (key) {
    case Qt::Key_Left: return -right;
    case Qt::Key_Right: return right;
    case Qt::Key_Up: return up;
    case Qt::Key_Down: return -up;
    case Qt::Key_PageUp: return -forward;  // towards the viewer
    case Qt::Key_PageDown: return forward;
    default: return Vec3::Zero();
    }
}

void Viewport::releaseAllPins() {
    const std::vector<WithRole<Pinning>> pins = document_.pinningComponents();
    if (pins.empty()) {
        Q_EMIT statusMessage(tr("The scene has no pins to release"));
        return;
    }
    // Edits lock by themselves: call them with no lock held.
    for (const WithRole<Pinning>& p : pins) {
        QString error;
        if (!document_.editPins(
                *p.component, [](Pinning& role, Cloth& cloth, double) { role.release(cloth); },
                &error)) {
            Q_EMIT statusMessage(error);
            return;
        }
    }
    selectedPin_.reset();
    Q_EMIT statusMessage(tr("Released the pins"));
}

void Viewport::selectNextPin() {
    const ClothFrame frame = document_.controller().frame();
    const std::optional<Index> dragged = draggedParticle();
    std::vector<Index> pins;
    for (std::size_t p = 0; p < frame.pinned.size(); ++p) {
        const auto index = static_cast<Index>(p);
        if (frame.pinned[p] && dragged != index) pins.push_back(index);
    }
    if (pins.empty()) {
        selectedPin_.reset();
        Q_EMIT statusMessage(tr("No pinned particle to select"));
        return;
    }
    // The next pin after the selected one, in index order, wrapping round.
    auto next = pins.begin();
    if (selectedPin_) {
        next = std::upper_bound(pins.begin(), pins.end(), *selectedPin_);
        if (next == pins.end()) next = pins.begin();
    }
    selectedPin_ = *next;
    Q_EMIT statusMessage(
        tr("Pin %1 selected: arrows and Page Up/Down move it, Esc deselects").arg(*next));
}

void Viewport::moveSelectedPin(const Vec3& offset) {
    const Index pin = *selectedPin_;
    // The component that holds the pin comes first; the others refuse a vertex they do not
    // hold.
    const std::vector<WithRole<Pinning>> pins = document_.pinningComponents(pin);
    QString error = tr("Particle %1 is not held by a pinning component").arg(pin);
    const auto move = [&](Pinning& role, Cloth& cloth, double time) {
        role.move(cloth, time, pin, offset, kPinMoveSeconds);
    };
    if (!pins.empty() && document_.editPins(*pins.front().component, move, &error)) {
        Q_EMIT statusMessage(tr("Moved pin %1").arg(pin));
        return;
    }
    Q_EMIT statusMessage(error);
}

}  // namespace weft::editor
