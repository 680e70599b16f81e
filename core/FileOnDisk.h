#pragma once
// What a file held when Strata last read or wrote it, to tell later whether another program (a second
// studio, a text editor, a git checkout) changed it before Strata writes over it.
//
// The bytes decide: a SHA-256 of what was read or written is compared with the file as it is now.
// Size and modification time alone cannot: a second studio can write another project of the same size
// within the file system's time resolution, and `cp -p`, `rsync -t` or `tar x` set an old time on new
// bytes. They only let the quick check (run whenever the window regains focus) skip reading a file that
// has not been touched since; a check before a write always reads the file.

#include <QByteArray>
#include <QDateTime>
#include <QString>

namespace strata {

class FileOnDisk {
public:
    enum class Change {
        Unchanged, // the same bytes (or not tracked)
        Modified,  // other bytes, or no longer a regular file Strata can read, or created since
        Deleted,   // gone (deleted or moved away)
    };

    // Tracks nothing: every check says Unchanged.
    FileOnDisk() = default;
    // The file at `path` as it is now, read whole (at most `maxBytes`; a file that is missing, bigger or not
    // a regular file is recorded as absent). Taken before the caller reads the file itself, so a write in
    // between is seen as a change later, never missed.
    static FileOnDisk read(const QString& path, qint64 maxBytes);
    // `bytes` were just written to `path` by this process.
    static FileOnDisk written(const QString& path, const QByteArray& bytes, qint64 maxBytes);
    // Only the hash of what the file held is known (kept in an autosave): every check reads the file.
    static FileOnDisk withHash(const QString& path, const QByteArray& sha256Hex, qint64 maxBytes);
    // The hex SHA-256 that hash() holds for these bytes.
    static QByteArray hashOf(const QByteArray& bytes);

    bool isTracked() const { return !path_.isEmpty(); }
    // The absolute path tracked; empty when none.
    const QString& path() const { return path_; }
    // Whether `path` names the tracked file (the same absolute path, or the same file through a link).
    bool isFile(const QString& path) const;
    bool existed() const { return existed_; }
    // The hex SHA-256 of the bytes recorded; empty when the file did not exist.
    const QByteArray& hash() const { return hash_; }

    // Reads the file and compares its bytes with the ones recorded.
    Change check() const;
    // As check(), but a file whose size and modification time are still the recorded ones counts as
    // unchanged without being read; a touched file whose bytes are the same updates the recorded time, so
    // the next quick check reads nothing. For frequent checks only, never before a write.
    Change quickCheck();

private:
    QString path_;
    qint64 maxBytes_ = 0;
    bool existed_ = false;
    QByteArray hash_;    // hex SHA-256 of the bytes; empty when the file did not exist
    qint64 size_ = -1;   // as stat reported it; -1 when not known
    QDateTime modified_; // invalid when not known
};

} // namespace strata
