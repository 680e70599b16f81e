#include "MainWindow.h"

#include "TerrainRebuilder.h"
#include "TerrainViewport.h"
#include "TextureLoader.h"
#include "TriplanarImages.h"

#include "ImageFile.h"
#include "MaterialPresets.h"
#include "ProjectFile.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QStatusBar>

namespace strata::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
{
    setObjectName(QStringLiteral("StrataMainWindow"));
    viewport_ = new TerrainViewport(this);
    setCentralWidget(viewport_);
    rebuilder_ = new TerrainRebuilder(this);
    // One colour config for the viewport's final pass and the textures' conversion.
    std::string colourWarning;
    const auto colour = render::ColourConfig::load(colourWarning);
    viewport_->setColourConfig(colour);
    textureCache_ = std::make_shared<render::TextureCache>(colour);
    textures_ = new TextureLoader(textureCache_, this);
    connect(textures_, &TextureLoader::finished, this, [this](int loaded, const QStringList& warnings) {
        // The loader filled the cache and reported its files: picking the projections' images from it
        // reads no file and has nothing new to say.
        QStringList reported;
        viewport_->setTextures(render::loadTriplanarImages(project_, *textureCache_, reported));
        viewport_->setMaterialImages(render::loadMaterialImages(project_, *textureCache_, reported));
        textureStatus_ = warnings.isEmpty()
                             ? tr("%n texture image(s) loaded", nullptr, loaded)
                             : tr("%n texture image(s) loaded; shown as a checker: %1", nullptr, loaded)
                                   .arg(warnings.join(QStringLiteral("; ")));
        if (!warnings.isEmpty()) notify(textureStatus_);
    });

    meshLabel_ = new QLabel(tr("No project"), this);
    mesherLabel_ = new QLabel(this);
    mesherLabel_->setObjectName(QStringLiteral("mesher"));
    busy_ = new QProgressBar(this);
    busy_->setRange(0, 0); // indeterminate: a build has no meaningful percentage
    busy_->setMaximumWidth(120);
    busy_->setFormat(tr("Meshing"));
    busy_->setVisible(false);
    noticeLabel_ = new QLabel(this);
    noticeLabel_->setObjectName(QStringLiteral("notice"));
    noticeLabel_->setStyleSheet(QStringLiteral("color: #b35c00"));
    statusBar()->addWidget(meshLabel_, 1);
    statusBar()->addWidget(noticeLabel_, 1);
    statusBar()->addPermanentWidget(busy_);
    statusBar()->addPermanentWidget(mesherLabel_);

    connect(rebuilder_, &TerrainRebuilder::started, this, [this] { busy_->setVisible(true); });
    connect(rebuilder_, &TerrainRebuilder::meshReady, this,
            [this](std::shared_ptr<const Mesh> mesh, const TerrainBuildStats& stats) {
                if (glFailure_.isEmpty())
                    meshLabel_->setText(
                        tr("%1  |  computing ambient occlusion...").arg(statistics(*mesh, stats)));
                viewport_->setMesh(std::move(mesh));
            });
    connect(rebuilder_, &TerrainRebuilder::finished, this, &MainWindow::onMeshBuilt);
    connect(viewport_, &TerrainViewport::cpuMeshNeeded, rebuilder_, &TerrainRebuilder::request);
    connect(viewport_, &TerrainViewport::mesherChosen, this, [this](bool gpu, const QString& reason) {
        mesherLabel_->setText(gpu ? tr("GPU mesher") : tr("CPU mesher"));
        mesherLabel_->setToolTip(reason);
    });
    connect(viewport_, &TerrainViewport::gpuMeshStarted, this, [this] { busy_->setVisible(true); });
    connect(viewport_, &TerrainViewport::gpuMeshReady, this, [this](const render::GpuMeshStats& s) {
        busy_->setVisible(false);
        if (!glFailure_.isEmpty()) return;
        const QLocale locale;
        meshLabel_->setText(
            tr("%1 triangles  |  %2 vertices  |  %3 of %4 blocks rebuilt on the GPU in %5 ms")
                .arg(locale.toString(qulonglong(s.triangles)), locale.toString(qulonglong(s.vertices)))
                .arg(s.blocksRebuilt)
                .arg(s.blocks)
                .arg(s.lastRebuildMs, 0, 'f', 0));
    });
    connect(viewport_, &TerrainViewport::glFailed, this, &MainWindow::showGlFailure);
    connect(viewport_, &TerrainViewport::colourProblem, this, [this](const QString& message) {
        // An empty message: the problem went away (the project's display/view works now).
        if (message.isEmpty()) {
            if (notice().startsWith(tr("Colour:"))) notify(QString());
        } else {
            notify(tr("Colour: %1").arg(message));
        }
    });
    connect(viewport_, &TerrainViewport::cameraChanged, this,
            [this](const CameraSettings& c) { project_.camera = c; });
    connect(viewport_, &TerrainViewport::materialCameraChanged, this,
            [this](const CameraSettings& c) { project_.materials.camera = c; });
    connect(viewport_, &TerrainViewport::lightChanged, this,
            [this](const LightSettings& l) { project_.light = l; });
    connect(viewport_, &TerrainViewport::wipeMoved, this,
            [this](float x) { project_.materials.wipePosition = x; });
    createMenus();
    setWindowTitle(tr("Strata"));
    if (!colourWarning.empty()) configNotice_ = tr("Colour: %1").arg(QString::fromStdString(colourWarning));
    notify(configNotice_);
}

