#pragma once

#include <cstdint>
#include <random>
#include <string>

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

/// The CommonRoad metadata of a generated scenario (2020a, its ID, the template and seed as its
/// source, an empty location); the template adds its tags.
[[nodiscard]] scenario::ScenarioMetadata generated_meta(ScenarioTemplate t, std::uint64_t seed,
                                                        double dt);
/// A number for SUMO's XML (4 decimals).
[[nodiscard]] std::string xml_number(double v);
/// SUMO's vTypes "car" and "truck", the drivers drawn within CommonRoad's interactive defaults.
[[nodiscard]] std::string vehicle_types(Draw& r);
/// A speed limit: 80, 100 or 120 km/h.
[[nodiscard]] double draw_limit(Draw& r);

/// The drafts of the templates on one carriageway (highway, overtake).
[[nodiscard]] ScenarioDraft draft_carriageway(ScenarioTemplate t, std::uint64_t seed);

/// The drafts of the templates whose roads meet at junctions (merge, lane drop, T junction,
/// crossroads): their lanelets come from SUMO's network (ScenarioDraft::on_net).
[[nodiscard]] ScenarioDraft draft_on_net(ScenarioTemplate t, std::uint64_t seed);

}  // namespace frenetix::sim
