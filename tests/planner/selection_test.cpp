// Selection: the cheapest collision-free candidate in cost order, whatever the threads and batch
// size.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <frenetix/checks/collision.hpp>
#include <frenetix/planner/selection.hpp>
#include <frenetix/planner/tracking.hpp>
#include <frenetix/prediction/occupancy.hpp>
#include <frenetix/scenario/obstacle_builder.hpp>
#include <frenetix/scenario/scenario.hpp>

#include "../support/test_support.hpp"
#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

using test::arc;
using test::evaluator;
using test::request;

TEST(Selection, CheapestCollisionFreeCandidateInCostOrder) {
    // A car standing on the reference 25 m ahead of the start (s = 35 on the arc, d = 0.5 lane):
    // the cheapest candidates drive into it; the selection must skip exactly those.
    const auto s = test::parked_car_on_arc(6.0);
    const auto world = prediction::Occupancy::build(s, 0, 31, prediction::PredictionConfig{});

    auto one = evaluator(1), two = evaluator(2);
    one->evaluate(request(8, 10, 10));
    two->evaluate(request(8, 10, 10));
    const checks::EgoFootprint ego{4.508, 1.610};
    SelectionChecks small_batches, large_batches;  // collision only
    small_batches.ego = large_batches.ego = ego;
    small_batches.batch = 16;
    large_batches.batch = 64;
    const Selection a = select_collision_free(*one, world, 0, small_batches);
    const Selection b = select_collision_free(*two, world, 0, large_batches);
    ASSERT_TRUE(a.candidate.has_value());
    EXPECT_EQ(a.candidate, b.candidate);  // independent of threads and batch size
    EXPECT_EQ(a.colliding, b.colliding);
    SelectionChecks single = small_batches;  // the shipped first batch on one thread
    single.batch = 1;
    const Selection one_by_one = select_collision_free(*one, world, 0, single);
    EXPECT_EQ(one_by_one.candidate, a.candidate);
    EXPECT_EQ(one_by_one.colliding, a.colliding);
    EXPECT_EQ(one_by_one.checked, a.checked);
    EXPECT_GT(a.colliding, 0u);  // the cheapest ones hit the car
    // Everything ranked before the choice collides; the choice itself does not.
    for (std::size_t k = 0; k < a.rank; ++k) {
        const auto c = one->result().ranking[k];
        EXPECT_TRUE(checks::first_collision(world, 0, one->x(c), one->y(c), one->theta(c), ego)
                        .has_value());
    }
    const auto c = *a.candidate;
    EXPECT_FALSE(
        checks::first_collision(world, 0, one->x(c), one->y(c), one->theta(c), ego).has_value());
    // The fates it reports (what render draws) agree with its counts and its choice.
    std::vector<CandidateFate> fates;
    small_batches.fates = &fates;
    const Selection f = select_collision_free(*one, world, 0, small_batches);
    ASSERT_EQ(f.candidate, a.candidate);
    ASSERT_EQ(fates.size(), one->candidate_count());
    const auto count = [&](CandidateFate x) {
        return static_cast<std::size_t>(std::count(fates.begin(), fates.end(), x));
    };
    const std::size_t feasible = one->result().feasible;
    EXPECT_EQ(count(CandidateFate::infeasible), one->candidate_count() - feasible);
    EXPECT_EQ(count(CandidateFate::colliding), f.colliding);
    EXPECT_EQ(count(CandidateFate::off_road), 0u);  // no road given
    EXPECT_EQ(count(CandidateFate::valid), 1u);
    EXPECT_EQ(fates[*f.candidate], CandidateFate::valid);
    // Judged on the tracked path with a cache, at a large and then a small margin (the ladder's
    // order): the same choices and counts as without one, and the second search starts from the
    // first one's simulations.
    const VehicleParameters veh = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2);
    SelectionChecks tracked = small_batches;
    tracked.fates = nullptr;
    tracked.tracking = &veh;
    const std::size_t c0 = one->result().ranking[0];
    tracked.start = {one->x(c0)[0], one->y(c0)[0], std::atan(veh.wheelbase() * one->kappa(c0)[0]),
                     one->v(c0)[0], one->theta(c0)[0]};
    TrackingCache cache;
    cache.reset(one->candidate_count(), one->steps());
    std::size_t simulated_before_small = 0;
    for (const double margin : {0.8, 0.0}) {
        tracked.ego = {4.508 + margin, 1.610 + margin};
        tracked.cache = nullptr;
        const Selection fresh = select_collision_free(*one, world, 0, tracked);
        tracked.cache = &cache;
        const Selection cached = select_collision_free(*one, world, 0, tracked);
        ASSERT_TRUE(fresh.candidate.has_value());
        EXPECT_EQ(cached.candidate, fresh.candidate) << margin;
        EXPECT_EQ(cached.checked, fresh.checked) << margin;
        EXPECT_EQ(cached.colliding, fresh.colliding) << margin;
        if (margin > 0.0) {
            for (std::size_t k = 0; k < one->candidate_count(); ++k)
                simulated_before_small += cache.done(k) > 0 ? 1 : 0;
        }
    }
    EXPECT_GT(simulated_before_small, 0u);
    EXPECT_EQ(count(CandidateFate::unchecked), feasible - f.checked);
    for (std::size_t k = 0; k < f.rank; ++k)
        EXPECT_EQ(fates[one->result().ranking[k]], CandidateFate::colliding) << k;
}

