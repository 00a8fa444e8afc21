#include <frenetix/planner/work.hpp>

namespace frenetix::planner {

namespace {
// What one operation of each kind costs, an evaluated state being 1: the least-squares fit of
// cycle time against the counts over the 188 corpus scenarios with the budget off (24,112
// cycles, one thread, two plans at a time on the project's 2-core VM; rounded to integers, the
// correlation 0.986; one unit took 26.7 ns there). A tracked state's collision check is mostly
// in its weight: the two counts move together, the fit cannot tell them apart.
constexpr std::uint64_t kEvaluated = 1;
constexpr std::uint64_t kCandidates = 16;  // generation, pairing, ranking: per candidate
constexpr std::uint64_t kGrown = 1;        // first touch of fresh buffer memory
constexpr std::uint64_t kTracked = 9;      // one RK4 tracking step
constexpr std::uint64_t kCollision = 2;
constexpr std::uint64_t kRoad = 18;  // the drivable-area query of one box
}  // namespace

std::uint64_t work_units(const CycleWork& w) {
    return kEvaluated * w.evaluated + kCandidates * w.candidates + kGrown * w.grown +
           kTracked * w.tracked + kCollision * w.collision + kRoad * w.road;
}

}  // namespace frenetix::planner
