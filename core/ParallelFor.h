#pragma once
// Runs fn(i) for i in [0, count) on up to `threads` threads (0: one per hardware thread), handing out
// indices dynamically so uneven items balance. Deterministic results are the caller's job: each item
// must write only its own output. When `cancel` becomes true no further items start.

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace strata {

inline int resolveThreadCount(int threads)
{
    return threads > 0 ? threads : std::max(1, int(std::thread::hardware_concurrency()));
}

using CancelFlag = std::atomic<bool>;

inline bool cancelled(const CancelFlag* cancel)
{
    return cancel && cancel->load(std::memory_order_relaxed);
}

template <class Fn> void parallelFor(size_t count, int threads, Fn&& fn, const CancelFlag* cancel = nullptr)
{
    const size_t workers = std::min(size_t(resolveThreadCount(threads)), count);
    if (workers <= 1) {
        for (size_t i = 0; i < count && !cancelled(cancel); ++i) fn(i);
        return;
    }
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t i = next++; i < count && !cancelled(cancel); i = next++) fn(i);
    };
    std::vector<std::jthread> pool;
    pool.reserve(workers - 1);
    for (size_t w = 1; w < workers; ++w) pool.emplace_back(work);
    work();
}

} // namespace strata