/// The reference for the end hold: candidate c's own path, braked straight ahead from its last
/// state at `b` to a stop and then standing, collision-free for `steps` steps after it.
bool holds_by_hand(const Evaluator& e, std::size_t c, const prediction::Occupancy& world,
                   const checks::EgoFootprint& ego, std::size_t steps, double b) {
    const auto x = e.x(c), y = e.y(c), th = e.theta(c), v = e.v(c);
    const std::size_t n = x.size();
    const double v_end = std::max(v[n - 1], 0.0);
    for (std::size_t k = 1; k <= steps; ++k) {
        const double t = std::min(0.1 * static_cast<double>(k), b > 0.0 ? v_end / b : 1e9);
        const double d = v_end * t - 0.5 * b * t * t;
        const std::vector<double> px{x[n - 1] + d * std::cos(th[n - 1])},
            py{y[n - 1] + d * std::sin(th[n - 1])}, pt{th[n - 1]};
        if (checks::first_collision(world, static_cast<int>(n - 1 + k), px, py, pt, ego))
            return false;
    }
    return true;
}

/// arc()'s road (parked_car_on_arc's, without its car) with one moving box: `length` x `width`
/// centred on the arc at s0 + speed * t, d = 0.5, from step `from` to step 120.
scenario::Scenario moving_box_on_arc(double s0, double speed, double length, double width,
                                     int from) {
    scenario::ScenarioData d = test::parked_car_on_arc(6.0).data();
    d.obstacles.clear();
    std::vector<scenario::State> states;
    for (int k = from; k <= 120; ++k) {
        const double s = s0 + speed * 0.1 * k;
        Vec2 at{};
        if (arc().to_cartesian(s, 0.5, at) != curvilinear::FrameStatus::ok)
            throw std::logic_error("the arc has no point at the box's s");
        states.push_back(scenario::exact_state(at, arc().at(s).theta, speed, k));
    }
    d.obstacles.push_back(scenario::rectangle_obstacle(8, scenario::ObstacleRole::dynamic_obstacle,
                                                       scenario::ObstacleType::car, length, width,
                                                       std::move(states)));
    return scenario::Scenario::create(std::move(d));
}

