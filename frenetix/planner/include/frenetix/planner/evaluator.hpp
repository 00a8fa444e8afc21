#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include <frenetix/checks/kinematic.hpp>
#include <frenetix/common/config.hpp>
#include <frenetix/common/vehicle.hpp>
#include <frenetix/costs/planner_costs.hpp>
#include <frenetix/curvilinear/frame.hpp>
#include <frenetix/curvilinear/frenet_state.hpp>
#include <frenetix/sampling/grid.hpp>
#include <frenetix/sampling/polynomial.hpp>

namespace frenetix::planner {

/// The longest candidate, in time steps: per-candidate scratch arrays of this size live on the
/// stack in the evaluator and in selection (no allocation per trajectory).
inline constexpr std::size_t kMaxSteps = 1024;

struct EvaluatorConfig {
    int threads = 2;      ///< size of the evaluator's TBB task arena
    int block_size = 64;  ///< candidates per parallel task
    friend bool operator==(const EvaluatorConfig&, const EvaluatorConfig&) = default;
    [[nodiscard]] static EvaluatorConfig from_config(ConfigNode node);
};

/// Where the plan starts, in Frenet coordinates: the time-domain state, and the arc-length form
/// of the lateral state (d' = dd/ds, d'' = d2d/ds2), which low-velocity mode uses instead.
struct StartState {
    curvilinear::FrenetState frenet;
    double d_prime = 0.0;
    double d_pprime = 0.0;
};

/// Longitudinal end condition of the sampled profiles.
enum class LongitudinalMode {
    velocity_keeping,  ///< quartic to an end speed (the grid's end_speeds)
    /// To standstill: the speed falls as a smooth cubic from the start's to 0 within
    /// T = 1.5 v0 / stop_deceleration (its peak deceleration), the offsets reached along the
    /// stopping distance (over arc length, as in low-velocity mode: a sideways move needs forward
    /// motion). One end time; the grid's end times are not used.
    stopping,
};

struct EvaluationRequest {
    StartState start;
    costs::GoalWindow goal;
    sampling::SamplingGrid grid;
    double desired_speed = 0.0;
    LongitudinalMode mode = LongitudinalMode::velocity_keeping;
    double stop_deceleration = 0.0;  ///< peak deceleration (m/s^2), stopping mode only
    /// Obstacle centres per plan step for the distance-to-obstacles cost (not owned; may be null).
    const costs::ObstaclesAlongPlan* obstacles = nullptr;
    double centre_offset = 0.0;  ///< ego box centre ahead of the planned point (b_r), metres
    double gap_offset = 0.0;     ///< subtracted from the gap (TR1: vehicle width / 2.5)
};

struct EvaluationResult {
    std::size_t sampled = 0;      ///< grid.size() (stopping: |d|)
    std::size_t prefiltered = 0;  ///< pairs removed by the 1-D longitudinal prefilter
    std::size_t evaluated = 0;    ///< pairs converted and checked
    std::size_t feasible = 0;
    /// States converted over all evaluated pairs (each stops at its first failing state): with
    /// the feasible ones' costs, what the evaluation's time follows (the cycle budget counts it).
    std::uint64_t converted_states = 0;
    bool low_velocity_mode = false;
    /// Rejections by reason over all sampled pairs (prefiltered pairs included).
    checks::RejectionCounts rejections{};
    /// Evaluated candidate indices: feasible ones by ascending cost, then infeasible ones; ties
    /// by index, so the order is the same whatever the thread count.
    std::vector<std::uint32_t> ranking;
};

/// Generates, converts, checks, costs and ranks sampled trajectories for one planning cycle.
/// Allocates its arena once and grows it only when a request needs more room; the per-candidate
/// hot path allocates nothing.
class Evaluator {
  public:
    Evaluator(const curvilinear::CurvilinearFrame& frame, VehicleParameters vehicle,
              sampling::SamplingConfig sampling, costs::CostWeights weights,
              EvaluatorConfig config);
    ~Evaluator();
    Evaluator(const Evaluator&) = delete;
    Evaluator& operator=(const Evaluator&) = delete;

