#pragma once
// The studio's main window: the viewport, the dock panels that edit the project, the menus (files, undo,
// views, export), settings, autosave and the status bar. It wires widgets to the document and the
// document's changes to the viewport, the mesher and the texture loader; it holds no rendering math.

#include "DiskConflictDialog.h"
#include "FileOnDisk.h"
#include "Project.h"
#include "ProjectDocument.h"
#include "TerrainBuilder.h"

#include <QMainWindow>
#include <QMessageBox>

#include <functional>
#include <memory>
#include <optional>

class QAction;
class QLabel;
class QMenu;
class QProgressBar;
class QTimer;

namespace strata {
struct Mesh;
}

namespace strata::render {
class ColourConfig;
class TextureCache;
} // namespace strata::render

namespace strata::ui {

class DensityDock;
class ExportDialog;
class LightingDock;
class MaterialDock;
class OctavesDock;
class PillarsDock;
class RebuildIndicator;
class RecoveryStore;
class ScreenshotExport;
class TerrainRebuilder;
class TextureLoader;
class TexturesDock;
class TerrainViewport;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // `recovery`: where autosaves go (nullptr: the application's data folder); tests pass their own.
    explicit MainWindow(QWidget* parent = nullptr, std::shared_ptr<RecoveryStore> recovery = nullptr);
    ~MainWindow() override;

    // Loads, validates and shows a project; on failure shows every problem and keeps the current one.
    // Does not ask about unsaved changes (openWithPrompt does).
    bool openProject(const QString& path);
    // Asks about unsaved changes first; false when the user cancelled or the file did not open.
    bool openWithPrompt(const QString& path);
    // Saves to the project's file (Save As when it has none or is a bundled one); false on failure, or when
    // the file changed on disk since this window read or wrote it and the user did not choose Overwrite.
    bool save();
    // Over the file this window read or wrote, the same question when another program changed it since.
    bool saveAs(const QString& path);
    // A new project from a bundled preset project (untitled).
    void newProject(const QString& bundledPath);
    // After start-up: an autosave a crashed studio left is offered; true when it was restored.
    bool offerRecovery();
    // Writes the recovery file now if the project is modified (the timer calls it every few minutes).
    void autosaveNow();
    // What the window does when it regains focus: a note in the status bar when the project's file was
    // changed or deleted on disk by another program since this window read or wrote it (once per version
    // of the file). True when it was.
    bool noticeChangeOnDisk();

    const Project& project() const { return doc_->project(); }
    ProjectDocument* document() const { return doc_; }
    const QString& projectPath() const { return doc_->path(); }
    TerrainViewport* viewport() const { return viewport_; }
    PillarsDock* pillarsDock() const { return pillars_; }
    TexturesDock* texturesDock() const { return texturesDock_; }
    LightingDock* lightingDock() const { return lighting_; }
    RebuildIndicator* rebuildIndicator() const { return rebuilding_; }
    // The statistics text of the status bar (tests read it); the GL failure instead when there is one.
    QString meshStatus() const;
    // The latest warning or note in the status bar (unknown keys, missing textures, colour, images), whole.
    QString notice() const;
    // "12 texture image(s) loaded" or the missing ones, once the texture loader has reported.
    const QString& textureStatus() const { return textureStatus_; }
    // How many meshes have been shown since the window opened (tests wait for a rebuild with it).
    int meshesShown() const { return meshesShown_; }
    QStringList recentFiles() const;
    // The Export Screenshot dialog, opened (non-modal) with the current project.
    ExportDialog* openExportDialog();