MainWindow::~MainWindow() = default;

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open..."), this, [this] {
        const QString dir = path_.startsWith(QLatin1Char(':')) ? QString() : QFileInfo(path_).absolutePath();
        const QString p = QFileDialog::getOpenFileName(
            this, tr("Open Project"), dir,
            tr("Strata projects (*.json);;Images exported by Strata (*.png *.exr);;All files (*)"));
        if (!p.isEmpty()) openProject(p);
    });
    open->setShortcut(QKeySequence::Open);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* frame = view->addAction(tr("&Frame All"), viewport_, &TerrainViewport::frameAll);
    frame->setObjectName(QStringLiteral("actionFrameAll"));
    frame->setShortcut(Qt::Key_F);
    // Back to the camera the project file holds.
    view->addAction(tr("&Reset Camera"), this, [this] {
        if (project_.view.mode == ViewMode::Materials) {
            project_.materials.camera = savedMaterialCamera_;
            viewport_->setMaterials(project_.materials);
            return;
        }
        project_.camera = savedCamera_;
        viewport_->setCamera(savedCamera_);
    });
    view->addSeparator();
    auto* views = new QActionGroup(this);
    const std::tuple<QString, ViewMode, const char*, Qt::Key> viewModes[] = {
        {tr("&Terrain"), ViewMode::Terrain, "actionTerrainView", Qt::Key_1},
        {tr("&Materials Side by Side"), ViewMode::Materials, "actionMaterialView", Qt::Key_2}};
    for (const auto& [label, mode, name, key] : viewModes) {
        QAction* a = view->addAction(label);
        a->setObjectName(QLatin1String(name));
        a->setCheckable(true);
        a->setShortcut(QKeySequence(Qt::CTRL | key));
        views->addAction(a);
        connect(a, &QAction::triggered, this, [this, m = mode] { setViewMode(m); });
    }
    QMenu* layouts = view->addMenu(tr("Material &Layout"));
    layouts->setObjectName(QStringLiteral("menuMaterialLayout"));
    for (const MaterialPreset& preset : materialPresets()) {
        const QString name = QString::fromLatin1(preset.name);
        QAction* a = layouts->addAction(presetTitle(name));
        a->setObjectName(QStringLiteral("actionMaterialPreset_") + name);
        a->setToolTip(QString::fromLatin1(preset.description));
        a->setStatusTip(a->toolTip());
        connect(a, &QAction::triggered, this, [this, name] {
            project_.materials = *applyMaterialPreset(name, project_.materials);
            viewport_->setMaterials(project_.materials);
            reloadMaterialImages();
            setViewMode(ViewMode::Materials);
        });
    }
    wipeAction_ = view->addAction(tr("A/B &Wipe"));
    wipeAction_->setObjectName(QStringLiteral("actionWipe"));
    wipeAction_->setCheckable(true);
    wipeAction_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_W)); // Ctrl+W is Close
    wipeAction_->setToolTip(tr("Panes 1 and 2 over the whole view, split by a line you drag"));
    connect(wipeAction_, &QAction::toggled, this, [this](bool on) {
        if (on == project_.materials.wipe) return;
        project_.materials.wipe = on && project_.materials.panes.size() >= 2;
        viewport_->setMaterials(project_.materials);
        if (on) setViewMode(ViewMode::Materials);
    });
    view->addSeparator();
    auto* group = new QActionGroup(this);
    const std::pair<QString, DebugView> modes[] = {
        {tr("&Shaded"), DebugView::Shaded},
        {tr("&Normals as Colour"), DebugView::Normals},
        {tr("&Ambient Occlusion Only"), DebugView::AmbientOcclusion}};
    int key = Qt::Key_1;
    for (const auto& [label, mode] : modes) {
        QAction* a = view->addAction(label);
        a->setCheckable(true);
        a->setChecked(mode == DebugView::Shaded);
        a->setShortcut(QKeySequence(Qt::ALT | Qt::Key(key++)));
        group->addAction(a);
        const DebugView m = mode;
        connect(a, &QAction::triggered, this, [this, m] {
            project_.view.debug = m;
            viewport_->setDebugView(m);
        });
    }
}

