#pragma once
// Memory for buffers of megabytes that are made, written whole at once and read soon: the sculpt layer's
// decoded data and blocks when a project is read. On the 2-core VM every first touch of a fresh 4 KiB page
// costs ~10 us in the kernel, which made the 48 MB a 1,000-stroke layer passes through on its way in
// ~120 ms of a 130 ms read (docs/benchmarks.md, "Sculpting"). Large buffers are mapped on their own and
// asked for transparent huge pages (Linux's MADV_HUGEPAGE; in the "madvise" mode Debian and most
// distributions set, only memory that asks gets them): one fault a 2 MiB page. Where the kernel grants none
// (THP off, no free huge page), they are ordinary pages. With the kernel's default defrag setting a first
// fault there may compact memory to find a huge page: on a machine short of free memory it can take longer
// than small pages would, never fail.

#include <cstddef>

namespace strata {

class LargeBuffer {
public:
    // `bytes` of uninitialised memory, aligned to at least 64 bytes; throws std::bad_alloc when there is none.
    explicit LargeBuffer(size_t bytes);
    ~LargeBuffer();
    LargeBuffer(LargeBuffer&& other) noexcept;
    LargeBuffer& operator=(LargeBuffer&& other) noexcept;
    LargeBuffer(const LargeBuffer&) = delete;
    LargeBuffer& operator=(const LargeBuffer&) = delete;

    char* data() { return data_; }
    const char* data() const { return data_; }
    size_t size() const { return size_; }
    // Whether the memory is a mapping of its own asked for huge pages (a buffer this large is).
    bool mapped() const { return mapping_ != nullptr; }

    // Below this, the allocator's memory: a huge page for less would be mostly waste.
    static constexpr size_t kMappedFrom = size_t(4) << 20;

private:
    void release();
    char* data_ = nullptr;
    size_t size_ = 0;
    void* mapping_ = nullptr; // the whole mapping when mapped, aligned within it
    size_t mappingBytes_ = 0;
};

// The same advice for memory another allocator gave and nothing has touched yet (a QByteArray about to be
// read into): the whole 2 MiB pages inside [data, data + bytes) are asked for; less than that, nothing.
void adviseHugePages(void* data, size_t bytes);

} // namespace strata
