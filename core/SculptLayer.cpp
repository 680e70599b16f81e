#include "SculptLayer.h"

#include "HalfFloat.h"
#include "MeshInputs.h"

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <vector>

namespace strata {

namespace {

int floorDiv(int a, int b)
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

bool allZero(const SculptLayer::Block& block)
{
    return std::all_of(block.begin(), block.end(), [](float v) { return v == 0.0f; });
}

// Where the field's grid sits on the lattice, when its samples are lattice samples: the lattice index of
// the field's sample (0, 0, 0). Within a millionth of a step, which float spacings of one grid reach.
std::optional<glm::ivec3> latticeOffsetOf(const GridGeometry& g, const SculptLattice& lattice)
{
    const float h = lattice.spacing;
    for (int axis = 0; axis < 3; ++axis)
        if (g.points[axis] > 1 && std::abs(g.spacing[axis] - h) > 1e-6f * h) return std::nullopt;
    const glm::vec3 steps = (g.origin - lattice.origin) / h;
    const glm::vec3 rounded = glm::round(steps);
    if (glm::any(glm::greaterThan(glm::abs(steps - rounded), glm::vec3(1e-4f)))) return std::nullopt;
    return glm::ivec3(rounded);
}

} // namespace

SculptLattice SculptLattice::ofGrid(const GridGeometry& grid)
{
    float h = grid.spacing.x;
    for (int axis = 1; axis < 3; ++axis)
        if (grid.points[axis] > 1) h = std::min(h, grid.spacing[axis]);
    return {grid.origin, h};
}

void SculptBox::include(const SculptBox& other)
{
    if (other.empty()) return;
    if (empty()) {
        *this = other;
        return;
    }
    lo = glm::min(lo, other.lo);
    hi = glm::max(hi, other.hi);
}

bool SculptBox::overlaps(const SculptBox& other) const
{
    if (empty() || other.empty()) return false;
    return glm::all(glm::lessThanEqual(lo, other.hi)) && glm::all(glm::lessThanEqual(other.lo, hi));
}

SculptLayer::BlockKey SculptLayer::blockOf(glm::ivec3 s)
{
    return {floorDiv(s.x, kBlockSide), floorDiv(s.y, kBlockSide), floorDiv(s.z, kBlockSide)};
}

int SculptLayer::indexInBlock(glm::ivec3 s)
{
    const BlockKey b = blockOf(s);
    const glm::ivec3 local = s - glm::ivec3(b[0], b[1], b[2]) * kBlockSide;
    return (local.z * kBlockSide + local.y) * kBlockSide + local.x;
}

float SculptLayer::at(glm::ivec3 s) const
{
    const auto found = blocks_.find(blockOf(s));
    return found == blocks_.end() ? 0.0f : (*found->second)[size_t(indexInBlock(s))];
}

float SculptLayer::sample(glm::vec3 p) const
{
    if (blocks_.empty() || !(lattice_.spacing > 0.0f)) return 0.0f;
    const glm::vec3 u = (p - lattice_.origin) / lattice_.spacing;
    const glm::vec3 base = glm::floor(u);
    const glm::vec3 t = u - base;
    const glm::ivec3 i0(base);
    float sum = 0.0f;
    for (int c = 0; c < 8; ++c) {
        const glm::ivec3 corner(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        const float w = (corner.x ? t.x : 1.0f - t.x) * (corner.y ? t.y : 1.0f - t.y) *
                        (corner.z ? t.z : 1.0f - t.z);
        if (w != 0.0f) sum += w * at(i0 + corner);
    }
    return sum;
}

SculptBox SculptLayer::reach() const
{
    SculptBox box;
    const float h = lattice_.spacing;
    for (const auto& [key, block] : blocks_) {
        const glm::vec3 lo = lattice_.origin + h * (glm::vec3(key[0], key[1], key[2]) * float(kBlockSide) - 1.0f);
        box.include({lo, lo + h * float(kBlockSide + 1)});
    }
    return box;
}

SculptGridOffsets SculptLayer::offsetsOn(const GridGeometry& g, int threads) const
{
    SculptGridOffsets out;
    if (blocks_.empty()) return out;
    // The grid's samples in the reach (one lattice step past the outermost offsets).
    const SculptBox box = reach();
    const SampleBox samples = SampleBox::within(g, box.lo, box.hi);
    if (samples.empty()) return out;
    const glm::ivec3 lo = samples.lo, hi = samples.hi;
    out.first = lo;
    out.size = hi - lo + 1;
    out.values.assign(size_t(out.size.x) * size_t(out.size.y) * size_t(out.size.z), 0.0f);
    auto boxIndex = [&](glm::ivec3 local) {
        return (size_t(local.z) * size_t(out.size.y) + size_t(local.y)) * size_t(out.size.x) + size_t(local.x);
    };
    if (const auto onLattice = latticeOffsetOf(g, lattice_)) {
        // Block by block, each writing its own samples: the blocks run in parallel.
        std::vector<const Blocks::value_type*> list;
        list.reserve(blocks_.size());
        for (const auto& entry : blocks_) list.push_back(&entry);
        parallelFor(list.size(), threads, [&](size_t n) {
            const auto& [key, block] = *list[n];
            const glm::ivec3 first = glm::ivec3(key[0], key[1], key[2]) * kBlockSide - *onLattice - lo;
            for (int z = 0; z < kBlockSide; ++z)
                for (int y = 0; y < kBlockSide; ++y)
                    for (int x = 0; x < kBlockSide; ++x) {
                        const glm::ivec3 local = first + glm::ivec3(x, y, z);
                        if (glm::any(glm::lessThan(local, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(local, out.size)))
                            continue;
                        out.values[boxIndex(local)] = (*block)[size_t((z * kBlockSide + y) * kBlockSide + x)];
                    }
        });
        return out;
    }
    parallelFor(size_t(out.size.z), threads, [&](size_t n) {
        const int k = lo.z + int(n);
        for (int j = lo.y; j <= hi.y; ++j)
            for (int i = lo.x; i <= hi.x; ++i) out.values[boxIndex(glm::ivec3(i, j, k) - lo)] = sample(g.position(i, j, k));
    });
    return out;
}

void SculptLayer::addTo(ScalarField& field, int threads, const CancelFlag* cancel, const SampleBox* only) const
{
    if (blocks_.empty() || cancelled(cancel)) return;
    const GridGeometry& g = field.geometry;
    const SampleBox all{glm::ivec3(0), g.points - 1};
    const SampleBox& within = only ? *only : all;
    if (within.empty()) return;
    if (const auto onLattice = latticeOffsetOf(g, lattice_)) {
        // On its own lattice, straight from the blocks (the values offsetsOn would copy), each block
        // adding to its own samples: no dense copy of the reach, which for a layer over the whole rock is
        // the whole grid.
        std::vector<const Blocks::value_type*> list;
        list.reserve(blocks_.size());
        for (const auto& entry : blocks_) list.push_back(&entry);
        parallelFor(
            list.size(), threads,
            [&](size_t n) {
                const auto& [key, block] = *list[n];
                const glm::ivec3 first = glm::ivec3(key[0], key[1], key[2]) * kBlockSide - *onLattice;
                const glm::ivec3 lo = glm::max(first, glm::max(within.lo, glm::ivec3(0)));
                const glm::ivec3 hi = glm::min(first + kBlockSide, glm::min(within.hi + 1, g.points));
                for (int z = lo.z; z < hi.z; ++z)
                    for (int y = lo.y; y < hi.y; ++y) {
                        const float* from = block->data() + ((z - first.z) * kBlockSide + (y - first.y)) * kBlockSide;
                        float* to = &field.values[field.index(0, y, z)];
                        for (int x = lo.x; x < hi.x; ++x) to[x] += from[x - first.x];
                    }
            },
            cancel);
        return;
    }
    const SculptGridOffsets offsets = offsetsOn(g, threads);
    if (offsets.empty() || cancelled(cancel)) return;
    const glm::ivec3 lo = glm::max(offsets.first, within.lo);
    const glm::ivec3 hi = glm::min(offsets.first + offsets.size - 1, within.hi);
    if (glm::any(glm::greaterThan(lo, hi))) return;
    parallelFor(
        size_t(hi.z - lo.z + 1), threads,
        [&](size_t n) {
            const int k = lo.z + int(n);
            for (int j = lo.y; j <= hi.y; ++j) {
                const glm::ivec3 at = glm::ivec3(lo.x, j, k) - offsets.first;
                const float* from = offsets.values.data() +
                                    (size_t(at.z) * size_t(offsets.size.y) + size_t(at.y)) * size_t(offsets.size.x) +
                                    size_t(at.x);
                float* to = &field.values[field.index(lo.x, j, k)];
                for (int i = lo.x; i <= hi.x; ++i) *to++ += *from++;
            }
        },
        cancel);
}

std::optional<SculptBox> SculptLayer::changedBetween(const SculptLayer* before, const SculptLayer* after)
{
    static const SculptLayer none;
    const SculptLayer& a = before ? *before : none;
    const SculptLayer& b = after ? *after : none;
    SculptBox changed;
    if (a.empty() && b.empty()) return changed;
    if (!a.empty() && !b.empty() && !(a.lattice_ == b.lattice_)) return std::nullopt;
    // The blocks either side holds and the other does not, or holds another copy of: a block is immutable
    // once a layer that others copy holds it (set() copies it on write), so one pointer is one content.
    auto blockReach = [](const SculptLayer& layer, const BlockKey& key) {
        const float h = layer.lattice_.spacing;
        const glm::vec3 lo =
            layer.lattice_.origin + h * (glm::vec3(key[0], key[1], key[2]) * float(kBlockSide) - 1.0f);
        return SculptBox{lo, lo + h * float(kBlockSide + 1)};
    };
    auto ia = a.blocks_.begin(), ib = b.blocks_.begin();
    while (ia != a.blocks_.end() || ib != b.blocks_.end()) {
        if (ib == b.blocks_.end() || (ia != a.blocks_.end() && ia->first < ib->first)) {
            changed.include(blockReach(a, ia->first));
            ++ia;
        } else if (ia == a.blocks_.end() || ib->first < ia->first) {
            changed.include(blockReach(b, ib->first));
            ++ib;
        } else {
            if (ia->second != ib->second && *ia->second != *ib->second) changed.include(blockReach(a, ia->first));
            ++ia;
            ++ib;
        }
    }
    return changed;
}

void SculptLayer::set(glm::ivec3 s, float offset)
{
    // Held as the half the file stores (exact round trip), within what a half holds: a brush never comes
    // near it (a dab moves the density by a tenth of its gradient times the radius), so the bound only
    // keeps a runaway script finite.
    // + 0: a tiny negative rounds to -0, which equals 0 but hashes apart from it.
    const float value = roundToHalf(std::clamp(offset, -kSculptMaxOffset, kSculptMaxOffset)) + 0.0f;
    const BlockKey key = blockOf(s);
    const auto found = blocks_.find(key);
    if (found == blocks_.end()) {
        if (value == 0.0f) return;
        auto block = std::make_shared<Block>();
        block->fill(0.0f);
        (*block)[size_t(indexInBlock(s))] = value;
        blocks_.emplace(key, std::move(block));
        return;
    }
    const float current = (*found->second)[size_t(indexInBlock(s))];
    if (current == value) return;
    // Copy on write: another layer (an undo step) may share this block.
    auto copy = found->second.use_count() == 1 ? std::const_pointer_cast<Block>(found->second)
                                               : std::make_shared<Block>(*found->second);
    (*copy)[size_t(indexInBlock(s))] = value;
    found->second = std::move(copy);
}

void SculptLayer::prune()
{
    std::erase_if(blocks_, [](const auto& entry) { return allZero(*entry.second); });
}

bool SculptLayer::operator==(const SculptLayer& other) const
{
    if (!(lattice_ == other.lattice_)) return false;
    // A block on one side only must hold zeros; blocks on both sides must match (or be the same block).
    auto a = blocks_.begin();
    auto b = other.blocks_.begin();
    while (a != blocks_.end() || b != other.blocks_.end()) {
        if (b == other.blocks_.end() || (a != blocks_.end() && a->first < b->first)) {
            if (!allZero(*a->second)) return false;
            ++a;
        } else if (a == blocks_.end() || b->first < a->first) {
            if (!allZero(*b->second)) return false;
            ++b;
        } else {
            if (a->second != b->second && *a->second != *b->second) return false;
            ++a;
            ++b;
        }
    }
    return true;
}

uint64_t SculptLayer::blockHash(const BlockKey& key, const Block& block)
{
    if (allZero(block)) return 0;
    // FNV-1a's multiply over 64-bit words, not bytes (a layer of 13,000 blocks hashes in ~5 ms, not ~40),
    // each word mixed by a rotation first so that its high bits reach the low ones.
    uint64_t h = fnv1a(kFnv1aOffsetBasis, key.data(), sizeof(key));
    static_assert(sizeof(Block) % 8 == 0);
    const auto* bytes = reinterpret_cast<const unsigned char*>(block.data());
    for (size_t i = 0; i < sizeof(Block); i += 8) {
        uint64_t word;
        std::memcpy(&word, bytes + i, 8);
        h = (h ^ (word ^ (word >> 29))) * 0x100000001b3ull;
        h ^= h >> 32;
    }
    return h;
}

uint64_t SculptLayer::contentHash() const
{
    uint64_t sum = 0;
    for (const auto& [key, block] : blocks_) sum += blockHash(key, *block);
    return contentHash(lattice_, sum);
}

uint64_t SculptLayer::contentHash(const SculptLattice& lattice, uint64_t blockHashSum)
{
    // A sum of the blocks' hashes, so that a stroke updates it from the blocks it touched (SculptEdits).
    return fnv1a(fnv1a(kFnv1aOffsetBasis, &lattice.origin, sizeof(lattice.origin)), &lattice.spacing,
                 sizeof(lattice.spacing)) +
           blockHashSum;
}

SculptEdits SculptEdits::of(SculptLayer layer)
{
    layer.prune();
    if (layer.empty()) return {};
    SculptEdits edits;
    edits.hash = layer.contentHash();
    edits.layer = std::make_shared<const SculptLayer>(std::move(layer));
    return edits;
}

SculptEdits SculptEdits::ofPruned(SculptLayer layer, uint64_t blockHashSum)
{
    if (layer.empty()) return {};
    SculptEdits edits;
    edits.hash = SculptLayer::contentHash(layer.lattice(), blockHashSum);
    edits.layer = std::make_shared<const SculptLayer>(std::move(layer));
    return edits;
}

SculptEdits SculptEdits::edited(const SculptEdits& before, SculptLayer after, const SculptBox& changed)
{
    if (!before.layer || !(before.layer->lattice() == after.lattice())) return of(std::move(after));
    // Only blocks the change reaches can differ: their hashes leave the sum and come back as they are now.
    const SculptLattice& l = after.lattice();
    uint64_t hash = before.hash;
    if (!changed.empty()) {
        const glm::ivec3 lo(glm::floor((changed.lo - l.origin) / l.spacing));
        const glm::ivec3 hi(glm::ceil((changed.hi - l.origin) / l.spacing));
        const SculptLayer::BlockKey a = SculptLayer::blockOf(lo), b = SculptLayer::blockOf(hi);
        for (int z = a[2]; z <= b[2]; ++z)
            for (int y = a[1]; y <= b[1]; ++y)
                for (int x = a[0]; x <= b[0]; ++x) {
                    const SculptLayer::BlockKey key{x, y, z};
                    if (auto it = before.layer->blocks().find(key); it != before.layer->blocks().end())
                        hash -= SculptLayer::blockHash(key, *it->second);
                    if (auto it = after.blocks().find(key); it != after.blocks().end())
                        hash += SculptLayer::blockHash(key, *it->second);
                }
    }
    after.prune();
    if (after.empty()) return {};
    SculptEdits edits;
    edits.hash = hash;
    edits.layer = std::make_shared<const SculptLayer>(std::move(after));
    return edits;
}

} // namespace strata
