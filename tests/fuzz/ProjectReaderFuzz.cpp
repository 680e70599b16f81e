// libFuzzer target: the project reader (parseProject / readProject) and the --set parser (applyOverride).
//
// Input: leading lines that start with "--set " are assignments, as the command line takes them (at most
// kMaxAssignments; the rest of each line, verbatim, is "key=value"); what follows is a project document.
// - No assignments: the document goes through parseProject, as a file on disk does.
// - Assignments: they are applied to the document (when it is a JSON object) and, when the document part
//   is empty, to the bundled default project (:/projects/cascades.strata.json), then readProject reads it,
//   as `strata validate FILE --set K=V` does. An assignment that fails refuses the load, as on the CLI.
//
// parseProject cuts the sculpt layer's data out of the bytes before Qt parses the rest (core/JsonStringFind.h):
// what it reads must be what Qt's parse of the whole document read by readProject gives (loaded or not,
// the same warnings, errors and project), and the string it finds must be the one Qt reads at that path.
//
// Nothing may crash, leak or hit undefined behaviour (the sanitizers), and every project that loads must
// survive a save: bytes1 = projectToBytes(p), p2 = parseProject(bytes1) loads, p2 == p, and
// projectToBytes(p2) == bytes1; saved into another folder it loads as p too; the saved document holds
// every parameter at its key. A violation prints what differs and aborts, so libFuzzer keeps the input.
//
// Run: make fuzz (FUZZ_SECONDS, 600 by default) or make fuzz-ci (a fixed number of runs, in .ci/run).

#include "JsonPath.h"
#include "JsonStringFind.h"
#include "ParamTable.h"
#include "ProjectFile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QtGlobal>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace {

using namespace strata;

constexpr int kMaxAssignments = 8;
// Where fuzzed documents pretend to live (nothing is there: texture paths resolve but find no file), and
// where the bundled default lives (its paths are resources).
const QString kFileDir = QStringLiteral("/strata-fuzz/projects");
const QString kBundledDir = QStringLiteral(":/projects");
// Where a Save As puts it: another branch, one level deeper.
const QString kOtherDir = QStringLiteral("/strata-fuzz/elsewhere/deeper");

[[noreturn]] void fail(const char* what, const QString& detail, const QByteArray& input,
                       const QByteArray& saved)
{
    std::fprintf(stderr, "\nProjectReaderFuzz: %s\n%s\n--- input (%lld bytes)\n%s\n--- saved\n%s\n", what,
                 detail.toLocal8Bit().constData(), static_cast<long long>(input.size()), input.constData(),
                 saved.constData());
    std::abort();
}

QString errorsOf(const ProjectLoad& r)
{
    QStringList lines;
    for (const auto& e : r.errors) lines << e.toString();
    return lines.join(QLatin1Char('\n'));
}

template <class Element>
void listDifferences(const ListDef& list, std::span<const FieldDef<Element>> table,
                     const std::vector<Element>& a, const std::vector<Element>& b, QStringList& out)
{
    const QString key = toQString(list.key);
    if (a.size() != b.size()) {
        out << QStringLiteral("%1: %2 vs %3 elements").arg(key).arg(a.size()).arg(b.size());
        return;
    }
    for (size_t i = 0; i < a.size(); ++i) {
        for (const auto& f : table)
            if (f.get(a[i]) != f.get(b[i]))
                out << QStringLiteral("%1[%2].%3: %4 vs %5")
                           .arg(key)
                           .arg(i)
                           .arg(toQString(f.key), formatValue(f.get(a[i])), formatValue(f.get(b[i])));
        if (a[i].extra != b[i].extra) out << QStringLiteral("%1[%2]: unknown keys differ").arg(key).arg(i);
    }
}

// What differs between two projects, for the failure message.
QString differences(const Project& a, const Project& b)
{
    QStringList out;
    for (const auto& f : projectParams())
        if (f.get(a) != f.get(b))
            out << QStringLiteral("%1: %2 vs %3")
                       .arg(toQString(f.key), formatValue(f.get(a)), formatValue(f.get(b)));
    listDifferences(kPillarList, pillarFields(), a.density.pillars, b.density.pillars, out);
    listDifferences(kOctaveList, octaveFields(), a.density.octaves, b.density.octaves, out);
    listDifferences(kTextureSetList, textureSetFields(), a.textureSets, b.textureSets, out);
    listDifferences(kMaterialPaneList, materialPaneFields(), a.materials.panes, b.materials.panes, out);
    listDifferences(kBookmarkList, bookmarkFields(), a.view.bookmarks, b.view.bookmarks, out);
    if (a.unknownKeys != b.unknownKeys)
        out << QStringLiteral("unknown keys: %1 vs %2")
                   .arg(QString::fromUtf8(QJsonDocument(a.unknownKeys).toJson(QJsonDocument::Compact)),
                        QString::fromUtf8(QJsonDocument(b.unknownKeys).toJson(QJsonDocument::Compact)));
    return out.isEmpty() ? QStringLiteral("(nothing differs that a parameter shows)")
                         : out.join(QLatin1Char('\n'));
}

