#include "RecoveryStore.h"

#include "ProjectFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QStandardPaths>

namespace strata::ui {

RecoveryStore::RecoveryStore(QString directory)
    : directory_(directory.isEmpty() ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                                           QStringLiteral("/recovery")
                                     : std::move(directory))
{
}

RecoveryStore::~RecoveryStore() = default; // a lock still held is released by QLockFile (the file stays)

QString RecoveryStore::recoveryFile() const
{
    return directory_ + QStringLiteral("/autosave.strata.json");
}

bool RecoveryStore::lock()
{
    QDir().mkpath(directory_);
    lock_ = std::make_unique<QLockFile>(directory_ + QStringLiteral("/strata.lock"));
    lock_->setStaleLockTime(0); // a lock whose process is gone is stale at once (QLockFile checks the pid)
    return lock_->tryLock(100);
}

// The recovery file is one JSON document, so a crash mid-write can never pair a project with another
// project's folder: {"strataRecovery": 1, "project": original path, "projectSha256": what that file held
// (optional), "baseDir": ..., "saved": ..., "document": the project as its own file would hold it}.
std::optional<RecoveredProject> RecoveryStore::pending(QString* error) const
{
    if (!isLocked() || !QFileInfo::exists(recoveryFile())) return std::nullopt;
    QFile file(recoveryFile());
    if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
    const QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
    const ProjectLoad r = readProject(root.value(QStringLiteral("document")).toObject(),
                                      root.value(QStringLiteral("baseDir")).toString());
    if (!r.ok()) {
        if (error)
            *error =
                QStringLiteral("%1: %2").arg(recoveryFile(), r.errors.empty() ? QStringLiteral("unreadable")
                                                                              : r.errors.front().toString());
        return std::nullopt;
    }
    return RecoveredProject{
        *r.project, root.value(QStringLiteral("project")).toString(),
        root.value(QStringLiteral("projectSha256")).toString().toLatin1(),
        QDateTime::fromString(root.value(QStringLiteral("saved")).toString(), Qt::ISODate)};
}

std::optional<QString> RecoveryStore::write(const Project& project, const QString& originalPath,
                                            const QByteArray& originalSha256)
{
    if (!isLocked()) return QStringLiteral("another Strata is running; it keeps the recovery file");
    QDir().mkpath(directory_);
    // Paths relative to the project's folder, as its own file would have them.
    const QString base = originalPath.isEmpty() || originalPath.startsWith(QLatin1Char(':'))
                             ? QDir::homePath()
                             : QFileInfo(originalPath).absolutePath();
    QJsonObject root{{"strataRecovery", 1},
                     {"project", originalPath},
                     {"baseDir", base},
                     {"saved", QDateTime::currentDateTime().toString(Qt::ISODate)}};
    if (!originalSha256.isEmpty())
        root.insert(QStringLiteral("projectSha256"), QString::fromLatin1(originalSha256));
    // The sculpt layer's megabytes spliced in, not taken through Qt's JSON: this runs on the GUI thread.
    const QByteArray bytes = projectToBytesWithin(root, QLatin1StringView("document"), project, base);
    QSaveFile f(recoveryFile());
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
        return QStringLiteral("%1: cannot write the recovery file: %2").arg(recoveryFile(), f.errorString());
    return std::nullopt;
}

void RecoveryStore::discard()
{
    if (!isLocked()) return;
    QFile::remove(recoveryFile());
}

void RecoveryStore::close()
{
    discard();
    if (lock_) lock_->unlock();
}

void RecoveryStore::release()
{
    if (lock_) lock_->unlock();
}

} // namespace strata::ui
