#pragma once
// The studio's main window: the viewport, the menus and the status bar with the mesh statistics.
// Edits and docks arrive with the editor issue; this window opens a project and shows its terrain.

#include "Project.h"
#include "TerrainBuilder.h"

#include <QMainWindow>

#include <memory>

class QAction;
class QLabel;
class QProgressBar;

namespace strata {
struct Mesh;
}

namespace strata::render {
class TextureCache;
}

namespace strata::ui {

class TerrainRebuilder;
class TextureLoader;
class TerrainViewport;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Loads, validates and shows a project; on failure shows every problem and keeps the current one.
    bool openProject(const QString& path);

    const Project& project() const { return project_; }
    const QString& projectPath() const { return path_; }
    TerrainViewport* viewport() const { return viewport_; }
    // The statistics text of the status bar (tests read it); the GL failure instead when there is one.
    QString meshStatus() const;
    // The latest warning or note in the status bar (unknown keys, missing textures, colour, images), whole.
    QString notice() const;
    // "12 texture images loaded" or the missing ones, once the texture loader has reported.
    const QString& textureStatus() const { return textureStatus_; }

private:
    void createMenus();
    void setViewMode(ViewMode mode);
    void reloadMaterialImages();
    static QString presetTitle(const QString& presetName);
    void onMeshBuilt(std::shared_ptr<const Mesh> mesh, const TerrainBuildStats& stats);
    QString statistics(const Mesh& mesh, const TerrainBuildStats& stats) const;
    void showGlFailure(const QString& message);
    void notify(const QString& message);

    Project project_;
    CameraSettings savedCamera_; // as the project file has it
    CameraSettings savedMaterialCamera_;
    QString path_;
    TerrainViewport* viewport_ = nullptr;
    TerrainRebuilder* rebuilder_ = nullptr;
    std::shared_ptr<strata::render::TextureCache> textureCache_;
    TextureLoader* textures_ = nullptr;
    QAction* wipeAction_ = nullptr;
    QLabel* meshLabel_ = nullptr;
    QLabel* noticeLabel_ = nullptr;
    QLabel* mesherLabel_ = nullptr;
    QProgressBar* busy_ = nullptr;
    QString glFailure_;
    QString textureStatus_;
    QString configNotice_; // a problem with the colour config, reported for as long as the window lives //
                           // why the viewport cannot draw, when it cannot
};

} // namespace strata::ui
