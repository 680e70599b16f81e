// Project files: round trips, unknown keys, versions, every kind of bad input, atomic saves.

#include "ProjectFile.h"
#include "JsonPath.h"
#include "ParamTable.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace strata {
namespace {

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

QString errorsOf(const ProjectLoad& r)
{
    QStringList lines;
    for (const auto& e : r.errors) lines << e.toString();
    return lines.join(QLatin1Char('\n'));
}

// A minimal valid document with `edit` applied.
ProjectLoad loadWith(const std::function<void(QJsonObject&)>& edit)
{
    QJsonObject root{
        {"format", "strata-project"}, {"version", 1}, {"density", QJsonObject{{"preset", "cascades"}}}};
    edit(root);
    return parseProject(QJsonDocument(root).toJson(), QStringLiteral("/projects"));
}

// The warnings that name a texture file not found (not the other warnings a minimal document gets).
int missingFileWarnings(const ProjectLoad& r)
{
    return int(std::count_if(r.warnings.begin(), r.warnings.end(),
                             [](const Diagnostic& w) { return w.message.contains("file not found"); }));
}

QJsonObject withDensity(QJsonObject root, const char* key, const QJsonValue& v)
{
    QJsonObject d = root.value("density").toObject();
    d.insert(QLatin1String(key), v);
    root.insert("density", d);
    return root;
}

TEST(ProjectFile, BundledProjectsLoadCleanly)
{
    for (const char* name : {"cascades", "sphere", "torus", "terrain"}) {
        const ProjectLoad r = loadProject(
            QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/%1.strata.json").arg(QLatin1String(name)));
        EXPECT_TRUE(r.ok()) << name << ": " << errorsOf(r).toStdString();
        EXPECT_TRUE(r.warnings.empty()) << name;
    }
    const ProjectLoad cascades =
        loadProject(QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/cascades.strata.json"));
    ASSERT_TRUE(cascades.ok());
    EXPECT_EQ(cascades.project->density, Project::defaults().density)
        << "the bundled default is the defaults";
}

TEST(ProjectFile, SaveAndLoadRoundTripsEveryField)
{
    QTemporaryDir dir;
    Project p = Project::defaults();
    p.density.preset = DensityPreset::Torus;
    p.density.shelf = 2.25f;
    p.density.pillars.pop_back();
    p.density.octaves[1].target = NoiseTarget::Density;
    p.camera.target = {0.5f, -1.0f, 2.0f};
    p.view.debug = DebugView::Normals;
    TextureSet rock;
    applyDefaults(textureSetFields(), rock);
    rock.name = "rock";
    rock.albedo = dir.filePath("tex/rock_albedo.png");
    rock.normal = dir.filePath("tex/rock_normal.png");
    rock.height = dir.filePath("tex/rock_height.exr");
    rock.albedoColourSpace = "sRGB";
    rock.heightColourSpace = "Linear Rec.709"; // any slot may declare its colour space
    p.textureSets.push_back(rock);
    const QString path = dir.filePath("p.strata.json");
    ASSERT_EQ(saveProject(p, path), std::nullopt);
    const ProjectLoad r = loadProject(path);
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(*r.project, p);
    // Floats are written as the shortest decimal that reads back the same.
    EXPECT_TRUE(readAll(path).contains("\"shelf\": 2.25")) << readAll(path).toStdString();
    EXPECT_TRUE(readAll(path).contains("\"helixRatio\": 3,"));
}

TEST(ProjectFile, TexturePathsAreRelativeToTheProjectFile)
{
    QTemporaryDir dir;
    QDir(dir.path()).mkpath("a/b");
    const QString doc =
        QStringLiteral(R"({"format": "strata-project", "version": 1, "density": {"preset": "sphere"},
        "textureSets": [{"name": "rock", "albedo": "../tex/rock.png"}]})");
    writeAll(dir.filePath("a/b/p.json"), doc.toUtf8());
    const ProjectLoad r = loadProject(dir.filePath("a/b/p.json"));
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->textureSets[0].albedo, QDir::cleanPath(dir.filePath("a/tex/rock.png")));
    // Saved elsewhere, the path is rewritten relative to the new file.
    ASSERT_EQ(saveProject(*r.project, dir.filePath("other.json")), std::nullopt);
    EXPECT_TRUE(readAll(dir.filePath("other.json")).contains("\"albedo\": \"a/tex/rock.png\""));
}

// The bundled project's images are Qt resources: saved anywhere, they must stay ":/..." (they were
// written "../../../:/textures/rock_albedo.png" and every set reopened as a checker).
TEST(ProjectFile, BundledTexturePathsSurviveASaveElsewhere)
{
    QTemporaryDir dir;
    QDir(dir.path()).mkpath("some/dir");
    const ProjectLoad bundled = loadProject(QStringLiteral(":/projects/cascades.strata.json"));
    ASSERT_TRUE(bundled.ok()) << errorsOf(bundled).toStdString();
    ASSERT_FALSE(bundled.project->textureSets.empty());
    const QString path = dir.filePath("some/dir/myrock.strata.json");
    ASSERT_EQ(saveProject(*bundled.project, path), std::nullopt);
    EXPECT_FALSE(readAll(path).contains("../")) << readAll(path).toStdString();
    EXPECT_TRUE(readAll(path).contains("\"albedo\": \":/textures/"));
    const ProjectLoad reopened = loadProject(path);
    ASSERT_TRUE(reopened.ok()) << errorsOf(reopened).toStdString();
    EXPECT_EQ(reopened.project->textureSets, bundled.project->textureSets);
    EXPECT_EQ(missingFileWarnings(reopened), 0);
}

// Files that the old writer corrupted load with their bundled images again.
TEST(ProjectFile, CorruptedBundledPathsOfOlderBuildsAreRepaired)
{
    const ProjectLoad r = loadWith([](QJsonObject& root) {
        root.insert("textureSets", QJsonArray{QJsonObject{
                                       {"name", "rock"}, {"albedo", "../../../:/textures/rock_albedo.png"}}});
    });
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->textureSets[0].albedo, ":/textures/rock_albedo.png");
    EXPECT_EQ(missingFileWarnings(r), 0);
}

