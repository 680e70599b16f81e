// FileOnDisk: a file another program changed is told from one it did not, by its bytes, whatever its size
// and time say; a deleted one, a folder or a FIFO in its place are named, never waited on.

#include "FileOnDisk.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace strata {
namespace {

constexpr qint64 kCap = 1024 * 1024;
using Change = FileOnDisk::Change;

void writeAll(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    ASSERT_EQ(f.write(bytes), bytes.size());
}

// Sets the file's modification time back to `when`, as `cp -p` or `tar x` would.
void setModified(const QString& path, const QDateTime& when)
{
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadWrite));
    ASSERT_TRUE(f.setFileTime(when, QFileDevice::FileModificationTime));
}

TEST(FileOnDisk, nothingTrackedIsNeverAChange)
{
    FileOnDisk none;
    EXPECT_FALSE(none.isTracked());
    EXPECT_EQ(none.check(), Change::Unchanged);
    EXPECT_EQ(none.quickCheck(), Change::Unchanged);
    EXPECT_FALSE(none.isFile(QStringLiteral("/tmp/x")));
}

TEST(FileOnDisk, theSameBytesAreUnchangedAndOthersOfTheSameSizeAndTimeAreNot)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.strata.json"));
    writeAll(path, "{\"radius\": 0.8}");
    const QDateTime when = QFileInfo(path).lastModified();
    FileOnDisk f = FileOnDisk::read(path, kCap);
    EXPECT_TRUE(f.existed());
    EXPECT_EQ(f.hash(), FileOnDisk::hashOf("{\"radius\": 0.8}"));
    EXPECT_EQ(f.check(), Change::Unchanged);
    EXPECT_EQ(f.quickCheck(), Change::Unchanged);

    // Another program writes other bytes of the same length and the time comes back: only the hash tells.
    writeAll(path, "{\"radius\": 0.6}");
    setModified(path, when);
    ASSERT_EQ(QFileInfo(path).lastModified(), when);
    EXPECT_EQ(f.check(), Change::Modified);

    // Rewritten with the bytes recorded (a touch, a save of the same project): no change.
    writeAll(path, "{\"radius\": 0.8}");
    setModified(path, when.addSecs(5));
    EXPECT_EQ(f.check(), Change::Unchanged);
    EXPECT_EQ(f.quickCheck(), Change::Unchanged); // and the new time is remembered

    writeAll(path, "{\"radius\": 0.75}"); // another size: the quick check sees it from the stat
    EXPECT_EQ(f.quickCheck(), Change::Modified);
    EXPECT_EQ(f.check(), Change::Modified);
}

TEST(FileOnDisk, writtenBytesAreWhatTheNextCheckExpects)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.strata.json"));
    writeAll(path, "ours");
    FileOnDisk f = FileOnDisk::written(path, "ours", kCap);
    EXPECT_EQ(f.check(), Change::Unchanged);
    EXPECT_EQ(f.quickCheck(), Change::Unchanged);
    EXPECT_TRUE(f.isFile(path));
    EXPECT_TRUE(f.isFile(QDir(dir.path()).filePath(QStringLiteral("./p.strata.json"))));
    EXPECT_FALSE(f.isFile(dir.filePath(QStringLiteral("other.strata.json"))));
    // Through a link to it: the same file.
    const QString link = dir.filePath(QStringLiteral("link.strata.json"));
    ASSERT_TRUE(QFile::link(path, link));
    EXPECT_TRUE(f.isFile(link));

    // Replaced by rename, as every careful writer saves (a new inode): the bytes still decide.
    const QString staged = dir.filePath(QStringLiteral(".staged"));
    writeAll(staged, "ours");
    ASSERT_TRUE(::rename(QFile::encodeName(staged).constData(), QFile::encodeName(path).constData()) == 0);
    EXPECT_EQ(f.check(), Change::Unchanged);
    writeAll(staged, "them");
    ASSERT_TRUE(::rename(QFile::encodeName(staged).constData(), QFile::encodeName(path).constData()) == 0);
    EXPECT_EQ(f.check(), Change::Modified);
}

TEST(FileOnDisk, deletedCreatedAndNotAFileAnyMore)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.strata.json"));
    writeAll(path, "ours");
    FileOnDisk f = FileOnDisk::read(path, kCap);
    ASSERT_TRUE(QFile::remove(path));
    EXPECT_EQ(f.check(), Change::Deleted);
    EXPECT_EQ(f.quickCheck(), Change::Deleted);

    // A folder or a FIFO where the file was: changed, and answered at once (a FIFO is not read).
    ASSERT_TRUE(QDir(dir.path()).mkdir(QStringLiteral("p.strata.json")));
    EXPECT_EQ(f.check(), Change::Modified);
    ASSERT_TRUE(QDir(dir.path()).rmdir(QStringLiteral("p.strata.json")));
    ASSERT_EQ(::mkfifo(QFile::encodeName(path).constData(), 0600), 0);
    EXPECT_EQ(f.check(), Change::Modified);
    ASSERT_TRUE(QFile::remove(path));

    // Bigger than the cap: not the file recorded.
    writeAll(path, QByteArray(kCap + 1, 'x'));
    EXPECT_EQ(f.check(), Change::Modified);
    ASSERT_TRUE(QFile::remove(path));

    // Absent when recorded, there now: someone created it.
    FileOnDisk absent = FileOnDisk::read(path, kCap);
    EXPECT_TRUE(absent.isTracked());
    EXPECT_FALSE(absent.existed());
    EXPECT_EQ(absent.check(), Change::Unchanged);
    writeAll(path, "them");
    EXPECT_EQ(absent.check(), Change::Modified);
}

TEST(FileOnDisk, onlyTheHashKnownIsCheckedByReading)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.strata.json"));
    writeAll(path, "ours");
    // No size or time recorded: even the quick check reads the file.
    EXPECT_EQ(FileOnDisk::withHash(path, FileOnDisk::hashOf("ours"), kCap).quickCheck(), Change::Unchanged);
    EXPECT_EQ(FileOnDisk::withHash(path, FileOnDisk::hashOf("them"), kCap).quickCheck(), Change::Modified);
    EXPECT_EQ(FileOnDisk::withHash(path, QByteArray(), kCap).check(), Change::Modified); // was not there
}

} // namespace
} // namespace strata
