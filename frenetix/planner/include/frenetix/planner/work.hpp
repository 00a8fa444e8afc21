#pragma once

#include <cstdint>

namespace frenetix::planner {

/// The work a planning cycle did, counted in the operations that take its time. The cycle budget
/// (loop.cycle_budget_work) is spent in these units rather than in milliseconds, so that where it
/// cuts a cycle, and so the solution, is the same on any machine, under any load and with any
/// number of threads.
struct CycleWork {
    std::uint64_t evaluated = 0;   ///< candidate states converted and checked (evaluator)
    std::uint64_t candidates = 0;  ///< candidates generated, paired and ranked (evaluator)
    std::uint64_t grown = 0;       ///< candidate states of fresh buffer memory (evaluator, cache)
    std::uint64_t tracked = 0;     ///< candidate states simulated by KS tracking (selection)
    std::uint64_t collision = 0;   ///< tracked states checked against the obstacles
    std::uint64_t road = 0;        ///< tracked states checked against the road

    CycleWork& operator+=(const CycleWork& o) {
        evaluated += o.evaluated;
        candidates += o.candidates;
        grown += o.grown;
        tracked += o.tracked;
        collision += o.collision;
        road += o.road;
        return *this;
    }
    friend bool operator==(const CycleWork&, const CycleWork&) = default;
};

/// Work units of `w`: each count weighted by what one operation of its kind costs, relative to
/// one evaluated candidate state (1 unit). The weights are the least-squares fit of cycle time
/// against the counts over the corpus (README, "The cycle budget"); a unit is about 27 ns of one
/// core of the project's VM.
[[nodiscard]] std::uint64_t work_units(const CycleWork& w);

}  // namespace frenetix::planner
