#include "GpuTerrainMesher.h"

#include "BuildBudget.h"
#include "DensityKernel.h"

#include "AmbientOcclusion.h"
#include "GlDriver.h"
#include "MarchingCubesTables.h"
#include "TerrainVertex.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace strata::render {
namespace {

constexpr int kGroupSize = 256; // local_size_x of the passes over sample points (density, listing, coarse)
// Storage buffer bindings of the passes (GL 4.3 promises 8), and uniform buffer bindings (0 is the
// density's, GpuDensity): the tables, and the vertex pass's occlusion directions.
constexpr GLuint kCellListBinding = 0, kJobsBinding = 1, kCountersBinding = 2, kFieldBinding = 3,
                 kVertexListBinding = 4, kVerticesBinding = 5, kEdgeVertexBinding = 6, kIndicesBinding = 7,
                 kCoarseBinding = 7;
// mc_common.glsl's VertexList and CellList blocks: a count, the dispatch's group counts (a uvec3, at 16),
// the items (uvec4s, at 32).
constexpr GLintptr kListDispatchOffset = 16;
constexpr size_t kListHeader = 32, kListItem = 16;
constexpr GLuint kTablesBinding = 1, kAoDirectionsBinding = 2;
// Texture units of the buffer textures the passes read the field and its coarse copy through.
constexpr GLuint kFieldUnit = 14, kCoarseUnit = 13;
constexpr size_t kCounterStride = 4; // uints per block in the counters buffer

// shaders/mc_tables.glsl's MarchingCubesTables block, std140.
struct GpuTables {
    uint32_t cases[256][4];
    int32_t cornerOffset[8][4];
    int32_t cellEdge[12][4];
};

struct GpuJob {
    int32_t firstPoint[4];
    uint32_t pool[4];
};

struct IndirectCommand {
    uint32_t count, instanceCount, firstIndex, baseVertex, baseInstance;
};

GLuint groups(int extent, int jobs)
{
    const size_t items = size_t(extent) * size_t(extent) * size_t(extent) * size_t(jobs);
    return GLuint((items + kGroupSize - 1) / kGroupSize);
}

uint64_t fnv1a(uint64_t h, const void* data, size_t size)
{
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
    return h;
}

template <class T> uint64_t hashValue(uint64_t h, const T& value)
{
    return fnv1a(h, &value, sizeof(value));
}

GLuint makeBuffer()
{
    GLuint b = 0;
    glGenBuffers(1, &b);
    return b;
}

// (Re)allocates a float buffer and points its R32F buffer texture at it.
void allocateFloatBuffer(GLuint buffer, GLuint texture, size_t bytes)
{
    glBindBuffer(GL_TEXTURE_BUFFER, buffer);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_COPY);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, buffer);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
}

void bindBufferTexture(GLuint unit, GLuint texture)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_BUFFER, texture);
    glActiveTexture(GL_TEXTURE0);
}

void deleteBuffer(GLuint& b)
{
    if (b) glDeleteBuffers(1, &b);
    b = 0;
}

} // namespace

GpuTerrainMesher::GpuTerrainMesher() = default;
GpuTerrainMesher::~GpuTerrainMesher() = default; // GL objects need release() with a context

bool GpuTerrainMesher::initialize()
{
    error_.clear();
    if (epoxy_gl_version() < 43) {
        error_ = "GPU marching cubes needs OpenGL 4.3 compute shaders";
        return false;
    }
    softwareRenderer_ = isSoftwareRenderer(glRendererName());
    // Built for the default project here, so that a program that does not build is reported now; a request
    // for other blocks or another density rebuilds what depends on them.
    const Project defaults = Project::defaults();
    if (!buildPasses(defaults.grid.voxelsPerBlock, densitySpecialisation(defaults.density))) return false;
    GpuTables t{};
    for (int c = 0; c < 256; ++c) {
        uint64_t edges = ~uint64_t(0);
        for (int k = 0; k < mc::kTables.triangleCount[size_t(c)] * 3; ++k) {
            edges &= ~(uint64_t(15) << (4 * k));
            edges |= uint64_t(mc::kTables.triangles[size_t(c)][size_t(k)]) << (4 * k);
        }
        t.cases[c][0] = uint32_t(edges);
        t.cases[c][1] = uint32_t(edges >> 32);
        t.cases[c][2] = mc::kTables.triangleCount[size_t(c)];
    }
    for (int i = 0; i < 8; ++i)
        for (int a = 0; a < 3; ++a) t.cornerOffset[i][a] = mc::kCornerOffset[size_t(i)][size_t(a)];
    for (int e = 0; e < 12; ++e) {
        const mc::CellEdge& ce = mc::kCellEdge[size_t(e)];
        t.cellEdge[e][0] = ce.dx;
        t.cellEdge[e][1] = ce.dy;
        t.cellEdge[e][2] = ce.dz;
        t.cellEdge[e][3] = ce.axis;
    }
    tables_ = makeBuffer();
    glBindBuffer(GL_UNIFORM_BUFFER, tables_);
    glBufferData(GL_UNIFORM_BUFFER, sizeof(t), &t, GL_STATIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    field_ = makeBuffer();
    coarse_ = makeBuffer();
    glGenTextures(1, &fieldTexture_);
    glGenTextures(1, &coarseTexture_);
    vertexList_ = makeBuffer();
    cellList_ = makeBuffer();
    aoDirections_ = makeBuffer();
    jobs_ = makeBuffer();
    counters_ = makeBuffer();
    edgeVertex_ = makeBuffer();
    commands_ = makeBuffer();
    glGenVertexArrays(1, &vao_);
    configureTerrainVertexArray(vao_);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        error_ = "OpenGL error " + std::to_string(e) + " while setting up GPU marching cubes";
        return false;
    }
    return true;
}