TEST(Selection, TheEndHoldPrefersTheCheapestEndThatCanStopClear) {
    // A car closing from 10 m behind the start at 14 m/s, never braking: ends on its line fail
    // the hold, whatever they brake at. Then a box across the whole road from step 35 on (after
    // every candidate's end): no end holds, and the first collision-free candidate is kept. In
    // each case the choice is what the hand reference says, for any batch size and threads.
    const std::vector<scenario::Scenario> worlds{moving_box_on_arc(0.0, 14.0, 4.5, 1.8, 0),
                                                 moving_box_on_arc(40.0, 0.0, 200.0, 14.0, 35)};
    std::size_t held_cases = 0, fallback_cases = 0;
    for (const scenario::Scenario& sc : worlds) {
        const auto world =
            prediction::Occupancy::build(sc, 0, 31 + 60, prediction::PredictionConfig{});
        auto one = evaluator(1), two = evaluator(2);
        one->evaluate(request(8, 10, 10));
        two->evaluate(request(8, 10, 10));
        const auto& ranking = one->result().ranking;
        const checks::EgoFootprint ego{4.508, 1.610};
        SelectionChecks plain;
        plain.ego = ego;
        plain.batch = 1;
        const Selection unheld = select_collision_free(*one, world, 0, plain);
        ASSERT_TRUE(unheld.candidate.has_value());
        for (const double b : {1.0, 3.0, 8.0}) {
            SelectionChecks hold = plain;
            hold.hold_steps = 60;
            hold.hold_deceleration = b;
            std::optional<std::size_t> first_clear, first_held;
            std::size_t failed_before = 0;
            for (std::size_t k = 0; k < one->result().feasible && !first_held; ++k) {
                const std::size_t c = ranking[k];
                if (checks::first_collision(world, 0, one->x(c), one->y(c), one->theta(c), ego))
                    continue;
                first_clear = first_clear.value_or(c);
                if (holds_by_hand(*one, c, world, ego, 60, b))
                    first_held = c;
                else
                    ++failed_before;
            }
            ASSERT_TRUE(first_clear.has_value());
            EXPECT_EQ(*first_clear, *unheld.candidate);
            const Selection a = select_collision_free(*one, world, 0, hold);
            SelectionChecks wide = hold;
            wide.batch = 64;
            const Selection w = select_collision_free(*two, world, 0, wide);
            ASSERT_TRUE(a.candidate.has_value()) << b;
            EXPECT_EQ(a.candidate, w.candidate) << b;
            EXPECT_EQ(a.unheld, w.unheld) << b;
            EXPECT_EQ(a.end_held, first_held.has_value()) << b;
            EXPECT_EQ(*a.candidate, first_held.value_or(*first_clear)) << b;
            EXPECT_EQ(a.unheld, failed_before) << b;
            held_cases += first_held && failed_before > 0;
            fallback_cases += !first_held;
        }
    }
    EXPECT_GE(held_cases, 2u);      // the follower: unheld ends passed over for a held one
    EXPECT_EQ(fallback_cases, 3u);  // the box: nothing holds, the first clear one is kept
}

// What a judged candidate costs, by hand: without tracking and without a road, the cheapest
// candidate (nothing in the way) is checked for collisions at each of its states and nothing is
// simulated; with tracking each state is also simulated once; with a road each is checked on it.
TEST(Selection, CountsTheStatesItSimulatesAndChecks) {
    const auto world = prediction::Occupancy::build(test::parked_car_on_arc(6.0), 0, 31,
                                                    prediction::PredictionConfig{});
    auto ev = evaluator(1);
    EvaluationRequest far = request(8, 10, 10);
    far.start.frenet.s = 200.0;  // the parked car (s = 35) is behind: the cheapest passes
    ev->evaluate(far);
    const std::uint64_t n = ev->steps();
    SelectionChecks checks;
    checks.ego = {4.508, 1.610};
    checks.batch = 1;
    const Selection plain = select_collision_free(*ev, world, 0, checks);
    ASSERT_TRUE(plain.candidate.has_value());
    ASSERT_EQ(plain.checked, 1u);
    EXPECT_EQ(plain.work, (CycleWork{.collision = n}));
    const VehicleParameters vehicle = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2);
    checks.tracking = &vehicle;
    const std::size_t c = ev->result().ranking[0];
    checks.start = {ev->x(c)[0], ev->y(c)[0], std::atan(vehicle.wheelbase() * ev->kappa(c)[0]),
                    ev->v(c)[0], ev->theta(c)[0]};
    const Selection tracked = select_collision_free(*ev, world, 0, checks);
    ASSERT_TRUE(tracked.candidate.has_value());
    EXPECT_EQ(tracked.work.tracked, tracked.work.collision);  // state by state, as far as it went
    EXPECT_EQ(tracked.work.tracked, n * tracked.checked);
    EXPECT_EQ(work_units(CycleWork{.evaluated = 7}), 7u);  // an evaluated state is the unit
    EXPECT_GT(work_units(tracked.work), work_units(plain.work));
}

