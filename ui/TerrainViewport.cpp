#include "FrameCommands.h"
#include "GlDriver.h"
#include "MaterialRenderer.h"
#include "RestFrame.h"
#include "TerrainRenderer.h"

#include "TerrainViewport.h"

#include "MaterialLayout.h"
#include "OrbitCamera.h"
#include "Project.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <utility>

namespace strata::ui {
namespace {
// Degrees of orbit per pixel of drag: a 1000-pixel drag turns the view about 1.4 times, as in Blender.
constexpr float kOrbitDegreesPerPixel = 0.5f;
// How often the frame at rest in steps is polled: its steps' fences signal within tens of milliseconds on
// llvmpipe, and a 0 ms timer would spin a core its rasteriser threads need.
constexpr int kRestStepPollMs = 2;
} // namespace

TerrainViewport::TerrainViewport(QWidget* parent)
    : QOpenGLWidget(parent)
    , renderer_(std::make_unique<render::TerrainRenderer>())
    , materials_(std::make_unique<render::MaterialRenderer>())
    , rest_(std::make_unique<render::RestFrame>())
    , restTimer_(new QTimer(this))
    , repaintTimer_(new QTimer(this))
    , stepTimer_(new QTimer(this))
{
    stepTimer_->setInterval(kRestStepPollMs);
    connect(stepTimer_, &QTimer::timeout, this, &TerrainViewport::advanceRestFrame);
    repaintTimer_->setSingleShot(true);
    repaintTimer_->setInterval(0);
    connect(repaintTimer_, &QTimer::timeout, this, qOverload<>(&TerrainViewport::update));
    restTimer_->setSingleShot(true);
    restTimer_->setInterval(render::FrameBudget::kRestMs);
    connect(restTimer_, &QTimer::timeout, this, &TerrainViewport::rested);
    // Until a project arrives, its defaults (an empty display name would be a colour error).
    const Project defaults = Project::defaults();
    frame_.camera = defaults.camera;
    frame_.light = defaults.light;
    materialFrame_ = render::materialFrame(defaults, 1, 1);
    colour_ = defaults.colour;
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true); // the wipe line's cursor
    setMinimumSize(320, 240);
}

TerrainViewport::~TerrainViewport()
{
    // The base class destroys the context after this destructor: drop the connection first, or the
    // context's aboutToBeDestroyed would call into a half-destroyed TerrainViewport (UBSan caught it).
    if (context()) disconnect(context(), nullptr, this, nullptr);
    releaseGl();
}

void TerrainViewport::releaseGl()
{
    if (!glReady_) return;
    makeCurrent();
    // The GPU meshes are drawn no more, and their owner frees them while the context lives.
    setGpuMeshes(nullptr, nullptr);
    Q_EMIT glReleasing();
    dropRestFrame();
    rest_->release();
    renderer_->release();
    materials_->release();
    doneCurrent();
    glReady_ = false;
}

void TerrainViewport::initializeGL()
{
    // Free GL objects while the context still exists (it can go before the widget does).
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &TerrainViewport::releaseGl,
            Qt::UniqueConnection);
    if (const render::Status ready = renderer_->initialize(); !ready) {
        glError_ = QString::fromStdString(ready.message());
        Q_EMIT glFailed(glError_); // nothing to draw with; the CPU path still reports the mesh
        return;
    }
    if (const render::Status& shaders = renderer_->shaderStatus(); !shaders)
        Q_EMIT colourProblem(QString::fromStdString(shaders.message()));
    renderer_->setColourConfig(colourConfig_);
    // The material view draws with the same context; a failure there leaves the terrain view working.
    render::Status materials = materials_->initialize();
    if (materials) materials = materials_->shaderStatus();
    if (!materials) Q_EMIT colourProblem(tr("material view: %1").arg(QString::fromStdString(materials.message())));
    materials_->setColourConfig(colourConfig_);
    materialImagesDirty_ = true;
    glReady_ = true;
    meshDirty_ = mesh_ != nullptr;
    coarseMeshDirty_ = coarseMesh_ != nullptr;
    texturesDirty_ = true;
    // The mesher is chosen there (TerrainPipeline), with this context current for the GPU's.
    const std::string rendererName = render::glRendererName();
    softwareRenderer_ = render::isSoftwareRenderer(rendererName);
    Q_EMIT glReady(QString::fromStdString(rendererName));
}

