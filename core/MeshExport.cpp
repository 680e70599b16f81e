#include "MeshExport.h"

#include <QFileInfo>
#include "RegularFile.h"

#include <bit>
#include <cstring>
#include <string>

namespace strata {
namespace {

float aoOf(const Mesh& m, size_t v)
{
    return m.ao.empty() ? 1.0f : m.ao[v];
}

QByteArray objBytes(const Mesh& m)
{
    std::string s;
    s.reserve(m.vertexCount() * 80 + m.triangleCount() * 30);
    s += "# Strata terrain: " + std::to_string(m.vertexCount()) + " vertices, " +
         std::to_string(m.triangleCount()) + " triangles; vertex colour = ambient occlusion\n";
    char line[160];
    for (size_t v = 0; v < m.vertexCount(); ++v) {
        const auto& p = m.positions[v];
        const float a = aoOf(m, v);
        s.append(line, size_t(std::snprintf(line, sizeof line, "v %.7g %.7g %.7g %.4f %.4f %.4f\n", p.x, p.y,
                                            p.z, a, a, a)));
    }
    for (const auto& n : m.normals)
        s.append(line, size_t(std::snprintf(line, sizeof line, "vn %.6f %.6f %.6f\n", n.x, n.y, n.z)));
    for (size_t t = 0; t < m.triangleCount(); ++t) {
        const uint32_t a = m.indices[t * 3] + 1, b = m.indices[t * 3 + 1] + 1, c = m.indices[t * 3 + 2] + 1;
        s.append(line,
                 size_t(std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", a, a, b, b, c, c)));
    }
    return QByteArray(s.data(), qsizetype(s.size()));
}

template <class T> void put(QByteArray& out, T value)
{
    static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, qsizetype(sizeof(T)));
}

QByteArray plyBytes(const Mesh& m)
{
    QByteArray out;
    out.reserve(qsizetype(200 + m.vertexCount() * 31 + m.triangleCount() * 13));
    out += "ply\nformat binary_little_endian 1.0\ncomment Strata terrain; ao: ambient occlusion, 1 = open\n";
    out += "element vertex " + QByteArray::number(qulonglong(m.vertexCount())) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    out += "property float nx\nproperty float ny\nproperty float nz\nproperty float ao\n";
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out += "element face " + QByteArray::number(qulonglong(m.triangleCount())) + "\n";
    out += "property list uchar uint vertex_indices\nend_header\n";
    for (size_t v = 0; v < m.vertexCount(); ++v) {
        for (int a = 0; a < 3; ++a) put(out, m.positions[v][a]);
        for (int a = 0; a < 3; ++a) put(out, m.normals[v][a]);
        const float ao = aoOf(m, v);
        put(out, ao);
        const auto grey = uint8_t(std::lround(std::clamp(ao, 0.0f, 1.0f) * 255.0f));
        put(out, grey);
        put(out, grey);
        put(out, grey);
    }
    for (size_t t = 0; t < m.triangleCount(); ++t) {
        put(out, uint8_t(3));
        for (int k = 0; k < 3; ++k) put(out, m.indices[t * 3 + size_t(k)]);
    }
    return out;
}

} // namespace

std::optional<MeshFormat> meshFormatForPath(const QString& path)
{
    const QString ext = QFileInfo(path).suffix().toLower();
    if (ext == QLatin1String("obj")) return MeshFormat::Obj;
    if (ext == QLatin1String("ply")) return MeshFormat::Ply;
    return std::nullopt;
}

std::optional<QString> writeMesh(const Mesh& mesh, const QString& path)
{
    const auto format = meshFormatForPath(path);
    if (!format)
        return QStringLiteral("%1: unknown mesh format '.%2' (use .obj or .ply)")
            .arg(path, QFileInfo(path).suffix());
    const QByteArray bytes = *format == MeshFormat::Obj ? objBytes(mesh) : plyBytes(mesh);
    return writeFileAtomically(path, bytes);
}

} // namespace strata
