#pragma once
// Reading and replacing files without being fooled by what a path names. Every file Strata reads
// (projects, images that carry one, textures) comes through readRegularFile; every file it writes
// (projects, images, meshes) goes through a temporary beside the target and replaceWith.
//
// What this guards against (each seen in a test): /dev/zero or /dev/urandom named as a project (a read
// that never ends), a FIFO (an open that never returns), a symlink to either, an output path that is a
// symlink to a device node (replaced by a regular file), concurrent writers to one output (temporary
// names colliding), a full disk (a truncated file reported as written).

#include <QByteArray>
#include <QIODevice>
#include <QString>

#include <functional>
#include <optional>

namespace strata {

// The whole file at `path` if it is a regular file (symlinks followed) of at most `maxBytes`; otherwise
// nullopt and `error` says why (without the path: the caller names the file as its messages do). The file is opened without blocking and checked on the
// open descriptor, so a FIFO or device is refused without waiting on it. Qt resources (":/...") read too.
std::optional<QByteArray> readRegularFile(const QString& path, qint64 maxBytes, QString& error);

// Why `path` is not a regular file Strata may open (checked on a descriptor opened without blocking, as
// readRegularFile does), or nullopt when it is one: for readers that open the file themselves (OIIO).
std::optional<QString> checkRegularFile(const QString& path);

// Whether `path` may be written over: it does not exist, or is a regular file (or a symlink to one).
// Otherwise a message naming it ("a device", "a folder", ...).
std::optional<QString> checkReplaceable(const QString& path);

// The path that writing `path` should replace: `path` itself, or the regular file a symlink names (the
// link stays a link).
QString replacementTarget(const QString& path);

// A new, uniquely named empty file beside `path` ("DIR/.NAME.strata-XXXXXX.EXT", keeping the extension
// writers choose their format by); empty with `error` set when the folder is not writable.
QString createTemporaryBeside(const QString& path, QString& error);

// Moves `temporary` over `target` in one step (rename(2): readers see the old file or the new, never
// neither; of concurrent writers the last rename wins). On failure the temporary is removed.
std::optional<QString> replaceWith(const QString& temporary, const QString& target);

// Writes `bytes` to `path` as one step: checks the target is replaceable, writes a temporary beside it
// checking every write, the flush and the close, then `beforeReplace` (may be empty; a message stops
// the save), then replaceWith. On any failure the old file is untouched and no temporary is left.
std::optional<QString> writeFileAtomically(const QString& path, const QByteArray& bytes,
                                           const std::function<std::optional<QString>(const QString& target)>&
                                               beforeReplace = {});

// The same with the contents written by `write` in pieces (false: a write failed), so that a large file
// is never whole in memory; `expectedBytes` is for the message when the disk fills.
std::optional<QString> writeFileAtomically(const QString& path, qint64 expectedBytes,
                                           const std::function<bool(QIODevice& file)>& write,
                                           const std::function<std::optional<QString>(const QString& target)>&
                                               beforeReplace = {});

// "the disk is full" when the folder of `path` has less than `needed` bytes free, else `fallback`: what a
// failed write should say.
QString writeFailureReason(const QString& path, qint64 needed, const QString& fallback);

} // namespace strata