// An image or a project file moved away from its textures still finds them where they were: the file
// records the folder its relative paths were written from, tried when nothing is beside the file.
TEST(ProjectFile, AMovedFileFindsItsTexturesFromTheFolderItWasSavedIn)
{
    QTemporaryDir dir;
    QDir(dir.path()).mkpath("work/tex");
    QDir(dir.path()).mkpath("mailed");
    writeAll(dir.filePath("work/tex/rock.png"), "not read here");
    Project p = Project::defaults();
    p.textureSets.resize(1);
    applyDefaults(textureSetFields(), p.textureSets[0]);
    p.textureSets[0].name = "rock";
    p.textureSets[0].albedo = dir.filePath("work/tex/rock.png");
    const QString saved = dir.filePath("work/p.strata.json");
    ASSERT_EQ(saveProject(p, saved), std::nullopt);
    EXPECT_TRUE(readAll(saved).contains("\"albedo\": \"tex/rock.png\"")) << "stored relative";

    // Beside the file first: a folder moved whole (project and textures) keeps working.
    QDir(dir.path()).rename("work", "moved");
    ProjectLoad whole = loadProject(dir.filePath("moved/p.strata.json"));
    ASSERT_TRUE(whole.ok()) << errorsOf(whole).toStdString();
    EXPECT_EQ(whole.project->textureSets[0].albedo, dir.filePath("moved/tex/rock.png"));

    // The file alone elsewhere: the folder it was saved in (now "moved" again) is the fallback.
    ASSERT_EQ(saveProject(*whole.project, dir.filePath("moved/p.strata.json")), std::nullopt);
    QFile::copy(dir.filePath("moved/p.strata.json"), dir.filePath("mailed/p.strata.json"));
    ProjectLoad alone = loadProject(dir.filePath("mailed/p.strata.json"));
    ASSERT_TRUE(alone.ok()) << errorsOf(alone).toStdString();
    EXPECT_EQ(alone.project->textureSets[0].albedo, dir.filePath("moved/tex/rock.png"));
    EXPECT_EQ(missingFileWarnings(alone), 0);

    // Found nowhere: the warning names the file where the project now is.
    QFile::remove(dir.filePath("moved/tex/rock.png"));
    alone = loadProject(dir.filePath("mailed/p.strata.json"));
    ASSERT_TRUE(alone.ok());
    EXPECT_EQ(alone.project->textureSets[0].albedo, dir.filePath("mailed/tex/rock.png"));
    EXPECT_EQ(missingFileWarnings(alone), 1);

    // The key is the format's own: not an unknown key, and a wrong type is an error by name.
    EXPECT_FALSE(loadWith([](QJsonObject& root) { root.insert("savedFolder", 3); }).ok());
}

