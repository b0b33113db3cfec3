#pragma once
// Bracketed 1-D root finder: Brent's method (Brent 1973, "Algorithms for Minimization
// without Derivatives", ch. 4), inverse quadratic / secant steps safeguarded by bisection.
// The root stays bracketed throughout, so it cannot diverge.
#include <cmath>
#include <limits>

namespace ecc::bridging {

// A root of f in [a, b], given fa = f(a) and fb = f(b) of opposite signs (or one of them
// zero), to within 2 eps |x| + x_tolerance. With a bracket of equal signs it returns the end
// with the smaller |f|.
template <class F>
double brent_root(F&& f, double a, double b, double fa, double fb, double x_tolerance) {
    if (fa == 0.0) {
        return a;
    }
    if (fb == 0.0) {
        return b;
    }
    if ((fa > 0.0) == (fb > 0.0)) {
        return std::abs(fa) < std::abs(fb) ? a : b;
    }
    constexpr double eps = std::numeric_limits<double>::epsilon();
    constexpr int max_iterations = 200; // Brent's bound is far below this for doubles
    double c = a;
    double fc = fa;
    double e = b - a;
    double d = e;
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
        if (std::abs(fc) < std::abs(fb)) {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        const double tol = 2.0 * eps * std::abs(b) + x_tolerance;
        const double m = 0.5 * (c - b);
        if (std::abs(m) <= tol || fb == 0.0) {
            break;
        }
        if (std::abs(e) < tol || std::abs(fa) <= std::abs(fb)) {
            e = m;
            d = e;
        } else {
            double s = fb / fa;
            double p = 0.0;
            double q = 0.0;
            if (a == c) {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                const double qa = fa / fc;
                const double r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if (p > 0.0) {
                q = -q;
            } else {
                p = -p;
            }
            s = e;
            e = d;
            if (2.0 * p < 3.0 * m * q - std::abs(tol * q) && p < std::abs(0.5 * s * q)) {
                d = p / q;
            } else {
                e = m;
                d = e;
            }
        }
        a = b;
        fa = fb;
        if (tol < std::abs(d)) {
            b += d;
        } else {
            b += (m > 0.0) ? tol : -tol;
        }
        fb = f(b);
        if ((fb > 0.0) == (fc > 0.0)) {
            c = a;
            fc = fa;
            e = b - a;
            d = e;
        }
    }
    return b;
}

} // namespace ecc::bridging
