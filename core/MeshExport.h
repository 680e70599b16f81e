#pragma once
// Writes a mesh as Wavefront OBJ (positions, normals, AO as a grey vertex colour "v x y z r g b") or
// binary little-endian PLY (float x y z nx ny nz ao, uchar red green blue). The file appears whole or not
// at all (QSaveFile).

#include "Mesh.h"

#include <QString>

#include <optional>

namespace strata {

enum class MeshFormat { Obj, Ply };

// From the file name's extension; nullopt for anything else.
std::optional<MeshFormat> meshFormatForPath(const QString& path);

// nullopt on success, otherwise a message that names the file.
std::optional<QString> writeMesh(const Mesh& mesh, const QString& path);

} // namespace strata
