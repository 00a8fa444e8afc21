#include <stdexcept>
#include <string>

#include <frenetix/common/polyline.hpp>

namespace frenetix {

double polyline_length(std::span<const Vec2> points) {
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) {
        length += distance(points[i - 1], points[i]);
    }
    return length;
}

std::vector<Vec2> pointwise_mean(std::span<const Vec2> a, std::span<const Vec2> b) {
    if (a.size() != b.size()) {
        throw std::invalid_argument("pointwise_mean: polylines have " + std::to_string(a.size()) +
                                    " and " + std::to_string(b.size()) + " points");
    }
    std::vector<Vec2> mean(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        mean[i] = midpoint(a[i], b[i]);
    }
    return mean;
}

double signed_area(std::span<const Vec2> ring) {
    const std::size_t n = ring.size();
    if (n < 3) {
        return 0.0;
    }
    double twice = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        twice += cross(ring[i], ring[(i + 1) % n]);
    }
    return 0.5 * twice;
}

}  // namespace frenetix