    /// All stages.
    const EvaluationResult& evaluate(const EvaluationRequest& request);

    // The stages one by one (the benchmark times them separately).
    void generate(const EvaluationRequest& request);  ///< 1-D sets, prefilter, pairing
    void evaluate_candidates();                       ///< conversion, feasibility, costs
    void rank();
    [[nodiscard]] const EvaluationResult& result() const { return result_; }
    /// Runs f inside the evaluator's task arena, so that parallel work on its candidates (the
    /// selection's checks) uses at most `threads` threads too.
    void execute(const std::function<void()>& f) const;

    [[nodiscard]] std::size_t steps() const { return steps_; }
    [[nodiscard]] std::size_t candidate_count() const { return pairs_.size(); }
    /// Candidate states by which the last evaluate() grew the channels (0 when they were large
    /// enough): fresh memory, whose first touch costs page faults (the cycle budget counts it).
    [[nodiscard]] std::size_t grown() const { return grown_; }

    /// Channels of evaluated candidate c, one value per step (t = i dt).
    [[nodiscard]] std::span<const double> x(std::size_t c) const { return channel(x_, c); }
    [[nodiscard]] std::span<const double> y(std::size_t c) const { return channel(y_, c); }
    [[nodiscard]] std::span<const double> theta(std::size_t c) const { return channel(theta_, c); }
    [[nodiscard]] std::span<const double> v(std::size_t c) const { return channel(v_, c); }
    [[nodiscard]] std::span<const double> a(std::size_t c) const { return channel(a_, c); }
    [[nodiscard]] std::span<const double> kappa(std::size_t c) const { return channel(kappa_, c); }
    [[nodiscard]] double cost(std::size_t c) const { return cost_[c]; }
    [[nodiscard]] checks::Infeasibility reason(std::size_t c) const { return reason_[c]; }
    [[nodiscard]] double end_time(std::size_t c) const { return lon_T_[pairs_[c].lon]; }
    [[nodiscard]] const sampling::Quintic& longitudinal(std::size_t c) const {
        return lon_poly_[pairs_[c].lon];
    }
    /// Candidate c's lateral quintic (the settling one up to the delay for a delayed move).
    [[nodiscard]] const sampling::Quintic& lateral(std::size_t c) const {
        return lat_poly_[pairs_[c].lat];
    }
    /// When candidate c's lateral move starts (0 unless it was sampled with a delay).
    [[nodiscard]] double lateral_delay(std::size_t c) const {
        const auto l = pairs_[c].lat;
        return lat_split_[l] < lat_T_[l] ? lat_split_[l] : 0.0;
    }
    [[nodiscard]] double end_offset(std::size_t c) const { return lat_d1_[pairs_[c].lat]; }

    /// The Frenet state of candidate c at step i, exactly as the evaluator converted it (for tests
    /// and for materialising a chosen plan).
    [[nodiscard]] curvilinear::FrenetStateArc frenet_at(std::size_t c, std::size_t i) const;

