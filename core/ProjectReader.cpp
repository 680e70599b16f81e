// Reading and validating project files: ProjectFile.h.

#include "JsonPath.h"
#include "JsonStringFind.h"
#include "ParamTable.h"
#include "ParamText.h"
#include "ProjectFile.h"
#include "ProjectLists.h"
#include "RegularFile.h"
#include "SculptLayerJson.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace strata {
namespace {

struct Reader {
    std::vector<Diagnostic>& errors;
    QString baseDir;
    QString savedFolder; // kSavedFolderKey of the document, if it has one

    void error(const QString& path, const QString& message) { errors.push_back({path, message}); }

    // Messages are ParamText's, so a file, --set and a dock word a problem the same way.
    std::optional<double> number(const QJsonValue& v, const QString& path, double lo, double hi, bool integer)
    {
        if (!v.isDouble()) {
            error(path, notANumber(integer, json::describe(v)));
            return std::nullopt;
        }
        const double d = v.toDouble();
        if (auto problem = numberProblem(d, integer, lo, hi, json::describe(v))) {
            error(path, *problem);
            return std::nullopt;
        }
        return d;
    }

    template <class Owner>
    std::optional<ParamValue> value(const FieldDef<Owner>& f, const QJsonValue& v, const QString& path)
    {
        switch (f.type) {
        case ParamType::Float:
        case ParamType::Int:
            if (auto d = number(v, path, f.min, f.max, f.type == ParamType::Int)) return ParamValue{*d};
            return std::nullopt;
        case ParamType::Bool:
            if (v.isBool()) return ParamValue{v.toBool()};
            error(path, notABool(json::describe(v)));
            return std::nullopt;
        case ParamType::Enum:
            for (auto n : f.enumNames)
                if (v.isString() && v.toString() == toQString(n)) return ParamValue{v.toString()};
            error(path, notAName(f.enumNames, json::describe(v)));
            return std::nullopt;
        case ParamType::Vec3: {
            if (!v.isArray() || v.toArray().size() != 3) {
                error(path, QStringLiteral("expected an array of 3 numbers, got %1").arg(json::describe(v)));
                return std::nullopt;
            }
            glm::dvec3 c;
            bool ok = true;
            for (int i = 0; i < 3; ++i) {
                const auto d =
                    number(v.toArray().at(i), QStringLiteral("%1[%2]").arg(path).arg(i), f.min, f.max, false);
                ok = ok && d.has_value();
                if (d) c[i] = *d;
            }
            return ok ? std::optional<ParamValue>(ParamValue{c}) : std::nullopt;
        }
        case ParamType::String:
        case ParamType::Path: {
            if (!v.isString()) {
                error(path, QStringLiteral("expected a string, got %1").arg(json::describe(v)));
                return std::nullopt;
            }
            QString s = v.toString();
            if (f.type == ParamType::Path) s = resolveStoredPath(s, baseDir, savedFolder);
            return ParamValue{s};
        }
        }
        return std::nullopt;
    }

    // Reads every field of `table` found in `object` into `out`; absent fields keep out's value.
    template <class Owner>
    void fields(std::span<const FieldDef<Owner>> table, const QJsonObject& object, const QString& prefix,
                Owner& out)
    {
        for (const auto& f : table) {
            const auto steps = json::splitPath(toQString(f.key));
            const QJsonValue v = json::get(object, *steps);
            if (v.isUndefined()) continue;
            if (auto parsed = value(f, v, prefix + toQString(f.key))) f.set(out, *parsed);
        }
    }

    // A list of objects, each read through its element table over the element defaults.
    template <class Element>
    void list(const QJsonObject& root, const ListDef& def, std::span<const FieldDef<Element>> table,
              std::vector<Element>& out)
    {
        const QString key = toQString(def.key);
        const QJsonValue v = json::get(root, *json::splitPath(key));
        if (v.isUndefined()) return; // keep the defaults
        if (!v.isArray()) {
            error(key, QStringLiteral("expected an array, got %1").arg(json::describe(v)));
            return;
        }
        const QJsonArray a = v.toArray();
        if (a.size() > def.maxCount) {
            error(key,
                  QStringLiteral("at most %1 entries are supported, got %2").arg(def.maxCount).arg(a.size()));
            return;
        }
        out.clear();
        QSet<QString> known;
        for (const auto& f : table) known.insert(toQString(f.key));
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QString path = QStringLiteral("%1[%2]").arg(key).arg(i);
            if (!a.at(i).isObject()) {
                error(path, QStringLiteral("expected an object, got %1").arg(json::describe(a.at(i))));
                continue;
            }
            Element e;
            applyDefaults(table, e);
            const QJsonObject o = a.at(i).toObject();
            fields(table, o, path + QLatin1Char('.'), e);
            for (auto it = o.begin(); it != o.end(); ++it)
                if (!known.contains(it.key())) e.extra.insert(it.key(), it.value());
            out.push_back(std::move(e));
        }
    }
};

