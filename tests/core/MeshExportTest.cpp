#include "MeshExport.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstring>

namespace strata {
namespace {

Mesh tetrahedron()
{
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.normals = {{-1, -1, -1}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.ao = {0.25f, 0.5f, 0.75f, 1.0f};
    m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    return m;
}

TEST(MeshExport, ObjHasPositionsColoursNormalsAndFaces)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("t.obj");
    ASSERT_EQ(writeMesh(tetrahedron(), path), std::nullopt);
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = f.readAll().split('\n');
    int v = 0, vn = 0, faces = 0;
    for (const QByteArray& l : lines) {
        v += l.startsWith("v ");
        vn += l.startsWith("vn ");
        faces += l.startsWith("f ");
    }
    EXPECT_EQ(v, 4);
    EXPECT_EQ(vn, 4);
    EXPECT_EQ(faces, 4);
    EXPECT_TRUE(lines.contains("v 1 0 0 0.5000 0.5000 0.5000")) << "AO as vertex colour";
    EXPECT_TRUE(lines.contains("f 1//1 3//3 2//2")) << "1-based, normals indexed like positions";
}

TEST(MeshExport, PlyIsBinaryWithNormalsAndAo)
{
    QTemporaryDir dir;
    const QString path = dir.filePath("t.ply");
    ASSERT_EQ(writeMesh(tetrahedron(), path), std::nullopt);
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    const qsizetype end = bytes.indexOf("end_header\n") + 11;
    const QByteArray header = bytes.left(end);
    EXPECT_TRUE(header.contains("format binary_little_endian 1.0"));
    EXPECT_TRUE(header.contains("element vertex 4"));
    EXPECT_TRUE(header.contains("property float nx"));
    EXPECT_TRUE(header.contains("property float ao"));
    EXPECT_TRUE(header.contains("element face 4"));
    const qsizetype vertexBytes = 4 * (7 * 4 + 3), faceBytes = 4 * (1 + 3 * 4);
    ASSERT_EQ(bytes.size(), end + vertexBytes + faceBytes);
    float ao = 0;
    std::memcpy(&ao, bytes.constData() + end + 31 + 24, 4); // second vertex, after x y z nx ny nz
    EXPECT_EQ(ao, 0.5f);
    EXPECT_EQ(uint8_t(bytes[end + 31 + 28]), 128) << "grey = round(0.5 * 255)";
}

TEST(MeshExport, RefusesUnknownFormatsAndUnwritablePaths)
{
    const auto e = writeMesh(tetrahedron(), "/tmp/x.stl");
    ASSERT_TRUE(e.has_value());
    EXPECT_TRUE(e->contains("unknown mesh format '.stl'"));
    const auto e2 = writeMesh(tetrahedron(), "/nonexistent/dir/x.obj");
    ASSERT_TRUE(e2.has_value());
    EXPECT_TRUE(e2->contains("/nonexistent/dir/x.obj"));
}

} // namespace
} // namespace strata
