#include "CommandLine.h"

#include "BuildBudget.h"
#include "ColourConfig.h"
#include "GlDriver.h"
#include "GpuTerrainMesher.h"
#include "HeadlessGlContext.h"
#include "ImageFile.h"
#include "MaterialPresets.h"
#include "MeshInBackground.h"
#include "MeshExport.h"
#include "MesherChoice.h"
#include "RegularFile.h"
#include "OffscreenRender.h"
#include "ParamReference.h"
#include "PhaseTimer.h"
#include "ProjectFile.h"
#include "TerrainBuilder.h"
#include "TextureCache.h"
#include "TriplanarImages.h"
#include "RenderedImage.h"

#include <QFileInfo>
#include <QTextStream>

#include <cstdio>
#include <future>
#include <memory>

namespace strata::app {
namespace {

// Exit codes: 0 success, 1 the input was refused (invalid project, unwritable output), 2 usage.
constexpr int kExitInvalid = 1;
constexpr int kExitUsage = 2;

QTextStream& err()
{
    static QTextStream s(stderr);
    return s;
}
QTextStream& out()
{
    static QTextStream s(stdout);
    return s;
}

struct Options {
    QString command;
    QString project;
    QString output;
    QStringList overrides;
    int threads = 0;
    bool ambientOcclusion = true;
    QString size = QStringLiteral("1280x720");
    QString view;            // empty: the project's view.mode
    QString materialsPreset; // a one-click material layout applied before rendering
    int bitDepth = 0;
    QString mesher; // empty: $STRATA_MESHER or auto
    bool verbose = false; // render: the time of each phase on stderr
};

int usage(const QString& message)
{
    err() << "strata: " << message << "\nTry 'strata --help'.\n";
    err().flush();
    return kExitUsage;
}

std::optional<Options> parse(const QStringList& args, int& exitCode)
{
    Options o;
    o.command = args.value(0);
    for (qsizetype i = 1; i < args.size(); ++i) {
        const QString& a = args[i];
        auto value = [&](const char* name) -> std::optional<QString> {
            if (i + 1 >= args.size()) {
                exitCode = usage(QStringLiteral("%1 needs a value").arg(QLatin1String(name)));
                return std::nullopt;
            }
            return args[++i];
        };
        if (a == QLatin1String("-o") || a == QLatin1String("--output")) {
            auto v = value("-o");
            if (!v) return std::nullopt;
            o.output = *v;
        } else if (a == QLatin1String("--set")) {
            auto v = value("--set");
            if (!v) return std::nullopt;
            o.overrides << *v;
        } else if (a.startsWith(QLatin1String("--set="))) {
            o.overrides << a.mid(6);
        } else if (a == QLatin1String("--threads")) {
            auto v = value("--threads");
            if (!v) return std::nullopt;
            bool ok = false;
            o.threads = v->toInt(&ok);
            if (!ok || o.threads < 0 || o.threads > 1024) {
                exitCode = usage(
                    QStringLiteral("--threads: expected a whole number from 0 (all cores) to 1024, got '%1'")
                        .arg(*v));
                return std::nullopt;
            }
        } else if (a == QLatin1String("--size")) {
            auto v = value("--size");
            if (!v) return std::nullopt;
            o.size = *v;
        } else if (a == QLatin1String("--view")) {
            auto v = value("--view");
            if (!v) return std::nullopt;
            o.view = *v;
        } else if (a == QLatin1String("--materials-preset")) {
            auto v = value("--materials-preset");
            if (!v) return std::nullopt;
            if (!materialPresetNames().contains(*v)) {
                exitCode = usage(QStringLiteral("--materials-preset: expected one of %1, got '%2'")
                                     .arg(materialPresetNames().join(QStringLiteral(", ")), *v));
                return std::nullopt;
            }
            o.materialsPreset = *v;
        } else if (a == QLatin1String("--depth")) {
            auto v = value("--depth");
            if (!v) return std::nullopt;
            bool ok = false;
            o.bitDepth = v->toInt(&ok);
            if (!ok) {
                exitCode = usage(QStringLiteral("--depth: expected 8, 16 or 32, got '%1'").arg(*v));
                return std::nullopt;
            }
        } else if (a == QLatin1String("--mesher")) {
            auto v = value("--mesher");
            if (!v) return std::nullopt;
            if (!render::isMesherName(v->toStdString())) {
                exitCode = usage(QStringLiteral("--mesher: expected auto, gpu or cpu, got '%1'").arg(*v));
                return std::nullopt;
            }
            o.mesher = *v;
        } else if (a == QLatin1String("--memory-budget")) {
            auto v = value("--memory-budget");
            if (!v) return std::nullopt;
            QString why;
            const auto bytes = parseByteSize(*v, why);
            if (!bytes) {
                exitCode = usage(QStringLiteral("--memory-budget: %1").arg(why));
                return std::nullopt;
            }
            setBuildBudgetBytes(*bytes);
        } else if (a == QLatin1String("--no-ao")) {
            o.ambientOcclusion = false;
        } else if (a == QLatin1String("--verbose") || a == QLatin1String("-v")) {
            o.verbose = true;
        } else if (a.startsWith(QLatin1Char('-')) && a.size() > 1) {
            exitCode = usage(QStringLiteral("%1: unknown option '%2'").arg(o.command, a));
            return std::nullopt;
        } else if (o.project.isEmpty()) {
            o.project = a;
        } else {
            exitCode = usage(QStringLiteral("%1: unexpected argument '%2'").arg(o.command, a));
            return std::nullopt;
        }
    }
    if (o.project.isEmpty()) {
        exitCode = usage(QStringLiteral("%1: which project? (strata %1 PROJECT ...)").arg(o.command));
        return std::nullopt;
    }
    return o;
}

// Loads with overrides and prints every diagnostic as "FILE: path: message".
std::optional<Project> load(const Options& o)
{
    const ProjectLoad r = loadProject(o.project, o.overrides);
    for (const Diagnostic& w : r.warnings) err() << o.project << ": warning: " << w.toString() << "\n";
    for (const Diagnostic& e : r.errors) err() << o.project << ": " << e.toString() << "\n";
    err().flush();
    return r.project;
}

int validate(const Options& o)
{
    const std::optional<Project> p = load(o);
    if (!p) return kExitInvalid;
    // A valid file can still be too big to build on this machine: say so, without failing (the file is
    // fine, and another machine's budget may hold it).
    if (auto refused = checkBuildBudget(*p, DensityKernel(p->density), buildBudgetBytes(), o.threads))
        err() << o.project << ": warning: cannot be built here: " << *refused << "\n";
    err().flush();
    out() << o.project << ": valid\n";
    return 0;
}

// The project with --set and --no-ao applied; nullopt when it is invalid.
std::optional<Project> loadForMeshing(const Options& o)
{
    std::optional<Project> p = load(o);
    if (p && !o.ambientOcclusion) p->ao.strength = 0.0f;
    return p;
}

// The project and its CPU mesh; nullopt when the project is invalid.
std::optional<Project> loadAndMesh(const Options& o, Mesh& mesh, TerrainBuildStats& stats)
{
    std::optional<Project> p = loadForMeshing(o);
    if (!p) return std::nullopt;
    TerrainBuilder builder;
    stats = builder.build(*p, mesh, o.threads);
    if (!stats.error.isEmpty()) {
        err() << o.project << ": " << stats.error << "\n";
        return std::nullopt;
    }
    return p;
}

int mesh(const Options& o)
{
    if (o.output.isEmpty())
        return usage(QStringLiteral("mesh: where to? (strata mesh PROJECT -o FILE.obj|.ply)"));
    if (!meshFormatForPath(o.output))
        return usage(QStringLiteral("mesh: %1: unknown mesh format (use .obj or .ply)").arg(o.output));
    if (!o.mesher.isEmpty() && o.mesher != QLatin1String("cpu"))
        return usage(QStringLiteral("mesh: --mesher %1: mesh export runs on the CPU mesher (only render "
                                    "takes --mesher)")
                         .arg(o.mesher));
    if (auto refused = checkReplaceable(o.output)) { // before the meshing, not after it
        err() << "strata: " << *refused << "\n";
        return kExitInvalid;
    }
    Mesh m;
    TerrainBuildStats s;
    if (!loadAndMesh(o, m, s)) return kExitInvalid;
    if (auto error = writeMesh(m, o.output)) {
        err() << "strata: " << *error << "\n";
        return kExitInvalid;
    }
    out() << QStringLiteral("%1: %2 triangles, %3 vertices from %4 voxels in %5 blocks "
                            "(density %6 ms, mesh %7 ms, ao %8 ms) -> %9\n")
                 .arg(o.project)
                 .arg(m.triangleCount())
                 .arg(m.vertexCount())
                 .arg(s.voxels)
                 .arg(s.blocks)
                 .arg(s.densityMs, 0, 'f', 1)
                 .arg(s.meshMs, 0, 'f', 1)
                 .arg(s.aoMs, 0, 'f', 1)
                 .arg(o.output);
    return 0;
}

// "1920x1080" -> (1920, 1080); nullopt with a message otherwise.
std::optional<std::pair<int, int>> parseSize(const QString& text, QString& error)
{
    const QStringList parts = text.toLower().split(QLatin1Char('x'));
    bool okW = false, okH = false;
    const int w = parts.size() == 2 ? parts[0].toInt(&okW) : 0,
              h = parts.size() == 2 ? parts[1].toInt(&okH) : 0;
    if (!okW || !okH) {
        error = QStringLiteral("--size: expected WIDTHxHEIGHT such as 1920x1080, got '%1'").arg(text);
        return std::nullopt;
    }
    if (w < 1 || h < 1 || w > render::kMaxImageSide || h > render::kMaxImageSide) {
        error = QStringLiteral("--size %1: each side must be from 1 to %2 pixels")
                    .arg(text)
                    .arg(render::kMaxImageSide);
        return std::nullopt;
    }
    return std::pair{w, h};
}

// Writes `image` with the project in its metadata, or says why not; 0 on success.
int writeRendered(const Options& o, const Project& p, const render::RenderedImage& image)
{
    const QString imageDir = QFileInfo(o.output).absolutePath();
    if (auto e = render::writeImage(o.output, image, {o.bitDepth}, projectToBytes(p, imageDir))) {
        err() << "strata: " << *e << "\n";
        return kExitInvalid;
    }
    return 0;
}

// The images a view samples, decoded on a thread of their own while the GL context, the shaders and the
// mesh are made (the cache is thread-safe; each image is decoded once).
struct DecodedImages {
    render::TriplanarImages triplanar;             // the terrain view's projections
    std::vector<render::ProjectionImages> panes;   // the material view's panes
    QStringList warnings;
};
std::future<DecodedImages> decodeInBackground(const Project& p, bool materials,
                                              std::shared_ptr<const render::ColourConfig> colour,
                                              PhaseTimer* phases)
{
    return std::async(std::launch::async, [p, materials, colour, phases] {
        PhaseTimer::Scope decoding(phases, "texture decoding (beside the rest)");
        render::TextureCache cache(colour);
        DecodedImages d;
        if (materials)
            d.panes = render::loadMaterialImages(p, cache, d.warnings);
        else
            d.triplanar = render::loadTriplanarImages(p, cache, d.warnings);
        return d;
    });
}

DecodedImages awaitImages(std::future<DecodedImages>& decoding, PhaseTimer* phases)
{
    PhaseTimer::Scope waiting(phases, "waiting for the textures");
    DecodedImages d = decoding.get();
    for (const QString& w : d.warnings) err() << "strata: warning: " << w << "\n";
    return d;
}

// What both views do after the frame: the errors and warnings, the image written, the phases (--verbose).
int finishRender(const Options& o, const Project& p, const render::RenderedImage& image,
                 const std::string& renderError, const std::string& colourWarning, PhaseTimer& timer)
{
    if (!renderError.empty()) {
        err() << "strata: render: " << QString::fromStdString(renderError) << "\n";
        return kExitInvalid;
    }
    if (!colourWarning.empty()) err() << "strata: warning: " << QString::fromStdString(colourWarning) << "\n";
    PhaseTimer::Scope writing(&timer, "encode and write");
    if (int e = writeRendered(o, p, image)) return e;
    writing.end();
    if (o.verbose) err() << "strata: phases:\n" << QString::fromStdString(timer.report());
    err().flush();
    return 0;
}

int renderMaterials(const Options& o, const Project& p, std::pair<int, int> size,
                    const render::HeadlessGlContext& gl, std::shared_ptr<const render::ColourConfig> colour,
                    std::future<DecodedImages> decoding, PhaseTimer& timer)
{
    const DecodedImages images = awaitImages(decoding, &timer);
    render::RenderedImage image;
    std::string colourWarning;
    const std::string renderError = render::renderMaterialImage(p, images.panes, size.first, size.second, image,
                                                                4096, colour, &colourWarning, {}, &timer);
    if (int e = finishRender(o, p, image, renderError, colourWarning, timer)) return e;
    const QStringList panes = materialPaneLabels(p.materials.panes);
    out() << QStringLiteral("%1: %2x%3, material view%4: %5 (render on %6) -> %7\n")
                 .arg(o.project)
                 .arg(size.first)
                 .arg(size.second)
                 .arg(p.materials.wipe ? QStringLiteral(" (A/B wipe)") : QString())
                 .arg(panes.join(QStringLiteral(" | ")), QString::fromStdString(gl.description()), o.output);
    return 0;
}

// The terrain view, from the mesher the choice names (the GPU's mesh stays on the GPU). `cpuMesh`, when
// given, has been building since before the GL context: it is the mesh unless the GPU mesher is chosen.
int renderTerrain(const Options& o, const Project& p, std::pair<int, int> size,
                  const render::HeadlessGlContext& gl, std::shared_ptr<const render::ColourConfig> colour,
                  std::future<DecodedImages> decoding, std::unique_ptr<MeshInBackground> cpuMesh,
                  PhaseTimer& timer)
{
    render::GpuTerrainMesher gpu;
    render::MesherChoice choice = render::chooseMesher(o.mesher.toStdString(), render::glRendererName(),
                                                       render::MesherAsker::CommandLine);
    if (choice.kind == render::MesherKind::Gpu) {
        cpuMesh.reset(); // cancelled: the GPU makes the mesh
        PhaseTimer::Scope meshing(&timer, "mesh (GPU)");
        if (!gpu.initialize() || gpu.request(p) < 0) choice = render::gpuUnavailable(gpu.error());
        else gpu.finish();
        if (!gpu.refusal().empty()) {
            err() << o.project << ": " << QString::fromStdString(gpu.refusal()) << "\n";
            gpu.release();
            return kExitInvalid;
        }
    }
    if (choice.kind == render::MesherKind::Cpu && !cpuMesh)
        cpuMesh = std::make_unique<MeshInBackground>(p, o.threads, &timer); // the GPU mesher failed
    render::TerrainSource source;
    if (cpuMesh) {
        source.mesh = &cpuMesh->mesh();
        // Waited for only once the textures are uploaded and the shaders built.
        source.awaitMesh = [&] { return cpuMesh->wait().error.toStdString(); };
    } else {
        source.gpu = &gpu;
    }
    source.textures = awaitImages(decoding, &timer).triplanar;
    render::RenderedImage image;
    std::string colourWarning;
    const std::string renderError = render::renderImage(p, source, size.first, size.second, image, 4096, colour,
                                                        &colourWarning, {}, &timer);
    gpu.release();
    if (cpuMesh && !cpuMesh->wait().error.isEmpty()) { // refused by the memory budget: no render
        err() << o.project << ": " << cpuMesh->wait().error << "\n";
        return kExitInvalid;
    }
    if (int e = finishRender(o, p, image, renderError, colourWarning, timer)) return e;
    const double meshMs = cpuMesh ? cpuMesh->wait().totalMs() : gpu.stats().lastRebuildMs;
    const size_t triangles = cpuMesh ? cpuMesh->mesh().triangleCount() : gpu.stats().triangles;
    out() << QStringLiteral("%1: %2x%3, %4 triangles (%5, %6 ms; render on %7) -> %8\n")
                 .arg(o.project)
                 .arg(size.first)
                 .arg(size.second)
                 .arg(triangles)
                 .arg(QString::fromStdString(choice.reason))
                 .arg(meshMs, 0, 'f', 0)
                 .arg(QString::fromStdString(gl.description()), o.output);
    return 0;
}

int renderCommand(const Options& o)
{
    PhaseTimer timer; // from the process's start: the first phase is the loader's and Qt's
    timer.add("start-up (loader, Qt)", 0, timer.nowMs());
    if (o.output.isEmpty())
        return usage(QStringLiteral("render: where to? (strata render PROJECT -o IMAGE.png|.jpg|.tif|.exr)"));
    if (!render::imageFormatForPath(o.output))
        return usage(
            QStringLiteral("render: %1: unknown image format (use .png, .jpg, .tif or .exr)").arg(o.output));
    // Every option before any work: a bit depth the format lacks, or an output that is a device, must not
    // wait for a 4096^2 render to be refused.
    if (auto problem = render::imageWriteProblem(o.output, {o.bitDepth})) {
        err() << "strata: " << *problem << "\n";
        return kExitInvalid;
    }
    QString error;
    const auto size = parseSize(o.size, error);
    if (!size) return usage(error);
    if (!o.view.isEmpty() && o.view != QLatin1String("terrain") && o.view != QLatin1String("materials"))
        return usage(QStringLiteral("--view: expected terrain or materials, got '%1'").arg(o.view));
    PhaseTimer::Scope reading(&timer, "project and OCIO config");
    std::optional<Project> p = loadForMeshing(o);
    if (!p) return kExitInvalid;
    if (!o.materialsPreset.isEmpty()) p->materials = *applyMaterialPreset(o.materialsPreset, p->materials);
    const bool materials = o.view.isEmpty()
                               ? (!o.materialsPreset.isEmpty() || p->view.mode == ViewMode::Materials)
                               : o.view == QLatin1String("materials");
    p->view.mode = materials ? ViewMode::Materials : ViewMode::Terrain; // the image reopens on what it shows
    std::string colourWarning;
    const auto colour = render::ColourConfig::load(colourWarning);
    if (!colourWarning.empty()) err() << "strata: warning: " << QString::fromStdString(colourWarning) << "\n";
    reading.end();

    // The textures and the CPU mesh start before the GL context, which takes its driver's loading time:
    // the mesh when the choice would be the CPU on a software driver, i.e. unless the GPU was asked for
    // (on a hardware driver auto picks the GPU, and this mesh is cancelled once that is known).
    auto decoding = decodeInBackground(*p, materials, colour, &timer);
    std::unique_ptr<MeshInBackground> cpuMesh;
    if (!materials && render::chooseMesher(o.mesher.toStdString(), "llvmpipe").kind == render::MesherKind::Cpu)
        cpuMesh = std::make_unique<MeshInBackground>(*p, o.threads, &timer);
    PhaseTimer::Scope egl(&timer, "EGL context");
    render::HeadlessGlContext gl;
    if (!gl.create()) {
        err() << "strata: render: " << QString::fromStdString(gl.error()) << "\n";
        return kExitInvalid;
    }
    egl.end();
    if (materials) return renderMaterials(o, *p, *size, gl, colour, std::move(decoding), timer);
    return renderTerrain(o, *p, *size, gl, colour, std::move(decoding), std::move(cpuMesh), timer);
}

// The numbers docs/project-format.md's Limits table states, as this build and this machine have them.
QString limitsText()
{
    const render::TextureBudget textures;
    return QStringLiteral(
               "Limits (docs/project-format.md, \"Limits\"):\n"
               "  project file, and the project an image carries   %1 (saving a larger one is refused)\n"
               "  density grid of a project                        %2 of samples\n"
               "  memory budget of a terrain build                 %3 (default: a quarter of the %4 this process may have;\n"
               "                                                   --memory-budget, STRATA_MEMORY_BUDGET or\n"
               "                                                   the studio's Edit > Memory Budget)\n"
               "    counts the samples, the mesher's scratch (%5 per block plus its edge caches), %6 per\n"
               "    vertex and %7 per triangle of the mesh (with its occlusion and one copy for the GPU\n"
               "    or the file being written)\n"
               "  one texture file                                 %8 pixels a side, %9 decoded (refused above)\n"
               "  a texture as kept and drawn                      %11 pixels a side (larger files are reduced)\n"
               "  all textures together                            %12 (in memory and on the GPU; images over it\n"
               "                                                   are reduced, or drawn as a checker, with a warning)\n"
               "  an exported image                                %10 pixels a side\n")
        .arg(formatBytes(double(kMaxProjectFileBytes)), formatBytes(kGridMemoryBudgetBytes),
             formatBytes(buildBudgetBytes()), formatBytes(physicalMemoryBytes()), formatBytes(kBlockBookkeepingBytes),
             formatBytes(kBuildBytesPerVertex), formatBytes(kBuildBytesPerTriangle))
        .arg(textures.file.maxSide)
        .arg(formatBytes(textures.file.maxDecodedBytes))
        .arg(render::kMaxImageSide)
        .arg(textures.maxSide)
        .arg(formatBytes(textures.maxTotalBytes));
}

} // namespace

QString helpText()
{
    return QStringLiteral(
        "Strata " STRATA_VERSION " - procedural terrain and parallax materials\n"
        "\n"
        "Usage:\n"
        "  strata [PROJECT]                     open the studio (default: the bundled cascades project)\n"
        "  strata validate PROJECT [--set K=V]  check a project file; prints every problem, exit 1 if any\n"
        "  strata mesh PROJECT -o FILE.obj|.ply [--set K=V ...] [--threads N] [--no-ao]\n"
        "                                       polygonise on the CPU and export positions, normals and\n"
        "                                       ambient occlusion (OBJ: vertex colour, PLY: 'ao' property)\n"
        "  strata render PROJECT -o IMAGE.png|.jpg|.tif|.exr [--size WxH] [--view terrain|materials]\n"
        "                [--materials-preset NAME] [--depth N] [--mesher auto|gpu|cpu] [--set K=V ...]\n"
        "                [--verbose]\n"
        "                                       render the project's terrain or material view headless\n"
        "                                       (no display, EGL);\n"
        "                                       PNG/JPEG/TIFF through the view transform, EXR scene-linear;\n"
        "                                       PNG and EXR carry the project (strata IMAGE reopens it)\n"
        "  strata help params                   every project parameter: type, default, range, meaning\n"
        "  strata help limits                   file sizes, the memory budget, texture and image sizes\n"
        "  strata --help | --version\n"
        "\n"
        "Options:\n"
        "  --set KEY=VALUE   override a parameter before validation, e.g. --set density.shelf=3,\n"
        "                    --set density.pillars[1].x=0.5, --set grid.boundsMin=-2,-4,-2\n"
        "                    (every key: docs/project-format.md)\n"
        "  -o, --output FILE the file to write\n"
        "  --threads N       worker threads (0, the default: one per core)\n"
        "  --no-ao           skip ambient occlusion (exported as 1)\n"
        "  --memory-budget SIZE\n"
        "                    the most a terrain build may use, e.g. 2GiB (default: a quarter of the\n"
        "                    machine's memory, or $STRATA_MEMORY_BUDGET); see strata help limits\n"
        "  --mesher M        render: auto (GPU compute on hardware drivers, CPU on llvmpipe), gpu or cpu;\n"
        "                    default $STRATA_MESHER or auto\n"
        "  --size WxH        image size, 1 to 8192 per side (default 1280x720)\n"
        "  --view V          render: terrain or materials (default: the project's view.mode)\n"
        "  --materials-preset NAME\n"
        "                    render: a material layout first (techniques, figure7, figure8, shapes, wipe;\n"
        "                    the seed's figures 7 and 8), and the material view unless --view says "
        "otherwise\n"
        "  --depth N         bits per channel: PNG/TIFF 8 or 16, EXR 16 (half) or 32 (float)\n"
        "  -v, --verbose     render: how long each phase took (start-up, project, EGL context, texture\n"
        "                    decoding, mesh, shaders, uploads, frame, encode) and when it started, on stderr\n"
        "\n"
        "Exit status: 0 success, 1 invalid input or failed write, 2 usage error.\n"
        "The subcommands need no display.\n");
}

bool isCommandLine(const QStringList& args)
{
    return args.size() > 1 ||
           (args.size() == 1 &&
            (args.first().startsWith(QLatin1Char('-')) || args.first() == QLatin1String("validate") ||
             args.first() == QLatin1String("mesh") || args.first() == QLatin1String("help")));
}

int runCommandLine(const QStringList& args)
{
    const QString first = args.value(0);
    if (first == QLatin1String("help") && args.value(1) == QLatin1String("params")) {
        out() << paramReferenceMarkdown();
        return 0;
    }
    if (first == QLatin1String("help") && args.value(1) == QLatin1String("limits")) {
        out() << limitsText();
        return 0;
    }
    if (first == QLatin1String("--help") || first == QLatin1String("-h") || first == QLatin1String("help")) {
        out() << helpText();
        return 0;
    }
    if (first == QLatin1String("--version")) {
        out() << "strata " STRATA_VERSION "\n";
        return 0;
    }
    if (first != QLatin1String("validate") && first != QLatin1String("mesh") &&
        first != QLatin1String("render")) {
        if (first.startsWith(QLatin1Char('-')))
            return usage(QStringLiteral("unknown option '%1'").arg(first));
        return usage(
            QStringLiteral("unknown command '%1' (the studio opens one project: strata PROJECT)").arg(first));
    }
    if (auto problem = memoryBudgetEnvironmentProblem()) return usage(*problem);
    int exitCode = 0;
    const std::optional<Options> o = parse(args, exitCode);
    if (!o) return exitCode;
    if (o->command == QLatin1String("render")) return renderCommand(*o);
    return o->command == QLatin1String("validate") ? validate(*o) : mesh(*o);
}

} // namespace strata::app
