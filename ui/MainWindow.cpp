// The studio's main window, the composition of its parts: MainWindow.h.

#include "MainWindow.h"

#include "DensityDock.h"
#include "LightingDock.h"
#include "ExportDialog.h"
#include "MaterialDock.h"
#include "MeshExportDialog.h"
#include "MeshExportNames.h"
#include "ProjectChange.h"
#include "ProjectFileNames.h"
#include "RecentProjects.h"
#include "ScreenshotExport.h"
#include "SculptDock.h"
#include "SculptMenu.h"
#include "SculptMode.h"
#include "SculptSession.h"
#include "StudioMenus.h"
#include "StudioStatus.h"
#include "TerrainPipeline.h"
#include "TerrainViewport.h"
#include "TextureLoader.h"
#include "TexturesDock.h"
#include "TriplanarImages.h"
#include "WheelGuard.h"

#include <QApplication>
#include <QMessageBox>
#include <QCloseEvent>
#include <QFileInfo>
#include <QMimeData>
#include <QTimer>

namespace strata::ui {
namespace {

bool isOpenableFile(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("json") || suffix == QLatin1String("png") ||
           suffix == QLatin1String("exr");
}

} // namespace

MainWindow::MainWindow(QWidget* parent, std::shared_ptr<RecoveryStore> recovery)
    : QMainWindow(parent)
    , doc_(new ProjectDocument(this))
{
    setObjectName(QStringLiteral("StrataMainWindow"));
    setAcceptDrops(true);
    setDockNestingEnabled(true);
    qApp->installEventFilter(new WheelGuard(this));
    viewport_ = new TerrainViewport(this);
    setCentralWidget(viewport_);
    // After the viewport: children go in the order they came, so the viewport's context, going first,
    // still finds the pipeline there to free the GPU meshes in it.
    pipeline_ = new TerrainPipeline(viewport_, this);
    pipeline_->setDocument(doc_);
    // One colour config for the viewport's final pass, the textures' conversion and exports.
    std::string colourWarning;
    colourConfig_ = render::ColourConfig::load(colourWarning);
    viewport_->setColourConfig(colourConfig_);
    textureCache_ = std::make_shared<render::TextureCache>(colourConfig_);
    textures_ = new TextureLoader(textureCache_, this);
    exporter_ = new ScreenshotExport(textureCache_, colourConfig_, this);
    status_ = new StudioStatus(this, viewport_, pipeline_, [this] { return files_->documentName(); });
    files_ = new ProjectFiles(doc_, this, status_, std::move(recovery));
    connect(textures_, &TextureLoader::finished, this, [this](int loaded, const QStringList& warnings) {
        reloadProjectImages();
        status_->texturesLoaded(loaded, warnings);
        docks_.textures->texturesLoaded();
    });
    connectViewport();

    // Each part follows the document for what it shows (core/ProjectChange.h); the window routes what is
    // left: the texture images, the panels (until they subscribe themselves), the menus' checks, the title.
    viewport_->followDocument(doc_);
    connect(doc_, &ProjectDocument::projectChanged, this, &MainWindow::onProjectChanged);
    connect(doc_, &ProjectDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(doc_, &ProjectDocument::pathChanged, this, &MainWindow::updateTitle);
    connect(doc_, &ProjectDocument::editRefused, this,
            [this](const QString& why) { status_->notify(tr("Not changed: %1").arg(why)); });

    docks_ = addStudioDocks(this, doc_, textureCache_, colourConfig_);
    // Sculpting: the session, the viewport's sculpt mode, its menu and dock (before the menus, so that
    // View > Panels lists the dock).
    sculpt_ = new SculptSession(doc_, this);
    // Opened, not exec()'d: the question comes from a mouse press in the viewport, which must return.
    sculpt_->setReplaceDamagedPrompt([this](const QString& question, SculptSession::ReplaceDamagedAnswer answered) {
        auto* box = new QMessageBox(QMessageBox::Question, tr("Sculpted edits damaged"), question,
                                    QMessageBox::Yes | QMessageBox::No, this);
        box->setObjectName(QStringLiteral("replaceDamagedLayerQuestion"));
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->setWindowModality(Qt::WindowModal);
        connect(box, &QMessageBox::finished, this, [this, box, answered = std::move(answered)](int) {
            const bool yes = box->clickedButton() == box->button(QMessageBox::Yes);
            answered(yes);
            // The load's warning said the damaged layer is kept: no longer what a save will do.
            const QString notice = status_->notice();
            if (yes && notice.contains(QLatin1String("sculpt")) && notice.contains(QLatin1String("damaged")))
                status_->notify(tr("Sculpting starts a new layer: it replaces the damaged one when the project "
                                   "is saved"));
        });
        box->open();
    });
    sculptMode_ = new SculptMode(sculpt_, doc_, viewport_, this);
    auto* sculptMenu = new SculptMenu(this, sculpt_);
    sculptDock_ = new SculptDock(doc_, sculpt_, sculptMenu->modeAction(), this);
    addDockWidget(Qt::RightDockWidgetArea, sculptDock_);
    tabifyDockWidget(docks_.lighting, sculptDock_);
    menus_ = new StudioMenus(this, doc_, viewport_, files_, status_);
    menus_->create();
    sculptMenu->install();
    connect(docks_.material, &MaterialDock::presetChosen, menus_, &StudioMenus::applyMaterialPreset);
    connect(menus_, &StudioMenus::exportRequested, this, [this] { openExportDialog(); });
    connect(menus_, &StudioMenus::meshExportRequested, this, [this] {
        // The project and the viewport's mesh as they are when Export is pressed.
        auto source = [this] {
            const std::shared_ptr<const Mesh> mesh = pipeline_->cpuMeshOf(project());
            const QString name = doc_->path().isEmpty() ? QString() : QFileInfo(doc_->path()).fileName();
            return MeshExportSource{project(), mesh, name, mesh ? mesh->triangleCount() : 0};
        };
        const QString folder = isWritablePath(doc_->path()) ? QFileInfo(doc_->path()).absolutePath() : lastProjectDirectory();
        openMeshExportDialog(this, source, suggestedMeshPath(folder, files_->documentName(), MeshExportFormat::Glb), status_);
    });
    connect(menus_, &StudioMenus::memoryBudgetChanged, this, [this] {
        docks_.density->refresh(project());
        pipeline_->request(project()); // a build the old budget refused is tried again
    });
    restoreWindowLayout(this);
    menus_->restoreNavigation();

    updateTitle();
    if (!colourWarning.empty())
        status_->setLastingNotice(tr("Colour: %1").arg(QString::fromStdString(colourWarning)));
    if (!files_->autosaves()) status_->setLastingNotice(tr("Another Strata is running: this window does not autosave."));
    status_->clearNotice();
}

MainWindow::~MainWindow()
{
    // The children outlive this body: what they signal while QWidget tears them down (the undo stack's
    // clean state, a last frame) must not reach a half-destroyed MainWindow (UBSan caught it).
    for (QObject* sender : std::initializer_list<QObject*>{doc_, doc_->undoStack(), viewport_, textures_, exporter_})
        disconnect(sender, nullptr, this, nullptr);
    files_->windowClosing(closeAccepted_);
}

void MainWindow::connectViewport()
{
    // The viewport's interactions: the cameras are the view (no undo), the sun and the wipe are edits. The
    // viewport already shows the camera it sends (TerrainViewport::setCamera ignores it coming back).
    connect(viewport_, &TerrainViewport::cameraChanged, doc_, &ProjectDocument::setCamera);
    connect(viewport_, &TerrainViewport::materialCameraChanged, doc_, &ProjectDocument::setMaterialCamera);
    connect(viewport_, &TerrainViewport::dragStarted, doc_, &ProjectDocument::beginGesture);
    connect(viewport_, &TerrainViewport::dragFinished, doc_, &ProjectDocument::endGesture);
    connect(viewport_, &TerrainViewport::lightChanged, this, [this](const LightSettings& l) {
        doc_->edit(
            tr("Move the sun"), [&](Project& p) { p.light = l; }, QStringLiteral("light.direction"));
    });
    connect(viewport_, &TerrainViewport::wipeMoved, this, [this](float x) {
        doc_->edit(
            tr("Move the wipe line"), [&](Project& p) { p.materials.wipePosition = x; },
            QStringLiteral("materials.wipePosition"));
    });
}

RebuildIndicator* MainWindow::rebuildIndicator() const
{
    return status_->rebuildIndicator();
}

QString MainWindow::meshStatus() const
{
    return status_->meshStatus();
}

QString MainWindow::notice() const
{
    return status_->notice();
}

const QString& MainWindow::textureStatus() const
{
    return status_->textureStatus();
}

int MainWindow::meshesShown() const
{
    return pipeline_->wholeMeshes();
}

QStringList MainWindow::recentFiles() const
{
    return recentProjects();
}

void MainWindow::changeEvent(QEvent* e)
{
    QMainWindow::changeEvent(e);
    // As editors do, coming back to the window: a stat, and a read only when the stat moved.
    if (e->type() == QEvent::ActivationChange && isActiveWindow()) files_->noticeChangeOnDisk();
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (!files_->maybeSave()) {
        e->ignore();
        return;
    }
    saveWindowLayout(this);
    closeAccepted_ = true; // saved, or discarded on purpose: nothing to recover
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
    const auto urls = e->mimeData()->urls();
    if (urls.size() == 1 && urls.first().isLocalFile() && isOpenableFile(urls.first().toLocalFile()))
        e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e)
{
    const auto urls = e->mimeData()->urls();
    if (urls.size() != 1 || !urls.first().isLocalFile()) return;
    e->acceptProposedAction();
    const QString path = urls.first().toLocalFile();
    // After the drop returns: a prompt inside a drop handler would block the drag source.
    QTimer::singleShot(0, this, [this, path] { openWithPrompt(path); });
}

void MainWindow::onProjectChanged(const ProjectChange& change)
{
    if (change.onlyAffects(kCameraAspects)) return; // an orbit: the viewport follows it alone
    const Project& p = project();
    if (change.affects(ChangeAspect::TextureSets)) {
        status_->clearTextureStatus();
        textures_->request(p.textureSets); // its images when loaded (reloadProjectImages)
    } else if (change.affects(ChangeAspect::TextureChoice)) {
        reloadProjectImages();
    }
    if (change.redisplays(ChangeAspect::View | ChangeAspect::MaterialView | ChangeAspect::Bookmarks))
        menus_->showProject(p, change.affects(ChangeAspect::Bookmarks));
    docks_.refresh(p, change);
    updateTitle();
}

void MainWindow::reloadProjectImages()
{
    // The loader filled the cache and reported its files: picking the images from it reads no file and has
    // nothing new to say.
    QStringList reported;
    viewport_->setTextures(render::loadTriplanarImages(project(), *textureCache_, reported));
    viewport_->setMaterialImages(render::loadMaterialImages(project(), *textureCache_, reported));
}

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] - Strata").arg(files_->documentName()));
    setWindowModified(doc_->isModified());
}

ExportDialog* MainWindow::openExportDialog()
{
    const QString base = doc_->path().isEmpty() ? tr("untitled") : QFileInfo(doc_->path()).completeBaseName();
    const QString suggested = lastProjectDirectory() + QLatin1Char('/') +
                              QString(base).remove(QStringLiteral(".strata")) + QStringLiteral(".png");
    const qreal dpr = viewport_->devicePixelRatioF();
    // The viewport's CPU mesh saves the export a rebuild, but only when it is this project's terrain.
    auto* dialog = new ExportDialog(exporter_, colourConfig_, project(),
                                    QSize(int(viewport_->width() * dpr), int(viewport_->height() * dpr)),
                                    pipeline_->cpuMeshOf(project()), suggested, this);
    dialog->setViewportMesher(pipeline_->mesher());
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &ExportDialog::exported, this,
            [this](const QString& path) { status_->notify(tr("Exported %1").arg(path)); });
    dialog->show();
    return dialog;
}

} // namespace strata::ui
