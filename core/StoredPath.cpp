// Resolving stored texture paths: StoredPath.h.

#include "StoredPath.h"

#include <QDir>
#include <QFileInfo>

namespace strata {
namespace {

// "../../../:/textures/x.png" -> ":/textures/x.png": a resource path that an older writer made relative
// to the project's folder. No real relative path starts with ":/" after its ".." steps.
QString repairedBundledPath(const QString& stored)
{
    qsizetype i = 0;
    while (true) {
        if (stored.mid(i, 3) == QLatin1String("../")) {
            i += 3;
        } else if (stored.mid(i, 2) == QLatin1String("./")) {
            i += 2;
        } else {
            break;
        }
    }
    const QString rest = stored.mid(i);
    return rest.startsWith(QLatin1String(":/")) ? rest : QString();
}

} // namespace

QString resolveStoredPath(const QString& stored, const QString& fileDir, const QString& savedFolder)
{
    if (stored.isEmpty() || isBundledPath(stored)) return stored;
    if (const QString repaired = repairedBundledPath(stored); !repaired.isEmpty()) return repaired;
    if (QDir::isAbsolutePath(stored)) return QDir::cleanPath(stored);
    const QString beside = QDir::cleanPath(QDir(fileDir).absoluteFilePath(stored));
    if (savedFolder.isEmpty() || QFileInfo::exists(beside)) return beside;
    const QString fromSavedFolder = QDir::cleanPath(QDir(savedFolder).absoluteFilePath(stored));
    // Neither exists: name the file where the project now is, as the "missing" warning should.
    return QFileInfo::exists(fromSavedFolder) ? fromSavedFolder : beside;
}

} // namespace strata
