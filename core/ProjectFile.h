#pragma once
// Reading, validating and writing project files (JSON). The format is documented in
// docs/project-format.md, which tests check against ParamTable.
//
// Error policy: nothing here throws or crashes on bad input; every problem becomes a Diagnostic that
// names the JSON path and what was expected, and loading reports all of them, not the first.

#include "ParamTable.h"
#include "Project.h"
#include "StoredPath.h"

#include <QByteArray>
#include <QJsonObject>
#include <QLatin1StringView>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace strata {

inline constexpr const char* kProjectFormatName = "strata-project";
inline constexpr int kProjectFormatVersion = 1;
// The largest density grid a project may have, whatever the machine: a format limit that keeps every
// sample index in 32 bits on the GPU. What a build may use on this machine is core/BuildBudget.h's.
inline constexpr double kGridMemoryBudgetBytes = 4.0 * 1024 * 1024 * 1024;
// Project files are small; anything larger is not one.
inline constexpr qint64 kMaxProjectFileBytes = 64 * 1024 * 1024;

struct Diagnostic {
    QString path;    // JSON path ("density.pillars[2].x"), empty for the whole file
    QString message; // what was expected and what was found
    QString toString() const { return path.isEmpty() ? message : path + QStringLiteral(": ") + message; }
};

struct ProjectLoad {
    std::optional<Project> project; // set when there are no errors
    std::vector<Diagnostic> errors;
    std::vector<Diagnostic> warnings; // unknown keys (kept on save), dangling texture-set names
    bool ok() const { return project.has_value(); }
};

// Reads and validates a project file, after applying command-line overrides ("key=value", see
// applyOverride) to the document. Relative texture paths resolve against the file's folder.
ProjectLoad loadProject(const QString& path, const QStringList& overrides = {});
// The same from bytes already read (an image's metadata, a test); baseDir resolves relative paths.
ProjectLoad parseProject(const QByteArray& json, const QString& baseDir);
// The same from a parsed document (after command-line overrides were applied to it).
ProjectLoad readProject(const QJsonObject& root, const QString& baseDir);
// The same over another table of scalars than projectParams() (tests/core/OneRowTest.cpp: a throwaway row).
ProjectLoad readProject(const QJsonObject& root, const QString& baseDir, std::span<const ProjectParam> table);

// Checks of the whole project beyond each field's type and range: bounds, layer counts, memory budget.
std::vector<Diagnostic> validateProject(const Project& project);
// Bytes the density grid and mesher scratch of these grid settings need.
double gridMemoryBytes(const GridSettings& grid);

// The document, with texture paths relative to baseDir and unknown keys as they were read.
QJsonObject projectToJson(const Project& project, const QString& baseDir);
QJsonObject projectToJson(const Project& project, const QString& baseDir,
                          std::span<const ProjectParam> table);
QByteArray projectToBytes(const Project& project, const QString& baseDir);
// The same inside a document of the caller's: `outer` with the project's document as its member `member`
// (the recovery file's "document"), written as Qt writes it, the sculpt layer spliced in alike.
QByteArray projectToBytesWithin(QJsonObject outer, QLatin1StringView member, const Project& project,
                                const QString& baseDir);

// Validates, then writes atomically (QSaveFile), keeping the previous file as PATH.bak. On any failure
// the old file is left byte-identical. nullopt on success, otherwise a message naming the file.
std::optional<QString> saveProject(const Project& project, const QString& path);

// Applies "key=value" (a ParamTable key, or a list element's field as "density.pillars[1].x") to a
// document before readProject validates it. The value is typed by the table ("0.5", "true", "cascades",
// "1,2,3"); an unknown key, a malformed assignment or a missing list element is an error.
std::optional<QString> applyOverride(QJsonObject& root, const QString& assignment);
std::optional<QString> applyOverride(QJsonObject& root, const QString& assignment,
                                     std::span<const ProjectParam> table);

} // namespace strata
