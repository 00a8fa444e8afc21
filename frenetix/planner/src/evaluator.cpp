#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <frenetix/common/tsan_region.hpp>
#include <frenetix/planner/evaluator.hpp>

namespace frenetix::planner {

using checks::Infeasibility;
using curvilinear::FrenetStateArc;

namespace {
constexpr double kMinSpeed = 1e-3;  // below it d' and d'' are not derived from time rates
}  // namespace

struct Evaluator::Arena {
    tbb::task_arena arena;
    explicit Arena(int threads) : arena(threads) {}
};

EvaluatorConfig EvaluatorConfig::from_config(ConfigNode n) {
    EvaluatorConfig c;
    c.threads = n.integer("threads");
    c.block_size = n.integer("block_size");
    n.finish();
    if (c.threads < 1 || c.threads > 256)
        n.fail("threads", "must be 1..256");
    if (c.block_size < 1)
        n.fail("block_size", "must be positive");
    return c;
}

Evaluator::Evaluator(const curvilinear::CurvilinearFrame& frame, VehicleParameters vehicle,
                     sampling::SamplingConfig sampling, costs::CostWeights weights,
                     EvaluatorConfig config)
    : frame_(frame),
      vehicle_(std::move(vehicle)),
      sampling_(sampling),
      weights_(weights),
      config_(config),
      limits_(vehicle_, sampling_.dt),
      arena_(std::make_unique<Arena>(config.threads)) {
    steps_ = static_cast<std::size_t>(sampling_.horizon_steps()) + 1;
    if (steps_ > kMaxSteps) {
        throw std::invalid_argument("evaluator: horizon / dt gives more than 1023 steps");
    }
}

Evaluator::~Evaluator() = default;

void Evaluator::execute(const std::function<void()>& f) const {
    arena_->arena.execute(f);
}

const EvaluationResult& Evaluator::evaluate(const EvaluationRequest& request) {
    generate(request);
    evaluate_candidates();
    rank();
    return result_;
}

void Evaluator::generate(const EvaluationRequest& req) {
    request_ = req;
    result_ = EvaluationResult{};
    const auto& st = req.start.frenet;
    const bool stopping = req.mode == LongitudinalMode::stopping;
    low_velocity_ = stopping || st.s_dot < sampling_.low_velocity_threshold;
    result_.low_velocity_mode = low_velocity_;
    const double dt = sampling_.dt;
    // Stopping: one end time, the cubic speed profile's (peak deceleration 1.5 v0 / T), on the
    // step grid and past the exact value, so that the ego is at rest at a step and the peak stays
    // strictly inside a deceleration given as exactly a_max.
    const double t_stop = 1.5 * std::max(st.s_dot, 0.0) / std::max(req.stop_deceleration, 1e-6);
    const std::vector<double> stop_time{(std::floor(t_stop / dt + 1e-9) + 1.0) * dt};
    const auto& times = stopping ? stop_time : req.grid.end_times;
    const std::size_t n_lon_per_T = stopping ? 1 : req.grid.end_speeds.size();
    build_longitudinal_set(times, n_lon_per_T);
    build_lateral_set(times);
    pair_profiles(times.size(), n_lon_per_T);
    const std::size_t need = pairs_.size() * steps_;
    grown_ = 0;
    if (x_.size() < need) {
        grown_ = need - x_.size();
        for (auto* ch : {&x_, &y_, &theta_, &v_, &a_, &kappa_})
            ch->resize(need);
    }
    cost_.resize(pairs_.size());
    reason_.resize(pairs_.size());
    converted_.resize(pairs_.size());
    tabulate();
}

void Evaluator::tabulate_longitudinal(std::size_t l) {
    const std::size_t n = steps_;
    const double dt = sampling_.dt;
    const auto& p = lon_poly_[l];
    const double T = lon_T_[l];
    LonStep* row = lon_steps_.data() + l * n;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) * dt;
        LonStep& o = row[i];
        if (low_velocity_) {
            // eval's fused form, as low-velocity mode has always converted.
            const auto e = p.eval(std::min(t, T));
            o = t <= T ? LonStep{e.x, e.dx, e.ddx, 0.0}
                       : LonStep{e.x + e.dx * (t - T), e.dx, 0.0, 0.0};
        } else if (t <= T) {
            p.eval2(t, o.s, o.s_dot, o.s_ddot);
        } else {
            double sT = 0.0, vT = 0.0, aT = 0.0;
            p.eval2(T, sT, vT, aT);
            o = {sT + vT * (t - T), vT, 0.0, 0.0};
        }
        o.inv_s_dot = o.s_dot > kMinSpeed ? 1.0 / o.s_dot : 0.0;
        stations_[l * n + i] = frame_.station(o.s);
    }
}

