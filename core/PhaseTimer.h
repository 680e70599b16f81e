#pragma once
// Wall-clock phases of one run, for `strata render --verbose` (issue 12: where a render spends its time).
// Phases may overlap (texture decoding runs beside the meshing), so each is kept as its start and its
// length from one origin, the process's own start: the first phase can then include what happens before
// main() (the dynamic loader binding Qt, OpenImageIO, OpenColorIO and Mesa). Thread-safe; no GL.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <mutex>
#include <string>
#include <vector>

#include <unistd.h>

namespace strata {

class PhaseTimer {
public:
    using Clock = std::chrono::steady_clock;
    struct Phase {
        std::string name;
        double startMs = 0; // from the process's start
        double ms = 0;
        int depth = 0; // 1: a part of the phase before it (the mesh's density, marching cubes, AO)
    };

    PhaseTimer()
        : origin_(Clock::now() - std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double, std::milli>(processAgeMs())))
    {
    }

    // Milliseconds since the process started (Linux: its start time in /proc/self/stat, in clock ticks,
    // so to about 10 ms); 0 where that cannot be read.
    static double processAgeMs()
    {
        std::FILE* f = std::fopen("/proc/self/stat", "r");
        if (!f) return 0;
        char buffer[1024] = {};
        const size_t n = std::fread(buffer, 1, sizeof buffer - 1, f);
        std::fclose(f);
        // Field 22 (starttime) counts from the ')' that ends field 2, the command name (which may hold
        // spaces): 20 fields after it.
        std::string text(buffer, n);
        size_t at = text.rfind(')');
        for (int field = 0; field < 20 && at != std::string::npos; ++field) at = text.find(' ', at + 1);
        if (at == std::string::npos) return 0;
        const double ticks = std::strtod(text.c_str() + at + 1, nullptr);
        timespec now{};
        ::clock_gettime(CLOCK_BOOTTIME, &now);
        const double nowMs = double(now.tv_sec) * 1e3 + double(now.tv_nsec) * 1e-6;
        const double age = nowMs - ticks * 1e3 / double(::sysconf(_SC_CLK_TCK));
        return age > 0 ? age : 0;
    }

    double nowMs() const { return std::chrono::duration<double, std::milli>(Clock::now() - origin_).count(); }

    void add(std::string name, double startMs, double ms, int depth = 0)
    {
        add({{std::move(name), startMs, ms, depth}});
    }
    // A phase with its parts after it, in one step: another thread's phase cannot come between them.
    void add(std::vector<Phase> phases)
    {
        std::lock_guard lock(mutex_);
        phases_.insert(phases_.end(), phases.begin(), phases.end());
    }

    // Times from construction to destruction (or end()).
    class Scope {
    public:
        Scope(PhaseTimer* timer, std::string name)
            : timer_(timer)
            , name_(std::move(name))
            , startMs_(timer ? timer->nowMs() : 0)
        {
        }
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;
        ~Scope() { end(); }
        void end()
        {
            if (timer_) timer_->add(name_, startMs_, timer_->nowMs() - startMs_);
            timer_ = nullptr;
        }

    private:
        PhaseTimer* timer_;
        std::string name_;
        double startMs_;
    };

    std::vector<Phase> phases() const
    {
        std::lock_guard lock(mutex_);
        return phases_;
    }

    // One line a phase: its name, how long it took and where it started, in the order they started (each
    // phase's parts under it), then the wall time so far.
    std::string report() const
    {
        std::vector<std::vector<Phase>> groups; // a phase and its parts
        for (const Phase& p : phases()) {
            if (p.depth == 0 || groups.empty()) groups.emplace_back();
            groups.back().push_back(p);
        }
        std::stable_sort(groups.begin(), groups.end(),
                         [](const auto& a, const auto& b) { return a.front().startMs < b.front().startMs; });
        std::string text;
        char line[160];
        for (const auto& group : groups)
            for (const Phase& p : group) {
                std::snprintf(line, sizeof line, "  %-*s%-*s %8.1f ms  (at %7.1f ms)\n", 2 * p.depth, "",
                              34 - 2 * p.depth, p.name.c_str(), p.ms, p.startMs);
                text += line;
            }
        std::snprintf(line, sizeof line, "  %-34s %8.1f ms\n", "wall", nowMs());
        return text + line;
    }

private:
    Clock::time_point origin_;
    mutable std::mutex mutex_;
    std::vector<Phase> phases_;
};

} // namespace strata
