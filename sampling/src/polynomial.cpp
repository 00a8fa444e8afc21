#include <frenetix/sampling/polynomial.hpp>

namespace frenetix::sampling {

Quartic quartic_velocity_keeping(double x0, double v0, double a0, double v1, double a1, double T) {
    Quartic p;
    p.c[0] = x0;
    p.c[1] = v0;
    p.c[2] = 0.5 * a0;
    const double A = v1 - v0 - a0 * T;
    const double B = a1 - a0;
    p.c[3] = (3.0 * A - B * T) / (3.0 * T * T);
    p.c[4] = (B * T - 2.0 * A) / (4.0 * T * T * T);
    return p;
}

Quintic quintic_boundary(double x0, double v0, double a0, double x1, double v1, double a1,
                         double T) {
    Quintic p;
    p.c[0] = x0;
    p.c[1] = v0;
    p.c[2] = 0.5 * a0;
    const double T2 = T * T, T3 = T2 * T;
    const double h = x1 - x0 - v0 * T - 0.5 * a0 * T2;
    const double g = v1 - v0 - a0 * T;
    const double k = a1 - a0;
    p.c[3] = (10.0 * h - 4.0 * g * T + 0.5 * k * T2) / T3;
    p.c[4] = (-15.0 * h + 7.0 * g * T - k * T2) / (T3 * T);
    p.c[5] = (6.0 * h - 3.0 * g * T + 0.5 * k * T2) / (T3 * T2);
    return p;
}

}  // namespace frenetix::sampling
