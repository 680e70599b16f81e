#pragma once
// Autosave and crash recovery. A modified project is written every few minutes to a recovery file in the
// application's data folder, never over the project itself. A QLockFile held for the life of the studio
// tells a crash from a second running instance: a recovery file whose lock is free was left by a studio
// that did not exit cleanly, and the next start offers it; a held lock belongs to a running studio, whose
// recovery file is left alone (the second instance autosaves nothing).

#include "Project.h"

#include <QDateTime>
#include <QLockFile>
#include <QString>

#include <memory>
#include <optional>

namespace strata::ui {

struct RecoveredProject {
    Project project;
    QString originalPath; // the file it was edited from; empty for an unsaved project
    // The hex SHA-256 of the original file as the edits started from it (FileOnDisk); empty when not known
    // (an unsaved project, a file that was not there, an autosave of an older Strata).
    QByteArray originalSha256;
    QDateTime saved;
};

class RecoveryStore {
public:
    // `directory` empty: <AppDataLocation>/recovery.
    explicit RecoveryStore(QString directory = {});
    ~RecoveryStore();

    // Takes the instance lock; false when another running Strata holds it.
    bool lock();
    bool isLocked() const { return lock_ && lock_->isLocked(); }
    // What a studio that did not exit cleanly left (only with the lock held). A recovery file that no
    // longer reads is reported in `error` and not offered.
    std::optional<RecoveredProject> pending(QString* error = nullptr) const;
    // Writes atomically (QSaveFile); nullopt on success, else the reason naming the file. `originalSha256`:
    // what the original file held when the edits started, so a restore can tell whether it changed since.
    std::optional<QString> write(const Project& project, const QString& originalPath,
                                 const QByteArray& originalSha256 = {});
    // The work is saved or deliberately dropped: nothing to recover.
    void discard();
    // A clean exit: no recovery file stays behind, the lock goes.
    void close();
    // Lets go of the lock and keeps the recovery file (an exit that left unsaved work).
    void release();
    // Tests: let go of the lock as a crash would, leaving the recovery file.
    void abandonForTest() { release(); }

    QString recoveryFile() const;

private:
    QString directory_;
    std::unique_ptr<QLockFile> lock_;
};

} // namespace strata::ui