// Sections of the document that must be objects when present: every object on the way to a parameter
// ("density", "grid", ..., and "materials.camera" inside "materials"). A section that is not an object
// would hide its parameters from the reader and, on save, from the writer (json::set does not cross it).
QSet<QString> sectionNames(std::span<const ProjectParam> table)
{
    QSet<QString> s;
    for (const auto& p : table) {
        const QString key = toQString(p.key);
        for (qsizetype dot = key.indexOf(QLatin1Char('.')); dot > 0;
             dot = key.indexOf(QLatin1Char('.'), dot + 1))
            s.insert(key.left(dot));
    }
    return s;
}

// The document with every key this version understands removed: what must survive a save untouched.
QJsonObject unknownPart(QJsonObject root, std::span<const ProjectParam> table)
{
    root.remove(QStringLiteral("format"));
    root.remove(QStringLiteral("version"));
    root.remove(QLatin1String(kSavedFolderKey));
    for (const auto& p : table) json::remove(root, *json::splitPath(toQString(p.key)));
    forEachList([&](const auto& list) { json::remove(root, *json::splitPath(toQString(list.def.key))); });
    root.remove(QLatin1String(kSculptKey));
    return root;
}

void collectUnknown(const QJsonObject& o, const QString& prefix, const QSet<QString>& sections,
                    std::vector<Diagnostic>& warnings)
{
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QString path = prefix.isEmpty() ? it.key() : prefix + QLatin1Char('.') + it.key();
        if (it.value().isObject() && sections.contains(path))
            collectUnknown(it.value().toObject(), path, sections, warnings);
        else
            warnings.push_back({path, QStringLiteral("unknown key, kept as it is on save")});
    }
}

// The sculpt layer. A damaged one does not refuse the project: it opens on its procedural terrain, the
// warnings say why the edits are not shown, and the damaged layer is kept as it was read (with the
// unknown keys) so that saving loses nothing; sculpting anew replaces it. `cut`, when given, is the
// layer's data cut from the file's bytes before Qt parsed the rest (parseCut), where "data" is empty.
void readSculpt(const QJsonObject& root, Project& p, std::vector<Diagnostic>& warnings, const EncodedSculptLayer* cut)
{
    const QJsonValue value = root.value(QLatin1String(kSculptKey));
    if (value.isUndefined()) return;
    std::vector<Diagnostic> problems;
    std::optional<EncodedSculptLayer> encoded;
    if (value.isObject()) {
        encoded = encodedSculptLayerOf(value.toObject());
        if (cut) {
            encoded->bytes = cut->bytes;
            encoded->begin = cut->begin;
            encoded->size = cut->size;
        }
    } else {
        problems.push_back({QLatin1String(kSculptKey), QStringLiteral("expected an object (the sculpt layer)")});
    }
    std::optional<uint64_t> blockHashSum;
    if (auto layer = encoded ? sculptLayerFromEncoded(*encoded, QLatin1String(kSculptKey), problems, &blockHashSum)
                             : std::nullopt) {
        // A lattice far finer than the grid is no layer the studio made (it is the grid's when made): a
        // dab on it would cost the cube of the ratio.
        const GridGeometry grid = GridGeometry::fromSettings(p.grid);
        const float gridSpacing = SculptLattice::ofGrid(grid).spacing;
        if (layer->lattice().spacing >= gridSpacing / 8.0f) {
            const double inFile = encoded->header.value(QStringLiteral("blocks")).toDouble();
            p.sculpt = SculptEdits::ofPruned(std::move(*layer), *blockHashSum);
            // Written back as read, unless the reader dropped blocks of zeros (then the file's text is not it).
            if (p.sculpt.layer && double(p.sculpt.layer->blocks().size()) == inFile)
                rememberSculptLayer(p.sculpt.layer, std::move(*encoded));
            return;
        }
        problems.push_back({QLatin1String(kSculptKey) + QStringLiteral(".spacing"),
                            QStringLiteral("%1 is more than 8 times finer than the grid's %2")
                                .arg(double(layer->lattice().spacing))
                                .arg(double(gridSpacing))});
    }
    for (Diagnostic& d : problems) {
        d.message += QStringLiteral("; the terrain is shown without its sculpted edits, and the damaged layer "
                                    "is kept as it is on save");
        warnings.push_back(std::move(d));
    }
    p.unknownKeys.insert(QLatin1String(kSculptKey), cut && encoded ? QJsonValue(encoded->toJson()) : value);
}