bool GpuTerrainMesher::longRangeFromFunction() const
{
    using L = Limits::LongRange;
    return limits_.longRange == L::Function || (limits_.longRange == L::Auto && !softwareRenderer_);
}

bool GpuTerrainMesher::fieldFromTexels() const
{
    using F = Limits::FieldReads;
    return limits_.fieldReads == F::BufferTexture || (limits_.fieldReads == F::Auto && softwareRenderer_);
}

std::string GpuTerrainMesher::passDefines() const
{
    return std::string(fieldFromTexels() ? "#define STRATA_FIELD_TEXELS 1\n"
                                         : "#define STRATA_FIELD_TEXELS 0\n") +
           "#define STRATA_CELLS " + std::to_string(passCells_) + "\n";
}

bool GpuTerrainMesher::buildPasses(int cells, const std::string& density)
{
    if (cells == passCells_ && density == densitySpecialisation_) return true;
    const bool allPasses = cells != passCells_;
    passCells_ = cells;
    densitySpecialisation_ = density;
    bool ok = true;
    if (allPasses) {
        for (auto [program, name] :
             {std::pair{&coarsePass_, "mc_coarse.comp"}, std::pair{&edgePass_, "mc_edges.comp"},
              std::pair{&dispatchPass_, "mc_dispatch.comp"},
              std::pair{&trianglePass_, "mc_triangles.comp"}}) {
            if (ok && !program->buildCompute(name, passDefines())) {
                error_ = program->error();
                ok = false;
            }
        }
        vertexPasses_[0].release();
    }
    vertexPasses_[1].release();
    if (ok && !densityPass_.buildCompute("mc_density.comp", passDefines() + density)) {
        error_ = densityPass_.error();
        ok = false;
    }
    if (ok && !vertexPass().valid()) ok = false; // the variant in use; the other is built when chosen
    if (!ok) {
        passCells_ = 0;
        densitySpecialisation_.clear();
    }
    return ok;
}

const ShaderProgram& GpuTerrainMesher::vertexPass()
{
    const bool function = longRangeFromFunction();
    ShaderProgram& p = vertexPasses_[function ? 1 : 0];
    const std::string defines = "#define STRATA_MAX_AO_RAYS " + std::to_string(AoRayPlan::kMaxRays) +
                                "\n#define STRATA_LONG_RANGE_FUNCTION " +
                                (function ? "1\n" + densitySpecialisation_ : std::string("0\n"));
    if (!p.valid() && !p.buildCompute("mc_vertices.comp", passDefines() + defines)) error_ = p.error();
    return p;
}

glm::ivec3 GpuTerrainMesher::blockCoord(int block) const
{
    return {block % blocks_.x, (block / blocks_.x) % blocks_.y, block / (blocks_.x * blocks_.y)};
}