// The work limit cuts a search at a batch boundary fixed by the work counted before it: the same
// candidates judged, the same choice and the same work for one thread and two, whatever the
// limit. A limit below the first batch's work judges that batch and no other.
TEST(Selection, AWorkLimitCutsTheSameWayOnAnyThreadCount) {
    const auto s = test::parked_car_on_arc(6.0);
    const auto world = prediction::Occupancy::build(s, 0, 31, prediction::PredictionConfig{});
    auto one = evaluator(1), two = evaluator(2);
    one->evaluate(request(8, 10, 10));
    two->evaluate(request(8, 10, 10));
    SelectionChecks checks;
    checks.ego = {4.508, 1.610};
    checks.batch = 1;
    const Selection full = select_collision_free(*one, world, 0, checks);
    ASSERT_TRUE(full.candidate.has_value());
    ASSERT_GT(full.checked, 8u);  // enough batches (1, 2, 4, ...) to cut between
    const std::uint64_t total = work_units(full.work);
    std::size_t cut = 0;
    for (std::uint64_t limit = 1; limit <= total + 1;
         limit += std::max<std::uint64_t>(1, total / 40)) {
        SelectionChecks limited = checks;
        limited.work_limit = limit;
        const Selection a = select_collision_free(*one, world, 0, limited);
        const Selection b = select_collision_free(*two, world, 0, limited);
        EXPECT_EQ(a.cut_short, b.cut_short) << limit;
        EXPECT_EQ(a.candidate, b.candidate) << limit;
        EXPECT_EQ(a.checked, b.checked) << limit;
        EXPECT_EQ(a.work, b.work) << limit;
        if (a.cut_short) {
            ++cut;
            EXPECT_FALSE(a.candidate.has_value()) << limit;
            EXPECT_GE(work_units(a.work), limit) << limit;  // it stopped because it was spent
        } else {
            EXPECT_EQ(a.candidate, full.candidate) << limit;
        }
    }
    EXPECT_GT(cut, 0u);
    SelectionChecks tiny = checks;
    tiny.work_limit = 1;
    EXPECT_EQ(select_collision_free(*one, world, 0, tiny).checked, 1u);  // the first batch only
}

