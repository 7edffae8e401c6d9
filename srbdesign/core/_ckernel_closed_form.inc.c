/*
 * Closed-form pieces of the integrator kernel (_ckernel.c, which includes this file once):
 * quadratic roots, the sloped- and arc-range motions, and the event-crossing solver.
 */

#ifndef SRB_CLOSED_FORM_H
#define SRB_CLOSED_FORM_H

#include <math.h>

/* Python's max(a, b) / min(a, b) for floats: the first argument unless the second compares
 * larger / smaller (differs from fmax/fmin only for NaN). */
static inline double py_max(double a, double b) { return (b > a) ? b : a; }
static inline double py_min(double a, double b) { return (b < a) ? b : a; }

/* Real roots of c0 + c1 u + c2 u^2 (numerically stable); NaN where absent. */
static inline void quad_roots(double c0, double c1, double c2, double *r1, double *r2)
{
    if (c2 == 0.0) {
        if (c1 == 0.0) {
            *r1 = NAN;
            *r2 = NAN;
            return;
        }
        *r1 = -c0 / c1;
        *r2 = NAN;
        return;
    }
    if (c0 == 0.0) {
        *r1 = 0.0;
        *r2 = -c1 / c2;
        return;
    }
    double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc < 0.0) {
        *r1 = NAN;
        *r2 = NAN;
        return;
    }
    double sq = sqrt(disc);
    double q = -0.5 * (c1 + copysign(sq, c1));
    if (q == 0.0) {
        *r1 = 0.0;
        *r2 = 0.0;
        return;
    }
    *r1 = q / c2;
    *r2 = c0 / q;
}

/* Smallest root u of c0 + c1 u + c2 u^2 with umin < u <= umax, or -1. */
static inline double first_root(double c0, double c1, double c2, double umin, double umax)
{
    double r1, r2;
    quad_roots(c0, c1, c2, &r1, &r2);
    double best = -1.0;
    if (r1 == r1 && umin < r1 && r1 <= umax)
        best = r1;
    if (r2 == r2 && umin < r2 && r2 <= umax && (best < 0.0 || r2 < best))
        best = r2;
    return best;
}

/* eq (20): sloped rolling range, x a cubic in tau */
static inline double x_slope(double tau, double x0, double v0, double a0, double a1)
{
    return x0 + tau * (v0 + tau * (0.5 * a0 + tau * a1 / 6.0));
}

static inline double v_slope(double tau, double v0, double a0, double a1)
{
    return v0 + tau * (a0 + 0.5 * a1 * tau);
}

/* eqs (21)/(22): arc range, x'' + w^2 x = P0 + P1 tau, written about the start of the step
 * (x0, v0, a0 = x''(0), j0 = x'''(0)) so that it stays accurate as w -> 0 (a huge R, a flat
 * surface; the cubic of the sloped range is the limit):
 *
 *     x = x0 + v0 tau + a0 C2 + j0 C3,   x' = v0 + a0 S1 + j0 C2,   x'' = a0 cos(w tau) + j0 S1,
 *
 * S1 = sin(w tau)/w, C2 = (1 - cos w tau)/w^2, C3 = (tau - S1)/w^2 (and C4 = (tau^2/2 - C2)/w^2
 * for the work), each as tau^n times a function of w tau evaluated without cancellation. */
static inline double sinc(double th) { return (th == 0.0) ? 1.0 : sin(th) / th; }

/* (th - sin th)/th^3 and (th^2/2 - 1 + cos th)/th^4: Taylor series below th = 1 (9 terms reach
 * round-off there), the direct forms above (at most a few ulps of cancellation). */
static inline double g3_of(double th)
{
    if (fabs(th) >= 1.0)
        return (th - sin(th)) / (th * th * th);
    double t2 = th * th, sum = 0.0, term = 1.0 / 6.0;
    for (int n = 0; n < 9; n++) {
        sum += term;
        term *= -t2 / ((2.0 * n + 4.0) * (2.0 * n + 5.0));
    }
    return sum;
}

static inline double g4_of(double th)
{
    if (fabs(th) >= 1.0) {
        double sh = sin(0.5 * th);
        return (0.5 * th * th - 2.0 * sh * sh) / (th * th * th * th);
    }
    double t2 = th * th, sum = 0.0, term = 1.0 / 24.0;
    for (int n = 0; n < 9; n++) {
        sum += term;
        term *= -t2 / ((2.0 * n + 5.0) * (2.0 * n + 6.0));
    }
    return sum;
}

static inline double c2_of(double tau, double w)
{
    double sc = sinc(0.5 * w * tau);
    return 0.5 * tau * tau * sc * sc;
}

static inline double x_arc(double tau, double x0, double v0, double a0, double j0, double w)
{
    return x0 + (v0 * tau + a0 * c2_of(tau, w) + j0 * tau * tau * tau * g3_of(w * tau));
}

static inline double v_arc(double tau, double v0, double a0, double j0, double w)
{
    return v0 + a0 * tau * sinc(w * tau) + j0 * c2_of(tau, w);
}

static inline double r_arc(double tau, double a0, double j0, double w)
{
    return a0 * cos(w * tau) + j0 * tau * sinc(w * tau);
}

/* tau = 2 atan(w z / 2) / w and its inverse z = 2 tan(w tau / 2) / w, both -> identity as w -> 0 */
static inline double z_to_tau(double z, double w)
{
    double y = 0.5 * w * z;
    return (y == 0.0) ? z : z * (atan(y) / y);
}

static inline double z_of_tau(double tau, double w)
{
    double y = 0.5 * w * tau;
    return (y == 0.0) ? tau : tau * (tan(y) / y);
}

/* Time in [lo, hi] where x(tau) = target; x is monotone on the bracket.
 * Newton's method safeguarded by bisection, iterated to round-off. */
static inline double solve_crossing(int is_arc, double target, double lo, double hi,
                                    double x0, double v0, double a0, double a1, double w)
{
    double glo, g, dg;
    if (is_arc)
        glo = x_arc(lo, x0, v0, a0, a1, w) - target;
    else
        glo = x_slope(lo, x0, v0, a0, a1) - target;
    double tau = 0.5 * (lo + hi);
    for (int it = 0; it < 200; it++) {
        if (is_arc) {
            g = x_arc(tau, x0, v0, a0, a1, w) - target;
            dg = v_arc(tau, v0, a0, a1, w);
        } else {
            g = x_slope(tau, x0, v0, a0, a1) - target;
            dg = v_slope(tau, v0, a0, a1);
        }
        if (g == 0.0)
            return tau;
        if ((g > 0.0) == (glo > 0.0)) {
            lo = tau;
            glo = g;
        } else {
            hi = tau;
        }
        if (hi - lo <= 4e-16 * py_max(fabs(hi), 1e-300))
            break;
        int step_ok = 0;
        if (dg != 0.0) {
            double tn = tau - g / dg;
            if (lo < tn && tn < hi) {
                step_ok = 1;
                if (fabs(tn - tau) <= 1e-16 * fabs(tau))
                    return tn;
                tau = tn;
            }
        }
        if (!step_ok)
            tau = 0.5 * (lo + hi);
    }
    return 0.5 * (lo + hi);
}

#endif /* SRB_CLOSED_FORM_H */