TEST(ProjectFile, UnknownKeysSurviveASaveAndAreReported)
{
    const ProjectLoad r = loadWith([](QJsonObject& root) {
        root.insert("plugin", QJsonObject{{"colour", "teal"}});
        root = withDensity(root, "futureKnob", 3);
        root = withDensity(root, "pillars", QJsonArray{QJsonObject{{"x", 0.1}, {"z", 0.2}, {"glow", true}}});
    });
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    QStringList warned;
    for (const auto& w : r.warnings) warned << w.path;
    EXPECT_TRUE(warned.contains("plugin"));
    EXPECT_TRUE(warned.contains("density.futureKnob"));
    const QJsonObject saved = projectToJson(*r.project, QStringLiteral("/projects"));
    EXPECT_EQ(saved.value("plugin").toObject().value("colour").toString(), "teal");
    EXPECT_EQ(saved.value("density").toObject().value("futureKnob").toInt(), 3);
    EXPECT_TRUE(
        saved.value("density").toObject().value("pillars").toArray().at(0).toObject().value("glow").toBool());
}

TEST(ProjectFile, NewerVersionsAreRefusedWithTheVersionNamed)
{
    const ProjectLoad r = loadWith([](QJsonObject& root) { root.insert("version", 7); });
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(errorsOf(r).contains("newer Strata (format version 7)")) << errorsOf(r).toStdString();
    EXPECT_TRUE(errorsOf(r).contains("up to 1"));
}

struct BadCase {
    const char* name;
    std::function<void(QJsonObject&)> edit;
    const char* expected; // a substring of the errors
};

