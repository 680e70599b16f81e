#pragma once
// The marching-cubes case tables (Lorensen & Cline, "Marching Cubes: A High Resolution 3D Surface
// Construction Algorithm", SIGGRAPH 1987), in Paul Bourke's corner and edge numbering ("Polygonising a
// scalar field", 1994), which GPU Gems 3 ch. 1 also uses. The one table set of Strata: the CPU mesher
// reads it and the GPU mesher uploads it.
//
// Rather than transcribing 4,096 numbers, the tables are derived at compile time from the cube: on each
// face the crossing edges are joined so that solid corners stay separated on ambiguous faces (a choice
// that depends only on the face, so neighbouring cells agree and the surface is a closed 2-manifold);
// the joined edges form loops, and each loop is fanned into triangles wound counter-clockwise as seen
// from the empty side (so the front face points away from the solid, along minus the density gradient).
// Case bit i is set when corner i is solid (density > 0).

#include <array>
#include <cstdint>

namespace strata::mc {

// Corner i of the unit cell, as (x, y, z) offsets.
constexpr std::array<std::array<int, 3>, 8> kCornerOffset = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// Edge i joins these two corners.
constexpr std::array<std::array<int, 2>, 12> kEdgeCorners = {
    {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

// Edge i as the grid edge it is: the offset of its lower corner and its axis (0 x, 1 y, 2 z).
struct CellEdge {
    int dx, dy, dz, axis;
};
constexpr std::array<CellEdge, 12> kCellEdge = {{{0, 0, 0, 0},
                                                 {1, 0, 0, 1},
                                                 {0, 1, 0, 0},
                                                 {0, 0, 0, 1},
                                                 {0, 0, 1, 0},
                                                 {1, 0, 1, 1},
                                                 {0, 1, 1, 0},
                                                 {0, 0, 1, 1},
                                                 {0, 0, 0, 2},
                                                 {1, 0, 0, 2},
                                                 {1, 1, 0, 2},
                                                 {0, 1, 0, 2}}};

constexpr int kMaxTriangles = 5;

struct Tables {
    std::array<uint16_t, 256> edgeMask{};                // bit e: edge e is crossed
    std::array<uint8_t, 256> triangleCount{};            // 0..5
    std::array<std::array<int8_t, 16>, 256> triangles{}; // edge triples, -1 terminated
};

namespace detail {

constexpr int edgeBetween(int a, int b)
{
    for (int e = 0; e < 12; ++e)
        if ((kEdgeCorners[e][0] == a && kEdgeCorners[e][1] == b) ||
            (kEdgeCorners[e][0] == b && kEdgeCorners[e][1] == a))
            return e;
    return -1;
}

// Each face's corners in counter-clockwise order seen from outside the cube: (c1 - c0) x (c2 - c1)
// points out of the cube.
constexpr std::array<std::array<int, 4>, 6> kFaces = {
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 4, 7, 3}, {1, 2, 6, 5}}};

constexpr Tables buildTables()
{
    Tables t{};
    for (int c = 0; c < 256; ++c) {
        auto solid = [c](int corner) { return ((c >> corner) & 1) != 0; };
        // next[e]: the loop runs from crossed edge e to next[e] across one face. Walking a face
        // counter-clockwise, a solid-to-empty edge (an exit) is joined to the empty-to-solid edge (the
        // entry) that opened the same run of solid corners; on an ambiguous face this isolates each
        // solid corner. Every crossed edge is an exit on one of its two faces and an entry on the other.
        std::array<int, 12> next{};
        for (int& n : next) n = -1;
        uint16_t mask = 0;
        for (const auto& f : kFaces) {
            for (int i = 0; i < 4; ++i) {
                const int a = f[i], b = f[(i + 1) % 4];
                if (!(solid(a) && !solid(b))) continue;
                int j = i;
                while (solid(f[(j + 3) % 4])) j = (j + 3) % 4;
                const int exit = edgeBetween(a, b);
                next[exit] = edgeBetween(f[(j + 3) % 4], f[j]);
                mask = uint16_t(mask | (1u << exit));
            }
        }
        t.edgeMask[c] = mask;
        int written = 0;
        std::array<bool, 12> used{};
        for (int start = 0; start < 12; ++start) {
            if (next[start] < 0 || used[start]) continue;
            std::array<int, 12> loop{};
            int n = 0;
            for (int e = start; !used[e]; e = next[e]) {
                used[e] = true;
                loop[n++] = e;
            }
            // Loop order runs clockwise seen from the empty side; reverse it in the fan.
            for (int k = 1; k + 1 < n; ++k) {
                t.triangles[c][written * 3 + 0] = int8_t(loop[0]);
                t.triangles[c][written * 3 + 1] = int8_t(loop[k + 1]);
                t.triangles[c][written * 3 + 2] = int8_t(loop[k]);
                ++written;
            }
        }
        t.triangleCount[c] = uint8_t(written);
        for (int k = written * 3; k < 16; ++k) t.triangles[c][k] = -1;
    }
    return t;
}

} // namespace detail

inline constexpr Tables kTables = detail::buildTables();

static_assert(kTables.triangleCount[0] == 0 && kTables.triangleCount[255] == 0);
static_assert(kTables.triangleCount[1] == 1 && kTables.edgeMask[1] == ((1 << 0) | (1 << 3) | (1 << 8)));

} // namespace strata::mc