bool GpuTerrainMesher::configure(const Project& project)
{
    geometry_ = GridGeometry::fromSettings(project.grid);
    blocks_ = {project.grid.blocksX, project.grid.blocksY, project.grid.blocksZ};
    cells_ = project.grid.voxelsPerBlock;
    ao_ = project.ao;
    midpoint_ = project.mesh.interpolation == MeshInterpolation::Midpoint;
    capBounds_ = project.mesh.capBounds;
    const int blockCount = blocks_.x * blocks_.y * blocks_.z;
    const size_t perBlock = size_t(cells_ + 1) * (cells_ + 1) * (cells_ + 1) * 3 * sizeof(uint32_t);
    batch_ = int(std::clamp<size_t>(limits_.scratchBytes / perBlock, 1, size_t(blockCount)));
    if (limits_.maxBatchBlocks > 0) batch_ = std::min(batch_, limits_.maxBatchBlocks);

    const size_t fieldBytes = geometry_.pointCount() * sizeof(float);
    GLint64 maxBlock = 0, maxTexels = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    glGetInteger64v(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    if (fieldBytes > size_t(maxBlock)) {
        error_ = "the grid's " + std::to_string(fieldBytes >> 20) +
                 " MiB of density samples exceed this "
                 "driver's largest storage buffer (" +
                 std::to_string(maxBlock >> 20) + " MiB)";
        return false;
    }
    if (fieldFromTexels() && geometry_.pointCount() > size_t(maxTexels)) {
        error_ = "the grid's " + std::to_string(geometry_.pointCount()) +
                 " density samples exceed this driver's largest buffer texture (" +
                 std::to_string(maxTexels) + " texels)";
        return false;
    }
    if (fieldBytes != fieldBytes_) {
        allocateFloatBuffer(field_, fieldTexture_, fieldBytes);
        fieldBytes_ = fieldBytes;
    }
    density_.update(project.density);
    // The passes are built for the project's block size, and those that evaluate the density for its
    // preset and loop counts.
    if (!buildPasses(cells_, densitySpecialisation(project.density))) return false;

    constexpr int stride = AoRayPlan::kLongRangeStride;
    coarseGeometry_ = geometry_;
    coarseGeometry_.points = (geometry_.points - 1) / stride + 1;
    coarseGeometry_.spacing = geometry_.spacing * float(stride); // as core's subsample() rounds it
    const size_t coarseBytes = coarseGeometry_.pointCount() * sizeof(float);
    if (coarseBytes != coarseBytes_) {
        allocateFloatBuffer(coarse_, coarseTexture_, coarseBytes);
        coarseBytes_ = coarseBytes;
    }

    std::vector<glm::vec4> dirs(size_t(AoRayPlan::kMaxRays), glm::vec4(0.0f)); // the block's full size
    const std::vector<glm::vec3> rays = aoDirections(std::clamp(ao_.rays, 1, AoRayPlan::kMaxRays));
    for (size_t r = 0; r < rays.size(); ++r) dirs[r] = glm::vec4(rays[r], 0.0f);
    glBindBuffer(GL_UNIFORM_BUFFER, aoDirections_);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(dirs.size() * sizeof(glm::vec4)), dirs.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    const size_t edgeBytes = size_t(batch_) * perBlock;
    if (edgeBytes != edgeVertexBytes_) {
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, edgeVertex_);
        glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(edgeBytes), nullptr, GL_DYNAMIC_COPY);
        edgeVertexBytes_ = edgeBytes;
    }
    const size_t counterBytes = size_t(blockCount) * kCounterStride * sizeof(uint32_t);
    if (counterBytes != countersBytes_) {
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, counters_);
        glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(counterBytes), nullptr, GL_DYNAMIC_READ);
        countersBytes_ = counterBytes;
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, jobs_);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(size_t(batch_) * sizeof(GpuJob)), nullptr,
                 GL_DYNAMIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    return true;
}

