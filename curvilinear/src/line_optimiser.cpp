#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

#include <nlopt.h>

#include <frenetix/curvilinear/line_optimiser.hpp>

namespace frenetix::curvilinear {

LineOptimiserConfig LineOptimiserConfig::from_config(ConfigNode node) {
    LineOptimiserConfig c;
    c.trigger_curvature = node.real_in("trigger_curvature", 0.0, 10.0);
    c.window_m = node.real_in("window_m", 0.0, 500.0);
    c.edge_clearance_m = node.real_in("edge_clearance_m", 0.0, 10.0);
    c.weight_curvature = node.real_in("weight_curvature", 0.0, 1e6);
    c.weight_curvature_rate = node.real_in("weight_curvature_rate", 0.0, 1e6);
    c.weight_offset = node.real_in("weight_offset", 0.0, 1e6);
    c.control_spacing_m = node.real_in("control_spacing_m", 0.1, 50.0);
    c.max_evaluations = node.integer("max_evaluations");
    if (c.max_evaluations < 1 || c.max_evaluations > 1000000)
        node.fail("max_evaluations", "must be in [1, 1000000]");
    node.finish();
    return c;
}

double menger_curvature(Vec2 a, Vec2 b, Vec2 c) {
    const Vec2 u = b - a, v = c - b, w = c - a;
    const double denom = norm(u) * norm(v) * norm(w);
    if (!(denom > 1e-18))
        return 0.0;
    return 2.0 * cross(u, v) / denom;
}

std::vector<Vec2> left_normals(std::span<const Vec2> path) {
    std::vector<Vec2> n(path.size(), Vec2{0.0, 0.0});
    if (path.size() < 2)
        return n;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const Vec2 t = path[std::min(i + 1, path.size() - 1)] - path[i == 0 ? 0 : i - 1];
        const double len = norm(t);
        if (len > 1e-12)
            n[i] = Vec2{-t.y / len, t.x / len};
    }
    return n;
}

namespace {

/// Uniform cubic B-spline basis centred at 0 (support (-2, 2), partition of unity).
double basis(double t) {
    t = std::abs(t);
    if (t < 1.0)
        return (4.0 - 6.0 * t * t + 3.0 * t * t * t) / 6.0;
    if (t < 2.0)
        return (2.0 - t) * (2.0 - t) * (2.0 - t) / 6.0;
    return 0.0;
}

/// The problem NLopt's callback sees. The offsets e_i are a cubic B-spline over arc length with
/// controls every control_spacing_m (a few dozen variables instead of a vertex each: the
/// curvature-rate term differentiates e three times, so per-vertex offsets make the problem
/// too ill-conditioned for a quasi-Newton method).
struct Problem {
    std::span<const Vec2> base;
    std::vector<Vec2> normal;
    std::vector<std::size_t> control;  ///< control index of each variable
    std::vector<double> e;             ///< offset per vertex
    std::size_t first = 0, last = 0;   ///< vertices the variables can move: [first, last)
    double h = 1.0, H = 2.0;           ///< vertex and control spacing
    LineOptimiserConfig c;
    int evaluations = 0;

