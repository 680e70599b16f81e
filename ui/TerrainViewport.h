#pragma once
// The OpenGL viewport: the terrain view or the material view, each with its own orbit camera driven
// Blender-style (drag: orbit, shift-drag or middle-drag: pan, wheel: zoom; the window binds F to
// frameAll()). Right-drag or ctrl-drag sweeps the sun in either view; in an A/B wipe, dragging the split
// line moves it.
// Frames keep to a frame budget (render/FrameBudget.h): while something moves (a drag, the wheel, an edit,
// a dock's gesture held open) they are drawn at a reduced scale, without MSAA and with fewer parallax
// layers when full frames do not fit the budget; kRestMs after the last change the full frame follows,
// once. Where a full frame does not fit the budget either, that frame at rest is drawn in steps across
// event-loop turns (render/RestFrame.h): the last frame stays on screen until it is whole, and any change
// (an orbit, an edit) drops it for a new frame.

#include "FrameBudget.h"
#include "MaterialFrame.h"
#include "Mesh.h"
#include "PreviewFrame.h"
#include "Project.h"
#include "ProjectSettings.h"
#include "TerrainTextures.h"

#include <QOpenGLWidget>
#include <QElapsedTimer>
#include <QTimer>

#include <glm/vec3.hpp>

#include <memory>

namespace strata::render {
class ColourConfig;
class GpuTerrainMesher;
class MaterialRenderer;
class RestFrame;
class TerrainRenderer;
} // namespace strata::render

namespace strata {
struct ProjectChange;
}

namespace strata::ui {

class ProjectDocument;

class TerrainViewport : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit TerrainViewport(QWidget* parent = nullptr);
    ~TerrainViewport() override;

    // The viewport draws the terrain it is handed (TerrainPipeline decides how it is made):
    // A CPU mesh to draw; nullptr: none, and no coarse mesh either.
    void setMesh(std::shared_ptr<const Mesh> mesh);
    // The coarse mesh of the same terrain (the progressive rebuild's first stage), for frames the frame
    // budget reduces to it.
    void setCoarseMesh(std::shared_ptr<const Mesh> mesh);
    // Or the GPU mesher's meshes, drawn from the GPU (made in this widget's context): the newest whole
    // one and the coarse stage of the same terrain (or null); both null: the CPU mesh is drawn.
    void setGpuMeshes(const render::GpuTerrainMesher* drawn, const render::GpuTerrainMesher* coarse);
    // The CPU mesh drawn (nullptr before the first, or while the GPU mesher draws).
    const std::shared_ptr<const Mesh>& mesh() const { return mesh_; }
    bool usesGpuMesher() const { return gpuDrawn_ != nullptr; }
    // Whether the terrain drawn at full quality is the progressive rebuild's coarse stage (the full mesh
    // of the last request is not whole yet).
    bool showsCoarseStage() const
    {
        return gpuDrawn_ ? gpuDrawn_ == gpuCoarse_ : mesh_ && mesh_ == coarseMesh_;
    }
    void setCamera(const CameraSettings& camera);
    const CameraSettings& camera() const { return frame_.camera; }
    void setLight(const LightSettings& light);
    // The project's material, triplanar and mesh-normal settings (shading only: no rebuild).
    void setShading(const Project& project);
    // The images the triplanar projections sample; uploaded at the next frame.
    void setTextures(const render::TriplanarImages& images);
    void setColour(const ColourSettings& colour);
    // The OCIO config the final pass uses (MainWindow loads it once for the viewport and the textures).
    void setColourConfig(std::shared_ptr<const render::ColourConfig> config);
    void setDebugView(DebugView view);
    // Which view is drawn, and what the material view shows (panes, their camera, the wipe).
    void setViewMode(ViewMode mode);
    ViewMode viewMode() const { return mode_; }
    void setMaterials(const MaterialViewSettings& materials);
    const render::MaterialFrame& materialFrame() const { return materialFrame_; }
    // Each pane's images, in pane order; uploaded at the next frame.
    void setMaterialImages(const std::vector<render::ProjectionImages>& images);
    DebugView debugView() const { return frame_.debug; }
    // Targets the mesh's bounds (the grid's when there is no mesh).
    void frameAll();
    // Follows `doc` (ViewportSubscription.cpp): each change shows what it affects (core/ProjectChange.h)
    // and nothing else, so that a density edit sets no light or shading, and all of it is one frame.
    void followDocument(ProjectDocument* doc);
    void setFallbackBounds(glm::vec3 lo, glm::vec3 hi);

