#include "TestFields.h"

#include <algorithm>
#include <array>
#include <map>

namespace strata::test {

ScalarField sampleField(glm::ivec3 points, glm::vec3 lo, glm::vec3 hi, const std::function<float(glm::vec3)>& f)
{
    return sampleFunction(GridGeometry::spanning(points, lo, hi), f);
}

Topology topology(const Mesh& m)
{
    Topology t;
    std::map<std::pair<uint32_t, uint32_t>, int> directed;
    for (size_t i = 0; i < m.triangleCount(); ++i) {
        const uint32_t v[3] = {m.indices[i * 3], m.indices[i * 3 + 1], m.indices[i * 3 + 2]};
        if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) ++t.degenerateTriangles;
        const glm::vec3 &a = m.positions[v[0]], &b = m.positions[v[1]], &c = m.positions[v[2]];
        if (a == b || b == c || a == c) ++t.zeroAreaTriangles;
        for (int e = 0; e < 3; ++e) ++directed[{v[e], v[(e + 1) % 3]}];
    }
    std::map<std::pair<uint32_t, uint32_t>, int> undirected;
    for (const auto& [e, n] : directed) {
        undirected[{std::min(e.first, e.second), std::max(e.first, e.second)}] += n;
        if (n > 1) ++t.inconsistentEdges;
    }
    for (const auto& [e, n] : undirected) {
        if (n == 1) ++t.boundaryEdges;
        if (n > 2) ++t.nonManifoldEdges;
    }
    t.eulerCharacteristic =
        (long long)m.vertexCount() - (long long)undirected.size() + (long long)m.triangleCount();
    return t;
}

std::vector<std::array<float, 9>> canonicalTriangles(const Mesh& m)
{
    std::vector<std::array<float, 9>> out;
    for (size_t i = 0; i < m.triangleCount(); ++i) {
        std::array<glm::vec3, 3> p = {m.positions[m.indices[i * 3]], m.positions[m.indices[i * 3 + 1]],
                                      m.positions[m.indices[i * 3 + 2]]};
        auto less = [](const glm::vec3& a, const glm::vec3& b) {
            return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
        };
        const int first = int(std::min_element(p.begin(), p.end(), less) - p.begin());
        std::array<float, 9> t{};
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) t[size_t(k * 3 + a)] = p[size_t((first + k) % 3)][a];
        out.push_back(t);
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace strata::test
