// Reading and replacing files safely: RegularFile.h.

#include "RegularFile.h"

#include "LargeBuffer.h"

#include "StoredPath.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStorageInfo>
#include <QTemporaryFile>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace strata {
namespace {

QString kindOf(mode_t mode)
{
    if (S_ISDIR(mode)) return QStringLiteral("a folder");
    if (S_ISFIFO(mode)) return QStringLiteral("a named pipe (FIFO)");
    if (S_ISCHR(mode) || S_ISBLK(mode)) return QStringLiteral("a device");
    if (S_ISSOCK(mode)) return QStringLiteral("a socket");
    return QStringLiteral("not a regular file");
}

QString mib(qint64 bytes)
{
    return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 1);
}

std::optional<QByteArray> readBundled(const QString& path, qint64 maxBytes, QString& error)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        error = QStringLiteral("cannot open: %1").arg(f.errorString());
        return std::nullopt;
    }
    if (f.size() > maxBytes) {
        error = QStringLiteral("%1 MiB is more than the %2 MiB allowed").arg(mib(f.size()), mib(maxBytes));
        return std::nullopt;
    }
    return f.readAll();
}

} // namespace

std::optional<QByteArray> readRegularFile(const QString& path, qint64 maxBytes, QString& error)
{
    if (isBundledPath(path)) return readBundled(path, maxBytes, error);
    const QByteArray native = QFile::encodeName(path);
    // O_NONBLOCK: opening a FIFO with no writer returns at once instead of waiting for one.
    const int fd = ::open(native.constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        error = QStringLiteral("cannot open: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
        return std::nullopt;
    }
    struct FdCloser {
        int fd;
        ~FdCloser() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        error = QStringLiteral("%1, not a file Strata reads").arg(kindOf(st.st_mode));
        return std::nullopt;
    }
    if (st.st_size > maxBytes) {
        error = QStringLiteral("%1 MiB is more than the %2 MiB allowed").arg(mib(qint64(st.st_size)), mib(maxBytes));
        return std::nullopt;
    }
    // Regular files do not block; reading stops at the cap even if the file grows meanwhile.
    // One byte more than the size, so that the read which finds the end needs no larger buffer (a move
    // would lose the huge pages asked for: a sculpted project is megabytes, core/LargeBuffer.h).
    QByteArray bytes;
    bytes.resize(qsizetype(std::min<qint64>(maxBytes, qint64(st.st_size) + 1)));
    adviseHugePages(bytes.data(), size_t(bytes.size()));
    qint64 done = 0;
    while (true) {
        if (done == bytes.size()) {
            if (done >= maxBytes) break;
            bytes.resize(qsizetype(std::min<qint64>(maxBytes, done + 65536)));
        }
        const ssize_t n = ::read(fd, bytes.data() + done, size_t(bytes.size() - done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            error = QStringLiteral("read failed: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
            return std::nullopt;
        }
        if (n == 0) break;
        done += n;
    }
    bytes.resize(qsizetype(done));
    return bytes;
}

std::optional<QString> checkRegularFile(const QString& path)
{
    if (isBundledPath(path)) return std::nullopt;
    const int fd = ::open(QFile::encodeName(path).constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return QStringLiteral("cannot open: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
    struct stat st {};
    const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    ::close(fd);
    if (regular) return std::nullopt;
    return QStringLiteral("%1, not a file Strata reads").arg(kindOf(st.st_mode));
}

std::optional<QString> checkReplaceable(const QString& path)
{
    struct stat st {};
    // stat follows a symlink: what matters is what writing through it would replace.
    if (::stat(QFile::encodeName(path).constData(), &st) != 0) {
        if (errno == ENOENT) return std::nullopt; // a new file (or a dangling link: replaced by the file)
        return QStringLiteral("%1: cannot check: %2").arg(path, QString::fromLocal8Bit(std::strerror(errno)));
    }
    if (S_ISREG(st.st_mode)) return std::nullopt;
    return QStringLiteral("%1 is %2; Strata writes only over regular files").arg(path, kindOf(st.st_mode));
}

QString replacementTarget(const QString& path)
{
    const QFileInfo info(path);
    if (info.isSymLink() && info.exists() && info.isFile()) return info.canonicalFilePath();
    return info.absoluteFilePath();
}

QString createTemporaryBeside(const QString& path, QString& error)
{
    const QFileInfo info(path);
    const QString suffix = info.suffix().isEmpty() ? QString() : QLatin1Char('.') + info.suffix();
    QTemporaryFile file(info.absoluteDir().filePath(QStringLiteral(".%1.strata-XXXXXX%2").arg(info.completeBaseName(), suffix)));
    file.setAutoRemove(false);
    if (!file.open()) {
        error = QStringLiteral("%1: cannot write in %2: %3").arg(path, info.absolutePath(), file.errorString());
        return QString();
    }
    // QTemporaryFile makes 0600 files; the file it becomes keeps the mode of the one it replaces, or gets
    // what a plain new file would (0666 less the umask), as QSaveFile does.
    struct stat old {};
    mode_t mode;
    if (::stat(QFile::encodeName(path).constData(), &old) == 0 && S_ISREG(old.st_mode)) {
        mode = old.st_mode & 07777;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    ::fchmod(file.handle(), mode);
    return file.fileName();
}

std::optional<QString> replaceWith(const QString& temporary, const QString& target)
{
    if (::rename(QFile::encodeName(temporary).constData(), QFile::encodeName(target).constData()) == 0)
        return std::nullopt;
    const QString why = QString::fromLocal8Bit(std::strerror(errno));
    QFile::remove(temporary);
    return QStringLiteral("%1: cannot move the finished file into place: %2").arg(target, why);
}

QString writeFailureReason(const QString& path, qint64 needed, const QString& fallback)
{
    const QStorageInfo storage(QFileInfo(path).absolutePath());
    if (storage.isValid() && storage.bytesAvailable() < std::max<qint64>(needed, 1))
        return QStringLiteral("the disk is full (%1 bytes free in %2)")
            .arg(storage.bytesAvailable())
            .arg(QFileInfo(path).absolutePath());
    return fallback;
}

std::optional<QString> writeFileAtomically(
    const QString& path, const QByteArray& bytes,
    const std::function<std::optional<QString>(const QString& target)>& beforeReplace)
{
    return writeFileAtomically(
        path, bytes.size(), [&bytes](QIODevice& file) { return file.write(bytes) == bytes.size(); },
        beforeReplace);
}

std::optional<QString> writeFileAtomically(
    const QString& path, qint64 expectedBytes, const std::function<bool(QIODevice& file)>& write,
    const std::function<std::optional<QString>(const QString& target)>& beforeReplace)
{
    if (auto refused = checkReplaceable(path)) return refused;
    const QString target = replacementTarget(path);
    QString error;
    const QString temporary = createTemporaryBeside(target, error);
    if (temporary.isEmpty()) return error;
    QFile file(temporary);
    bool ok = file.open(QIODevice::WriteOnly | QIODevice::Truncate) && write(file) && file.flush();
    // The data must be on disk before the rename makes it the file: a crash right after must not leave
    // an empty "new" file (ext4 delayed allocation).
    ok = ok && ::fsync(file.handle()) == 0;
    const QString why = file.errorString();
    file.close();
    ok = ok && file.error() == QFileDevice::NoError;
    if (!ok) {
        QFile::remove(temporary);
        return QStringLiteral("%1: not written: %2").arg(path, writeFailureReason(target, expectedBytes, why));
    }
    if (beforeReplace)
        if (auto stop = beforeReplace(target)) {
            QFile::remove(temporary);
            return stop;
        }
    return replaceWith(temporary, target);
}

} // namespace strata