    // How mouse buttons move the camera: Blender-like (left orbits, shift-left or middle pans, wheel zooms)
    // or Maya/Substance-like (Alt + left orbits, Alt + middle pans, Alt + right zooms; wheel zooms).
    enum class Navigation { Blender, Maya };
    void setNavigation(Navigation n) { navigation_ = n; }
    Navigation navigation() const { return navigation_; }
    // The last frame's time (scene + present, the GPU idle at its end), milliseconds; for a frame at rest
    // drawn in steps, the sum of its steps' GPU times.
    double lastFrameMs() const { return lastFrameMs_; }
    // Whether the frame at rest (either view's) is drawn in steps when full frames do not fit the budget
    // (the default), or whole in one paintGL as before (tests compare the two).
    void setRestFrameInSteps(bool inSteps) { restInSteps_ = inSteps; }
    // A frame at rest is being drawn in steps (the last frame is on screen meanwhile).
    bool restFrameInProgress() const;
    // The steps the last frame at rest drawn in steps took, and the longest that one held this thread
    // (its issue), milliseconds; 0 before any.
    int lastRestFrameSteps() const { return lastRestSteps_; }
    double lastRestFrameLongestStepMs() const { return lastRestLongestMs_; }
    // The quality the last frame was drawn at.
    const render::FrameQuality& lastFrameQuality() const { return lastQuality_; }
    // The triangles the last terrain frame drew (the coarse mesh's in a frame reduced to it).
    size_t lastFrameTriangles() const { return lastTriangles_; }
    // The size the renderer drew the last scene at (before upscaling), in pixels.
    glm::ivec2 lastSceneSize() const { return lastSceneSize_; }
    // Auto (the default), always full or always fast; and the budget of a moving frame, milliseconds.
    void setFramePreference(render::FrameQualityPreference preference);
    render::FrameQualityPreference framePreference() const { return budgets_[0].preference(); }
    void setFrameBudgetMs(double ms);
    double frameBudgetMs() const { return budgets_[0].budgetMs(); }
    // A gesture elsewhere (a dock's slider or pillar drag) is open: frames stay fast until it closes.
    void setInteracting(bool interacting);
    // A rebuild is under way (CPU or GPU): frames stay within the budget until its last stage is drawn,
    // so that only the finished terrain gets the full frame.
    void setBuilding(bool building);

