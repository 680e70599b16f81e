// Writing project files and applying command-line overrides: ProjectFile.h.

#include "JsonPath.h"
#include "ParamTable.h"
#include "ProjectFile.h"
#include "RegularFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <charconv>
#include <cmath>
#include <cstdlib>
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
    // No folder (the defaults, a test): paths stay as they are in memory, absolute or bundled.
    std::optional<QDir> base;
    if (!baseDir.isEmpty()) base = QDir(QDir(baseDir).absolutePath());
    QJsonObject root = p.unknownKeys;
    root.insert(QStringLiteral("format"), QLatin1String(kProjectFormatName));
    root.insert(QStringLiteral("version"), kProjectFormatVersion);
    // Where the relative paths were written from: a reader that finds a file missing beside the project
    // (an image mailed or moved alone) tries the same relative path from here.
    if (base && !isBundledPath(baseDir)) root.insert(QLatin1String(kSavedFolderKey), base->absolutePath());
    for (const auto& f : projectParams())
        json::set(root, *json::splitPath(toQString(f.key)), toJson(f, p, base));
    json::set(root, *json::splitPath(toQString(kPillarList.key)),
              listToJson(p.density.pillars, pillarFields(), base));
    json::set(root, *json::splitPath(toQString(kOctaveList.key)),
              listToJson(p.density.octaves, octaveFields(), base));
    json::set(root, *json::splitPath(toQString(kTextureSetList.key)),
              listToJson(p.textureSets, textureSetFields(), base));
    json::set(root, *json::splitPath(toQString(kMaterialPaneList.key)),
              listToJson(p.materials.panes, materialPaneFields(), base));
    json::set(root, *json::splitPath(toQString(kBookmarkList.key)),
              listToJson(p.view.bookmarks, bookmarkFields(), base));
    return root;
}

QByteArray projectToBytes(const Project& p, const QString& baseDir)
{
    return QJsonDocument(projectToJson(p, baseDir)).toJson(QJsonDocument::Indented);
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

template <class Owner>
std::optional<ParamType> fieldType(std::span<const FieldDef<Owner>> table, const QString& key)
{
    for (const auto& f : table)
        if (toQString(f.key) == key) return f.type;
    return std::nullopt;
}

std::optional<ParamType> elementFieldType(const ListDef& list, const QString& field)
{
    if (&list == &kPillarList) return fieldType(pillarFields(), field);
    if (&list == &kOctaveList) return fieldType(octaveFields(), field);
    if (&list == &kMaterialPaneList) return fieldType(materialPaneFields(), field);
    if (&list == &kBookmarkList) return fieldType(bookmarkFields(), field);
    return fieldType(textureSetFields(), field);
}

QJsonValue typedValue(ParamType type, const QString& text)
{
    bool ok = false;
    switch (type) {
    case ParamType::Float:
    case ParamType::Int: {
        const double d = text.trimmed().toDouble(&ok);
        return ok ? QJsonValue(d) : QJsonValue(text);
    }
    case ParamType::Bool: {
        const QString t = text.trimmed().toLower();
        if (t == QLatin1String("true") || t == QLatin1String("1") || t == QLatin1String("on")) return true;
        if (t == QLatin1String("false") || t == QLatin1String("0") || t == QLatin1String("off")) return false;
        return text;
    }
    case ParamType::Vec3: {
        QJsonArray a;
        for (const QString& part : text.split(QLatin1Char(','))) a.append(typedValue(ParamType::Float, part));
        return a;
    }
    case ParamType::Enum:
    case ParamType::String:
    case ParamType::Path:
        return text;
    }
    return text;
}

} // namespace

std::optional<QString> applyOverride(QJsonObject& root, const QString& assignment)
{
    const qsizetype eq = assignment.indexOf(QLatin1Char('='));
    if (eq <= 0) return QStringLiteral("--set %1: expected key=value").arg(assignment);
    const QString key = assignment.left(eq).trimmed();
    const QString text = assignment.mid(eq + 1);
    const auto steps = json::splitPath(key);
    if (!steps) return QStringLiteral("--set %1: malformed key").arg(key);

    std::optional<ParamType> type;
    if (const ProjectParam* p = findProjectParam(key.toStdString())) type = p->type;
    // A list element's field: "<list>[i].<field>".
    for (const ListDef* list :
         {&kPillarList, &kOctaveList, &kTextureSetList, &kMaterialPaneList, &kBookmarkList}) {
        if (type || !key.startsWith(toQString(list->key) + QLatin1Char('[')) || steps->size() < 2) continue;
        type = elementFieldType(*list, steps->last());
        if (!type)
            return QStringLiteral("--set %1: %2 has no field '%3'")
                .arg(key, toQString(list->key), steps->last());
        // A list the document leaves out is the default list: index into that.
        const QStringList listSteps = *json::splitPath(toQString(list->key));
        if (json::get(root, listSteps).isUndefined())
            json::set(root, listSteps, json::get(projectToJson(Project::defaults(), QString()), listSteps));
    }
    if (!type) return QStringLiteral("--set %1: unknown parameter (see docs/project-format.md)").arg(key);
    if (!json::set(root, *steps, typedValue(*type, text)))
        return QStringLiteral("--set %1: no such element (lists can grow by one at the end)").arg(key);
    return std::nullopt;
}

} // namespace strata