int GpuTerrainMesher::request(const Project& project)
{
    if (!vao_) return 0;
    const glm::ivec3 oldBlocks = blocks_;
    const int oldCells = cells_;
    const bool sameLayout =
        project.grid.voxelsPerBlock == oldCells &&
        glm::ivec3(project.grid.blocksX, project.grid.blocksY, project.grid.blocksZ) == oldBlocks &&
        !state_.empty();
    // Everything a block's samples depend on, and everything its triangles depend on. The density
    // function is global: an edit of it changes every block.
    const DensityUniforms uniforms = makeDensityUniforms(project.density);
    uint64_t fieldCommon = 0xcbf29ce484222325ull;
    fieldCommon = hashValue(fieldCommon, uniforms);
    fieldCommon = hashValue(fieldCommon, project.density.seed);
    fieldCommon = hashValue(fieldCommon, project.grid);
    fieldCommon = hashValue(fieldCommon, project.mesh.capBounds); // the samples on the grid's faces
    uint64_t meshCommon = hashValue(fieldCommon, project.ao);
    meshCommon = hashValue(meshCommon, project.mesh.interpolation);
    const int blockCount = project.grid.blocksX * project.grid.blocksY * project.grid.blocksZ;
    std::vector<uint64_t> keys(static_cast<size_t>(blockCount)), fieldKeys(static_cast<size_t>(blockCount));
    for (int b = 0; b < blockCount; ++b) {
        keys[size_t(b)] = hashValue(meshCommon, b);
        fieldKeys[size_t(b)] = hashValue(fieldCommon, b);
    }

    if (build_.active && build_.keys == keys) return int(build_.rebuilt.size());
    if (build_.fence) glDeleteSync(build_.fence);
    build_ = Build{};
    refusal_.clear();
    // Back to the mesh drawn (an undo after a refused edit): nothing to build, nothing to check.
    if (sameLayout && std::all_of(state_.begin(), state_.end(), [&](const BlockState& st) {
            return st.key == keys[size_t(&st - state_.data())];
        }))
        return 0;
    // On the GUI thread: the estimate (~0.1 s when the grid's worst case does not fit) runs once per
    // density, grid and budget, not on every step of a slider that moves something else.
    const double allowed = budget();
    if (budgetCheckedFor_ != fieldCommon || budgetCheckedAt_ != allowed) {
        const auto refused = checkBuildBudget(project, DensityKernel(project.density), allowed);
        budgetRefusal_ = refused ? refused->toStdString() : std::string();
        budgetCheckedFor_ = fieldCommon;
        budgetCheckedAt_ = allowed;
    }
    if (!budgetRefusal_.empty()) {
        refusal_ = budgetRefusal_;
        return 0;
    }
    requested_ = project;
    if (!configure(project)) return -1;
    if (!sameLayout) {
        state_.assign(size_t(blockCount), BlockState{});
        fieldKeys_.assign(size_t(blockCount), 0);
    }

    // Blocks to sample are those whose samples in field_ are not the project's; blocks whose mesh changes
    // shape are those whose current mesh was made from other samples (a superseded build may have sampled
    // the new density without meshing it).
    std::vector<int> dirty, unsampled, reshaped;
    for (int b = 0; b < blockCount; ++b) {
        if (state_[size_t(b)].key == keys[size_t(b)]) continue;
        dirty.push_back(b);
        if (fieldKeys_[size_t(b)] != fieldKeys[size_t(b)]) unsampled.push_back(b);
        if (state_[size_t(b)].fieldKey != fieldKeys[size_t(b)]) reshaped.push_back(b);
    }
    if (dirty.empty()) return 0;
    startBuild(std::move(keys), dirty, reshaped);
    build_.fieldKeys = std::move(fieldKeys);
    build_.densityQueue = std::move(unsampled);
    build_.sampled = int(build_.densityQueue.size());
    return int(dirty.size());
}

void GpuTerrainMesher::rebuildBlock(int block)
{
    if (build_.active || block < 0 || size_t(block) >= state_.size()) return;
    std::vector<uint64_t> keys(state_.size());
    for (size_t b = 0; b < state_.size(); ++b) keys[b] = state_[b].key;
    startBuild(std::move(keys), {block}, {});
}

void GpuTerrainMesher::startBuild(std::vector<uint64_t> keys, const std::vector<int>& blocks,
                                  const std::vector<int>& reshaped)
{
    build_ = Build{};
    build_.active = true;
    build_.start = std::chrono::steady_clock::now();
    build_.keys = std::move(keys);
    build_.queue = blocks;
    build_.rebuilt = blocks;
    // Blocks kept are copied as they are. A block rebuilt from the same samples (an edit of the occlusion
    // or the interpolation) makes as many vertices and triangles as before. New samples can move the
    // surface anywhere, so such a block gets half as much again as it had, and at least half as much again
    // as the mean block with a surface had: a block that was nearly empty may now hold a cliff, and a run
    // again costs ~10 % of a full rebuild. A block that never had a mesh gets a guess from its size.
    const size_t n = state_.size();
    std::vector<uint32_t> vertexNeed(n), indexNeed(n);
    std::vector<Range> frontRanges(n);
    std::vector<bool> copy(n, true), reshape(n, false);
    uint64_t surfaceVertices = 0, surfaceIndices = 0, surfaceBlocks = 0;
    for (size_t b = 0; b < n; ++b) {
        vertexNeed[b] = state_[b].vertices;
        indexNeed[b] = state_[b].indices;
        frontRanges[b] = state_[b].range;
        surfaceVertices += state_[b].vertices;
        surfaceIndices += state_[b].indices;
        surfaceBlocks += state_[b].indices > 0 ? 1 : 0;
    }
    for (int b : reshaped) reshape[size_t(b)] = true;
    const auto meanVertices = uint32_t(surfaceVertices / std::max<uint64_t>(surfaceBlocks, 1));
    const auto meanIndices = uint32_t(surfaceIndices / std::max<uint64_t>(surfaceBlocks, 1));
    const auto fresh = uint32_t(limits_.initialVerticesPerFace * float((cells_ + 1) * (cells_ + 1)));
    for (int b : blocks) {
        const BlockState& s = state_[size_t(b)];
        copy[size_t(b)] = false;
        if (s.key == 0) {
            vertexNeed[size_t(b)] = fresh;
            indexNeed[size_t(b)] = fresh * 6;
        } else if (!reshape[size_t(b)]) {
            vertexNeed[size_t(b)] = s.vertices;
            indexNeed[size_t(b)] = s.indices;
        } else {
            vertexNeed[size_t(b)] = std::max(s.vertices, meanVertices) * 3 / 2 + 256;
            indexNeed[size_t(b)] = std::max(s.indices, meanIndices) * 3 / 2 + 1536;
        }
    }
    layoutBackPool(vertexNeed, indexNeed, &front_, &frontRanges, copy);
}

