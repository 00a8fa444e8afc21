#pragma once

#include <cstdint>
#include <random>

#include <frenetix/sim/scenario_generator.hpp>

namespace frenetix::sim {

/// Numbers drawn from a seed, identical on every platform: mt19937_64's output is standardised,
/// the standard distributions are not, so the mapping to ranges is ours.
class Draw {
  public:
    explicit Draw(std::uint64_t seed) : engine_(seed) {}
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) {
        const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
        return lo + (hi - lo) * u;
    }
    /// Uniform whole number in [lo, hi].
    int integer(int lo, int hi) {
        return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
    }

  private:
    std::mt19937_64 engine_;
};

/// The drafts of the templates on one carriageway (highway, overtake).
[[nodiscard]] ScenarioDraft draft_carriageway(ScenarioTemplate t, std::uint64_t seed);

}  // namespace frenetix::sim
