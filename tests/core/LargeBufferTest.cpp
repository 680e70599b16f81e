// Large buffers (core/LargeBuffer.h): mapped on their own from 4 MiB, aligned to a huge page, asked for
// transparent huge pages where the kernel has them, and freed by whoever holds them last.

#include "LargeBuffer.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QFileInfo>

#include <cstdint>
#include <cstring>
#include <utility>

using namespace strata;

namespace {

// The VmFlags line /proc/self/smaps gives the mapping holding `address`.
QByteArray vmFlagsAt(const void* address)
{
    QFile smaps(QStringLiteral("/proc/self/smaps"));
    if (!smaps.open(QIODevice::ReadOnly)) return {};
    const auto at = reinterpret_cast<uintptr_t>(address);
    bool inside = false;
    for (const QByteArray& line : smaps.readAll().split('\n')) {
        const qsizetype dash = line.indexOf('-'), space = line.indexOf(' ');
        if (dash > 0 && space > dash && !line.startsWith("VmFlags")) {
            bool okLo = false, okHi = false;
            const uintptr_t lo = line.left(dash).toULongLong(&okLo, 16);
            const uintptr_t hi = line.mid(dash + 1, space - dash - 1).toULongLong(&okHi, 16);
            if (okLo && okHi) {
                inside = at >= lo && at < hi;
                continue;
            }
        }
        if (inside && line.startsWith("VmFlags:")) return line;
    }
    return {};
}

} // namespace

TEST(LargeBuffer, ALargeOneIsAMappingOfItsOwnAlignedToAHugePage)
{
    LargeBuffer big(size_t(13) << 20);
    ASSERT_TRUE(big.mapped());
    EXPECT_EQ(reinterpret_cast<uintptr_t>(big.data()) % (size_t(2) << 20), 0u);
    std::memset(big.data(), 0x5a, big.size()); // all of it is writable
    EXPECT_EQ(big.data()[big.size() - 1], 0x5a);
    // Where the kernel has transparent huge pages, the mapping is marked for them ("hg"), granted or not.
    if (QFileInfo::exists(QStringLiteral("/sys/kernel/mm/transparent_hugepage/enabled"))) {
        EXPECT_TRUE(vmFlagsAt(big.data()).contains(" hg")) << vmFlagsAt(big.data()).toStdString();
    }
}

TEST(LargeBuffer, ASmallOneIsTheAllocatorsAndEmptyOnesWork)
{
    LargeBuffer small(1000);
    EXPECT_FALSE(small.mapped());
    EXPECT_EQ(reinterpret_cast<uintptr_t>(small.data()) % 64, 0u);
    std::memset(small.data(), 1, small.size());
    LargeBuffer none(0);
    EXPECT_NE(none.data(), nullptr);
    EXPECT_EQ(none.size(), 0u);
}

TEST(LargeBuffer, MovingHandsTheMemoryOver)
{
    LargeBuffer a(LargeBuffer::kMappedFrom);
    char* memory = a.data();
    memory[0] = 7;
    LargeBuffer b(std::move(a));
    EXPECT_EQ(b.data(), memory);
    EXPECT_EQ(b.data()[0], 7);
    EXPECT_EQ(a.size(), 0u); // NOLINT(bugprone-use-after-move): the moved-from state is part of the contract
    LargeBuffer c(16);
    c = std::move(b);
    EXPECT_EQ(c.data(), memory);
    EXPECT_TRUE(c.mapped());
}