void GpuTerrainMesher::layoutBackPool(const std::vector<uint32_t>& vertexNeed,
                                      const std::vector<uint32_t>& indexNeed, const Pool* source,
                                      const std::vector<Range>* sourceRanges, const std::vector<bool>& copy)
{
    const size_t n = vertexNeed.size();
    build_.ranges.assign(n, Range{});
    size_t vertices = 0, indices = 0;
    for (size_t b = 0; b < n; ++b) {
        Range& r = build_.ranges[b];
        r.firstVertex = uint32_t(vertices);
        r.vertexCapacity = vertexNeed[b];
        r.firstIndex = uint32_t(indices);
        r.indexCapacity = indexNeed[b];
        vertices += vertexNeed[b];
        indices += indexNeed[b];
    }
    // Copying from the back pool into itself would overlap: a grown layout always gets new buffers, with
    // room to grow by half again, so that the next builds reuse them (fresh pages cost ~10 us per 4 KiB on
    // first touch here: ~70 ms for the default project's pools).
    Pool old{};
    if (source == &back_ || back_.vertexCapacity < vertices || back_.indexCapacity < indices) {
        old = back_;
        back_ = Pool{};
        back_.vertexCapacity = std::max<size_t>(vertices + vertices / 2, 1);
        back_.indexCapacity = std::max<size_t>(indices + indices / 2, 1);
        back_.vertices = makeBuffer();
        glBindBuffer(GL_COPY_WRITE_BUFFER, back_.vertices);
        glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(back_.vertexCapacity * sizeof(TerrainVertex)), nullptr,
                     GL_DYNAMIC_COPY);
        back_.indices = makeBuffer();
        glBindBuffer(GL_COPY_WRITE_BUFFER, back_.indices);
        glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(back_.indexCapacity * sizeof(uint32_t)), nullptr,
                     GL_DYNAMIC_COPY);
    }
    const Pool& from = source == &back_ ? old : *source;
    auto copyRange = [](GLuint src, GLuint dst, uint32_t srcFirst, uint32_t dstFirst, uint32_t count,
                        size_t elementSize) {
        if (count == 0) return;
        glBindBuffer(GL_COPY_READ_BUFFER, src);
        glBindBuffer(GL_COPY_WRITE_BUFFER, dst);
        glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, GLintptr(srcFirst * elementSize),
                            GLintptr(dstFirst * elementSize), GLsizeiptr(count * elementSize));
    };
    for (size_t b = 0; b < n && from.vertices; ++b) {
        if (!copy[b]) continue;
        const Range &s = (*sourceRanges)[b], &d = build_.ranges[b];
        copyRange(from.vertices, back_.vertices, s.firstVertex, d.firstVertex, vertexNeed[b],
                  sizeof(TerrainVertex));
        copyRange(from.indices, back_.indices, s.firstIndex, d.firstIndex, indexNeed[b], sizeof(uint32_t));
    }
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    releasePool(old);
}