TEST(ProjectFile, BadFieldsAreReportedByJsonPath)
{
    const BadCase cases[] = {
        {"string for a number",
         [](QJsonObject& r) {
             r = withDensity(r, "pillars",
                             QJsonArray{QJsonObject{}, QJsonObject{}, QJsonObject{{"x", "abc"}}});
         },
         "density.pillars[2].x: expected a number, got \"abc\""},
        {"out of range", [](QJsonObject& r) { r = withDensity(r, "edgeExponent", 99); },
         "density.edgeExponent: expected a number in [0.1, 16], got 99"},
        {"not an integer",
         [](QJsonObject& r) {
             r.insert("grid", QJsonObject{{"voxelsPerBlock", 4.5}});
         },
         "grid.voxelsPerBlock: expected an integer, got 4.5"},
        {"unknown enum", [](QJsonObject& r) { r = withDensity(r, "preset", "cube"); },
         "density.preset: expected one of sphere, torus, cascades, terrain, got \"cube\""},
        {"short vector",
         [](QJsonObject& r) {
             r.insert("camera", QJsonObject{{"target", QJsonArray{1, 2}}});
         },
         "camera.target: expected an array of 3 numbers, got an array"},
        {"bad vector element",
         [](QJsonObject& r) {
             r.insert("camera", QJsonObject{{"target", QJsonArray{1, "x", 3}}});
         },
         "camera.target[1]: expected a number, got \"x\""},
        {"bool", [](QJsonObject& r) { r = withDensity(r, "floorEnabled", "yes"); },
         "density.floorEnabled: expected true or false, got \"yes\""},
        {"section not an object", [](QJsonObject& r) { r.insert("grid", 3); },
         "grid: expected an object, got 3"},
        {"list not an array", [](QJsonObject& r) { r = withDensity(r, "octaves", QJsonObject{}); },
         "density.octaves: expected an array, got an object"},
        {"too many pillars",
         [](QJsonObject& r) {
             QJsonArray a;
             for (int i = 0; i < 40; ++i) a.append(QJsonObject{});
             r = withDensity(r, "pillars", a);
         },
         "density.pillars: at most 32 entries are supported, got 40"},
        {"missing preset", [](QJsonObject& r) { r.insert("density", QJsonObject{}); },
         "density.preset: missing"},
        {"missing density", [](QJsonObject& r) { r.remove("density"); }, "density: missing"},
        {"missing format", [](QJsonObject& r) { r.remove("format"); }, "format: missing"},
        {"wrong format", [](QJsonObject& r) { r.insert("format", "blender"); },
         "format: expected \"strata-project\", got \"blender\""},
        {"missing version", [](QJsonObject& r) { r.remove("version"); }, "version: missing"},
        {"bounds inverted",
         [](QJsonObject& r) {
             r.insert("grid",
                      QJsonObject{{"boundsMin", QJsonArray{0, 0, 0}}, {"boundsMax", QJsonArray{1, -1, 1}}});
         },
         "grid.boundsMax[1]: must be greater than grid.boundsMin[1]"},
        {"layers",
         [](QJsonObject& r) {
             r.insert("material", QJsonObject{{"minLayers", 40}, {"maxLayers", 10}});
         },
         "material.minLayers: must not exceed material.maxLayers (40 > 10)"},
        {"absurd grid",
         [](QJsonObject& r) {
             r.insert("grid",
                      QJsonObject{{"blocksX", 64}, {"blocksY", 64}, {"blocksZ", 64}, {"voxelsPerBlock", 64}});
         },
         "would need 256.4 GiB for the density grid alone; a project's grid may take at most 4 GiB"},
        {"duplicate texture sets",
         [](QJsonObject& r) {
             r.insert("textureSets", QJsonArray{QJsonObject{{"name", "a"}}, QJsonObject{{"name", "a"}}});
         },
         "textureSets[1].name: \"a\" is used twice"},
    };
    for (const BadCase& c : cases) {
        const ProjectLoad r = loadWith(c.edit);
        EXPECT_FALSE(r.ok()) << c.name;
        EXPECT_TRUE(errorsOf(r).contains(QLatin1String(c.expected))) << c.name << ": got\n"
                                                                     << errorsOf(r).toStdString();
    }
}

TEST(ProjectFile, EveryProblemIsReportedAtOnce)
{
    const ProjectLoad r = loadWith([](QJsonObject& root) {
        root = withDensity(root, "shelf", "x");
        root = withDensity(root, "edge", -1);
        root.insert("camera", QJsonObject{{"fovY", 500}});
    });
    EXPECT_EQ(r.errors.size(), 3u) << errorsOf(r).toStdString();
}