void Evaluator::tabulate() {
    // Every longitudinal profile is paired with every lateral one of its end time: its states and
    // the frame's stations along it are computed here once, not once per pair.
    const std::size_t n = steps_;
    const double dt = sampling_.dt;
    lon_steps_.resize(lon_poly_.size() * n);
    stations_.resize(lon_poly_.size() * n);
    lat_steps_.resize(low_velocity_ ? 0 : lat_poly_.size() * n);
    TsanRegion region;
    arena_->arena.execute([&] {
        // Range bodies (not the index overload, whose wrapper TBB builds on this stack).
        const auto longitudinal = [&](const tbb::blocked_range<std::size_t>& r) {
            const auto task = region.task();
            for (std::size_t l = r.begin(); l != r.end(); ++l) {
                if (lon_reject_[l] == Infeasibility::none)
                    tabulate_longitudinal(l);
            }
        };
        const auto lateral = [&](const tbb::blocked_range<std::size_t>& r) {
            const auto task = region.task();
            for (std::size_t l = r.begin(); l != r.end(); ++l) {
                for (std::size_t i = 0; i < n; ++i) {
                    const double t = static_cast<double>(i) * dt;
                    LatStep& o = lat_steps_[l * n + i];
                    o = {lat_d1_[l], 0.0, 0.0};
                    if (t <= lat_T_[l])
                        lateral_at(l, t, o.d, o.d_dot, o.d_ddot);
                }
            }
        };
        region.fork(longitudinal, lateral);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lon_poly_.size()), longitudinal);
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, lat_steps_.size() / std::max<std::size_t>(n, 1)),
            lateral);
    });
    region.joined();
}

void Evaluator::build_longitudinal_set(std::span<const double> times, std::size_t per_time) {
    // One profile per (T, end speed), checked in 1-D before pairing.
    const auto& st = request_.start.frenet;
    const bool stopping = request_.mode == LongitudinalMode::stopping;
    const double dt = sampling_.dt;
    lon_poly_.clear();
    lon_T_.clear();
    lon_reject_.clear();
    for (double T : times) {
        for (std::size_t k = 0; k < per_time; ++k) {
            sampling::Quintic p;
            const double v_end = stopping ? 0.0 : request_.grid.end_speeds[k];
            const auto q =
                sampling::quartic_velocity_keeping(st.s, st.s_dot, st.s_ddot, v_end, 0.0, T);
            std::copy(q.c.begin(), q.c.end(), p.c.begin());  // c5 stays 0
            Infeasibility reject = Infeasibility::none;
            const auto last = static_cast<std::size_t>(std::floor(T / dt + 1e-9));
            for (std::size_t i = 0; i <= last && reject == Infeasibility::none; ++i) {
                const auto e = p.eval(static_cast<double>(i) * dt);
                if (e.dx < -1e-5) {
                    reject = Infeasibility::negative_speed;
                } else if (e.ddx < -vehicle_.a_max || e.ddx > vehicle_.a_max) {
                    reject = Infeasibility::acceleration;
                }
            }
            lon_poly_.push_back(p);
            lon_T_.push_back(T);
            lon_reject_.push_back(reject);
        }
    }
}