// Migrations from older format versions, one step each, oldest first. Version 1 is the first.
QJsonObject migrate(QJsonObject root, int /*fromVersion*/)
{
    return root;
}

// readProject, with the sculpt layer's data cut out of the document when `cut` is given (readSculpt).
ProjectLoad readDocument(const QJsonObject& input, const QString& baseDir, std::span<const ProjectParam> table,
                         const EncodedSculptLayer* cut)
{
    ProjectLoad result;
    Reader r{result.errors, baseDir, {}};

    const QJsonValue format = input.value(QStringLiteral("format"));
    if (format.isUndefined())
        r.error(QStringLiteral("format"), QStringLiteral("missing (expected \"strata-project\")"));
    else if (format.toString() != QLatin1String(kProjectFormatName))
        r.error(QStringLiteral("format"),
                QStringLiteral("expected \"strata-project\", got %1").arg(json::describe(format)));
    const QJsonValue versionValue = input.value(QStringLiteral("version"));
    if (versionValue.isUndefined()) {
        r.error(QStringLiteral("version"),
                QStringLiteral("missing (expected an integer, at most %1)").arg(kProjectFormatVersion));
        return result;
    }
    const auto version = r.number(versionValue, QStringLiteral("version"), 1, 1e9, true);
    if (!version) return result;
    if (*version > kProjectFormatVersion) {
        r.error(
            QStringLiteral("version"),
            QStringLiteral("the file was written by a newer Strata (format version %1); this build reads "
                           "versions up to %2, so it refuses the file rather than lose what it cannot read")
                .arg(int(*version))
                .arg(kProjectFormatVersion));
        return result;
    }
    const QJsonObject root = migrate(input, int(*version));
    if (const QJsonValue saved = root.value(QLatin1String(kSavedFolderKey)); saved.isString())
        r.savedFolder = saved.toString();
    else if (!saved.isUndefined())
        r.error(QLatin1String(kSavedFolderKey),
                QStringLiteral("expected a string (the folder the file's paths were written from), got %1")
                    .arg(json::describe(saved)));

    const QSet<QString> sections = sectionNames(table);
    for (const QString& section : sections) {
        const QJsonValue v = json::get(root, *json::splitPath(section));
        if (!v.isUndefined() && !v.isObject())
            r.error(section, QStringLiteral("expected an object, got %1").arg(json::describe(v)));
    }
    if (!root.value(QStringLiteral("density")).isObject())
        r.error(QStringLiteral("density"), QStringLiteral("missing (every project needs a density model)"));
    else if (!root.value(QStringLiteral("density")).toObject().contains(QStringLiteral("preset"))) {
        QStringList names;
        for (auto n : densityPresetNames()) names << toQString(n);
        const QString last = names.takeLast();
        r.error(QStringLiteral("density.preset"), QStringLiteral("missing (expected %1 or %2)")
                                                      .arg(names.join(QStringLiteral(", ")), last));
    }

    Project p = Project::defaults();
    r.fields(table, root, QString(), p);
    p.textureSets.clear(); // a document without texture sets has none (the defaults' are for a new project)
    forEachList([&](const auto& list) { r.list(root, list.def, list.fields, list.in(p)); });
    p.unknownKeys = unknownPart(root, table);
    collectUnknown(p.unknownKeys, QString(), sections, result.warnings);
    readSculpt(root, p, result.warnings, cut);

    // Cross-field checks too, so one run reports every problem (fields that failed kept their defaults).
    for (Diagnostic& d : validateProject(p)) result.errors.push_back(std::move(d));
    // Missing images render as the placeholder: worth a warning that names the file, not a refusal.
    for (size_t i = 0; i < p.textureSets.size(); ++i)
        for (const auto& f : textureSetFields()) {
            if (f.type != ParamType::Path) continue;
            const QString file = std::get<QString>(f.get(p.textureSets[i]));
            if (!file.isEmpty() && !QFileInfo::exists(file))
                result.warnings.push_back(
                    {QStringLiteral("textureSets[%1].%2").arg(i).arg(toQString(f.key)),
                     QStringLiteral("file not found: %1 (shown as a checker)").arg(file)});
        }
    // Triplanar slots naming no texture set render as the placeholder: worth a warning, not a refusal.
    QSet<QString> names;
    QStringList listed;
    for (const auto& t : p.textureSets) {
        names.insert(t.name);
        listed << t.name;
    }
    for (const auto& [key, name] : triplanarSlots(p.triplanar))
        if (!p.textureSets.empty() && !names.contains(*name))
            result.warnings.push_back({QString::fromLatin1(key),
                                       QStringLiteral("no texture set named \"%1\" (the project's sets: %2); "
                                                      "that projection is drawn untextured")
                                           .arg(*name, listed.join(QStringLiteral(", ")))});
    for (size_t i = 0; i < p.materials.panes.size(); ++i)
        if (!p.textureSets.empty() && !names.contains(p.materials.panes[i].textureSet))
            result.warnings.push_back(
                {QStringLiteral("materials.panes[%1].textureSet").arg(i),
                 QStringLiteral("no texture set named \"%1\" (the project's sets: %2); "
                                "that pane is drawn untextured")
                     .arg(p.materials.panes[i].textureSet, listed.join(QStringLiteral(", ")))});
    if (result.errors.empty()) result.project = std::move(p);
    return result;
}

} // namespace