void TerrainViewport::uploadChanges()
{
    if (meshDirty_) {
        renderer_->upload(mesh_ ? *mesh_ : Mesh{}); // none: draw no terrain (another project's would mislead)
        meshDirty_ = false;
    }
    if (coarseMeshDirty_) {
        renderer_->uploadCoarse(coarseMesh_ ? *coarseMesh_ : Mesh{});
        coarseMeshDirty_ = false;
    }
    if (texturesDirty_) {
        renderer_->setTextures(textures_);
        texturesDirty_ = false;
    }
    if (mode_ == ViewMode::Materials && materialImagesDirty_) {
        materials_->setPaneImages(materialImages_);
        materialImagesDirty_ = false;
    }
}

void TerrainViewport::paintGL()
{
    if (!glReady_) {
        // A visible failure, never a black widget: magenta, with the message in the status bar.
        render::fillWithErrorColour(defaultFramebufferObject());
        return;
    }
    const qreal dpr = devicePixelRatioF();
    const glm::ivec2 display(int(width() * dpr), int(height() * dpr));
    render::FrameBudget& budget = budgets_[mode_ == ViewMode::Materials ? 1 : 0];
    if (restReady_) {
        // The frame at rest drawn in steps is whole: shown at once (and again for a grab).
        rest_->presentTo(defaultFramebufferObject());
        if (!restRecorded_) {
            restRecorded_ = true;
            budget.record(restQuality_, rest_->costMs());
            lastFrameMs_ = rest_->costMs();
            lastRestSteps_ = rest_->steps();
            lastRestLongestMs_ = rest_->longestIssueMs();
        }
        lastQuality_ = restQuality_;
        lastTriangles_ = renderer_->triangleCount(restQuality_);
        lastSceneSize_ = mode_ == ViewMode::Materials ? materials_->sceneSize() : renderer_->sceneSize();
        Q_EMIT frameDrawn();
        return;
    }
    // Whatever this frame draws goes through the renderer's targets: a frame at rest in steps is over.
    dropRestFrame();
    uploadChanges();
    frameClock_.start();
    render::FrameQuality quality = budget.next(moving_ || drag_ != Drag::None || interacting_ || building_);
    // A view's first full frame has not been measured: drawn whole here, on a software rasteriser it could
    // hold the thread for a second. There the first frame is the fast one and the full frame follows in
    // steps, which measures it. (A GPU draws it whole: its steps' costs, counted to the poll that sees each
    // fence, would overstate it.)
    if (restInSteps_ && softwareRenderer_ && budget.fullFrameMs() < 0.0 && quality.isFull() &&
        budget.preference() == render::FrameQualityPreference::Auto)
        quality = budget.fastFrame();
    quality = drawable(quality);
    const glm::ivec2 scene = render::sceneSize(display, quality.scale);
    std::string colourProblemText;
    if (mode_ == ViewMode::Materials) {
        materials_->renderScene(materialFrameToDraw(scene, quality));
        materials_->present(defaultFramebufferObject(), colour_, display);
        colourProblemText = materials_->colourStatus().message();
    } else {
        renderer_->renderScene(terrainFrameToDraw(scene, quality));
        renderer_->present(defaultFramebufferObject(), colour_, display);
        colourProblemText = renderer_->colourStatus().message();
    }
    // The budget needs what the frame cost with the GPU idle; issuing it is only part of that (llvmpipe
    // and hardware drivers both defer the work).
    render::waitForGpu();
    lastFrameMs_ = double(frameClock_.nsecsElapsed()) / 1e6;
    // The budget is what the GUI thread is held for: the frame, then Qt putting it in the window, which
    // happens after paintGL returns (about 30 ms on llvmpipe under Xvfb). A zero timer measures both.
    QTimer::singleShot(0, this, [this, quality, mode = mode_, clock = frameClock_] {
        budgets_[mode == ViewMode::Materials ? 1 : 0].record(quality, double(clock.nsecsElapsed()) / 1e6);
    });
    lastQuality_ = quality;
    lastTriangles_ = renderer_->triangleCount(quality);
    lastSceneSize_ = mode_ == ViewMode::Materials ? materials_->sceneSize() : renderer_->sceneSize();
    // The frame at rest follows this one, when it is another (Always Fast draws the same: no loop).
    if (quality != drawable(budget.next(false))) restTimer_->start();
    Q_EMIT frameDrawn();
    const QString colourError = QString::fromStdString(colourProblemText);
    if (colourError != lastColourError_) {
        lastColourError_ = colourError;
        Q_EMIT colourProblem(colourError); // empty: it is solved
    }
}

render::MaterialFrame TerrainViewport::materialFrameToDraw(glm::ivec2 scene, const render::FrameQuality& quality) const
{
    render::MaterialFrame f = materialFrame_;
    f.light = frame_.light;
    f.width = scene.x;
    f.height = scene.y;
    f.quality = quality;
    // Reduced, they would come out larger and blurred: back at rest (Always Fast keeps them).
    f.labels = quality.scale == 1.0f ||
               budgets_[1].preference() == render::FrameQualityPreference::AlwaysFast;
    return f;
}

