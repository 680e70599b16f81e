#include "LargeBuffer.h"

#include <sys/mman.h>

#include <cstdint>
#include <algorithm>
#include <cstdlib>
#include <new>
#include <utility>

namespace strata {
namespace {

constexpr size_t kHugePage = size_t(2) << 20; // x86-64's and most arm64 kernels' transparent huge page

size_t roundUp(size_t n, size_t to)
{
    return (n + to - 1) / to * to;
}

} // namespace

LargeBuffer::LargeBuffer(size_t bytes) : size_(bytes)
{
    if (bytes < kMappedFrom) {
        data_ = static_cast<char*>(std::aligned_alloc(64, roundUp(std::max<size_t>(bytes, 1), 64)));
        if (!data_) throw std::bad_alloc();
        return;
    }
    if (bytes > SIZE_MAX / 2) throw std::bad_alloc(); // no such memory; and roundUp below cannot wrap
    // A huge page is only granted to a whole aligned 2 MiB of the mapping: map one page more and start at
    // the first aligned address in it. The unaligned slack is never touched, so it costs no memory; the
    // last huge page, if granted, may hold up to 2 MiB past `bytes`.
    const size_t used = roundUp(bytes, kHugePage);
    mappingBytes_ = used + kHugePage;
    mapping_ = ::mmap(nullptr, mappingBytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapping_ == MAP_FAILED) {
        mapping_ = nullptr;
        throw std::bad_alloc();
    }
    const auto start = roundUp(reinterpret_cast<uintptr_t>(mapping_), kHugePage);
    data_ = reinterpret_cast<char*>(start);
    // Advice, not a requirement: where transparent huge pages are off it fails and the pages are small.
    (void)::madvise(data_, used, MADV_HUGEPAGE);
}

void adviseHugePages(void* data, size_t bytes)
{
    if (bytes < LargeBuffer::kMappedFrom) return;
    const uintptr_t begin = roundUp(reinterpret_cast<uintptr_t>(data), kHugePage);
    const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) / kHugePage * kHugePage;
    if (end > begin) (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

LargeBuffer::~LargeBuffer()
{
    release();
}

void LargeBuffer::release()
{
    if (mapping_) ::munmap(mapping_, mappingBytes_);
    else std::free(data_);
    data_ = nullptr;
    mapping_ = nullptr;
    size_ = mappingBytes_ = 0;
}

LargeBuffer::LargeBuffer(LargeBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)),
      mapping_(std::exchange(other.mapping_, nullptr)), mappingBytes_(std::exchange(other.mappingBytes_, 0))
{
}

LargeBuffer& LargeBuffer::operator=(LargeBuffer&& other) noexcept
{
    if (this != &other) {
        release();
        data_ = std::exchange(other.data_, nullptr);
        size_ = std::exchange(other.size_, 0);
        mapping_ = std::exchange(other.mapping_, nullptr);
        mappingBytes_ = std::exchange(other.mappingBytes_, 0);
    }
    return *this;
}

} // namespace strata