ProjectLoad readProject(const QJsonObject& input, const QString& baseDir)
{
    return readDocument(input, baseDir, projectParams(), nullptr);
}

ProjectLoad readProject(const QJsonObject& input, const QString& baseDir, std::span<const ProjectParam> table)
{
    return readDocument(input, baseDir, table, nullptr);
}

std::vector<Diagnostic> validateProject(const Project& p)
{
    std::vector<Diagnostic> errors;
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
        if (!(p.grid.boundsMin[a] < p.grid.boundsMax[a]))
            errors.push_back({QStringLiteral("grid.boundsMax[%1]").arg(a),
                              QStringLiteral("must be greater than grid.boundsMin[%1] along %2 (%3 <= %4)")
                                  .arg(a)
                                  .arg(QLatin1String(axes[a]))
                                  .arg(double(p.grid.boundsMax[a]))
                                  .arg(double(p.grid.boundsMin[a]))});
    if (p.material.minLayers > p.material.maxLayers)
        errors.push_back({QStringLiteral("material.minLayers"),
                          QStringLiteral("must not exceed material.maxLayers (%1 > %2)")
                              .arg(p.material.minLayers)
                              .arg(p.material.maxLayers)});
    if (p.materials.panes.empty())
        errors.push_back({toQString(kMaterialPaneList.key),
                          QStringLiteral("needs at least one pane (the material view shows 1 to %1)")
                              .arg(kMaterialPaneList.maxCount)});
    if (p.materials.wipe && p.materials.panes.size() < 2)
        errors.push_back({QStringLiteral("materials.wipe"),
                          QStringLiteral("an A/B wipe needs two panes, the project has %1")
                              .arg(p.materials.panes.size())});
    for (size_t i = 0; i < p.materials.panes.size(); ++i)
        if (p.materials.panes[i].minLayers > p.materials.panes[i].maxLayers)
            errors.push_back({QStringLiteral("materials.panes[%1].minLayers").arg(i),
                              QStringLiteral("must not exceed maxLayers (%1 > %2)")
                                  .arg(p.materials.panes[i].minLayers)
                                  .arg(p.materials.panes[i].maxLayers)});
    const double bytes = gridMemoryBytes(p.grid);
    if (bytes > kGridMemoryBudgetBytes) {
        const auto& g = p.grid;
        errors.push_back(
            {QStringLiteral("grid"),
             QStringLiteral(
                 "%1 x %2 x %3 blocks of %4^3 voxels would need %5 GiB for the density grid alone; a "
                 "project's grid may take at most %6 GiB (lower grid.voxelsPerBlock or the block counts)")
                 .arg(g.blocksX)
                 .arg(g.blocksY)
                 .arg(g.blocksZ)
                 .arg(g.voxelsPerBlock)
                 .arg(bytes / (1024.0 * 1024 * 1024), 0, 'f', 1)
                 .arg(kGridMemoryBudgetBytes / (1024.0 * 1024 * 1024), 0, 'f', 0)});
    }
    QSet<QString> names;
    for (size_t i = 0; i < p.textureSets.size(); ++i) {
        const QString path = QStringLiteral("textureSets[%1].name").arg(i);
        const QString& name = p.textureSets[i].name;
        if (name.isEmpty())
            errors.push_back({path, QStringLiteral("missing (every texture set needs a name)")});
        else if (names.contains(name))
            errors.push_back({path, QStringLiteral("\"%1\" is used twice").arg(name)});
        names.insert(name);
    }
    return errors;
}