render::PreviewFrame TerrainViewport::terrainFrameToDraw(glm::ivec2 scene, const render::FrameQuality& quality) const
{
    render::PreviewFrame f = frame_;
    f.width = scene.x;
    f.height = scene.y;
    f.quality = quality;
    return f;
}

render::FrameQuality TerrainViewport::drawable(render::FrameQuality quality) const
{
    quality.coarseMesh = quality.coarseMesh && mode_ == ViewMode::Terrain && renderer_->hasCoarseMesh();
    return quality;
}

void TerrainViewport::resizeGL(int, int)
{
    // Dragging the window's edge is movement too: the frames at each size are the budget's.
    dropRestFrame(); // drawn for the old size
    moving_ = true;
    restTimer_->start();
}

void TerrainViewport::changed()
{
    // What the frame at rest in progress would show is out of date: the next frame supersedes it.
    dropRestFrame();
    moving_ = true;
    restTimer_->start();
    // Through a zero timer, not update() at once: a repaint request is a posted event, which Qt serves
    // before timers and input, so a change arriving during a frame (the next mesh stage, the next edit)
    // would draw the next frame straight after it, holding the event loop for two frames.
    if (!repaintTimer_->isActive()) repaintTimer_->start();
}

void TerrainViewport::rested()
{
    // The release, the gesture's end or the last stage of a rebuild starts the timer again.
    if (drag_ != Drag::None || interacting_ || building_) return;
    moving_ = false;
    const render::FrameBudget& budget = budgets_[mode_ == ViewMode::Materials ? 1 : 0];
    const render::FrameQuality atRest = drawable(budget.next(false));
    if (atRest == lastQuality_ || restFrameInProgress() || restReady_) return; // once; none if on screen
    // Full frames that fit the budget (a GPU) are drawn whole as any other frame; unmeasured ones in steps
    // on a software rasteriser (see paintGL), whole elsewhere.
    const bool fits = budget.fullFrameMs() >= 0.0 && budget.fullFrameMs() <= budget.budgetMs();
    const bool unmeasured = budget.fullFrameMs() < 0.0;
    if (!restInSteps_ || fits || (unmeasured && !softwareRenderer_) || !glReady_) {
        update();
        return;
    }
    startRestFrame(atRest);
}

bool TerrainViewport::restFrameInProgress() const
{
    return rest_->inProgress();
}

void TerrainViewport::startRestFrame(const render::FrameQuality& quality)
{
    makeCurrent();
    uploadChanges();
    const qreal dpr = devicePixelRatioF();
    const glm::ivec2 display(int(width() * dpr), int(height() * dpr));
    const glm::ivec2 scene = render::sceneSize(display, quality.scale);
    restQuality_ = quality;
    if (mode_ == ViewMode::Materials)
        rest_->start(*materials_, materialFrameToDraw(scene, quality), colour_);
    else
        rest_->start(*renderer_, terrainFrameToDraw(scene, quality), colour_);
    rest_->advance(); // the first step now: the event loop comes round between steps
    doneCurrent();
    stepTimer_->start();
}

void TerrainViewport::advanceRestFrame()
{
    if (!rest_->inProgress()) {
        stepTimer_->stop();
        return;
    }
    makeCurrent();
    const bool whole = rest_->advance();
    doneCurrent();
    if (!whole) return;
    stepTimer_->stop();
    restReady_ = true;
    restRecorded_ = false;
    update(); // paintGL shows it
}

void TerrainViewport::dropRestFrame()
{
    stepTimer_->stop();
    restReady_ = false;
    rest_->cancel();
}

void TerrainViewport::setInteracting(bool interacting)
{
    interacting_ = interacting;
    if (!interacting) restTimer_->start();
}

void TerrainViewport::setBuilding(bool building)
{
    building_ = building;
    if (!building) restTimer_->start();
}

void TerrainViewport::setFramePreference(render::FrameQualityPreference preference)
{
    for (render::FrameBudget& b : budgets_) b.setPreference(preference);
    changed(); // shown at once, and the full frame after the rest as usual
}

void TerrainViewport::setFrameBudgetMs(double ms)
{
    for (render::FrameBudget& b : budgets_) b.setBudgetMs(ms);
}

void TerrainViewport::setShading(const Project& project)
{
    if (frame_.material == project.material && frame_.triplanar == project.triplanar &&
        frame_.normals == project.mesh.normals)
        return;
    frame_.material = project.material;
    frame_.triplanar = project.triplanar;
    frame_.normals = project.mesh.normals;
    changed();
}