void Evaluator::build_lateral_set(std::span<const double> times) {
    // One quintic per (T, end offset), to rest at the offset (time domain). In low-velocity mode
    // the lateral motion is a quintic over arc length whose length depends on the longitudinal
    // profile, so it is built per candidate instead.
    const auto& st = request_.start.frenet;
    const auto& grid = request_.grid;
    const bool stopping = request_.mode == LongitudinalMode::stopping;
    lat_poly_.clear();
    lat_second_.clear();
    lat_T_.clear();
    lat_d1_.clear();
    lat_split_.clear();
    lat_begin_.clear();
    for (double T : times) {
        lat_begin_.push_back(lat_poly_.size());
        for (double d1 : grid.end_offsets) {
            lat_poly_.push_back(low_velocity_ ? sampling::Quintic{}
                                              : sampling::quintic_boundary(
                                                    st.d, st.d_dot, st.d_ddot, d1, 0.0, 0.0, T));
            lat_second_.push_back({});
            lat_split_.push_back(T);
            lat_T_.push_back(T);
            lat_d1_.push_back(d1);
            // Delayed moves (time domain only): settle at the current offset, then move.
            if (low_velocity_ || stopping)
                continue;
            for (double delay : grid.lateral_delays) {
                if (!(delay > 0.0 && T - delay >= grid.min_move_time - 1e-9))
                    continue;
                lat_poly_.push_back(
                    sampling::quintic_boundary(st.d, st.d_dot, st.d_ddot, st.d, 0.0, 0.0, delay));
                lat_second_.push_back(
                    sampling::quintic_boundary(st.d, 0.0, 0.0, d1, 0.0, 0.0, T - delay));
                lat_split_.push_back(delay);
                lat_T_.push_back(T);
                lat_d1_.push_back(d1);
            }
        }
    }
    lat_begin_.push_back(lat_poly_.size());
}

void Evaluator::pair_profiles(std::size_t n_times, std::size_t per_time) {
    // Pairs with the same T, in (T, speed, lateral profile) order; a longitudinal profile the
    // prefilter rejected counts all its pairs as rejected.
    pairs_.clear();
    for (std::size_t t = 0; t < n_times; ++t) {
        const std::size_t n_lat = lat_begin_[t + 1] - lat_begin_[t];
        result_.sampled += n_lat * per_time;
        for (std::size_t k = 0; k < per_time; ++k) {
            const std::size_t lon = t * per_time + k;
            if (lon_reject_[lon] != Infeasibility::none) {
                result_.prefiltered += n_lat;
                result_.rejections[static_cast<std::size_t>(lon_reject_[lon])] += n_lat;
                continue;
            }
            for (std::size_t j = lat_begin_[t]; j < lat_begin_[t + 1]; ++j) {
                pairs_.push_back({static_cast<std::uint32_t>(lon), static_cast<std::uint32_t>(j)});
            }
        }
    }
    result_.evaluated = pairs_.size();
}

void Evaluator::lateral_at(std::size_t l, double t, double& d, double& d_dot,
                           double& d_ddot) const {
    if (t <= lat_split_[l])
        lat_poly_[l].eval2(t, d, d_dot, d_ddot);
    else
        lat_second_[l].eval2(t - lat_split_[l], d, d_dot, d_ddot);
}

FrenetStateArc Evaluator::time_state(const LonStep& lon, const LatStep& lat) {
    FrenetStateArc f{};
    f.s = lon.s;
    f.s_dot = lon.s_dot;
    f.s_ddot = lon.s_ddot;
    f.d = lat.d;
    if (f.s_dot > kMinSpeed) {
        f.d_prime = lat.d_dot * lon.inv_s_dot;
        f.d_pprime = (lat.d_ddot - f.d_prime * f.s_ddot) * (lon.inv_s_dot * lon.inv_s_dot);
    }
    return f;
}

Evaluator::ArcLateral Evaluator::arc_lateral(std::size_t c) const {
    // Low-velocity mode: d as a quintic in sigma = s - s0 over the distance the longitudinal
    // profile covers (solved once per candidate).
    const auto& st = request_.start;
    ArcLateral a;
    a.s0 = st.frenet.s;
    a.d0 = st.frenet.d;
    a.d1 = lat_d1_[pairs_[c].lat];
    a.length = lon_poly_[pairs_[c].lon].eval(lon_T_[pairs_[c].lon]).x - a.s0;
    if (a.length > 1e-3) {
        a.q = sampling::quintic_boundary(a.d0, st.d_prime, st.d_pprime, a.d1, 0.0, 0.0, a.length);
    }
    return a;
}

FrenetStateArc Evaluator::arc_state(const LonStep& lon, const ArcLateral& lat) {
    FrenetStateArc f{};
    f.s = lon.s;
    f.s_dot = lon.s_dot;
    f.s_ddot = lon.s_ddot;
    if (lat.length <= 1e-3) {
        f.d = lat.d0;
        return f;
    }
    const double sigma = f.s - lat.s0;
    if (sigma >= lat.length) {
        f.d = lat.d1;
    } else {
        const auto e = lat.q.eval(std::max(0.0, sigma));
        f.d = e.x;
        f.d_prime = e.dx;
        f.d_pprime = e.ddx;
    }
    return f;
}