// Save -> load -> save of a project that loaded from `input`.
void checkRoundTrip(const Project& p, const QString& baseDir, const QByteArray& input)
{
    if (!validateProject(p).empty()) fail("a project that loaded does not validate", QString(), input, {});
    const QByteArray saved = projectToBytes(p, baseDir);
    const ProjectLoad again = parseProject(saved, baseDir);
    if (!again.ok()) fail("the saved project does not load", errorsOf(again), input, saved);
    if (!(*again.project == p))
        fail("the saved project loads as a different project", differences(p, *again.project), input, saved);
    const QByteArray resaved = projectToBytes(*again.project, baseDir);
    if (resaved != saved)
        fail("saving the reloaded project gives different bytes", QString::fromUtf8(resaved), input, saved);

    // Saved into another folder (Save As): the relative paths are rewritten for it, the project is the same.
    const QByteArray moved = projectToBytes(p, kOtherDir);
    const ProjectLoad movedLoad = parseProject(moved, kOtherDir);
    if (!movedLoad.ok()) fail("the project saved elsewhere does not load", errorsOf(movedLoad), input, moved);
    if (!(*movedLoad.project == p))
        fail("the project saved elsewhere loads as a different project", differences(p, *movedLoad.project),
             input, moved);

    // Nothing the writer was asked to write may be dropped (json::set refuses to cross a non-object).
    const QJsonObject doc = QJsonDocument::fromJson(saved).object();
    for (const auto& f : projectParams())
        if (json::get(doc, *json::splitPath(toQString(f.key))).isUndefined())
            fail("the saved document lacks a parameter", toQString(f.key), input, saved);
    const std::pair<const ListDef*, size_t> lists[] = {
        {&kPillarList, p.density.pillars.size()},  {&kOctaveList, p.density.octaves.size()},
        {&kTextureSetList, p.textureSets.size()},  {&kMaterialPaneList, p.materials.panes.size()},
        {&kBookmarkList, p.view.bookmarks.size()},
    };
    for (const auto& [list, count] : lists) {
        const QJsonValue v = json::get(doc, *json::splitPath(toQString(list->key)));
        if (!v.isArray() || size_t(v.toArray().size()) != count)
            fail("the saved document lacks a list or some of its elements", toQString(list->key), input,
                 saved);
    }
}

QString linesOf(const std::vector<Diagnostic>& diagnostics)
{
    QStringList lines;
    for (const auto& d : diagnostics) lines << d.toString();
    return lines.join(QLatin1Char('\n'));
}

// The cut read (parseProject) against the whole one (Qt's parse, then readProject).
void checkAsReadWhole(const ProjectLoad& r, const QByteArray& document, const QByteArray& input)
{
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(document, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) {
        if (r.ok()) fail("a document Qt does not parse as an object loaded", QString(), input, {});
        return;
    }
    static constexpr std::string_view kDataPath[] = {"sculpt", "data"};
    if (const auto span = findJsonString(document, kDataPath)) {
        const QJsonValue v = doc.object().value(QStringLiteral("sculpt")).toObject().value(QStringLiteral("data"));
        if (!v.isString() || v.toString() != QString::fromUtf8(document.mid(span->begin, span->size)))
            fail("the string found at sculpt.data is not the one Qt reads there", QString(), input, {});
    }
    const ProjectLoad whole = readProject(doc.object(), kFileDir);
    if (r.ok() != whole.ok() || linesOf(r.errors) != linesOf(whole.errors))
        fail("the cut read and the whole read disagree on errors", linesOf(r.errors) + "\n---\n" + linesOf(whole.errors),
             input, {});
    if (linesOf(r.warnings) != linesOf(whole.warnings))
        fail("the cut read and the whole read disagree on warnings",
             linesOf(r.warnings) + "\n---\n" + linesOf(whole.warnings), input, {});
    if (r.ok() && !(*r.project == *whole.project))
        fail("the cut read and the whole read give different projects", differences(*r.project, *whole.project), input, {});
}

const QJsonObject& bundledDefault()
{
    static const QJsonObject root = [] {
        QFile f(QStringLiteral(":/projects/cascades.strata.json"));
        if (!f.open(QIODevice::ReadOnly)) {
            std::fprintf(stderr, "ProjectReaderFuzz: the bundled default project is not linked in\n");
            std::abort();
        }
        return QJsonDocument::fromJson(f.readAll()).object();
    }();
    return root;
}

// Applies every assignment as the command line does, then reads; round-trips what loads.
void checkOverrides(QJsonObject root, const QStringList& assignments, const QString& baseDir,
                    const QByteArray& input)
{
    bool refused = false;
    for (const QString& a : assignments)
        if (applyOverride(root, a)) refused = true;
    if (refused) return;
    const ProjectLoad r = readProject(root, baseDir);
    if (r.ok()) checkRoundTrip(*r.project, baseDir, input);
}

} // namespace

// Qt's warnings about what the input names ("Broken filename passed to function" for a path holding a
// NUL, looked up as a texture) would fill the log and slow the run; fatal messages still abort.
extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& message) {
        if (type != QtFatalMsg) return;
        std::fprintf(stderr, "ProjectReaderFuzz: Qt: %s\n", message.toLocal8Bit().constData());
        std::abort();
    });
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray input(reinterpret_cast<const char*>(data), qsizetype(size));

    QStringList assignments;
    qsizetype at = 0;
    while (assignments.size() < kMaxAssignments && input.mid(at, 6) == "--set ") {
        const qsizetype end = input.indexOf('\n', at);
        const qsizetype stop = end < 0 ? input.size() : end;
        assignments << QString::fromUtf8(input.mid(at + 6, stop - at - 6));
        at = end < 0 ? input.size() : end + 1;
    }
    const QByteArray document = input.mid(at);

    if (assignments.isEmpty()) {
        const ProjectLoad r = parseProject(document, kFileDir);
        checkAsReadWhole(r, document, input);
        if (r.ok()) checkRoundTrip(*r.project, kFileDir, input);
        return 0;
    }
    if (document.trimmed().isEmpty()) {
        checkOverrides(bundledDefault(), assignments, kBundledDir, input);
        return 0;
    }
    const QJsonDocument doc = QJsonDocument::fromJson(document);
    if (doc.isObject()) checkOverrides(doc.object(), assignments, kFileDir, input);
    return 0;
}
