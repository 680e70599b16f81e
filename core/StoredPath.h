#pragma once
// How a project file names its texture images, and how a reader finds them again: the rule of
// docs/project-format.md ("Paths"), in one place for the writer, the reader and the studio.

#include <QString>

namespace strata {

// The top-level key that records the absolute folder a file's relative paths were written against.
inline constexpr const char* kSavedFolderKey = "savedFolder";

// Qt resource paths (":/textures/rock_albedo.png"): images bundled in the binary, the same in every
// build, so they are stored verbatim wherever the project is saved.
inline bool isBundledPath(const QString& path)
{
    return path.startsWith(QLatin1Char(':'));
}

// The path a stored texture path names, given the folder of the file that holds it (a project file or
// an image that carries one) and the folder it was written from (kSavedFolderKey; may be empty).
// - bundled and absolute paths stay as they are;
// - a relative path resolves beside the file first and, when nothing is there but something is at the
//   same relative path from the folder it was written from (the image was moved or mailed alone), there;
// - paths that builds before 2026-12-15 corrupted when saving a bundled project ("../../:/textures/x.png") read as the bundled
//   path they were.
QString resolveStoredPath(const QString& stored, const QString& fileDir, const QString& savedFolder);

} // namespace strata
