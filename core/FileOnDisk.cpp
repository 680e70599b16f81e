// Telling whether another program changed a file since Strata read or wrote it: FileOnDisk.h.

#include "FileOnDisk.h"

#include "RegularFile.h"

#include <QCryptographicHash>
#include <QFileInfo>

namespace strata {
namespace {

QString absolute(const QString& path)
{
    return QFileInfo(path).absoluteFilePath();
}

// What stat says now (symlinks followed); exists false when there is nothing at the path.
struct Stat {
    bool exists = false;
    qint64 size = -1;
    QDateTime modified;
};

Stat statOf(const QString& path)
{
    const QFileInfo info(path); // a fresh QFileInfo: nothing cached
    if (!info.exists()) return {};
    return {true, info.size(), info.lastModified()};
}

} // namespace

QByteArray FileOnDisk::hashOf(const QByteArray& bytes)
{
    return QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex();
}

FileOnDisk FileOnDisk::read(const QString& path, qint64 maxBytes)
{
    FileOnDisk f;
    f.path_ = absolute(path);
    f.maxBytes_ = maxBytes;
    // Stat first: a write between the stat and the read leaves an old time beside new bytes, which the
    // quick check reads again (the other order would pair the new time with old bytes and miss the write).
    const Stat st = statOf(f.path_);
    QString error;
    const auto bytes = readRegularFile(f.path_, maxBytes, error);
    if (!bytes) return f; // absent, or nothing Strata would read: recorded as absent
    f.existed_ = true;
    f.hash_ = hashOf(*bytes);
    if (st.exists && st.size == bytes->size()) {
        f.size_ = st.size;
        f.modified_ = st.modified;
    }
    return f;
}

FileOnDisk FileOnDisk::written(const QString& path, const QByteArray& bytes, qint64 maxBytes)
{
    FileOnDisk f;
    f.path_ = absolute(path);
    f.maxBytes_ = maxBytes;
    f.existed_ = true;
    f.hash_ = hashOf(bytes);
    // The time is the one our write left, unless someone wrote after it already (then the size may tell,
    // and the quick check reads the file again).
    const Stat st = statOf(f.path_);
    if (st.exists && st.size == bytes.size()) {
        f.size_ = st.size;
        f.modified_ = st.modified;
    }
    return f;
}

FileOnDisk FileOnDisk::withHash(const QString& path, const QByteArray& sha256Hex, qint64 maxBytes)
{
    FileOnDisk f;
    f.path_ = absolute(path);
    f.maxBytes_ = maxBytes;
    f.existed_ = !sha256Hex.isEmpty();
    f.hash_ = sha256Hex;
    return f;
}

bool FileOnDisk::isFile(const QString& path) const
{
    if (!isTracked() || path.isEmpty()) return false;
    if (absolute(path) == path_) return true;
    const QString a = QFileInfo(path).canonicalFilePath();
    return !a.isEmpty() && a == QFileInfo(path_).canonicalFilePath();
}

FileOnDisk::Change FileOnDisk::check() const
{
    if (!isTracked()) return Change::Unchanged;
    const Stat st = statOf(path_);
    if (!st.exists) return existed_ ? Change::Deleted : Change::Unchanged;
    if (!existed_) return Change::Modified; // created since
    if (size_ >= 0 && st.size != size_) return Change::Modified;
    QString error;
    const auto bytes = readRegularFile(path_, maxBytes_, error);
    // A folder, a FIFO or a file too big now: not what was written, whatever it is.
    if (!bytes) return Change::Modified;
    return hashOf(*bytes) == hash_ ? Change::Unchanged : Change::Modified;
}

FileOnDisk::Change FileOnDisk::quickCheck()
{
    if (!isTracked()) return Change::Unchanged;
    const Stat st = statOf(path_);
    if (existed_ && st.exists && size_ >= 0 && modified_.isValid() && st.size == size_ &&
        st.modified == modified_)
        return Change::Unchanged;
    const Change change = check();
    if (change == Change::Unchanged && st.exists) {
        size_ = st.size;
        modified_ = st.modified;
    }
    return change;
}

} // namespace strata
