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

/* eqs (21)/(22): arc range, a line plus a sinusoid of w */
static inline double x_arc(double tau, double e0, double e1, double A, double B, double w)
{
    return e0 + e1 * tau + A * cos(w * tau) + B * sin(w * tau);
}

static inline double v_arc(double tau, double e1, double A, double B, double w)
{
    return e1 + w * (B * cos(w * tau) - A * sin(w * tau));
}

/* Time in [lo, hi] where x(tau) = target; x is monotone on the bracket.
 * Newton's method safeguarded by bisection, iterated to round-off. */
static inline double solve_crossing(int is_arc, double target, double lo, double hi,
                                    double x0, double v0, double a0, double a1,
                                    double e0, double e1, double A, double B, double w)
{
    double glo, g, dg;
    if (is_arc)
        glo = x_arc(lo, e0, e1, A, B, w) - target;
    else
        glo = x_slope(lo, x0, v0, a0, a1) - target;
    double tau = 0.5 * (lo + hi);
    for (int it = 0; it < 200; it++) {
        if (is_arc) {
            g = x_arc(tau, e0, e1, A, B, w) - target;
            dg = v_arc(tau, e1, A, B, w);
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
