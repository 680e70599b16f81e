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

QString RecoveryStore::infoFile() const
{
    return directory_ + QStringLiteral("/autosave.info.json");
}

bool RecoveryStore::lock()
{
    QDir().mkpath(directory_);
    lock_ = std::make_unique<QLockFile>(directory_ + QStringLiteral("/strata.lock"));
    lock_->setStaleLockTime(0); // a lock whose process is gone is stale at once (QLockFile checks the pid)
    return lock_->tryLock(100);
}

std::optional<RecoveredProject> RecoveryStore::pending(QString* error) const
{
    if (!isLocked() || !QFileInfo::exists(recoveryFile())) return std::nullopt;
    QFile info(infoFile());
    QJsonObject meta;
    if (info.open(QIODevice::ReadOnly)) meta = QJsonDocument::fromJson(info.readAll()).object();
    const QString original = meta.value(QStringLiteral("project")).toString();
    const QString base = meta.value(QStringLiteral("baseDir")).toString();
    QFile file(recoveryFile());
    if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
    const ProjectLoad r = parseProject(file.readAll(), base);
    if (!r.ok()) {
        if (error) *error = QStringLiteral("%1: %2").arg(recoveryFile(), r.errors.front().toString());
        return std::nullopt;
    }
    return RecoveredProject{
        *r.project, original,
        QDateTime::fromString(meta.value(QStringLiteral("saved")).toString(), Qt::ISODate)};
}

std::optional<QString> RecoveryStore::write(const Project& project, const QString& originalPath)
{
    if (!isLocked()) return QStringLiteral("another Strata is running; it keeps the recovery file");
    QDir().mkpath(directory_);
    // Paths relative to the project's folder, as its own file would have them.
    const QString base = originalPath.isEmpty() || originalPath.startsWith(QLatin1Char(':'))
                             ? QDir::homePath()
                             : QFileInfo(originalPath).absolutePath();
    const QByteArray bytes = projectToBytes(project, base);
    const QJsonObject meta{{"project", originalPath},
                           {"baseDir", base},
                           {"saved", QDateTime::currentDateTime().toString(Qt::ISODate)}};
    for (const auto& [path, data] :
         {std::pair{recoveryFile(), bytes}, std::pair{infoFile(), QJsonDocument(meta).toJson()}}) {
        QSaveFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(data) != data.size() || !f.commit())
            return QStringLiteral("%1: cannot write the recovery file: %2").arg(path, f.errorString());
    }
    return std::nullopt;
}

void RecoveryStore::discard()
{
    if (!isLocked()) return;
    QFile::remove(recoveryFile());
    QFile::remove(infoFile());
}

void RecoveryStore::close()
{
    discard();
    if (lock_) lock_->unlock();
}

void RecoveryStore::abandonForTest()
{
    if (lock_) lock_->unlock();
}

} // namespace strata::ui
