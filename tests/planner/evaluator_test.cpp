// The evaluator: counts add up, ranking order, candidate conversion against single-point
// conversion, 1 vs 2 threads bit-identical, the distance term, stopping, delayed and
// low-velocity modes.
#include <cmath>

#include <gtest/gtest.h>

#include <frenetix/planner/evaluator.hpp>
#include <frenetix/planner/selection.hpp>

#include "evaluator_fixture.hpp"

namespace frenetix::planner {
namespace {

using checks::Infeasibility;
using test::arc;
using test::evaluator;
using test::request;

TEST(Evaluator, CountsAddUpAndRankingIsOrdered) {
    auto e = evaluator(2);
    const EvaluationResult& r = e->evaluate(request(8, 10, 10));
    EXPECT_EQ(r.sampled, 800u);
    EXPECT_EQ(r.evaluated + r.prefiltered, r.sampled);
    std::size_t rejected = 0;
    for (std::size_t k = 0; k < checks::kInfeasibilityCount; ++k)
        rejected += r.rejections[k];
    EXPECT_EQ(r.rejections[0], 0u);  // "none" is never a rejection
    EXPECT_EQ(r.feasible + rejected, r.sampled);
    EXPECT_GT(r.feasible, 100u);
    EXPECT_GT(r.prefiltered, 0u);  // braking from 10 to 0.1 m/s in 1.1 s exceeds a_max
    ASSERT_EQ(r.ranking.size(), r.evaluated);
    for (std::size_t k = 0; k < r.ranking.size(); ++k) {
        const bool feasible = e->reason(r.ranking[k]) == Infeasibility::none;
        EXPECT_EQ(feasible, k < r.feasible);
        if (k > 0 && feasible) {
            EXPECT_LE(e->cost(r.ranking[k - 1]), e->cost(r.ranking[k]));
        }
    }
    // The best candidate heads for the desired speed and the reference path.
    const auto best = r.ranking.front();
    EXPECT_NEAR(e->v(best).back(), 15.0, 3.0);
    EXPECT_LT(std::abs(e->end_offset(best)), 1.0);
}

/// Candidate c's Frenet state at time t built straight from its longitudinal profile and the
/// given lateral value (position, speed, acceleration at t), both held past T.
template <class LateralEval>
curvilinear::FrenetState independent_state(const Evaluator& e, std::size_t c, double t,
                                           const LateralEval& lat) {
    const double T = e.end_time(c);
    const auto lon = e.longitudinal(c).eval(std::min(t, T));
    return {lon.x + (t > T ? lon.dx * (t - T) : 0.0),
            lon.dx,
            t > T ? 0.0 : lon.ddx,
            t > T ? e.end_offset(c) : lat.x,
            t > T ? 0.0 : lat.dx,
            t > T ? 0.0 : lat.ddx};
}

/// Candidate c's Cartesian channels at step i equal the single-point conversion of fs.
void expect_channels_match(const Evaluator& e, std::size_t c, std::size_t i,
                           const curvilinear::FrenetState& fs) {
    curvilinear::CartesianState cs{};
    ASSERT_EQ(curvilinear::frenet_to_cartesian(arc(), fs, cs), curvilinear::StateStatus::ok);
    ASSERT_NEAR(e.x(c)[i], cs.x, 1e-9) << c << " " << i;
    ASSERT_NEAR(e.y(c)[i], cs.y, 1e-9);
    ASSERT_NEAR(e.theta(c)[i], cs.theta, 1e-9);
    ASSERT_NEAR(e.v(c)[i], cs.v, 1e-9);
    ASSERT_NEAR(e.a(c)[i], cs.a, 1e-9);
    ASSERT_NEAR(e.kappa(c)[i], cs.kappa, 1e-9);
}

TEST(Evaluator, CandidateConversionMatchesSinglePointConversion) {
    auto e = evaluator(1);
    const EvaluationResult& r = e->evaluate(request(8, 10, 10));
    const double dt = 0.1;
    int checked = 0;
    for (std::size_t k = 0; k < r.feasible; k += 7) {
        const std::size_t c = r.ranking[k];
        const double T = e->end_time(c);
        ASSERT_EQ(e->lateral_delay(c), 0.0);  // the regular grid has no delayed moves
        for (std::size_t i = 0; i < e->steps(); ++i) {
            // Independent: the time-domain state straight from the two polynomials.
            const double t = static_cast<double>(i) * dt;
            const auto fs = independent_state(*e, c, t, e->lateral(c).eval(std::min(t, T)));
            expect_channels_match(*e, c, i, fs);
            if (testing::Test::HasFatalFailure())
                return;
            Vec2 p{};
            ASSERT_EQ(arc().to_cartesian(fs.s, fs.d, p), curvilinear::FrameStatus::ok);
            ASSERT_NEAR(e->x(c)[i], p.x, 1e-9);
        }
        ++checked;
    }
    EXPECT_GT(checked, 10);
}

// One pass of kinematic checks (each step as it is converted) is all a candidate gets: every
// feasible one must pass the whole-trajectory check, and the cheapest infeasible ones were
// rejected for a kinematic reason or the domain, never silently.
TEST(Evaluator, FeasibleCandidatesPassTheWholeTrajectoryCheck) {
    auto e = evaluator(1);
    const EvaluationResult& r = e->evaluate(request(11, 34, 34));
    const auto p = load_vehicle(FRENETIX_TEST_CONFIG_DIR "/vehicles", 2);
    ASSERT_GT(r.feasible, 1000u);
    for (std::size_t k = 0; k < r.feasible; ++k) {
        const std::size_t c = r.ranking[k];
        ASSERT_EQ(checks::check_kinematics(p, 0.1, {e->theta(c), e->v(c), e->a(c), e->kappa(c)}),
                  checks::Infeasibility::none)
            << c;
    }
    EXPECT_LT(r.feasible, r.evaluated);  // some were rejected: the check is not vacuous
}

// Low-velocity mode plans d over arc length, d(t) = q(s(t) - s0); its lateral jerk cost is the
// integral of d'''(t)^2. At constant speed v that is v^5 times q's own squared-jerk integral
// over [0, L] (d''' = q''' v^3, dt = dsigma / v): the hand-derived value it must equal.
TEST(Evaluator, LowVelocityLateralJerkCostIsTheTimeIntegralOfTheComposedJerk) {
    const double v = 1.5, T = 3.0;  // below the 2 m/s threshold
    EvaluationRequest req = request(1, 1, 1, v);
    req.grid.end_times = {T};
    req.grid.end_speeds = {v};  // the quartic to the same speed at zero acceleration: s linear
    req.grid.end_offsets = {0.4, 0.5, 0.6};  // gentle: 0.1 m over 4.5 m
    costs::CostWeights with;
    with.lateral_jerk = 1.0;
    costs::CostWeights without = with;
    without.lateral_jerk = 0.0;
    auto a = evaluator(1, with);
    auto b = evaluator(1, without);
    const EvaluationResult& ra = a->evaluate(req);
    b->evaluate(req);
    ASSERT_TRUE(ra.low_velocity_mode);
    ASSERT_EQ(ra.feasible, 3u);
    for (std::size_t c = 0; c < 3; ++c) {
        const double d1 = a->end_offset(c);
        const auto q = sampling::quintic_boundary(0.5, 0.0, 0.0, d1, 0.0, 0.0, v * T);
        const double expected = std::pow(v, 5) * q.squared_jerk_integral(v * T);
        if (d1 != 0.5) {
            ASSERT_GT(expected, 1e-3);
        }
        EXPECT_NEAR(a->cost(c) - b->cost(c), expected, 1e-6 * (1.0 + expected)) << d1;
    }
}

TEST(Evaluator, OneAndTwoThreadsGiveBitIdenticalResults) {
    costs::CostWeights w;
    w.orientation_offset = 0.5;  // exercise every term
    w.acceleration = 0.1;
    auto one = evaluator(1, w);
    auto two = evaluator(2, w);
    const auto req = request(11, 34, 34);
    const EvaluationResult& a = one->evaluate(req);
    const EvaluationResult& b = two->evaluate(req);
    ASSERT_EQ(a.ranking, b.ranking);
    EXPECT_EQ(a.rejections, b.rejections);
    EXPECT_EQ(a.feasible, b.feasible);
    for (std::size_t c = 0; c < one->candidate_count(); ++c) {
        ASSERT_EQ(one->cost(c), two->cost(c)) << c;  // bit-identical, not just close
        ASSERT_EQ(one->reason(c), two->reason(c));
    }
}

TEST(Evaluator, ObstacleTermAddsTheSlowReferenceCostAndFavoursKeepingDistance) {
    // A car 25 m ahead in the ego's lane, driving at 8 m/s, during the whole horizon.
    costs::ObstaclesAlongPlan table;
    for (int i = 0; i <= 30; ++i) {
        const std::vector<costs::FrenetObstacle> row{{35.0 + 0.8 * i, 0.5}};
        table.add_step(row);
    }
    costs::CostWeights w;
    w.distance_to_obstacles = 50.0;
    auto plain = evaluator(1);
    auto with = evaluator(1, w);
    EvaluationRequest req = request(8, 10, 10);
    plain->evaluate(req);
    req.obstacles = &table;
    req.centre_offset = 1.5;
    req.gap_offset = 0.67;
    const EvaluationResult& res = with->evaluate(req);
    ASSERT_GT(res.feasible, 50u);
    std::size_t checked = 0;
    for (std::size_t k = 0; k < res.feasible; ++k) {
        const auto c = res.ranking[k];
        std::vector<double> s, d;
        for (std::size_t i = 0; i < with->steps(); ++i) {
            const auto f = with->frenet_at(c, i);
            s.push_back(f.s + 1.5);
            d.push_back(f.d);
        }
        const double term = costs::distance_to_obstacles(table, s, d, 0.67, 0.1);
        ASSERT_NEAR(with->cost(c) - plain->cost(c), 50.0 * term, 1e-9 * (1.0 + term)) << c;
        ++checked;
    }
    EXPECT_EQ(checked, res.feasible);
    // The cheapest candidate stays farther behind the car than the cheapest without the term.
    const auto gap_at_end = [](const Evaluator& e) {
        return 35.0 + 0.8 * 30 - e.frenet_at(e.result().ranking[0], e.steps() - 1).s;
    };
    EXPECT_GT(gap_at_end(*with), gap_at_end(*plain));
}

TEST(Evaluator, ReusesItsArenaAcrossRequestsOfDifferentSize) {
    auto e = evaluator(2);
    const auto big = e->evaluate(request(11, 34, 34)).ranking;
    const auto small = e->evaluate(request(8, 10, 10));
    auto fresh = evaluator(2);
    EXPECT_EQ(fresh->evaluate(request(8, 10, 10)).ranking, small.ranking);
    EXPECT_EQ(e->evaluate(request(11, 34, 34)).ranking, big);
}

TEST(Evaluator, StoppingModeComesToRestWithinTheDecelerationsDistance) {
    auto e = evaluator(1);
    EvaluationRequest r = request(8, 1, 5, 8.0);
    r.mode = LongitudinalMode::stopping;
    r.stop_deceleration = 5.0;
    r.grid.end_offsets.push_back(0.5);  // the current offset, as the level grids add it
    // v(t) = v0 (1 - 3 tau^2 + 2 tau^3) over T = 1.5 v0 / 5 = 2.4 s, moved to the next step (2.5 s)
    // so that the peak 1.5 v0 / T at tau = 1/2 stays inside a deceleration given as exactly
    // a_max: 4.8 m/s^2; distance v0 T / 2 = 10 m. The offsets are reached along it.
    const EvaluationResult& res = e->evaluate(r);
    EXPECT_EQ(res.sampled, 6u);  // one end time, not the grid's 8
    EXPECT_TRUE(res.low_velocity_mode);
    // At the vehicle's own steering-rate bound only the straight stop is feasible over 10 m (a
    // 1 m shift needs about 1.3 rad/s); the cycle checks emergencies with the relaxed bounds.
    ASSERT_GT(res.feasible, 0u);
    for (std::size_t k = 0; k < res.feasible; ++k) {
        const auto c = res.ranking[k];
        const double T = e->end_time(c);
        EXPECT_NEAR(T, 2.5, 1e-12);
        double peak = 0.0;
        for (std::size_t i = 0; i < e->steps(); ++i) {
            const auto f = e->frenet_at(c, i);
            peak = std::max(peak, -f.s_ddot);
            EXPECT_GE(f.s_dot, -1e-9);
        }
        EXPECT_LE(peak, 4.8 + 1e-9);
        EXPECT_GT(peak, 4.79);  // sampled at 0.1 s, next to the peak at T / 2 = 1.25 s
        const auto end = e->frenet_at(c, e->steps() - 1);
        EXPECT_NEAR(end.s, 20.0, 1e-9);
        EXPECT_NEAR(end.s_dot, 0.0, 1e-9);
        EXPECT_NEAR(end.d, e->end_offset(c), 1e-9);
    }
}

TEST(Evaluator, DelayedLateralMovesSettleThenMoveAsTheirTwoQuinticsSay) {
    auto e = evaluator(1);
    EvaluationRequest r = request(8, 4, 5);
    r.start.frenet.d_dot = 0.2;  // moving sideways at the start: the hold must settle first
    r.grid.lateral_delays = {1.0};
    r.grid.min_move_time = 1.1;
    const EvaluationResult& res = e->evaluate(r);
    // End times 1.1 .. 3.0 (8): the delayed move needs T >= 2.1, which the last three have.
    std::size_t expected = 0;
    for (double T : r.grid.end_times)
        expected += 4 * 5 * (T >= 2.1 - 1e-9 ? 2 : 1);
    EXPECT_EQ(res.sampled, expected);
    EXPECT_EQ(r.grid.size(), expected);
    int delayed = 0;
    const double dt = 0.1;
    for (std::size_t k = 0; k < res.feasible; ++k) {
        const std::size_t c = res.ranking[k];
        if (e->lateral_delay(c) == 0.0)
            continue;
        ++delayed;
        EXPECT_DOUBLE_EQ(e->lateral_delay(c), 1.0);
        const double T = e->end_time(c);
        const auto& st = r.start.frenet;
        const auto settle = sampling::quintic_boundary(st.d, st.d_dot, st.d_ddot, st.d, 0, 0, 1.0);
        const auto move = sampling::quintic_boundary(st.d, 0, 0, e->end_offset(c), 0, 0, T - 1.0);
        for (std::size_t i = 0; i < e->steps(); ++i) {
            const double t = static_cast<double>(i) * dt;
            const auto lat = t <= 1.0 ? settle.eval(t) : move.eval(std::min(t, T) - 1.0);
            const auto fs = independent_state(*e, c, t, lat);
            expect_channels_match(*e, c, i, fs);
            if (testing::Test::HasFatalFailure())
                return;
            ASSERT_NEAR(e->frenet_at(c, i).d, fs.d, 1e-12);
        }
        // Held: back at the start offset (at rest sideways) when the move begins.
        EXPECT_NEAR(e->frenet_at(c, 10).d, st.d, 1e-12);
    }
    EXPECT_GT(delayed, 0);
}

TEST(Evaluator, LowVelocityModePlansLaterallyOverArcLength) {
    auto e = evaluator(1);
    EvaluationRequest r = request(8, 10, 5, 1.0);  // 1 m/s < the 2 m/s threshold
    r.start.d_prime = 0.0;
    const EvaluationResult& res = e->evaluate(r);
    EXPECT_TRUE(res.low_velocity_mode);
    ASSERT_GT(res.feasible, 0u);
    for (std::size_t k = 0; k < res.feasible; ++k) {
        const auto c = res.ranking[k];
        const auto end = e->frenet_at(c, e->steps() - 1);
        EXPECT_NEAR(end.d, e->end_offset(c), 1e-9);  // the offset is reached by the horizon
        // Heading follows d' = dd/ds, defined at any speed.
        const auto mid = e->frenet_at(c, 5);
        curvilinear::CartesianState cs{};
        ASSERT_EQ(curvilinear::frenet_to_cartesian(arc(), mid, cs), curvilinear::StateStatus::ok);
        EXPECT_NEAR(e->theta(c)[5], cs.theta, 1e-12);
    }
}

}  // namespace
}  // namespace frenetix::planner