TEST(ProjectFile, BrokenFilesGiveClearMessages)
{
    QTemporaryDir dir;
    const QByteArray good =
        readAll(QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/cascades.strata.json"));
    writeAll(dir.filePath("truncated.json"), good.left(good.size() / 2));
    EXPECT_TRUE(errorsOf(loadProject(dir.filePath("truncated.json"))).contains("not valid JSON at line"));
    EXPECT_TRUE(errorsOf(loadProject(dir.filePath("truncated.json"))).contains("truncated"));
    writeAll(dir.filePath("garbage.json"), QByteArray("\x89PNG\r\n\x1a\n garbage", 16));
    EXPECT_TRUE(errorsOf(loadProject(dir.filePath("garbage.json"))).contains("not valid JSON at line 1"));
    writeAll(dir.filePath("array.json"), "[1, 2]");
    EXPECT_TRUE(errorsOf(loadProject(dir.filePath("array.json")))
                    .contains("expected a JSON object at the top level"));
    writeAll(
        dir.filePath("inf.json"),
        R"({"format": "strata-project", "version": 1, "density": {"preset": "cascades", "shelf": 1e999}})");
    EXPECT_FALSE(loadProject(dir.filePath("inf.json")).ok()) << "1e999 is not a finite number";
    EXPECT_TRUE(errorsOf(loadProject(dir.filePath("missing.json"))).contains("cannot open"));
    writeAll(dir.filePath("empty.json"), "");
    EXPECT_FALSE(loadProject(dir.filePath("empty.json")).ok());
}

TEST(ProjectFile, SavingKeepsABackupAndFailedSavesChangeNothing)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("p.strata.json");
    Project p = Project::defaults();
    ASSERT_EQ(saveProject(p, path), std::nullopt);
    const QByteArray first = readAll(path);
    p.density.shelf = 3.0f;
    ASSERT_EQ(saveProject(p, path), std::nullopt);
    EXPECT_EQ(readAll(path + ".bak"), first) << "the previous file is kept as .bak";
    const QByteArray second = readAll(path);

    // An invalid project (NaN, out of range) is refused before anything is written.
    p.density.shelf = std::numeric_limits<float>::quiet_NaN();
    const auto error = saveProject(p, path);
    ASSERT_TRUE(error.has_value());
    EXPECT_TRUE(error->contains("density.shelf")) << error->toStdString();
    EXPECT_EQ(readAll(path), second) << "byte-identical after a failed save";
    EXPECT_EQ(readAll(path + ".bak"), first);

    // An unwritable destination names the file and creates nothing.
    const QString nowhere = dir.filePath("no/such/dir/p.json");
    const auto e2 = saveProject(Project::defaults(), nowhere);
    ASSERT_TRUE(e2.has_value());
    EXPECT_TRUE(e2->contains(nowhere));
    EXPECT_FALSE(QFile::exists(nowhere));
}

// A saved file keeps the mode of the one it replaced (the temporary it is written as starts 0600).
TEST(ProjectFile, ASaveKeepsTheFilesPermissions)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("p.strata.json");
    ASSERT_EQ(saveProject(Project::defaults(), path), std::nullopt);
    ASSERT_TRUE(::chmod(QFile::encodeName(path).constData(), 0640) == 0);
    ASSERT_EQ(saveProject(Project::defaults(), path), std::nullopt);
    struct stat st {};
    ASSERT_EQ(::stat(QFile::encodeName(path).constData(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
    EXPECT_TRUE(QFileInfo::exists(path + ".bak"));
}

TEST(ProjectFile, OverridesAreTypedAndValidatedLikeTheFile)
{
    const QString path = QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/cascades.strata.json");
    ProjectLoad r =
        loadProject(path, {"density.shelf=3", "density.pillars[1].x=0.25", "density.floorEnabled=true",
                           "grid.boundsMin=-2,-4,-2", "density.preset=torus"});
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->density.shelf, 3.0f);
    EXPECT_EQ(r.project->density.pillars[1].x, 0.25f);
    EXPECT_TRUE(r.project->density.floorEnabled);
    EXPECT_EQ(r.project->grid.boundsMin, glm::vec3(-2, -4, -2));
    EXPECT_EQ(r.project->density.preset, DensityPreset::Torus);

    EXPECT_TRUE(errorsOf(loadProject(path, {"density.shelf=abc"}))
                    .contains("density.shelf: expected a number, got \"abc\""));
    EXPECT_TRUE(errorsOf(loadProject(path, {"density.shelff=1"}))
                    .contains("--set density.shelff: unknown parameter"));
    EXPECT_TRUE(errorsOf(loadProject(path, {"density.shelf"})).contains("expected key=value"));
    EXPECT_TRUE(errorsOf(loadProject(path, {"density.pillars[9].x=1"})).contains("no such element"));
    EXPECT_TRUE(errorsOf(loadProject(path, {"density.pillars[0].y=1"})).contains("has no field 'y'"));
    EXPECT_TRUE(errorsOf(loadProject(path, {"density.shelf=nan"})).contains("density.shelf"));
    // A list the file leaves out is the default list, so indexing it keeps the other defaults.
    QTemporaryDir dir;
    writeAll(dir.filePath("p.json"),
             R"({"format": "strata-project", "version": 1, "density": {"preset": "cascades"}})");
    r = loadProject(dir.filePath("p.json"), {"density.pillars[3].strength=2"});
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->density.pillars.size(), 4u);
    EXPECT_EQ(r.project->density.pillars[3].strength, 2.0f);
    EXPECT_EQ(r.project->density.pillars[0], Project::defaults().density.pillars[0]);
}

} // namespace
} // namespace strata