// A spent budget (the cycle's) cuts the search short: nothing is judged, every feasible candidate
// stays unchecked and the search says it was cut (goal pass included); an unbounded limit changes
// nothing.
TEST(Selection, ASpentBudgetJudgesNothingAndAnUnboundedOneChangesNothing) {
    const auto s = test::parked_car_on_arc(6.0);
    const auto world = prediction::Occupancy::build(s, 0, 31, prediction::PredictionConfig{});
    auto ev = evaluator(2);
    ev->evaluate(request(8, 10, 10));
    SelectionChecks checks;
    checks.ego = {4.508, 1.610};
    checks.batch = 16;
    std::vector<CandidateFate> fates;
    checks.fates = &fates;
    const Selection full = select_collision_free(*ev, world, 0, checks);
    ASSERT_TRUE(full.candidate.has_value());
    ASSERT_GT(full.colliding, 0u);
    EXPECT_FALSE(full.cut_short);
    int goal_tests = 0;
    for (const bool with_goal : {false, true}) {
        SelectionChecks cut = checks;
        if (with_goal) {  // a goal nobody reaches: the goal pass runs first
            cut.reaches_goal = [&goal_tests](int, double, double, double, double) {
                ++goal_tests;
                return false;
            };
        }
        cut.work_limit = 0;
        const Selection none = select_collision_free(*ev, world, 0, cut);
        EXPECT_TRUE(none.cut_short) << with_goal;
        EXPECT_FALSE(none.candidate.has_value()) << with_goal;
        EXPECT_EQ(none.checked, 0u) << with_goal;
        EXPECT_EQ(static_cast<std::size_t>(
                      std::count(fates.begin(), fates.end(), CandidateFate::unchecked)),
                  ev->result().feasible)
            << with_goal;
        cut.work_limit = std::numeric_limits<std::uint64_t>::max();
        cut.reaches_goal = nullptr;
        const Selection same = select_collision_free(*ev, world, 0, cut);
        EXPECT_FALSE(same.cut_short);
        EXPECT_EQ(same.candidate, full.candidate);
        EXPECT_EQ(same.checked, full.checked);
        EXPECT_EQ(same.colliding, full.colliding);
    }
    EXPECT_EQ(goal_tests, 0);  // the spent budget stopped the goal pass before any test
}

TEST(Selection, RunsInTheEvaluatorsArenaSoItsThreadCountBoundsIt) {
    // The goal test runs inside the selection's parallel loops: it sees the arena they run in.
    const auto world = prediction::Occupancy::build(frenetix::test::straight_road_scenario(false),
                                                    0, 31, prediction::PredictionConfig{});
    for (const int threads : {1, 2}) {
        auto e = evaluator(threads);
        e->evaluate(request(8, 10, 10));
        std::atomic<int> widest{0};
        SelectionChecks checks;
        checks.ego = {4.508, 1.610};
        checks.reaches_goal = [&](int, double, double, double, double) {
            int seen = tbb::this_task_arena::max_concurrency();
            int old = widest.load();
            while (seen > old && !widest.compare_exchange_weak(old, seen)) {
            }
            return false;
        };
        const Selection sel = select_collision_free(*e, world, 0, checks);
        EXPECT_TRUE(sel.candidate.has_value());
        EXPECT_EQ(widest.load(), threads);
    }
}

// The goal pass skips a candidate when the goal is farther than the tracked ego can drive: the
// bound it relies on is that a tracked ego never outruns the faster of its start and the plan's
// speeds, so it is within i dt v_top of where it started after i steps. Random plans, random
// starts (some faster than the plan, some steered hard).
TEST(Selection, TrackedEgoStaysWithinTheSpeedBoundTheGoalPassUses) {
    const VehicleParameters p = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 1);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double dt = 0.1;
    const std::size_t n = 31;
    std::vector<double> v(n), kappa(n), x(n), y(n), th(n), vt(n);
    double tightest = 0.0;  // largest distance / bound seen
    for (int trial = 0; trial < 2000; ++trial) {
        KsState start{0.0, 0.0, 0.6 * (u(rng) - 0.5), 30.0 * u(rng), 6.3 * u(rng)};
        for (std::size_t i = 0; i < n; ++i) {
            v[i] = 35.0 * u(rng);
            kappa[i] = 0.4 * (u(rng) - 0.5);
        }
        simulate_tracking(p, start, v, kappa, dt, x, y, th, vt);
        double v_top = start.v;
        for (std::size_t i = 0; i < n; ++i) {
            v_top = std::max(v_top, v[i]);
            const double bound = static_cast<double>(i) * dt * v_top;
            const double dist = std::hypot(x[i] - start.x, y[i] - start.y);
            ASSERT_LE(dist, bound * (1.0 + 1e-9) + 1e-9) << trial << " step " << i;
            if (bound > 0.0)
                tightest = std::max(tightest, dist / bound);
        }
    }
    EXPECT_GT(tightest, 0.5);  // the bound is not vacuous
}

}  // namespace
}  // namespace frenetix::planner
