#pragma once
// The artist's sculpted edits (issue 15): a sparse density offset added to the procedural density, so
// that hand edits and procedure live together. Changing a pillar keeps a carved cave because the cave is
// an offset at fixed world positions, not a change of the parameters.
//
// Why a sparse block grid and not a replayed stroke list (docs/architecture.md, "The sculpt layer"):
// - Cost independent of history: meshing reads one offset a sample whether the artist made 10 strokes or
//   10,000; replaying strokes would cost every stroke at every load and every rebuild.
// - Smooth and flatten read the field they change. Replayed over a procedural field that has changed
//   since (a pillar moved), they would give another result; stored as offsets, they keep what the artist
//   saw when they made the stroke.
// - Undo is cheap: blocks are immutable and shared, so a snapshot of the layer (one undo step) copies a
//   map of pointers, and a stroke's step costs only the blocks it touched.
//
// The lattice is the project's density grid at the time the layer was made: the samples coincide, so the
// offsets add to the grid's samples exactly (no resampling, the CPU and GPU meshers add the same numbers).
// Should the grid change later, the layer is sampled trilinearly at the new grid's points.

#include "ParallelFor.h"
#include "ScalarField.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace strata {

// Sample (i, j, k) of the lattice sits at origin + spacing * (i, j, k); i, j, k may be negative.
struct SculptLattice {
    glm::vec3 origin{0.0f};
    float spacing = 0.0f;
    bool operator==(const SculptLattice&) const = default;
    // The lattice of a project's density grid: its origin, and its x spacing (cells are cubic when the
    // bounds and the block counts are; otherwise the smallest spacing, so no detail is lost).
    static SculptLattice ofGrid(const GridGeometry& grid);
};

// The layer's offsets on a grid's samples: a box of the grid (first sample, size), x fastest. What addTo
// adds, and what the GPU's density pass adds (render/GpuSculptLayer.h): one definition, the same floats.
struct SculptGridOffsets {
    glm::ivec3 first{0};
    glm::ivec3 size{0};
    std::vector<float> values;
    bool empty() const { return values.empty(); }
};

// A world-space box, empty when lo > hi on any axis.
struct SculptBox {
    glm::vec3 lo{1.0f};
    glm::vec3 hi{0.0f};
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    void include(const SculptBox& other);
    bool overlaps(const SculptBox& other) const;
};

// The largest offset a layer holds (a half's range is 65504).
inline constexpr float kSculptMaxOffset = 60000.0f;

class SculptLayer {
public:
    static constexpr int kBlockSide = 8;
    static constexpr int kBlockSamples = kBlockSide * kBlockSide * kBlockSide;
    using Block = std::array<float, kBlockSamples>;
    using BlockKey = std::array<int, 3>; // block (bx, by, bz) holds samples [8 bx, 8 bx + 8) ...
    using Blocks = std::map<BlockKey, std::shared_ptr<const Block>>;

    SculptLayer() = default;
    explicit SculptLayer(const SculptLattice& lattice) : lattice_(lattice) {}

    const SculptLattice& lattice() const { return lattice_; }
    bool empty() const { return blocks_.empty(); }
    const Blocks& blocks() const { return blocks_; }
    size_t memoryBytes() const { return blocks_.size() * (sizeof(Block) + 64); }

    // The offset at a lattice sample: 0 where no block holds it.
    float at(glm::ivec3 sample) const;
    // Trilinear between the lattice's samples (0 outside every block).
    float sample(glm::vec3 p) const;
    // The offsets on the grid's samples within the layer's reach: exact when the grid's samples are
    // lattice samples (the same spacing and an origin on the lattice: a layer made on this grid), trilinear
    // otherwise. Deterministic; empty when the reach misses the grid.
    SculptGridOffsets offsetsOn(const GridGeometry& grid, int threads = 0) const;
    // Adds to the field the floats offsetsOn(field's grid) gives (on the layer's own lattice straight from
    // the blocks, without the dense copy); with `only`, to the samples in that box alone (a field updated
    // where a stroke changed it: core/TerrainBuilder.h).
    void addTo(ScalarField& field, int threads = 0, const CancelFlag* cancel = nullptr,
               const SampleBox* only = nullptr) const;
    // Where the offsets of two layers can differ, as a world box holding every changed block's influence
    // (as reach() counts it); empty when they are equal. Null is an empty layer. nullopt when both hold
    // offsets on different lattices (everywhere, then). Costs a walk of both block maps, not a comparison
    // of their offsets, but where the layers hold different copies of a block.
    static std::optional<SculptBox> changedBetween(const SculptLayer* before, const SculptLayer* after);
    // The world box holding every non-zero offset's influence (one lattice step beyond the samples, where
    // trilinear reads fade out); empty for an empty layer.
    SculptBox reach() const;

    // Writes one sample's offset, rounded to half precision (the file's: core/SculptLayerJson.h) and
    // bounded by kSculptMaxOffset; copies its block if another layer shares it. Zeros leave blocks in
    // place (prune() drops the blocks left all zero).
    void set(glm::ivec3 sample, float value);
    // Drops blocks whose offsets are all zero: after a stroke, so that undoing into zero costs nothing.
    void prune();
    // Replaces the blocks, as read from a file; keys and values are the reader's to validate.
    void assignBlocks(Blocks blocks) { blocks_ = std::move(blocks); }

    // Same lattice and same offsets everywhere (blocks shared or not; a missing block equals one of zeros).
    bool operator==(const SculptLayer& other) const;

    // The lattice's FNV-1a plus the sum of blockHash over the blocks: equal layers (operator==) hash
    // equal, and a change of some blocks changes the hash by theirs alone.
    uint64_t contentHash() const;
    // The same from the sum of blockHash over a layer's blocks, taken where they were made (the reader).
    static uint64_t contentHash(const SculptLattice& lattice, uint64_t blockHashSum);
    // FNV-1a of a block's key and offsets; 0 for a block of zeros (it equals no block).
    static uint64_t blockHash(const BlockKey& key, const Block& block);

    static BlockKey blockOf(glm::ivec3 sample);
    static int indexInBlock(glm::ivec3 sample);

private:
    SculptLattice lattice_;
    Blocks blocks_;
};

// The project's layer (Project::sculpt): immutable once made and shared by every copy of the project
// (the undo history's, a rebuild's), so that copying a project never copies offsets; a stroke makes a
// new layer that shares the blocks it did not touch. Its content hash is taken once, when it is made:
// the mesh's inputs (core/MeshInputs.h) compare and key it on every edit.
struct SculptEdits {
    std::shared_ptr<const SculptLayer> layer; // null: nothing sculpted
    uint64_t hash = 0;                        // contentHash() of the layer, 0 when empty

    static SculptEdits of(SculptLayer layer);
    // The same for a layer with no block of zeros, whose blocks' hashes were summed where they were decoded
    // (core/SculptLayerJson.cpp, on every core): no pass over the megabytes again to prune and hash them.
    static SculptEdits ofPruned(SculptLayer layer, uint64_t blockHashSum);
    // `after` is `before`'s layer changed only within `changed` (a dab's box): the hash updated from the
    // blocks there, not taken again over the whole layer (a stroke's dabs come many times a second).
    static SculptEdits edited(const SculptEdits& before, SculptLayer after, const SculptBox& changed);
    bool empty() const { return !layer || layer->empty(); }
    bool operator==(const SculptEdits& other) const
    {
        if (layer == other.layer || (empty() && other.empty())) return true;
        return hash == other.hash && layer && other.layer && *layer == *other.layer;
    }
};

} // namespace strata
