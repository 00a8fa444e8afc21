#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include <frenetix/costs/tr1.hpp>

namespace frenetix::costs {

double simpson(std::span<const double> y, double h) {
    const std::size_t n = y.size();
    if (n < 2)
        return 0.0;
    if (n == 2)
        return 0.5 * h * (y[0] + y[1]);
    auto composite = [&](std::size_t count) {  // odd count of samples starting at 0
        double sum = y[0] + y[count - 1];
        for (std::size_t i = 1; i + 1 < count; ++i)
            sum += (i % 2 ? 4.0 : 2.0) * y[i];
        return sum * h / 3.0;
    };
    if (n % 2 == 1)
        return composite(n);
    return composite(n - 1) + h * (5.0 * y[n - 1] + 8.0 * y[n - 2] - y[n - 3]) / 12.0;
}

std::vector<double> gradient(std::span<const double> y, double dx) {
    const std::size_t n = y.size();
    std::vector<double> g(n, 0.0);
    if (n < 2)
        return g;
    g[0] = (y[1] - y[0]) / dx;
    g[n - 1] = (y[n - 1] - y[n - 2]) / dx;
    for (std::size_t i = 1; i + 1 < n; ++i)
        g[i] = (y[i + 1] - y[i - 1]) / (2.0 * dx);
    return g;
}

std::vector<double> savgol_filter(std::span<const double> y, int window, int polyorder) {
    const auto n = static_cast<int>(y.size());
    if (window % 2 == 0 || window <= polyorder || window > n) {
        throw std::invalid_argument("savgol_filter: need an odd window in (polyorder, N]");
    }
    // Least squares on x = 0 .. window-1; the same pseudo-inverse serves every window.
    Eigen::MatrixXd A(window, polyorder + 1);
    for (int r = 0; r < window; ++r) {
        for (int c = 0; c <= polyorder; ++c)
            A(r, c) = std::pow(static_cast<double>(r), c);
    }
    const Eigen::MatrixXd pinv = (A.transpose() * A).ldlt().solve(A.transpose());
    const int half = window / 2;
    std::vector<double> out(y.size());
    for (int i = 0; i < n; ++i) {
        const int lo = std::clamp(i - half, 0, n - window);
        const Eigen::Map<const Eigen::VectorXd> w(y.data() + lo, window);
        const Eigen::VectorXd coeff = pinv * w;
        const double x = static_cast<double>(i - lo);
        double v = 0.0;
        for (int c = polyorder; c >= 0; --c)
            v = v * x + coeff(c);
        out[static_cast<std::size_t>(i)] = v;
    }
    return out;
}

std::vector<double> cleanup_discontinuities(std::span<const double> s, double v0, double dt,
                                            double tolerance) {
    std::vector<double> out(s.begin(), s.end());
    if (out.size() < 2)
        return out;
    double offset = 0.0;
    double s_dot = v0;
    for (std::size_t k = 1; k < out.size(); ++k) {
        double value = s[k] + offset;
        const double predicted = out[k - 1] + s_dot * dt;
        if (std::abs(value - predicted) > tolerance) {
            offset += predicted - value;
            value = predicted;
        } else {
            s_dot = (value - out[k - 1]) / dt;
        }
        out[k] = value;
    }
    return out;
}

double steering_rate_cost(std::span<const double> delta, double dt) {
    if (delta.size() < 2)
        return 0.0;
    std::vector<double> sq(delta.size() - 1);
    for (std::size_t k = 0; k + 1 < delta.size(); ++k) {
        const double rate = (delta[k + 1] - delta[k]) / dt;
        sq[k] = rate * rate;
    }
    return simpson(sq, dt);
}

double lane_center_cost(std::span<const double> d, double dt) {
    std::vector<double> sq(d.size());
    for (std::size_t k = 0; k < d.size(); ++k)
        sq[k] = d[k] * d[k];
    return simpson(sq, dt);
}

double distance_to_obstacles_cost(std::span<const double> distance, double dt, double w_dist) {
    std::vector<double> c(distance.size());
    for (std::size_t k = 0; k < distance.size(); ++k) {
        c[k] = std::isinf(distance[k]) ? 0.0 : std::exp(-w_dist * distance[k]);
    }
    return simpson(c, dt);
}

double longitudinal_jerk_cost(std::span<const double> s, double v0, double dt) {
    std::vector<double> clean = cleanup_discontinuities(s, v0, dt);
    const auto n = static_cast<int>(clean.size());
    int window = std::min(static_cast<int>(std::floor(n / 1.5)), 13);
    window -= (window % 2) + 1;
    if (window > 4)
        clean = savgol_filter(clean, window, 3);
    const auto v = gradient(clean, dt);
    const auto a = gradient(v, dt);
    auto j = gradient(a, dt);
    for (double& x : j)
        x *= x;
    return simpson(j, dt);
}

}  // namespace frenetix::costs
