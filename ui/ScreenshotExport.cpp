#include "ScreenshotExport.h"

#include "HeadlessGlContext.h"
#include "ImageFile.h"
#include "OffscreenRender.h"
#include "ProjectFile.h"
#include "TerrainBuilder.h"
#include "TriplanarImages.h"

#include <QFileInfo>
#include <QMetaObject>

namespace strata::ui {

ScreenshotExport::ScreenshotExport(std::shared_ptr<render::TextureCache> textures,
                                   std::shared_ptr<const render::ColourConfig> colour, QObject* parent)
    : QObject(parent)
    , textures_(std::move(textures))
    , colour_(std::move(colour))
{
}

ScreenshotExport::~ScreenshotExport()
{
    cancel_ = true;
    if (worker_.joinable()) worker_.join();
}

bool ScreenshotExport::start(ScreenshotRequest request)
{
    if (running_) return false;
    if (worker_.joinable()) worker_.join();
    cancel_ = false;
    running_ = true;
    worker_ = std::thread([this, r = std::move(request)]() mutable { run(std::move(r)); });
    return true;
}

void ScreenshotExport::cancel()
{
    cancel_ = true;
}

void ScreenshotExport::run(ScreenshotRequest r)
{
    auto report = [this](double fraction, const QString& stage) {
        QMetaObject::invokeMethod(
            this, [this, fraction, stage] { Q_EMIT progress(fraction, stage); }, Qt::QueuedConnection);
    };
    auto done = [this](const QString& error, const QString& path) {
        QMetaObject::invokeMethod(
            this,
            [this, error, path] {
                running_ = false;
                Q_EMIT finished(error, path);
            },
            Qt::QueuedConnection);
    };
    render::HeadlessGlContext gl;
    if (!gl.create()) return done(QString::fromStdString(gl.error()), r.path);
    render::RenderedImage image;
    std::string error, warning;
    QStringList textureWarnings;
    const bool terrain = r.view == ViewMode::Terrain;
    // Meshing is the first half of a terrain export (unless the mesh came with the request).
    const double renderStart = terrain && !r.mesh ? 0.5 : 0.0;
    auto renderProgress = [&](double f) {
        report(renderStart + (1.0 - renderStart) * f, tr("Rendering"));
        return !cancel_.load();
    };
    if (terrain) {
        std::shared_ptr<const Mesh> mesh = r.mesh;
        if (!mesh) {
            report(0.0, tr("Meshing"));
            auto built = std::make_shared<Mesh>();
            TerrainBuilder builder;
            TerrainBuildStats stats;
            if (!builder.buildMesh(r.project, *built, stats, 0, &cancel_)) {
                return done(QString::fromLatin1(render::kRenderCancelled), r.path);
            }
            report(0.3, tr("Ambient occlusion"));
            if (!builder.buildOcclusion(r.project, *built, stats, 0, &cancel_))
                return done(QString::fromLatin1(render::kRenderCancelled), r.path);
            mesh = std::move(built);
        }
        render::TerrainSource source;
        source.mesh = mesh.get();
        source.textures = render::loadTriplanarImages(r.project, *textures_, textureWarnings);
        error = render::renderImage(r.project, source, r.width, r.height, image, 1024, colour_, &warning,
                                    renderProgress);
    } else {
        const auto images = render::loadMaterialImages(r.project, *textures_, textureWarnings);
        error = render::renderMaterialImage(r.project, images, r.width, r.height, image, 1024, colour_,
                                            &warning, renderProgress);
    }
    if (!error.empty()) return done(QString::fromStdString(error), r.path);
    if (cancel_) return done(QString::fromLatin1(render::kRenderCancelled), r.path);
    report(1.0, tr("Writing"));
    Project stored = r.project;
    stored.view.mode = r.view;
    if (auto e = render::writeImage(r.path, image, {r.bitDepth},
                                    projectToBytes(stored, QFileInfo(r.path).absolutePath())))
        return done(*e, r.path);
    done(QString(), r.path);
}

} // namespace strata::ui
