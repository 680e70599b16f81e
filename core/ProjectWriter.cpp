// Writing project files and applying command-line overrides: ProjectFile.h.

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

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <unistd.h>

namespace strata {
namespace {

// Model values are floats; write the shortest decimal that reads back as the same float ("0.8", not
// "0.800000011920929"), so project files stay readable and diff cleanly.
QJsonValue number(double d)
{
    if (!std::isfinite(d)) return QJsonValue(d); // written as null: the round-trip check refuses it
    const float f = float(d);
    if (double(f) != d) return QJsonValue(d);
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, f);
    *res.ptr = '\0';
    return QJsonValue(std::strtod(buf, nullptr));
}

// Bundled images (Qt resources, ":/...") are the same in every build wherever the project goes: kept
// verbatim, never made relative to a folder. Files are stored relative to the folder written against,
// unless that relative path would read back as something else: a file or folder whose name starts with
// ':' ("/proj/:x" is ":x" from /proj, a bundled path; "/:/x" is "../:/x", an older build's corrupted
// bundled path) is stored absolute.
QString storedPath(const QString& path, const std::optional<QDir>& base)
{
    if (path.isEmpty() || isBundledPath(path) || !base) return path;
    const QString relative = base->relativeFilePath(path);
    if (resolveStoredPath(relative, base->absolutePath(), QString()) !=
        QDir::cleanPath(base->absoluteFilePath(path)))
        return path;
    return relative;
}

template <class Owner> QJsonValue toJson(const FieldDef<Owner>& f, const Owner& o, const std::optional<QDir>& base)
{
    const ParamValue v = f.get(o);
    switch (f.type) {
    case ParamType::Float:
    case ParamType::Int:
        return number(std::get<double>(v));
    case ParamType::Bool:
        return std::get<bool>(v);
    case ParamType::Vec3: {
        const auto c = std::get<glm::dvec3>(v);
        return QJsonArray{number(c.x), number(c.y), number(c.z)};
    }
    case ParamType::Path:
        return storedPath(std::get<QString>(v), base);
    case ParamType::Enum:
    case ParamType::String:
        return std::get<QString>(v);
    }
    return {};
}

template <class Element>
QJsonArray listToJson(const std::vector<Element>& list, std::span<const FieldDef<Element>> table,
                      const std::optional<QDir>& base)
{
    QJsonArray a;
    for (const Element& e : list) {
        QJsonObject o = e.extra;
        for (const auto& f : table) json::set(o, *json::splitPath(toQString(f.key)), toJson(f, e, base));
        a.append(o);
    }
    return a;
}

} // namespace

QJsonObject projectToJson(const Project& p, const QString& baseDir)
{
    return projectToJson(p, baseDir, projectParams());
}

namespace {

// The document but for the sculpt layer.
QJsonObject procedureToJson(const Project& p, const QString& baseDir, std::span<const ProjectParam> table)
{
    // No folder (the defaults, a test): paths stay as they are in memory, absolute or bundled.
    std::optional<QDir> base;
    if (!baseDir.isEmpty()) base = QDir(QDir(baseDir).absolutePath());
    QJsonObject root = p.unknownKeys;
    root.insert(QStringLiteral("format"), QLatin1String(kProjectFormatName));
    root.insert(QStringLiteral("version"), kProjectFormatVersion);
    // Where the relative paths were written from: a reader that finds a file missing beside the project
    // (an image mailed or moved alone) tries the same relative path from here.
    if (base && !isBundledPath(baseDir)) root.insert(QLatin1String(kSavedFolderKey), base->absolutePath());
    for (const auto& f : table) json::set(root, *json::splitPath(toQString(f.key)), toJson(f, p, base));
    forEachList([&](const auto& list) {
        json::set(root, *json::splitPath(toQString(list.def.key)), listToJson(list.in(p), list.fields, base));
    });
    return root;
}

} // namespace

QJsonObject projectToJson(const Project& p, const QString& baseDir, std::span<const ProjectParam> table)
{
    QJsonObject root = procedureToJson(p, baseDir, table);
    // An empty layer writes nothing (a layer read damaged is in the unknown keys, kept as it was).
    if (!p.sculpt.empty()) root.insert(QLatin1String(kSculptKey), sculptLayerToJson(p.sculpt.layer));
    return root;
}

// The layer's data is spliced into the bytes Qt writes around an empty "data" (core/JsonStringFind.h):
// the same bytes as the document written whole (tests/core/ProjectCutTest.cpp), without taking its
// megabytes of base64 through a QString and back to UTF-8.
QByteArray projectToBytes(const Project& p, const QString& baseDir)
{
    return projectToBytesWithin({}, {}, p, baseDir);
}

QByteArray projectToBytesWithin(QJsonObject outer, QLatin1StringView member, const Project& p, const QString& baseDir)
{
    QJsonObject document = procedureToJson(p, baseDir, projectParams());
    const auto written = [&] {
        if (member.isEmpty()) return QJsonDocument(document).toJson(QJsonDocument::Indented);
        outer.insert(member, document);
        return QJsonDocument(outer).toJson(QJsonDocument::Indented);
    };
    if (p.sculpt.empty()) return written();
    const EncodedSculptLayer layer = encodedSculptLayer(p.sculpt.layer);
    QJsonObject sculpt = layer.header;
    sculpt.insert(QLatin1String(kSculptDataKey), QString());
    document.insert(QLatin1String(kSculptKey), sculpt);
    const QByteArray around = written();
    const std::string_view project[] = {std::string_view(member.data(), size_t(member.size())), kSculptKey, kSculptDataKey};
    const std::optional<JsonStringSpan> empty =
        findJsonString(around, member.isEmpty() ? std::span(project).subspan(1) : std::span(project));
    // Qt writes keys unescaped and each once, so this always finds it; if it ever did not, the document
    // written whole is the same file.
    if (!empty || empty->size != 0) {
        document.insert(QLatin1String(kSculptKey), layer.toJson());
        return written();
    }
    QByteArray bytes;
    bytes.reserve(around.size() + layer.size);
    bytes.append(around.constData(), empty->begin);
    bytes.append(layer.data());
    bytes.append(around.constData() + empty->begin, around.size() - empty->begin);
    return bytes;
}