    // Empty while GL works; the reason otherwise (version too old, shader failure).
    const QString& glError() const { return glError_; }

Q_SIGNALS:
    // GL is up (`glRenderer`: GL_RENDERER), and its context is about to go; both with the context current,
    // so that the GPU mesher's owner can start and free it there.
    void glReady(const QString& glRenderer);
    void glReleasing();
    void cameraChanged(const strata::CameraSettings& camera);
    void materialCameraChanged(const strata::CameraSettings& camera);
    void lightChanged(const strata::LightSettings& light);
    void wipeMoved(float position);
    // A drag that edits the project (the sun, the wipe line) begins and ends: one undo step.
    void dragStarted();
    void dragFinished();
    void frameDrawn();
    void glFailed(const QString& message);
    // The colour config or the project's display/view could not be used (a fallback is shown); an empty
    // message when that is over.
    void colourProblem(const QString& message);

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;

private:
    void releaseGl();
    // Something on screen changed: draw it, within the frame budget until things rest.
    void changed();
    void rested();
    // The frame at rest in steps: started from rested(), advanced from stepTimer_, shown by paintGL.
    void startRestFrame(const render::FrameQuality& quality);
    void advanceRestFrame();
    void dropRestFrame();
    // What changed since the last frame, into the renderers (mesh, coarse mesh, textures, pane images).
    void uploadChanges();
    // `quality` as this viewport can draw it (and as the budget must learn it): the coarse mesh only in
    // the terrain view and where there is one.
    render::FrameQuality drawable(render::FrameQuality quality) const;
    // What a frame of `quality` at the scene's size `scene` draws, in each view.
    render::MaterialFrame materialFrameToDraw(glm::ivec2 scene, const render::FrameQuality& quality) const;
    render::PreviewFrame terrainFrameToDraw(glm::ivec2 scene, const render::FrameQuality& quality) const;
    void changeCamera(const CameraSettings& c);
    void showChange(const ProjectChange& change);
    // The drawn view's camera: the terrain's or the material view's.
    CameraSettings& activeCamera();
    bool nearWipeLine(QPointF position) const;

    enum class Drag { None, Orbit, Pan, Zoom, Light, Wipe };

    std::unique_ptr<render::TerrainRenderer> renderer_;
    std::unique_ptr<render::MaterialRenderer> materials_;
    std::unique_ptr<render::RestFrame> rest_;
    bool restInSteps_ = true;
    bool softwareRenderer_ = false; // llvmpipe: unmeasured full frames are drawn in steps
    bool restReady_ = false;    // rest_ is complete: paintGL presents it (again, for a grab)
    bool restRecorded_ = false; // and the budget has learnt its cost
    render::FrameQuality restQuality_;
    int lastRestSteps_ = 0;
    double lastRestLongestMs_ = 0.0;
    ViewMode mode_ = ViewMode::Terrain;
    render::MaterialFrame materialFrame_; // everything but the size
    std::vector<render::ProjectionImages> materialImages_;
    bool materialImagesDirty_ = false;
    const render::GpuTerrainMesher* gpuDrawn_ = nullptr;
    const render::GpuTerrainMesher* gpuCoarse_ = nullptr;
    std::shared_ptr<const Mesh> mesh_;
    bool meshDirty_ = false;
    std::shared_ptr<const Mesh> coarseMesh_;
    bool coarseMeshDirty_ = false;
    bool glReady_ = false;
    QString glError_;
    QString lastColourError_;
    std::shared_ptr<const render::ColourConfig> colourConfig_;
    render::PreviewFrame frame_; // everything but the size, which paintGL() sets
    render::TriplanarImages textures_;
    bool texturesDirty_ = false;
    ColourSettings colour_;
    glm::vec3 boundsLo_{-1.0f}, boundsHi_{1.0f};
    QPoint lastMouse_;
    Drag drag_ = Drag::None;
    Navigation navigation_ = Navigation::Blender;
    double lastFrameMs_ = 0;
    render::FrameBudget budgets_[2]; // the terrain view's and the material view's: their costs differ
    render::FrameQuality lastQuality_;
    size_t lastTriangles_ = 0;
    glm::ivec2 lastSceneSize_{0, 0};
    QTimer* restTimer_ = nullptr;
    QTimer* repaintTimer_ = nullptr; // changes repaint once the event loop has come round
    QTimer* stepTimer_ = nullptr;    // polls and advances the frame at rest in steps
    QElapsedTimer frameClock_;       // since the last frame began
    bool moving_ = false;      // changed within the rest time
    bool interacting_ = false; // a dock's gesture is open
    bool building_ = false;    // a rebuild is under way
    ProjectDocument* doc_ = nullptr;
    bool sendingCamera_ = false; // the document is told a camera this viewport already shows
};

} // namespace strata::ui
