#include <cmath>

#include <frenetix/common/angle.hpp>

namespace frenetix {

double wrap_to_pi(double angle) {
    double r = std::remainder(angle, kTwoPi);  // in [-pi, pi], exact
    if (r <= -kPi) {
        r += kTwoPi;
    }
    return r;
}

double subtract_orientations(double lhs, double rhs) {
    return std::fmod((lhs - rhs) + kPi * 3.0, 2.0 * kPi) - kPi;
}

double wrap_to_two_pi(double angle) {
    double r = std::fmod(angle, kTwoPi);
    if (r < 0.0) {
        r += kTwoPi;
    }
    // fmod of a tiny negative number plus 2*pi can round up to exactly 2*pi.
    return r >= kTwoPi ? 0.0 : r;
}

}  // namespace frenetix