std::optional<QString> saveProject(const Project& p, const QString& path)
{
    const QString dir = QFileInfo(path).absolutePath();
    const QByteArray bytes = projectToBytes(p, dir);
    // Read back what would be written with the reader itself: the file on disk is always one that loads.
    const ProjectLoad check = parseProject(bytes, dir);
    if (!check.ok()) {
        QStringList problems;
        for (const auto& e : check.errors) problems << e.toString();
        return QStringLiteral("%1: not saved, the project is invalid: %2")
            .arg(path, problems.join(QStringLiteral("; ")));
    }
    // One size rule for reading, embedding and saving: what is written here must load again.
    if (bytes.size() > kMaxProjectFileBytes)
        return QStringLiteral("%1: not saved: the project would be %2 MiB, more than the %3 MiB a project file "
                              "may hold")
            .arg(path)
            .arg(double(bytes.size()) / (1024.0 * 1024.0), 0, 'f', 1)
            .arg(kMaxProjectFileBytes / (1024 * 1024));
    // The previous file becomes NAME.bak just before the new one replaces it: linked (or copied) to a
    // temporary name and renamed over the old backup, so the project file and the .bak are each always
    // whole, whenever the process dies.
    auto keepBackup = [](const QString& target) -> std::optional<QString> {
        if (!QFileInfo(target).isFile()) return std::nullopt;
        const QString backup = target + QStringLiteral(".bak");
        if (auto refused = checkReplaceable(backup)) return QStringLiteral("not saved: %1").arg(*refused);
        QString error;
        const QString staged = createTemporaryBeside(backup, error);
        if (staged.isEmpty()) return QStringLiteral("%1: not saved: %2").arg(target, error);
        QFile::remove(staged);
        const bool linked = ::link(QFile::encodeName(target).constData(), QFile::encodeName(staged).constData()) == 0 ||
                               QFile::copy(target, staged);
        if (!linked)
            return QStringLiteral("%1: not saved: cannot keep the previous version as %2 (%3)")
                .arg(target, backup, writeFailureReason(backup, QFileInfo(target).size(), QStringLiteral("copy failed")));
        if (auto e = replaceWith(staged, backup)) return QStringLiteral("not saved: %1").arg(*e);
        return std::nullopt;
    };
    if (auto e = writeFileAtomically(path, bytes, keepBackup)) return e;
    return std::nullopt;
}

namespace {

// A parsed value as the document holds it (the reader checks it again, as it checks the whole file).
QJsonValue jsonOf(const ParamValue& v)
{
    if (const double* d = std::get_if<double>(&v)) return *d;
    if (const bool* b = std::get_if<bool>(&v)) return *b;
    if (const QString* s = std::get_if<QString>(&v)) return *s;
    const auto& c = std::get<glm::dvec3>(v);
    return QJsonArray{c.x, c.y, c.z};
}

template <class Owner>
const FieldDef<Owner>* findField(std::span<const FieldDef<Owner>> table, const QString& key)
{
    for (const auto& f : table)
        if (toQString(f.key) == key) return &f;
    return nullptr;
}

} // namespace

std::optional<QString> applyOverride(QJsonObject& root, const QString& assignment)
{
    return applyOverride(root, assignment, projectParams());
}

std::optional<QString> applyOverride(QJsonObject& root, const QString& assignment,
                                     std::span<const ProjectParam> table)
{
    const qsizetype eq = assignment.indexOf(QLatin1Char('='));
    if (eq <= 0) return QStringLiteral("--set %1: expected key=value").arg(assignment);
    const QString key = assignment.left(eq).trimmed();
    const QString text = assignment.mid(eq + 1);
    const auto steps = json::splitPath(key);
    if (!steps) return QStringLiteral("--set %1: malformed key").arg(key);

    std::optional<ParsedParam> parsed;
    if (const ProjectParam* p = findField(table, key)) parsed = parseParamText(*p, key, text);
    // A list element's field: "<list>[i].<field>".
    std::optional<QString> refused;
    forEachList([&](const auto& list) {
        const QString listKey = toQString(list.def.key);
        if (parsed || refused || !key.startsWith(listKey + QLatin1Char('[')) || steps->size() < 2) return;
        const auto* f = findField(list.fields, steps->last());
        if (!f) {
            refused = QStringLiteral("--set %1: %2 has no field '%3'").arg(key, listKey, steps->last());
            return;
        }
        parsed = parseParamText(*f, key, text);
        // A list the document leaves out is the default list: index into that.
        const QStringList listSteps = *json::splitPath(listKey);
        if (json::get(root, listSteps).isUndefined())
            json::set(root, listSteps, json::get(projectToJson(Project::defaults(), QString()), listSteps));
    });
    if (refused) return refused;
    if (!parsed) return QStringLiteral("--set %1: unknown parameter (see docs/project-format.md)").arg(key);
    if (!parsed->value) return parsed->error;
    if (!json::set(root, *steps, jsonOf(*parsed->value)))
        return QStringLiteral("--set %1: no such element (lists can grow by one at the end)").arg(key);
    return std::nullopt;
}

} // namespace strata