    [[nodiscard]] Vec2 point(std::size_t i) const { return base[i] + e[i] * normal[i]; }
    [[nodiscard]] double kappa(std::size_t i) const {
        return menger_curvature(point(i - 1), point(i), point(i + 1));
    }
    [[nodiscard]] double weight(std::size_t i, std::size_t k) const {
        return basis(static_cast<double>(i) * h / H - static_cast<double>(k));
    }
    /// The vertices control k moves: |s_i - k H| < 2 H.
    void support(std::size_t k, std::size_t& lo, std::size_t& hi) const {
        const double a = (static_cast<double>(k) - 2.0) * H / h,
                     b = (static_cast<double>(k) + 2.0) * H / h;
        lo = static_cast<std::size_t>(std::max(0.0, std::floor(a) + 1.0));
        hi = std::min(base.size(), static_cast<std::size_t>(std::max(0.0, std::ceil(b))));
    }
    void set(const double* x) {
        std::fill(e.begin() + static_cast<std::ptrdiff_t>(first),
                  e.begin() + static_cast<std::ptrdiff_t>(last), 0.0);
        for (std::size_t v = 0; v < control.size(); ++v) {
            std::size_t lo = 0, hi = 0;
            support(control[v], lo, hi);
            for (std::size_t i = lo; i < hi; ++i)
                e[i] += x[v] * weight(i, control[v]);
        }
    }
    /// The cost terms that vertex j's offset changes: the curvatures at j-1..j+1, the rate
    /// terms between j-2..j+2 and j's offset term.
    [[nodiscard]] double local(std::size_t j) const {
        const std::size_t n = base.size();
        const std::size_t lo = j >= 2 ? j - 2 : 0, hi = std::min(j + 2, n - 1);
        double k[5] = {0, 0, 0, 0, 0};
        for (std::size_t i = lo; i <= hi; ++i)
            k[i - lo] = i >= 1 && i + 1 < n ? kappa(i) : 0.0;
        double sum = c.weight_offset * e[j] * e[j];
        for (std::size_t i = j >= 1 ? j - 1 : 0; i <= std::min(j + 1, hi); ++i) {
            if (i >= 1 && i + 1 < n)
                sum += c.weight_curvature * k[i - lo] * k[i - lo];
        }
        for (std::size_t i = lo; i < hi; ++i) {
            if (i >= 1 && i + 2 < n) {
                const double r = (k[i + 1 - lo] - k[i - lo]) / h;
                sum += c.weight_curvature_rate * r * r;
            }
        }
        return sum * h;
    }
    [[nodiscard]] double total() const {
        const std::size_t n = base.size();
        double sum = 0.0, previous = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            sum += c.weight_offset * e[i] * e[i];
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double k = kappa(i);
            sum += c.weight_curvature * k * k;
            if (i >= 2) {
                const double r = (k - previous) / h;
                sum += c.weight_curvature_rate * r * r;
            }
            previous = k;
        }
        return sum * h;
    }
};

double objective(unsigned n, const double* x, double* grad, void* data) {
    auto& p = *static_cast<Problem*>(data);
    ++p.evaluations;
    p.set(x);
    if (grad != nullptr) {
        // dJ/de_j by central differences of the terms e_j touches (the cost is a sum of local
        // terms, so that is the whole partial derivative), then the chain rule to the controls.
        constexpr double kStep = 1e-6;
        std::vector<double> de(p.last - p.first, 0.0);
        for (std::size_t j = p.first; j < p.last; ++j) {
            const double keep = p.e[j];
            p.e[j] = keep + kStep;
            const double up = p.local(j);
            p.e[j] = keep - kStep;
            const double down = p.local(j);
            p.e[j] = keep;
            de[j - p.first] = (up - down) / (2.0 * kStep);
        }
        for (unsigned v = 0; v < n; ++v) {
            std::size_t lo = 0, hi = 0;
            p.support(p.control[v], lo, hi);
            double g = 0.0;
            for (std::size_t i = lo; i < hi; ++i)
                g += de[i - p.first] * p.weight(i, p.control[v]);
            grad[v] = g;
        }
    }
    return p.total();
}

const char* result_text(nlopt_result r) {
    switch (r) {
        case NLOPT_SUCCESS:
            return "success";
        case NLOPT_STOPVAL_REACHED:
            return "stopval_reached";
        case NLOPT_FTOL_REACHED:
            return "ftol_reached";
        case NLOPT_XTOL_REACHED:
            return "xtol_reached";
        case NLOPT_MAXEVAL_REACHED:
            return "maxeval_reached";
        case NLOPT_MAXTIME_REACHED:
            return "maxtime_reached";
        case NLOPT_ROUNDOFF_LIMITED:
            return "roundoff_limited";
        case NLOPT_INVALID_ARGS:
            return "invalid_args";
        case NLOPT_OUT_OF_MEMORY:
            return "out_of_memory";
        case NLOPT_FORCED_STOP:
            return "forced_stop";
        default:
            return "failure";
    }
}

