#pragma once

namespace frenetix {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

/// Wraps an angle into (-pi, pi]. Exact at the boundary: -pi maps to +pi so that every heading has
/// exactly one representation (the checker compares headings modulo 2*pi).
[[nodiscard]] double wrap_to_pi(double angle);

/// lhs - rhs as commonroad-io's subtract_orientations computes it: fmod(lhs - rhs + 3 pi, 2 pi)
/// - pi, in [-pi, pi) for differences above -3 pi (fmod keeps the sign below that). The
/// checker's cost code decides with it, so its rounding and range are kept.
[[nodiscard]] double subtract_orientations(double lhs, double rhs);

/// Wraps an angle into [0, 2*pi).
[[nodiscard]] double wrap_to_two_pi(double angle);

}  // namespace frenetix