void GpuTerrainMesher::dispatchBatch(const std::vector<int>& blocks, bool densityPass)
{
    const int k = int(blocks.size());
    std::vector<GpuJob> jobs(static_cast<size_t>(k));
    const uint32_t zero[kCounterStride] = {};
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counters_);
    for (int i = 0; i < k; ++i) {
        const int b = blocks[size_t(i)];
        const glm::ivec3 first = blockCoord(b) * cells_;
        const Range& r = build_.ranges[size_t(b)];
        jobs[size_t(i)] = {{first.x, first.y, first.z, b},
                           {r.firstVertex, r.vertexCapacity, r.firstIndex, r.indexCapacity}};
        if (!densityPass)
            glBufferSubData(GL_SHADER_STORAGE_BUFFER, GLintptr(size_t(b) * sizeof(zero)), sizeof(zero), zero);
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, jobs_);
    glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(jobs.size() * sizeof(GpuJob)), jobs.data());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);

    density_.bind();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kJobsBinding, jobs_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCountersBinding, counters_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kFieldBinding, field_);
    bindBufferTexture(kFieldUnit, fieldTexture_);
    bindBufferTexture(kCoarseUnit, coarseTexture_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kVerticesBinding, back_.vertices);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEdgeVertexBinding, edgeVertex_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kIndicesBinding, back_.indices);
    glBindBufferBase(GL_UNIFORM_BUFFER, kTablesBinding, tables_);

    // mc_common.glsl's uniforms.
    auto use = [&](const ShaderProgram& p) {
        glUseProgram(p.id());
        glUniform3iv(p.uniform("u_points"), 1, &geometry_.points.x);
        glUniform3fv(p.uniform("u_gridOrigin"), 1, &geometry_.origin.x);
        glUniform3fv(p.uniform("u_gridSpacing"), 1, &geometry_.spacing.x);
        glUniform1i(p.uniform("u_jobCount"), k);
    };
    auto run = [&](const ShaderProgram& p, int extent) {
        use(p);
        glDispatchCompute(groups(extent, k), 1, 1);
    };
    if (densityPass) {
        for (int b : blocks) fieldKeys_[size_t(b)] = build_.fieldKeys[size_t(b)];
        use(densityPass_);
        glUniform1i(densityPass_.uniform("u_capBounds"), capBounds_ ? 1 : 0);
        glDispatchCompute(groups(cells_ + 1, k), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
        glUseProgram(0);
        return;
    }
    if (build_.coarseStale && !longRangeFromFunction()) {
        // All the batches' samples are in (density passes come first): subsample them once per build.
        const ShaderProgram& cp = coarsePass_;
        use(cp);
        glUniform3iv(cp.uniform("u_coarsePoints"), 1, &coarseGeometry_.points.x);
        glUniform1i(cp.uniform("u_coarseStride"), AoRayPlan::kLongRangeStride);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCoarseBinding, coarse_);
        glDispatchCompute(GLuint((coarseGeometry_.pointCount() + kGroupSize - 1) / kGroupSize), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
        build_.coarseStale = false;
    }
    // The lists hold at most the vertices the batch's ranges can take, and as many cells as their
    // indices can (a listed cell has at least one triangle).
    size_t vertexCapacity = 0, cellCapacity = 0;
    for (int b : blocks) {
        vertexCapacity += build_.ranges[size_t(b)].vertexCapacity;
        cellCapacity += build_.ranges[size_t(b)].indexCapacity / 3;
    }
    auto prepareList = [](GLuint buffer, size_t& bytesHeld, size_t items, GLuint binding) {
        const size_t bytes = kListHeader + std::max<size_t>(items, 1) * kListItem;
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
        if (bytes > bytesHeld) {
            glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_COPY);
            bytesHeld = bytes;
        }
        const uint32_t header[kListHeader / 4] = {};
        glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(header), header);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer);
    };
    prepareList(vertexList_, vertexListBytes_, vertexCapacity, kVertexListBinding);
    prepareList(cellList_, cellListBytes_, cellCapacity, kCellListBinding);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEdgeVertexBinding, edgeVertex_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kIndicesBinding, back_.indices);

    run(edgePass_, cells_ + 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(dispatchPass_.id());
    glDispatchCompute(1, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);

    use(trianglePass_);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, cellList_);
    glDispatchComputeIndirect(kListDispatchOffset);

    const glm::vec3 h = geometry_.spacing;
    const AoRayPlan plan = aoRayPlan(ao_, std::min({h.x, h.y, h.z}));
    const ShaderProgram& vp = vertexPass();
    use(vp);
    const glm::vec3 halfInverse = 0.5f / h, inverse = 1.0f / h; // as the CPU rounds them
    glUniform3fv(vp.uniform("u_halfInverseSpacing"), 1, &halfInverse.x);
    glUniform3fv(vp.uniform("u_inverseSpacing"), 1, &inverse.x);
    glUniform1i(vp.uniform("u_midpoint"), midpoint_ ? 1 : 0);
    const bool occlude = ao_.strength > 0.0f && ao_.rays > 0;
    glUniform1i(vp.uniform("u_aoRays"), occlude ? std::min(ao_.rays, AoRayPlan::kMaxRays) : 0);
    glUniform1i(vp.uniform("u_aoShortSamples"), AoRayPlan::kShortSamples);
    glUniform1i(vp.uniform("u_aoLongSamples"), AoRayPlan::kLongSamples);
    glUniform1f(vp.uniform("u_aoStart"), plan.start);
    glUniform1f(vp.uniform("u_aoShortReach"), plan.shortReach);
    glUniform1f(vp.uniform("u_aoLongReach"), plan.longReach);
    glUniform1f(vp.uniform("u_aoStrength"), ao_.strength);
    glUniform3iv(vp.uniform("u_coarsePoints"), 1, &coarseGeometry_.points.x);
    const glm::vec3 coarseInverse = 1.0f / coarseGeometry_.spacing;
    glUniform3fv(vp.uniform("u_coarseInverseSpacing"), 1, &coarseInverse.x);
    glBindBufferBase(GL_UNIFORM_BUFFER, kAoDirectionsBinding, aoDirections_);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, vertexList_);
    glDispatchComputeIndirect(kListDispatchOffset);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_VERTEX_ATTRIB_ARRAY_BARRIER_BIT |
                    GL_ELEMENT_ARRAY_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    glUseProgram(0);
}