void TerrainViewport::setTextures(const render::TriplanarImages& images)
{
    textures_ = images;
    texturesDirty_ = true;
    changed();
}

void TerrainViewport::setGpuMeshes(const render::GpuTerrainMesher* drawn, const render::GpuTerrainMesher* coarse)
{
    // The same meshers after a swap draw a new mesh: only "none, as before" is no change.
    if (!drawn && !gpuDrawn_ && !coarse && !gpuCoarse_) return;
    gpuDrawn_ = drawn;
    gpuCoarse_ = coarse;
    renderer_->setGpuMesher(drawn);
    renderer_->setCoarseGpuMesher(coarse);
    changed();
}

void TerrainViewport::setMesh(std::shared_ptr<const Mesh> mesh)
{
    if (!mesh && coarseMesh_) setCoarseMesh(nullptr);
    mesh_ = std::move(mesh);
    meshDirty_ = true;
    changed();
}

void TerrainViewport::setCoarseMesh(std::shared_ptr<const Mesh> mesh)
{
    coarseMesh_ = std::move(mesh);
    coarseMeshDirty_ = true;
    if (lastQuality_.coarseMesh) changed(); // it is what the last frame drew
}

void TerrainViewport::setCamera(const CameraSettings& camera)
{
    if (frame_.camera == camera) return;
    frame_.camera = camera;
    changed();
}

void TerrainViewport::setLight(const LightSettings& light)
{
    if (frame_.light == light) return;
    frame_.light = light;
    changed();
}

void TerrainViewport::setColour(const ColourSettings& colour)
{
    if (colour_ == colour) return;
    colour_ = colour;
    changed();
}

void TerrainViewport::setColourConfig(std::shared_ptr<const render::ColourConfig> config)
{
    colourConfig_ = std::move(config);
    if (glReady_) {
        makeCurrent();
        renderer_->setColourConfig(colourConfig_);
        materials_->setColourConfig(colourConfig_);
        doneCurrent();
    }
    changed();
}

void TerrainViewport::setDebugView(DebugView view)
{
    if (frame_.debug == view) return;
    frame_.debug = view;
    changed();
}

void TerrainViewport::setViewMode(ViewMode mode)
{
    if (mode_ == mode) return;
    mode_ = mode;
    changed();
}

void TerrainViewport::setMaterials(const MaterialViewSettings& m)
{
    if (materialFrame_.panes == m.panes && materialFrame_.camera == m.camera &&
        materialFrame_.wipe == (m.wipe && m.panes.size() >= 2) && materialFrame_.wipePosition == m.wipePosition)
        return;
    materialFrame_.panes = m.panes;
    materialFrame_.camera = m.camera;
    materialFrame_.wipe = m.wipe && m.panes.size() >= 2;
    materialFrame_.wipePosition = m.wipePosition;
    changed();
}

void TerrainViewport::setMaterialImages(const std::vector<render::ProjectionImages>& images)
{
    materialImages_ = images;
    materialImagesDirty_ = true;
    changed();
}

void TerrainViewport::setFallbackBounds(glm::vec3 lo, glm::vec3 hi)
{
    boundsLo_ = lo;
    boundsHi_ = hi;
}