double Evaluator::arc_lateral_jerk(std::size_t c, const ArcLateral& lat) const {
    // d(t) = q(sigma(t)) with sigma = s(t) - s0, so d''' = q''' s_dot^3 + 3 q'' s_dot s_ddot +
    // q' s_dddot: not a polynomial in t. Simpson's rule on 2 intervals per time step over [0, T]
    // (sigma reaches the quintic's length at T, d stays constant after).
    if (lat.length <= 1e-3)
        return 0.0;
    const auto& lon = lon_poly_[pairs_[c].lon];
    const double T = lon_T_[pairs_[c].lon];
    const int m = 2 * std::max(1, static_cast<int>(std::ceil(T / sampling_.dt)));
    const double h = T / m;
    double sum = 0.0;
    for (int k = 0; k <= m; ++k) {
        const auto e = lon.eval(k * h);
        const auto q = lat.q.eval(std::clamp(e.x - lat.s0, 0.0, lat.length));
        const double j = q.dddx * e.dx * e.dx * e.dx + 3.0 * q.ddx * e.dx * e.ddx + q.dx * e.dddx;
        sum += (k == 0 || k == m ? 1.0 : k % 2 == 1 ? 4.0 : 2.0) * j * j;
    }
    return sum * h / 3.0;
}

FrenetStateArc Evaluator::frenet_at(std::size_t c, std::size_t i) const {
    const LonStep& lon = lon_steps_[pairs_[c].lon * steps_ + i];
    if (low_velocity_)
        return arc_state(lon, arc_lateral(c));
    return time_state(lon, lat_steps_[pairs_[c].lat * steps_ + i]);
}

Evaluator::Profiles Evaluator::profiles(std::size_t c) const {
    const Pair p = pairs_[c];
    Profiles pr{lon_poly_[p.lon],
                lat_poly_[p.lat],
                lat_second_[p.lat],
                lon_T_[p.lon],
                lat_d1_[p.lat],
                lat_split_[p.lat],
                0.0,
                0.0};
    double aT = 0.0;
    pr.lon.eval2(pr.T, pr.sT, pr.vT, aT);
    return pr;
}

/// Per-candidate values the cost terms need beyond the channels, on the task's stack.
struct Evaluator::Scratch {
    std::array<double, kMaxSteps> d;        ///< lateral offset of the planned point
    std::array<double, kMaxSteps> s;        ///< arc length of the ego box centre
    std::array<double, kMaxSteps> heading;  ///< theta - theta_ref (0 unless weighted)
    std::uint32_t converted = 0;            ///< states converted before convert() returned
};

void Evaluator::evaluate_one(std::size_t c) {
    Scratch scratch;  // 24 KB on the stack: nothing allocated per candidate
    const Infeasibility reason = convert(c, scratch);
    reason_[c] = reason;
    converted_[c] = scratch.converted;
    cost_[c] = reason == Infeasibility::none ? cost_of(c, scratch) : 0.0;
}

Infeasibility Evaluator::convert(std::size_t c, Scratch& scratch) {
    const std::size_t n = steps_;
    const std::size_t base = c * n;
    // The longitudinal states and stations come from the tables; the lateral state from the
    // table (time domain) or the candidate's arc-length quintic (low-velocity mode). frenet_at()
    // reads the same, and is what the tests compare this loop against.
    const LonStep* lon = lon_steps_.data() + pairs_[c].lon * n;
    const curvilinear::Station* station = stations_.data() + pairs_[c].lon * n;
    const LatStep* lat = low_velocity_ ? nullptr : lat_steps_.data() + pairs_[c].lat * n;
    const ArcLateral arc = low_velocity_ ? arc_lateral(c) : ArcLateral{};
    const checks::KinematicView view{{theta_.data() + base, n},
                                     {v_.data() + base, n},
                                     {a_.data() + base, n},
                                     {kappa_.data() + base, n}};
    for (std::size_t i = 0; i < n; ++i) {
        scratch.converted = static_cast<std::uint32_t>(i + 1);
        const FrenetStateArc f =
            low_velocity_ ? arc_state(lon[i], arc) : time_state(lon[i], lat[i]);
        if (f.s_dot < -1e-5)
            return Infeasibility::negative_speed;
        curvilinear::CartesianState out{};
        if (station[i].status != curvilinear::FrameStatus::ok ||
            curvilinear::frenet_to_cartesian(frame_, station[i], f, out) ==
                curvilinear::StateStatus::out_of_domain) {
            return Infeasibility::out_of_domain;
        }
        x_[base + i] = out.x;
        y_[base + i] = out.y;
        theta_[base + i] = out.theta;
        v_[base + i] = out.v;
        a_[base + i] = out.a;
        kappa_[base + i] = out.kappa;
        scratch.d[i] = f.d;
        scratch.s[i] = f.s + request_.centre_offset;
        // The only kinematic check: a step is checked as it is converted (rates against the step
        // before), so an infeasible candidate stops at its first violating point and a feasible
        // one has passed check_kinematics over all its steps.
        const Infeasibility reason = checks::check_step(limits_, view, i);
        if (reason != Infeasibility::none)
            return reason;
        scratch.heading[i] =
            weights_.orientation_offset > 0.0 ? out.theta - station[i].ref.theta : 0.0;
    }
    return Infeasibility::none;
}