namespace strata {
namespace {

TEST(ProjectFile, ATriplanarSlotNamingNoSetIsAWarningThatListsTheSets)
{
    const ProjectLoad r =
        loadProject(QStringLiteral(STRATA_SOURCE_DIR "/resources/projects/cascades.strata.json"),
                    {QStringLiteral("triplanar.yTop=granite")});
    ASSERT_TRUE(r.ok()) << "a warning, not a refusal";
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].path, QStringLiteral("triplanar.yTop"));
    EXPECT_TRUE(r.warnings[0].message.contains(QStringLiteral("\"granite\"")))
        << r.warnings[0].message.toStdString();
    EXPECT_TRUE(r.warnings[0].message.contains(QStringLiteral("rock, moss")))
        << r.warnings[0].message.toStdString();
}

} // namespace
} // namespace strata

namespace strata {
namespace {

// A section inside a section was taken for an unknown key: {"materials": {"camera": 5}} loaded with a
// warning, and a save then dropped every materials.camera value (the writer cannot put
// "materials.camera.yaw" inside a number). tests/fuzz's check that a saved document holds every
// parameter aborts on it (tests/fuzz/corpus/regression-nested-section-not-an-object.strata.json).
TEST(ProjectFile, ASectionInsideASectionMustBeAnObject)
{
    for (const QJsonValue& bad :
         {QJsonValue(5), QJsonValue(QJsonArray{1}), QJsonValue("camera"), QJsonValue()}) {
        const ProjectLoad r = loadWith([&](QJsonObject& root) {
            root.insert("materials", QJsonObject{{"camera", bad}, {"wipePosition", 0.25}});
        });
        EXPECT_FALSE(r.ok()) << json::describe(bad).toStdString();
        EXPECT_TRUE(errorsOf(r).contains(
            QStringLiteral("materials.camera: expected an object, got %1").arg(json::describe(bad))))
            << errorsOf(r).toStdString();
    }
}

// A texture whose path relative to the project's folder starts with ':' was written so and read back as
// a bundled image (":x.png"), or as an older build's corrupted bundled path ("../:/y.png" -> ":/y.png").
// tests/fuzz's check that a saved project loads as the same project aborts on it
// (tests/fuzz/corpus/regression-colon-*.strata.json).
TEST(ProjectFile, FilesNamedWithAColonStayFilesThroughASave)
{
    QTemporaryDir dir;
    const QString projects = dir.filePath("projects");
    ASSERT_TRUE(QDir().mkpath(projects));
    const QString path = projects + QStringLiteral("/p.strata.json");
    Project p = Project::defaults();
    p.textureSets.push_back({});
    applyDefaults(textureSetFields(), p.textureSets[0]);
    p.textureSets[0].name = QStringLiteral("colons");
    p.textureSets[0].albedo = projects + QStringLiteral("/:x.png");    // a file named ":x.png" beside it
    p.textureSets[0].normal = dir.path() + QStringLiteral("/:/y.png"); // in a folder named ":" above it
    p.textureSets[0].height = projects + QStringLiteral("/tex/h.png"); // a plain one stays relative
    ASSERT_EQ(saveProject(p, path), std::nullopt);
    const QJsonObject saved = QJsonDocument::fromJson(readAll(path)).object();
    const QJsonObject set = saved.value("textureSets").toArray().at(0).toObject();
    EXPECT_EQ(set.value("albedo").toString(), p.textureSets[0].albedo);
    EXPECT_EQ(set.value("normal").toString(), p.textureSets[0].normal);
    EXPECT_EQ(set.value("height").toString(), QStringLiteral("tex/h.png"));
    const ProjectLoad r = loadProject(path);
    ASSERT_TRUE(r.ok()) << errorsOf(r).toStdString();
    EXPECT_EQ(r.project->textureSets[0].albedo, p.textureSets[0].albedo);
    EXPECT_EQ(r.project->textureSets[0].normal, p.textureSets[0].normal);
    EXPECT_EQ(r.project->textureSets[0].height, p.textureSets[0].height);
}

} // namespace
} // namespace strata