bool GpuTerrainMesher::step(double budgetMs)
{
    if (!build_.active) return false;
    const auto t0 = std::chrono::steady_clock::now();
    // Every changed block's samples first: a block's vertices read its neighbours' samples.
    for (std::vector<int>* queue : {&build_.densityQueue, &build_.queue}) {
        const bool density = queue == &build_.densityQueue;
        while (!queue->empty()) {
            const size_t k = std::min(queue->size(), size_t(batch_));
            const std::vector<int> batch(queue->begin(), queue->begin() + ptrdiff_t(k));
            queue->erase(queue->begin(), queue->begin() + ptrdiff_t(k));
            dispatchBatch(batch, density);
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            if (ms >= budgetMs) return false;
        }
    }
    if (!build_.fence) {
        build_.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        glFlush();
    }
    return collect(false);
}

void GpuTerrainMesher::finish()
{
    while (build_.active) {
        if (step(1e9)) break;
        if (build_.active && build_.queue.empty() && build_.fence) collect(true);
    }
}

bool GpuTerrainMesher::collect(bool wait)
{
    const GLenum r = glClientWaitSync(build_.fence, GL_SYNC_FLUSH_COMMANDS_BIT, wait ? GLuint64(60e9) : 0);
    if (r != GL_ALREADY_SIGNALED && r != GL_CONDITION_SATISFIED) return false;
    glDeleteSync(build_.fence);
    build_.fence = nullptr;
    const size_t n = state_.size();
    std::vector<uint32_t> counts(n * kCounterStride);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counters_);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(counts.size() * sizeof(uint32_t)),
                       counts.data());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);

    build_.vertices.resize(n);
    build_.indices.resize(n);
    for (size_t b = 0; b < n; ++b) {
        build_.vertices[b] = state_[b].vertices;
        build_.indices[b] = state_[b].indices;
    }
    std::vector<int> overflow;
    for (int b : build_.rebuilt) {
        const uint32_t v = counts[size_t(b) * kCounterStride], i = counts[size_t(b) * kCounterStride + 1];
        build_.vertices[size_t(b)] = v;
        build_.indices[size_t(b)] = i;
        const Range& range = build_.ranges[size_t(b)];
        if (v > range.vertexCapacity || i > range.indexCapacity) overflow.push_back(b);
    }
    if (overflow.empty()) {
        swap();
        return true;
    }
    // Grow the ranges that overflowed, keep everything else where it is in content, and run those again.
    std::vector<uint32_t> vertexNeed(n), indexNeed(n);
    std::vector<bool> copy(n, true);
    for (size_t b = 0; b < n; ++b) {
        vertexNeed[b] = std::min(build_.vertices[b], build_.ranges[b].vertexCapacity);
        indexNeed[b] = std::min(build_.indices[b], build_.ranges[b].indexCapacity);
    }
    for (int b : overflow) {
        copy[size_t(b)] = false;
        vertexNeed[size_t(b)] = build_.vertices[size_t(b)] + build_.vertices[size_t(b)] / 8 + 64;
        indexNeed[size_t(b)] = build_.indices[size_t(b)] + build_.indices[size_t(b)] / 8 + 384;
    }
    // The grown back pool (with its room to grow by half) beside the front pool, the field and the scratch.
    double vertices = 0, indices = 0;
    for (size_t b = 0; b < n; ++b) {
        vertices += vertexNeed[b];
        indices += indexNeed[b];
    }
    const double bytes = 1.5 * (vertices * sizeof(TerrainVertex) + indices * sizeof(uint32_t)) +
                         double(front_.vertexCapacity * sizeof(TerrainVertex) + front_.indexCapacity * sizeof(uint32_t)) +
                         double(fieldBytes_ + coarseBytes_ + limits_.scratchBytes);
    if (bytes > budget() && requested_) {
        size_t triangles = 0;
        for (size_t b = 0; b < n; ++b) triangles += build_.indices[b] / 3;
        refusal_ = meshOverBudgetMessage(*requested_, budget(), triangles, 1.0).toStdString();
        build_ = Build{}; // the front pool, the last whole mesh, stays drawn
        return false;
    }
    const std::vector<Range> oldRanges = build_.ranges;
    layoutBackPool(vertexNeed, indexNeed, &back_, &oldRanges, copy);
    build_.queue = overflow;
    build_.retried += int(overflow.size());
    return false;
}