double Evaluator::cost_of(std::size_t c, const Scratch& scratch) const {
    const std::size_t n = steps_;
    const double dt = sampling_.dt;
    const Profiles pr = profiles(c);
    const double T = pr.T, split = pr.split;
    costs::CostInputs in;
    in.longitudinal_jerk_integral = pr.lon.squared_jerk_integral(T);
    in.lateral_jerk_integral =
        low_velocity_ ? arc_lateral_jerk(c, arc_lateral(c))
                      : pr.lat.squared_jerk_integral(std::min(split, T)) +
                            (split < T ? pr.second.squared_jerk_integral(T - split) : 0.0);
    in.v = {v_.data() + c * n, n};
    in.a = {a_.data() + c * n, n};
    in.d = {scratch.d.data(), n};
    in.heading_offset = {scratch.heading.data(), n};
    in.desired_speed = request_.desired_speed;
    in.dt = dt;
    in.obstacles = request_.obstacles;
    in.s_centre = {scratch.s.data(), n};
    in.gap_offset = request_.gap_offset;
    auto s_at = [&](double t) { return t <= T ? pr.lon.eval(t).x : pr.sT + pr.vT * (t - T); };
    in.goal = request_.goal;
    in.horizon = static_cast<double>(n - 1) * dt;
    in.s_at_late = s_at(request_.goal.t_late);
    in.s_at_early = s_at(request_.goal.t_early);
    return costs::evaluate_costs(weights_, in).total;
}

void Evaluator::evaluate_candidates() {
    const std::size_t count = pairs_.size();
    const auto block = static_cast<std::size_t>(config_.block_size);
    TsanRegion region;
    arena_->arena.execute([&] {
        const auto body = [&](const tbb::blocked_range<std::size_t>& r) {
            const auto task = region.task();
            for (std::size_t c = r.begin(); c != r.end(); ++c)
                evaluate_one(c);
        };
        region.fork(body);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, block), body,
                          tbb::simple_partitioner());
    });
    region.joined();
    // Counting after the parallel pass keeps the counts independent of scheduling.
    result_.feasible = 0;
    result_.converted_states = 0;
    for (std::size_t c = 0; c < count; ++c) {
        result_.converted_states += converted_[c];
        if (reason_[c] == Infeasibility::none) {
            ++result_.feasible;
        } else {
            ++result_.rejections[static_cast<std::size_t>(reason_[c])];
        }
    }
}

void Evaluator::rank() {
    auto& order = result_.ranking;
    order.resize(pairs_.size());
    for (std::size_t c = 0; c < order.size(); ++c)
        order[c] = static_cast<std::uint32_t>(c);
    // A strict total order (feasible first, cost, index): any sort gives the same answer.
    auto before = [this](std::uint32_t l, std::uint32_t r) {
        const bool fl = reason_[l] == Infeasibility::none;
        const bool fr = reason_[r] == Infeasibility::none;
        if (fl != fr)
            return fl;
        if (fl && cost_[l] != cost_[r])
            return cost_[l] < cost_[r];
        return l < r;
    };
#ifdef FRENETIX_TSAN
    // TBB's sort runs in tasks TsanRegion cannot reach; the order is the same (see above).
    std::sort(order.begin(), order.end(), before);
#else
    arena_->arena.execute([&] { tbb::parallel_sort(order.begin(), order.end(), before); });
#endif
}

}  // namespace frenetix::planner
