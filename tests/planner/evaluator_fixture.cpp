#include "evaluator_fixture.hpp"

#include <cmath>
#include <vector>

#include <frenetix/common/vehicle.hpp>
#include <frenetix/curvilinear/settings.hpp>
#include <frenetix/planner/settings.hpp>

namespace frenetix::planner::test {

const curvilinear::CurvilinearFrame& arc() {
    static const curvilinear::CurvilinearFrame f = [] {
        std::vector<Vec2> pts;
        for (int i = 0; i <= 600; ++i) {
            const double phi = 300.0 / 500.0 * i / 600.0;
            pts.push_back({500.0 * std::sin(phi), 500.0 - 500.0 * std::cos(phi)});
        }
        return curvilinear::CurvilinearFrame(std::move(pts));
    }();
    return f;
}

EvaluationRequest request(int nt, int nv, int nd, double v0) {
    EvaluationRequest r;
    r.start.frenet = {10.0, v0, 0.0, 0.5, 0.0, 0.0};
    r.grid.end_times = sampling::linspace(1.1, 3.0, nt);
    r.grid.end_speeds = sampling::linspace(0.1, 20.0, nv);
    r.grid.end_offsets = sampling::linspace(-3.0, 3.0, nd);
    r.desired_speed = 15.0;
    return r;
}

std::unique_ptr<Evaluator> evaluator(int threads, costs::CostWeights w) {
    EvaluatorConfig c;
    c.threads = threads;
    c.block_size = 16;
    return std::make_unique<Evaluator>(arc(), load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2),
                                       sampling::SamplingConfig{}, w, c);
}

PlannerSetup shipped_setup() {
    PlannerSetup s;
    s.planner = load_planner_settings(FRENETIX_TEST_CONFIG_DIR "/planner.yaml");
    s.route = curvilinear::load_route_settings(FRENETIX_TEST_CONFIG_DIR "/route.yaml");
    s.vehicle = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
    return s;
}

}  // namespace frenetix::planner::test