bool MainWindow::openProject(const QString& path)
{
    // An image Strata exported carries its project: open that (a note says where it came from).
    const bool fromImage = render::imageFormatForPath(path).has_value();
    ProjectLoad r;
    if (fromImage) {
        QString error;
        if (const auto json = render::readProjectFromImage(path, error))
            r = parseProject(*json, QFileInfo(path).absolutePath());
        else
            r.errors.push_back({QString(), error});
    } else {
        r = loadProject(path);
    }
    if (!r.ok()) {
        QStringList lines;
        for (const Diagnostic& e : r.errors) lines << e.toString();
        QMessageBox box(QMessageBox::Warning, tr("Cannot open project"),
                        tr("%1 could not be opened:").arg(QFileInfo(path).fileName()), QMessageBox::Ok, this);
        box.setDetailedText(lines.join(QLatin1Char('\n')));
        box.setInformativeText(lines.mid(0, 5).join(QLatin1Char('\n')));
        box.setObjectName(QStringLiteral("openErrorBox"));
        if (qEnvironmentVariableIsSet("STRATA_NO_DIALOGS"))
            notify(lines.join(QStringLiteral("; ")));
        else
            box.exec();
        return false;
    }
    notify(configNotice_); // a broken $OCIO stays reported; the last project's notes go
    project_ = *r.project;
    savedCamera_ = project_.camera;
    savedMaterialCamera_ = project_.materials.camera;
    path_ = path;
    setWindowTitle(tr("%1 - Strata").arg(QFileInfo(path).fileName()));
    viewport_->setCamera(project_.camera);
    viewport_->setLight(project_.light);
    viewport_->setShading(project_);
    viewport_->setColour(project_.colour);
    viewport_->setDebugView(project_.view.debug);
    viewport_->setMaterials(project_.materials);
    setViewMode(project_.view.mode);
    viewport_->setFallbackBounds(project_.grid.boundsMin, project_.grid.boundsMax);
    if (glFailure_.isEmpty()) meshLabel_->setText(tr("%1: meshing...").arg(QFileInfo(path).fileName()));
    for (const Diagnostic& w : r.warnings) notify(tr("Warning: %1").arg(w.toString()));
    if (fromImage) notify(tr("Opened the project stored in the image %1").arg(QFileInfo(path).fileName()));
    viewport_->requestTerrain(project_);
    textureStatus_.clear();
    textures_->request(project_.textureSets);
    return true;
}

void MainWindow::setViewMode(ViewMode mode)
{
    project_.view.mode = mode;
    viewport_->setViewMode(mode);
    const char* name = mode == ViewMode::Materials ? "actionMaterialView" : "actionTerrainView";
    if (auto* a = findChild<QAction*>(QLatin1String(name))) a->setChecked(true);
    wipeAction_->setEnabled(project_.materials.panes.size() >= 2);
    wipeAction_->setChecked(project_.materials.wipe);
}

void MainWindow::reloadMaterialImages()
{
    // The sets are the project's, loaded with it; only the panes' choice of set changed.
    QStringList warnings;
    viewport_->setMaterialImages(render::loadMaterialImages(project_, *textureCache_, warnings));
}

QString MainWindow::presetTitle(const QString& name)
{
    if (name == QLatin1String("techniques")) return tr("Four &Techniques");
    if (name == QLatin1String("figure7")) return tr("Normal vs Parallax (seed figure &7)");
    if (name == QLatin1String("figure8")) return tr("Height Factor Too Low vs Too High (seed figure &8)");
    if (name == QLatin1String("shapes")) return tr("&Shapes");
    if (name == QLatin1String("wipe")) return tr("Normal vs Occlusion, A/B &Wipe");
    return name;
}

QString MainWindow::statistics(const Mesh& mesh, const TerrainBuildStats& stats) const
{
    const QLocale locale;
    QString text = tr("%1 triangles  |  %2 vertices  |  %3 voxels in %4 blocks  |  density %5 ms, mesh %6 ms")
                       .arg(locale.toString(qulonglong(mesh.triangleCount())),
                            locale.toString(qulonglong(mesh.vertexCount())),
                            locale.toString(qulonglong(stats.voxels)), QString::number(stats.blocks))
                       .arg(stats.densityMs, 0, 'f', 0)
                       .arg(stats.meshMs, 0, 'f', 0);
    if (!mesh.ao.empty()) text += tr(", AO %1 ms").arg(stats.aoMs, 0, 'f', 0);
    return text;
}

void MainWindow::onMeshBuilt(std::shared_ptr<const Mesh> mesh, const TerrainBuildStats& stats)
{
    busy_->setVisible(rebuilder_->busy());
    if (glFailure_.isEmpty()) meshLabel_->setText(statistics(*mesh, stats));
    viewport_->setMesh(std::move(mesh));
}

QString MainWindow::meshStatus() const
{
    return meshLabel_->text();
}

QString MainWindow::notice() const
{
    return noticeLabel_->toolTip();
}

void MainWindow::notify(const QString& message)
{
    // Warnings stay until replaced: a label of their own, elided, whole in the tooltip.
    noticeLabel_->setToolTip(message);
    noticeLabel_->setText(noticeLabel_->fontMetrics().elidedText(message, Qt::ElideRight, 600));
}

void MainWindow::showGlFailure(const QString& message)
{
    // The reason replaces the mesh statistics for good: there is nothing to draw them for.
    glFailure_ = message;
    mesherLabel_->setText(tr("OpenGL unavailable"));
    meshLabel_->setText(message);
    if (!qEnvironmentVariableIsSet("STRATA_NO_DIALOGS")) QMessageBox::critical(this, tr("OpenGL"), message);
}

} // namespace strata::ui