  private:
    std::size_t grown_ = 0;
    struct Pair {
        std::uint32_t lon, lat;
    };
    [[nodiscard]] std::span<const double> channel(const std::vector<double>& ch,
                                                  std::size_t c) const {
        return {ch.data() + c * steps_, steps_};
    }
    /// Candidate c's two profiles, and the longitudinal state at its end time T.
    struct Profiles {
        const sampling::Quintic& lon;
        const sampling::Quintic& lat;     ///< up to split
        const sampling::Quintic& second;  ///< after split (a delayed move)
        double T, d1, split;
        double sT, vT;  ///< s and s_dot at T (the constant-speed tail starts there)
    };
    [[nodiscard]] Profiles profiles(std::size_t c) const;
    struct Scratch;
    void evaluate_one(std::size_t c);
    /// Frenet -> Cartesian into the channels, each step checked as it is converted; stops at the
    /// first failing step.
    [[nodiscard]] checks::Infeasibility convert(std::size_t c, Scratch& scratch);
    /// A 1-D profile's state at one step (the tables generate() fills).
    struct LonStep {
        double s, s_dot, s_ddot;
        double inv_s_dot;  ///< 1 / s_dot (0 at or below kMinSpeed): d' and d'' without a division
    };
    struct LatStep {
        double d, d_dot, d_ddot;
    };
    /// Low-velocity mode's lateral motion of one candidate: a quintic over arc length.
    struct ArcLateral {
        sampling::Quintic q;
        double s0 = 0.0, d0 = 0.0, d1 = 0.0, length = 0.0;
    };
    [[nodiscard]] static curvilinear::FrenetStateArc time_state(const LonStep& lon,
                                                                const LatStep& lat);
    [[nodiscard]] ArcLateral arc_lateral(std::size_t c) const;
    [[nodiscard]] static curvilinear::FrenetStateArc arc_state(const LonStep& lon,
                                                               const ArcLateral& lat);
    /// Integral of d'''(t)^2 of a low-velocity candidate (its lateral jerk cost).
    [[nodiscard]] double arc_lateral_jerk(std::size_t c, const ArcLateral& lat) const;
    [[nodiscard]] double cost_of(std::size_t c, const Scratch& scratch) const;
    // generate()'s steps.
    void build_longitudinal_set(std::span<const double> times, std::size_t per_time);
    void build_lateral_set(std::span<const double> times);
    void pair_profiles(std::size_t n_times, std::size_t per_time);
    /// The 1-D profiles' states per step and the frame's stations along the longitudinal ones.
    void tabulate();
    /// One longitudinal profile's states and stations (a task of tabulate).
    void tabulate_longitudinal(std::size_t l);
    /// Lateral profile l at time t (t <= its T).
    void lateral_at(std::size_t l, double t, double& d, double& d_dot, double& d_ddot) const;

    const curvilinear::CurvilinearFrame& frame_;
    VehicleParameters vehicle_;
    sampling::SamplingConfig sampling_;
    costs::CostWeights weights_;
    EvaluatorConfig config_;
    checks::KinematicLimits limits_;
    struct Arena;  // the TBB task_arena, kept out of this header (TBB headers are heavy)
    std::unique_ptr<Arena> arena_;
    std::size_t steps_ = 0;

    EvaluationRequest request_;
    bool low_velocity_ = false;
    // 1-D sets (longitudinal profiles are stored as quintics; a quartic has c5 = 0).
    std::vector<sampling::Quintic> lon_poly_;
    std::vector<double> lon_T_;
    std::vector<checks::Infeasibility> lon_reject_;
    // Lateral profiles: lat_poly_ up to lat_split_ (T for a move that starts at once), then, for
    // a delayed move, lat_second_ (in time since the split) up to T. lat_begin_[t]..[t + 1] are
    // end time t's.
    std::vector<sampling::Quintic> lat_poly_, lat_second_;
    std::vector<double> lat_T_, lat_d1_, lat_split_;
    std::vector<std::size_t> lat_begin_;
    std::vector<Pair> pairs_;
    // Longitudinal profile x step: states and stations; lateral profile x step: states (time
    // domain only). Filled by tabulate().
    std::vector<LonStep> lon_steps_;
    std::vector<curvilinear::Station> stations_;
    std::vector<LatStep> lat_steps_;
    // Arena: channel x candidate x step, grown on demand, never shrunk.
    std::vector<double> x_, y_, theta_, v_, a_, kappa_;
    std::vector<double> cost_;
    std::vector<checks::Infeasibility> reason_;
    std::vector<std::uint32_t> converted_;  ///< Scratch::converted per candidate
    EvaluationResult result_;
};

}  // namespace frenetix::planner
