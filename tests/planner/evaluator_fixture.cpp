#include "evaluator_fixture.hpp"

#include <cmath>
#include <stdexcept>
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

scenario::Scenario parked_car_on_arc(double half_width_m) {
    scenario::ScenarioData d;
    d.meta.benchmark_id = "ZAM_Select-1_1_T-1";
    scenario::Lanelet l;
    l.id = 1;
    for (std::size_t i = 0; i < arc().size(); i += 10) {
        const double th = arc().theta()[i];
        const Vec2 p{arc().x()[i], arc().y()[i]};
        l.left.points.push_back(p + half_width_m * Vec2{-std::sin(th), std::cos(th)});
        l.right.points.push_back(p - half_width_m * Vec2{-std::sin(th), std::cos(th)});
    }
    l.types = {scenario::LaneletType::urban};
    d.lanelets.push_back(l);
    scenario::Obstacle o;
    o.id = 9;
    o.role = scenario::ObstacleRole::static_obstacle;
    o.type = scenario::ObstacleType::parked_vehicle;
    o.shape = {scenario::Rectangle{4.5, 1.8, {}, 0.0}};
    Vec2 at{};
    if (arc().to_cartesian(35.0, 0.5, at) != curvilinear::FrameStatus::ok)
        throw std::logic_error("the arc has no point at s = 35, d = 0.5");
    scenario::State st;
    st.position = at;
    st.orientation = scenario::RealRange::of(arc().at(35.0).theta);
    st.time = scenario::StepRange::of(0);
    o.initial_state = st;
    d.obstacles.push_back(o);
    scenario::PlanningProblem p;
    p.id = 2;
    p.initial_state.position = {arc().x()[20], arc().y()[20]};
    p.initial_state.velocity = scenario::RealRange::of(10.0);
    d.planning_problems.push_back(p);
    return scenario::Scenario::create(std::move(d));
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