void TerrainViewport::frameAll()
{
    if (mode_ == ViewMode::Materials) {
        // Every shape fits this box (core/ShapeMesh.h); the panes share the camera, so frame one pane.
        CameraSettings c = materialFrame_.camera;
        const auto rects =
            materialPaneRects(int(materialFrame_.panes.size()), width(), height(), materialFrame_.wipe);
        const float aspect = rects.empty() ? 1.0f : float(rects[0].z) / float(std::max(rects[0].w, 1));
        OrbitCamera::frame(c, glm::vec3(-1.0f), glm::vec3(1.0f), aspect);
        changeCamera(c);
        return;
    }
    glm::vec3 lo = boundsLo_, hi = boundsHi_;
    if (mesh_ && !mesh_->positions.empty()) {
        lo = hi = mesh_->positions.front();
        for (const glm::vec3& p : mesh_->positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    CameraSettings c = frame_.camera;
    OrbitCamera::frame(c, lo, hi, float(width()) / float(std::max(height(), 1)));
    changeCamera(c);
}

CameraSettings& TerrainViewport::activeCamera()
{
    return mode_ == ViewMode::Materials ? materialFrame_.camera : frame_.camera;
}

void TerrainViewport::changeCamera(const CameraSettings& c)
{
    activeCamera() = c;
    changed();
    // The change the document announces for it is this camera: not shown a second time (showChange).
    sendingCamera_ = true;
    if (mode_ == ViewMode::Materials)
        Q_EMIT materialCameraChanged(c);
    else
        Q_EMIT cameraChanged(c);
    sendingCamera_ = false;
}

bool TerrainViewport::nearWipeLine(QPointF position) const
{
    if (mode_ != ViewMode::Materials || !materialFrame_.wipe) return false;
    return std::abs(position.x() - double(wipeLineX(materialFrame_.wipePosition, width()))) <= 6.0;
}

void TerrainViewport::mousePressEvent(QMouseEvent* e)
{
    // A second button during an editing drag ends that drag first: its gesture must not stay open.
    if (drag_ == Drag::Light || drag_ == Drag::Wipe) Q_EMIT dragFinished();
    lastMouse_ = e->position().toPoint();
    const Qt::MouseButton b = e->button();
    const Qt::KeyboardModifiers m = e->modifiers();
    drag_ = Drag::None;
    if (navigation_ == Navigation::Maya && (m & Qt::AltModifier)) {
        // Alt + left orbits, Alt + middle pans, Alt + right zooms (Maya, Substance).
        drag_ = b == Qt::LeftButton     ? Drag::Orbit
                : b == Qt::MiddleButton ? Drag::Pan
                : b == Qt::RightButton  ? Drag::Zoom
                                        : Drag::None;
    } else if (b == Qt::RightButton || (b == Qt::LeftButton && (m & Qt::ControlModifier))) {
        drag_ = Drag::Light;
    } else if (b == Qt::LeftButton && nearWipeLine(e->position())) {
        drag_ = Drag::Wipe;
    } else if (navigation_ == Navigation::Blender && b == Qt::LeftButton) {
        drag_ = (m & Qt::ShiftModifier) ? Drag::Pan : Drag::Orbit;
    } else if (navigation_ == Navigation::Blender && b == Qt::MiddleButton) {
        drag_ = Drag::Pan;
    }
    if (drag_ == Drag::Light || drag_ == Drag::Wipe) Q_EMIT dragStarted();
}

void TerrainViewport::mouseMoveEvent(QMouseEvent* e)
{
    if (drag_ != Drag::None && e->buttons() == Qt::NoButton) {
        // The release went elsewhere (a dialog took the mouse): the drag is over, or its gesture would stay
        // open and every frame reduced.
        mouseReleaseEvent(e);
    }
    if (drag_ == Drag::None) {
        // The split line says it can be dragged.
        setCursor(nearWipeLine(e->position()) ? Qt::SplitHCursor : Qt::ArrowCursor);
        return;
    }
    const QPoint p = e->position().toPoint();
    const QPoint d = p - lastMouse_;
    lastMouse_ = p;
    if (drag_ == Drag::Wipe) {
        materialFrame_.wipePosition =
            std::clamp(float(e->position().x()) / float(std::max(width(), 1)), 0.0f, 1.0f);
        changed();
        Q_EMIT wipeMoved(materialFrame_.wipePosition);
        return;
    }
    if (drag_ == Drag::Light) {
        // Across: the sun goes round; up and down: it rises and sets (never below -10 degrees, where
        // nothing is lit, nor past the zenith).
        frame_.light.azimuth =
            std::remainder(frame_.light.azimuth + float(d.x()) * kOrbitDegreesPerPixel, 360.0f);
        frame_.light.elevation =
            std::clamp(frame_.light.elevation - float(d.y()) * kOrbitDegreesPerPixel, -10.0f, 90.0f);
        changed();
        Q_EMIT lightChanged(frame_.light);
        return;
    }
    CameraSettings c = activeCamera();
    if (drag_ == Drag::Pan)
        OrbitCamera::pan(c, float(d.x()), float(d.y()), float(height()));
    else if (drag_ == Drag::Zoom)
        OrbitCamera::zoom(c, float(d.x() - d.y()) / 40.0f);
    else
        OrbitCamera::orbit(c, -float(d.x()) * kOrbitDegreesPerPixel, float(d.y()) * kOrbitDegreesPerPixel);
    changeCamera(c);
}

void TerrainViewport::mouseReleaseEvent(QMouseEvent*)
{
    if (drag_ == Drag::Light || drag_ == Drag::Wipe) Q_EMIT dragFinished();
    drag_ = Drag::None;
    restTimer_->start();
}

void TerrainViewport::wheelEvent(QWheelEvent* e)
{
    CameraSettings c = activeCamera();
    OrbitCamera::zoom(c, float(e->angleDelta().y()) / 120.0f);
    changeCamera(c);
}

} // namespace strata::ui