void GpuTerrainMesher::swap()
{
    std::swap(front_, back_);
    size_t vertices = 0, indices = 0;
    for (size_t b = 0; b < state_.size(); ++b) {
        BlockState& s = state_[b];
        s.key = build_.keys[b];
        if (!build_.fieldKeys.empty()) s.fieldKey = build_.fieldKeys[b];
        s.vertices = build_.vertices[b];
        s.indices = build_.indices[b];
        s.range = build_.ranges[b];
        vertices += s.vertices;
        indices += s.indices;
    }
    writeCommands();
    glBindVertexArray(vao_);
    glBindVertexBuffer(0, front_.vertices, 0, sizeof(TerrainVertex));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, front_.indices);
    glBindVertexArray(0);
    stats_.vertices = vertices;
    stats_.triangles = indices / 3;
    stats_.blocks = int(state_.size());
    stats_.blocksRebuilt = int(build_.rebuilt.size());
    stats_.blocksRetried = build_.retried;
    stats_.blocksSampled = build_.sampled;
    stats_.lastRebuildMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - build_.start).count();
    build_ = Build{};
}

void GpuTerrainMesher::writeCommands()
{
    std::vector<IndirectCommand> commands;
    commands.reserve(state_.size());
    for (const BlockState& s : state_)
        commands.push_back({s.indices, s.indices > 0 ? 1u : 0u, s.range.firstIndex, s.range.firstVertex, 0});
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commands_);
    glBufferData(GL_DRAW_INDIRECT_BUFFER, GLsizeiptr(commands.size() * sizeof(IndirectCommand)),
                 commands.data(), GL_DYNAMIC_DRAW);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
}

void GpuTerrainMesher::draw() const
{
    if (stats_.triangles == 0) return;
    glBindVertexArray(vao_);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commands_);
    glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, nullptr, GLsizei(stats_.blocks), 0);
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
    glBindVertexArray(0);
}

Mesh GpuTerrainMesher::readBack() const
{
    Mesh m;
    if (!front_.vertices) return m;
    std::vector<TerrainVertex> vertices;
    std::vector<uint32_t> indices;
    for (const BlockState& s : state_) {
        vertices.resize(s.vertices);
        indices.resize(s.indices);
        glBindBuffer(GL_COPY_READ_BUFFER, front_.vertices);
        glGetBufferSubData(GL_COPY_READ_BUFFER,
                           GLintptr(s.range.firstVertex) * GLintptr(sizeof(TerrainVertex)),
                           GLsizeiptr(vertices.size() * sizeof(TerrainVertex)), vertices.data());
        glBindBuffer(GL_COPY_READ_BUFFER, front_.indices);
        glGetBufferSubData(GL_COPY_READ_BUFFER, GLintptr(s.range.firstIndex) * GLintptr(sizeof(uint32_t)),
                           GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data());
        const auto base = uint32_t(m.positions.size());
        for (const TerrainVertex& v : vertices) {
            m.positions.emplace_back(v.position[0], v.position[1], v.position[2]);
            m.normals.emplace_back(v.normal[0], v.normal[1], v.normal[2]);
            m.ao.push_back(v.ao);
        }
        for (uint32_t i : indices) m.indices.push_back(base + i);
    }
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    return m;
}

double GpuTerrainMesher::budget() const
{
    return budgetBytes_ > 0 ? budgetBytes_ : buildBudgetBytes();
}

void GpuTerrainMesher::releasePool(Pool& pool)
{
    deleteBuffer(pool.vertices);
    deleteBuffer(pool.indices);
    pool = Pool{};
}

void GpuTerrainMesher::release()
{
    if (build_.fence) glDeleteSync(build_.fence);
    build_ = Build{};
    densityPass_.release();
    coarsePass_.release();
    edgePass_.release();
    dispatchPass_.release();
    for (ShaderProgram& p : vertexPasses_) p.release();
    densitySpecialisation_.clear();
    passCells_ = 0;
    trianglePass_.release();
    density_.release();
    for (GLuint* b : {&tables_, &aoDirections_, &jobs_, &counters_, &edgeVertex_, &commands_, &field_,
                      &coarse_, &vertexList_, &cellList_})
        deleteBuffer(*b);
    for (GLuint* t : {&fieldTexture_, &coarseTexture_}) {
        if (*t) glDeleteTextures(1, t);
        *t = 0;
    }
    if (vao_) glDeleteVertexArrays(1, &vao_);
    vao_ = 0;
    edgeVertexBytes_ = countersBytes_ = fieldBytes_ = vertexListBytes_ = cellListBytes_ = coarseBytes_ = 0;
    fieldKeys_.clear();
    releasePool(front_);
    releasePool(back_);
    state_.clear();
    stats_ = {};
}

} // namespace strata::render