double gridMemoryBytes(const GridSettings& g)
{
    const double n = double(g.voxelsPerBlock);
    const double px = double(g.blocksX) * n + 1, py = double(g.blocksY) * n + 1,
                 pz = double(g.blocksZ) * n + 1;
    // 4 bytes per density sample, plus the mesher's per-row spans (12 bytes per row of samples).
    return px * py * pz * 4.0 + py * pz * 12.0;
}

namespace {

std::optional<QJsonObject> parseDocument(const QByteArray& bytes, std::vector<Diagnostic>& errors)
{
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError) {
        // Report a line and column: that is what an editor shows.
        const QByteArray before = bytes.left(err.offset);
        const qsizetype line = before.count('\n') + 1;
        const qsizetype column = err.offset - (before.lastIndexOf('\n') + 1) + 1;
        errors.push_back(
            {QString(), QStringLiteral("not valid JSON at line %1, column %2: %3%4")
                            .arg(line)
                            .arg(column)
                            .arg(err.errorString(), err.offset >= bytes.size() - 1
                                                        ? QStringLiteral(" (the file looks truncated)")
                                                        : QString())});
        return std::nullopt;
    }
    if (!doc.isObject()) {
        errors.push_back({QString(), QStringLiteral("expected a JSON object at the top level")});
        return std::nullopt;
    }
    return doc.object();
}

// The document read with the sculpt layer's data cut out of its bytes first (core/JsonStringFind.h): Qt
// parses the few kilobytes around it and the layer decodes from the file's own bytes, which its encoded
// form then shares (a 1,000-stroke project: no 21 MB UTF-16 copy of its 10 MB of base64). nullopt when the
// data is not where it is simply found, or when the read has an error or any warning about the layer:
// then the whole document is parsed as it always was (the layer decoded again), so that the diagnostics,
// their JSON line and column included, are that parse's and a damaged layer is kept exactly as the file
// held it. Other warnings are the same either way (the rest of the document is the same).
std::optional<ProjectLoad> parseCut(const QByteArray& bytes, const QString& baseDir, const QStringList& overrides)
{
    static constexpr std::string_view kDataPath[] = {kSculptKey, kSculptDataKey};
    const std::optional<JsonStringSpan> data = findJsonString(bytes, kDataPath);
    if (!data) return std::nullopt;
    QByteArray rest;
    rest.reserve(bytes.size() - data->size);
    rest.append(bytes.constData(), data->begin);
    rest.append(bytes.constData() + data->begin + data->size, bytes.size() - data->begin - data->size);
    std::vector<Diagnostic> errors;
    std::optional<QJsonObject> root = parseDocument(rest, errors);
    if (!root) return std::nullopt;
    for (const QString& o : overrides)
        if (applyOverride(*root, o)) return std::nullopt;
    EncodedSculptLayer cut;
    cut.bytes = bytes;
    cut.begin = data->begin;
    cut.size = data->size;
    ProjectLoad r = readDocument(*root, baseDir, projectParams(), &cut);
    const auto aboutTheLayer = [](const Diagnostic& d) {
        return d.path == QLatin1String(kSculptKey) || d.path.startsWith(QLatin1String(kSculptKey) + QLatin1Char('.'));
    };
    if (!r.errors.empty() || std::any_of(r.warnings.begin(), r.warnings.end(), aboutTheLayer)) return std::nullopt;
    return r;
}

ProjectLoad parseWithOverrides(const QByteArray& bytes, const QString& baseDir, const QStringList& overrides)
{
    if (std::optional<ProjectLoad> cut = parseCut(bytes, baseDir, overrides)) return std::move(*cut);
    ProjectLoad r;
    std::optional<QJsonObject> root = parseDocument(bytes, r.errors);
    if (!root) return r;
    for (const QString& o : overrides)
        if (auto error = applyOverride(*root, o)) r.errors.push_back({QString(), *error});
    if (!r.errors.empty()) return r;
    return readProject(*root, baseDir);
}

} // namespace

ProjectLoad parseProject(const QByteArray& bytes, const QString& baseDir)
{
    return parseWithOverrides(bytes, baseDir, {});
}

ProjectLoad loadProject(const QString& path, const QStringList& overrides)
{
    ProjectLoad r;
    QString error;
    // Only a regular file, and no more of it than a project may hold (/dev/zero, a FIFO: refused at once).
    const auto bytes = readRegularFile(path, kMaxProjectFileBytes, error);
    if (!bytes) {
        r.errors.push_back({QString(), error});
        return r;
    }
    return parseWithOverrides(*bytes, QFileInfo(path).absolutePath(), overrides);
}

} // namespace strata