    // Questions the window asks; tests replace them (the defaults show message boxes).
    using SavePrompt = std::function<QMessageBox::StandardButton(const QString& question)>;
    void setSavePrompt(SavePrompt prompt) { savePrompt_ = std::move(prompt); }
    // Save As: given the suggested path, the path chosen ("" to cancel); the suffix rule applies after.
    using SavePathPrompt = std::function<QString(const QString& suggested)>;
    void setSavePathPrompt(SavePathPrompt prompt) { savePathPrompt_ = std::move(prompt); }
    // Save, when the file changed on disk since this window read or wrote it: given the question, the
    // choice (nobody to ask: Cancel, nothing written).
    using DiskConflictPrompt = std::function<DiskConflictChoice(const QString& question)>;
    void setDiskConflictPrompt(DiskConflictPrompt prompt) { diskConflictPrompt_ = std::move(prompt); }
    using RecoveryPrompt = std::function<bool(const QString& question)>;
    void setRecoveryPrompt(RecoveryPrompt prompt) { recoveryPrompt_ = std::move(prompt); }
    RecoveryStore* recovery() const { return recovery_.get(); }

protected:
    void changeEvent(QEvent* e) override;
    void closeEvent(QCloseEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;

private:
    void createDocks();
    void createMenus();
    void rebuildRecentMenu();
    void rebuildBookmarksMenu();
    void addRecent(const QString& path);
    void restoreSettings();
    void saveSettings() const;
    // Unsaved changes: save, discard or cancel; true when it is fine to go on.
    bool maybeSave();
    // The project's file as this window read or wrote it; `since` finishes "changed on disk ... since you".
    void trackFile(FileOnDisk file, const QString& since);
    // Saving over `path`, which another program changed: asks. nullopt: write it (Overwrite); otherwise
    // what the save returns (saved elsewhere, reloaded, cancelled).
    std::optional<bool> resolveChangeOnDisk(const QString& path);
    // The project's file as it is on disk now, our changes discarded; false when it does not open.
    bool reloadFromDisk(const QString& note);
    // Focused editors commit what is typed in them (before a save, a close, an open).
    void commitTyping();
    void onProjectChanged(const Project& before, const Project& after);
    void refreshDocks(const Project& before, const Project& after, bool all);
    void reloadProjectImages();
    void updateTitle();
    void setViewMode(ViewMode mode);
    void applyMaterialPreset(const QString& name);
    void onMeshBuilt(std::shared_ptr<const Mesh> mesh, const TerrainBuildStats& stats);
    QString statistics(const Mesh& mesh, const TerrainBuildStats& stats) const;
    void showGlFailure(const QString& message);
    void notify(const QString& message);
    void updateOverlay();
    static QString presetTitle(const QString& presetName);
    QString lastDirectory() const;
    // The Save As dialog (or the test's prompt): a path with the project suffix, or "" when cancelled.
    // `suffix` is added to the proposed name (" (mine)" beside a file another program changed).
    QString askSavePath(const QString& suffix = {});
    // The project's file name, or what an unsaved one is called ("Untitled", the image it came from).
    QString documentName() const;

    ProjectDocument* doc_ = nullptr;
    std::shared_ptr<RecoveryStore> recovery_;
    bool recoveryLocked_ = false;
    bool closeAccepted_ = false;
    QTimer* autosave_ = nullptr;
    TerrainViewport* viewport_ = nullptr;
    TerrainRebuilder* rebuilder_ = nullptr;
    std::shared_ptr<const render::ColourConfig> colourConfig_;
    std::shared_ptr<strata::render::TextureCache> textureCache_;
    TextureLoader* textures_ = nullptr;
    ScreenshotExport* exporter_ = nullptr;
    std::shared_ptr<const Mesh> lastMesh_;    // the CPU mesh shown, for exports
    std::optional<Project> meshRequestedFor_; // the project the last terrain request was for
    DensityDock* density_ = nullptr;
    PillarsDock* pillars_ = nullptr;
    OctavesDock* octaves_ = nullptr;
    MaterialDock* material_ = nullptr;
    TexturesDock* texturesDock_ = nullptr;
    LightingDock* lighting_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* bookmarksMenu_ = nullptr;
    QMenu* docksMenu_ = nullptr;
    QAction* wipeAction_ = nullptr;
    QLabel* meshLabel_ = nullptr;
    QLabel* noticeLabel_ = nullptr;
    QLabel* mesherLabel_ = nullptr;
    QLabel* overlay_ = nullptr;
    bool coarseOnlyRequested_ = false; // a drag's rebuilds stop at the coarse stage until it ends
    QProgressBar* busy_ = nullptr;
    RebuildIndicator* rebuilding_ = nullptr;
    QString glFailure_;
    QString textureStatus_;
    QString configNotice_; // a problem with the colour config, reported for as long as the window lives
    QString mesherName_;
    QString lastRebuild_;
    size_t triangles_ = 0;
    int meshesShown_ = 0;
    bool meshOfThisDocument_ = false; // a mesh of the open project was drawn (a refusal keeps it)
    CameraSettings savedCamera_; // as the project file has them
    CameraSettings savedMaterialCamera_;
    QString untitledName_;      // an unsaved project opened from an image: the image's file name
    FileOnDisk onDisk_;         // the project's file as this window last read or wrote it
    QString onDiskSince_;       // "opened it", "last saved it": when that was
    FileOnDisk reportedChange_; // the version of the file a focus note already told about
    SavePrompt savePrompt_;
    SavePathPrompt savePathPrompt_;
    RecoveryPrompt recoveryPrompt_;
    DiskConflictPrompt diskConflictPrompt_;
};

} // namespace strata::ui