/// Which vertices may move: those within window_m (along the path) of one curving more than
/// the trigger, but not the first and last two (the line joins the untouched path smoothly).
std::vector<char> movable(std::span<const Vec2> path, double h, const LineOptimiserConfig& c) {
    const std::size_t n = path.size();
    const auto reach = static_cast<std::size_t>(std::ceil(c.window_m / h));
    std::vector<char> mark(n, 0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (std::abs(menger_curvature(path[i - 1], path[i], path[i + 1])) <= c.trigger_curvature)
            continue;
        for (std::size_t j = i >= reach ? i - reach : 0; j <= std::min(n - 1, i + reach); ++j)
            mark[j] = 1;
    }
    for (std::size_t i = 0; i < std::min<std::size_t>(2, n); ++i)
        mark[i] = mark[n - 1 - i] = 0;
    return mark;
}

}  // namespace

std::vector<Vec2> optimise_line(std::span<const Vec2> path, double spacing,
                                std::span<const double> room_left,
                                std::span<const double> room_right,
                                const LineOptimiserConfig& config, LineOptimiserReport* report) {
    LineOptimiserReport local_report;
    LineOptimiserReport& r = report != nullptr ? *report : local_report;
    r = {};
    std::vector<Vec2> out(path.begin(), path.end());
    if (config.trigger_curvature <= 0.0 || path.size() < 5 || !(spacing > 0.0) ||
        room_left.size() != path.size() || room_right.size() != path.size())
        return out;
    Problem p;
    p.base = path;
    p.normal = left_normals(path);
    p.e.assign(path.size(), 0.0);
    p.h = spacing;
    p.H = std::max(config.control_spacing_m, spacing);
    p.c = config;
    const std::vector<char> mark = movable(path, spacing, config);
    // A control is a variable when every vertex it moves may move; its bounds are the tightest
    // of those vertices' (the spline is a convex combination of its controls, so the line
    // stays within every vertex's bounds).
    std::vector<double> lower, upper;
    p.first = path.size();
    const auto controls =
        static_cast<std::size_t>(std::floor(static_cast<double>(path.size() - 1) * spacing / p.H)) +
        1;
    for (std::size_t k = 2; k + 2 < controls; ++k) {
        std::size_t lo = 0, hi = 0;
        p.support(k, lo, hi);
        bool ok = lo < hi;
        double lb = -1e300, ub = 1e300;
        for (std::size_t i = lo; i < hi && ok; ++i) {
            ok = mark[i] != 0;
            lb = std::max(lb, std::min(0.0, -(room_right[i] - config.edge_clearance_m)));
            ub = std::min(ub, std::max(0.0, room_left[i] - config.edge_clearance_m));
        }
        if (!ok || ub - lb < 1e-3)
            continue;  // (a control with no room stays: L-BFGS fails on degenerate bounds)
        p.control.push_back(k);
        lower.push_back(lb);
        upper.push_back(ub);
        p.first = std::min(p.first, lo);
        p.last = std::max(p.last, hi);
    }
    const std::size_t m = p.control.size();
    if (m == 0)
        return out;
    r.optimised = true;
    r.free_vertices = p.last - p.first;
    r.cost_before = p.total();
    std::vector<double> x(m, 0.0);
    nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, static_cast<unsigned>(m));
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, objective, &p);
    nlopt_set_ftol_rel(opt, 1e-10);
    nlopt_set_xtol_abs1(opt, 1e-6);
    nlopt_set_maxeval(opt, config.max_evaluations);
    double best = 0.0;
    const nlopt_result res = nlopt_optimize(opt, x.data(), &best);
    nlopt_destroy(opt);
    r.result = result_text(res);
    r.evaluations = p.evaluations;
    if (res < 0) {
        p.set(std::vector<double>(m, 0.0).data());
        r.cost_after = r.cost_before;
        return out;  // the solver failed: keep the centre line
    }
    p.set(x.data());
    r.cost_after = p.total();
    for (std::size_t i = 0; i < path.size(); ++i) {
        out[i] = p.point(i);
        r.max_offset_m = std::max(r.max_offset_m, std::abs(p.e[i]));
    }
    return out;
}

}  // namespace frenetix::curvilinear
