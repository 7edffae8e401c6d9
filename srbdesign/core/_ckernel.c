/*
 * Event-driven closed-form integrator for the SRB / IRM-SRB / ARI-SRB equation of motion.
 *
 * C99 translation, line by line, of the former numba kernel in srbdesign/core/_kernel.py
 * (same branch order, same tolerances, same event and status codes). It is loaded with
 * ctypes by srbdesign/core/_kernel.py; the CPython module init at the end only exists so
 * that setuptools can build this file as an Extension and importlib can locate it.
 * Compile WITHOUT -ffast-math and without floating-point contraction: the event logic relies
 * on IEEE semantics (NaN tests, signed zeros, exact comparisons).
 *
 * The equation (see srbdesign.core.models; eqs 10-15 and 20-22 of the paper):
 *
 *     M x'' = -F_D s - c f(t) - F_r(x),    s = sgn(x'),   f = x_g''
 *
 * is integrated exactly for a ground acceleration f that is piecewise linear between the
 * sample times t[i]. Within one regime (stick, or slip with a fixed sign s in one range)
 * the equation is linear with linear forcing, so each step is closed form:
 *
 * - sloped range (eq 20): x'' is linear in time, x a cubic;
 * - arc range (eqs 21/22): M x'' + k x = -s F_D - c f: a line plus a sinusoid of w = sqrt(k/M);
 * - stick (Sections 2.2, 3.1): x'' = 0 while the holding force |c f + F_r(x)| <= F_D.
 *
 * Events are located in closed form or by a bracketed Newton iteration to round-off, and the
 * regime restarts there: velocity zero (reversal or stick), breakaway (|H| = F_D, a linear
 * equation), and arc/slope transitions (|x| = d). Coulomb friction is never smoothed.
 *
 * Peaks are exact for the piecewise-linear forcing: |x| peaks at velocity zeros or step ends;
 * |x'' + f| is linear in time in the sloped range and in stick, and in the arc range its
 * interior extrema are found in closed form. At every event both one-sided accelerations count.
 *
 * The work done by the ground W_in = -c \int f x' dt and the friction dissipation
 * \int F_D |x'| dt are accumulated in closed form for the energy-balance check.
 */

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <math.h>
#include <stdint.h>

#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF /* gcc: off already in ISO C mode (-std=c99) */
#endif

#if defined(_WIN32)
#define SRB_EXPORT __declspec(dllexport)
#else
#define SRB_EXPORT __attribute__((visibility("default")))
#endif

#define EV_STICK 1
#define EV_BREAKAWAY 2
#define EV_REVERSAL 3
#define EV_ENTER_SLOPE 4
#define EV_ENTER_ARC 5

#define STATUS_OK 0
#define STATUS_STALLED 2
#define STATUS_FULL 3

static const double HALF_PI = 0.5 * 3.14159265358979323846;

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

/* Append one event (time, kind, x, v); 0 when the arrays are full (the caller retries). */
static inline int push_event(double *Et, int64_t *Ek, double *Ex, double *Ev, int64_t ecap,
                             int64_t *ne, double t, int64_t kind, double x, double v)
{
    if (*ne == ecap)
        return 0;
    Et[*ne] = t;
    Ek[*ne] = kind;
    Ex[*ne] = x;
    Ev[*ne] = v;
    *ne += 1;
    return 1;
}

/* Append one history row (t, x, v, a); 0 when the arrays are full (the caller retries). */
static inline int push_row(double *Ht, double *Hx, double *Hv, double *Ha, int64_t cap,
                           int64_t *nh, double t, double x, double v, double a)
{
    if (*nh == cap)
        return 0;
    Ht[*nh] = t;
    Hx[*nh] = x;
    Hv[*nh] = v;
    Ha[*nh] = a;
    *nh += 1;
    return 1;
}

/*
 * Integrate from rest at t[0]; ag [m/s^2] piecewise linear on t [s] (n_points samples).
 *
 * Parameters: M inertia [kg], c ground-inertia coefficient [kg], F_D [N], k arc stiffness
 * [N/m], K0 sloped-range force [N], d arc range [m], store: keep the histories in
 * Ht, Hx, Hv, Ha (capacity hcap each); events go to Et, Ek, Ex, Ev (capacity ecap each).
 * The output arrays are preallocated by the caller; when one is full the kernel returns
 * STATUS_FULL and the caller retries with larger arrays.
 *
 * Outputs: scalars[9] = [peak_a, t_peak_a, peak_x, t_peak_x, x_end, v_end, W_in, E_f, n_steps],
 * counts[2] = [n_history, n_events]. Returns the status (STATUS_OK, _STALLED or _FULL).
 */
SRB_EXPORT int srb_integrate(const double *t, const double *ag, int64_t n_points,
                             double M, double c, double F_D, double k, double K0, double d,
                             int store,
                             double *Ht, double *Hx, double *Hv, double *Ha, int64_t hcap,
                             double *Et, int64_t *Ek, double *Ex, double *Ev, int64_t ecap,
                             double *scalars, int64_t *counts)
{
    int64_t n = n_points - 1;
    double w = sqrt(k / M);
    double w2 = w * w;
    double w3 = w2 * w;
    double h_arc_max = HALF_PI / w;

    int64_t cap = hcap;
    int64_t nh = 0;
    int64_t ne = 0;

    double x = 0.0;
    double v = 0.0;
    int64_t mode = 0; /* 0 stick, +1/-1 slip direction */
    int64_t zone = 0; /* 0 arc range, +1/-1 sloped range on that side */
    double W_in = 0.0;
    double E_f = 0.0;
    double peak_a = fabs(ag[0]);
    double t_pa = t[0];
    double peak_x = 0.0;
    double t_px = t[0];
    int status = STATUS_OK;
    int64_t nsteps = 0;

    if (store) {
        Ht[0] = t[0];
        Hx[0] = 0.0;
        Hv[0] = 0.0;
        Ha[0] = ag[0];
        nh = 1;
    }

    for (int64_t i = 0; i < n; i++) {
        double ti = t[i];
        double te = t[i + 1];
        double f1 = (ag[i + 1] - ag[i]) / (te - ti);
        double tc = ti;
        int64_t guard = 0;
        while (tc < te) {
            guard += 1;
            nsteps += 1;
            if (guard > 100000) {
                status = STATUS_STALLED;
                break;
            }
            double hr = te - tc;
            double f0 = ag[i] + f1 * (tc - ti);
            double Fr;
            if (zone == 0)
                Fr = k * x;
            else
                Fr = K0 * (double)zone;

            /* kinds of things that can end this sub-step */
            int ev_kind = 0; /* 0 none, 1 velocity zero, 2 boundary, 3 breakaway */
            double a_left = 0.0;
            double tn = 0.0, xn = 0.0, vn = 0.0;
            int64_t snew = 0;

            if (mode == 0) {
                /* ---- stick: x'' = 0 while |c f + F_r(x)| <= F_D (Sections 2.2, 3.1) ---- */
                double H0 = c * f0 + Fr;
                double dH = c * f1;
                double tau = -1.0;
                /* |H0| within round-off of F_D: the direction dH decides (breakaway only if |H| grows) */
                double tol_H = 1e-12 * (F_D + fabs(c * f0) + fabs(Fr));
                snew = 0;
                if (H0 > F_D + tol_H) {
                    tau = 0.0;
                    snew = -1;
                } else if (H0 < -F_D - tol_H) {
                    tau = 0.0;
                    snew = 1;
                } else if (dH > 0.0) {
                    double r = (F_D - H0) / dH;
                    if (r <= hr) {
                        tau = py_max(r, 0.0);
                        snew = -1;
                    }
                } else if (dH < 0.0) {
                    double r = (-F_D - H0) / dH;
                    if (r <= hr) {
                        tau = py_max(r, 0.0);
                        snew = 1;
                    }
                }
                if (tau < 0.0) {
                    tn = te;
                    a_left = ag[i + 1];
                    xn = x;
                    vn = 0.0;
                } else {
                    tn = (tau >= hr) ? te : tc + tau;
                    a_left = f0 + f1 * tau;
                    xn = x;
                    vn = 0.0;
                    ev_kind = 3;
                }
            } else {
                int64_t s = mode;
                double sd = (double)s;
                /* regime starts exactly on the boundary: switch range first (no time passes) */
                if (zone == 0 && sd * x >= d) {
                    zone = s;
                    if (!push_event(Et, Ek, Ex, Ev, ecap, &ne, tc, EV_ENTER_SLOPE, x, v)) {
                        status = STATUS_FULL;
                        break;
                    }
                    continue;
                }
                if (zone != 0 && s == -zone && (double)zone * x <= d) {
                    zone = 0;
                    if (!push_event(Et, Ek, Ex, Ev, ecap, &ne, tc, EV_ENTER_ARC, x, v)) {
                        status = STATUS_FULL;
                        break;
                    }
                    continue;
                }
                if (v == 0.0) {
                    /* From rest the bearing moves in direction s only if x''(0) pushes that way, or
                     * is zero and about to: where |H| only touches F_D and turns back (a
                     * breakaway or reversal found at a sample where the forcing kinks) it stays. */
                    double a_start = (zone == 0) ? -(sd * F_D + c * f0 + k * x) / M
                                                 : -(sd * F_D + c * f0 + K0 * (double)zone) / M;
                    double jerk = -c * f1 / M;
                    double tol_a = 1e-12 * (F_D + fabs(c * f0) + fabs(Fr)) / M;
                    if (!(sd * a_start > tol_a || (sd * a_start >= -tol_a && sd * jerk > 0.0))) {
                        if (ne > 0 && Et[ne - 1] == tc && Ek[ne - 1] == EV_BREAKAWAY) {
                            ne -= 1; /* it never broke away */
                        } else if (ne > 0 && Et[ne - 1] == tc && Ek[ne - 1] == EV_REVERSAL) {
                            Ek[ne - 1] = EV_STICK; /* it stopped rather than reversed */
                        } else if (!push_event(Et, Ek, Ex, Ev, ecap, &ne, tc, EV_STICK, x, v)) {
                            status = STATUS_FULL;
                            break;
                        }
                        mode = 0;
                        continue;
                    }
                }
                if (sd * v < 0.0) {
                    /* round-off carried the velocity past zero: treat as a velocity zero now */
                    v = 0.0;
                    tn = tc;
                    xn = x;
                    vn = 0.0;
                    a_left = -(sd * F_D + c * f0 + Fr) / M + f0;
                    ev_kind = 1;
                } else if (zone == 0) {
                    /* ---- arc range, eqs (21)/(22): M x'' + k x = -s F_D - c f ---- */
                    double he = py_min(hr, h_arc_max);
                    double e0 = (-sd * F_D - c * f0) / k;
                    double e1 = -c * f1 / k;
                    double A = x - e0;
                    if (v == 0.0 && sd * A > 0.0) {
                        /* starting from rest the motion is in direction s: x''(0) = -w^2 A
                         * cannot oppose it (round-off at breakaway, where x''(0) = 0) */
                        A = 0.0;
                    }
                    double B = (v - e1) / w;
                    double umax = tan(0.5 * w * he);
                    double umin = (v == 0.0) ? 1e-13 * umax : 0.0;
                    /* v(tau) = 0 with u = tan(w tau / 2): (v) + (-2 A w) u + (2 e1 - v) u^2 = 0 */
                    double u = first_root(v, -2.0 * A * w, 2.0 * e1 - v, umin, umax);
                    double tau_v = (u >= 0.0) ? 2.0 * atan(u) / w : -1.0;
                    double tau = (tau_v >= 0.0) ? tau_v : he;
                    double xe = x_arc(tau, e0, e1, A, B, w);
                    if (sd * xe > d) {
                        tau = solve_crossing(1, sd * d, 0.0, tau, 0.0, 0.0, 0.0, 0.0,
                                             e0, e1, A, B, w);
                        ev_kind = 2;
                    } else if (tau_v >= 0.0) {
                        ev_kind = 1;
                    }
                    double th = w * tau;
                    double cs = cos(th);
                    double sn = sin(th);
                    xn = e0 + e1 * tau + A * cs + B * sn;
                    vn = e1 + w * (B * cs - A * sn);
                    a_left = -w2 * (A * cs + B * sn) + f0 + f1 * tau;
                    /* interior extrema of |x'' + f|: (f1 - w3 B) + 2 w3 A u + (f1 + w3 B) u^2 = 0 */
                    double ut = tan(0.5 * th);
                    double rr[2];
                    quad_roots(f1 - w3 * B, 2.0 * w3 * A, f1 + w3 * B, &rr[0], &rr[1]);
                    for (int j = 0; j < 2; j++) {
                        double r = rr[j];
                        if (r == r && 0.0 < r && r < ut) {
                            double tm = 2.0 * atan(r) / w;
                            double am = fabs(-w2 * (A * cos(w * tm) + B * sin(w * tm)) + f0 + f1 * tm);
                            if (am > peak_a) {
                                peak_a = am;
                                t_pa = tc + tm;
                            }
                        }
                    }
                    /* work of the ground: -c * int f v dtau (closed form) */
                    double sh = sin(0.5 * th);
                    double omc = 2.0 * (sh * sh); /* 1 - cos */
                    double I = e1 * (f0 * tau + 0.5 * f1 * tau * tau);
                    I += B * (f0 * sn + f1 * (tau * sn - omc / w));
                    I -= A * (f0 * omc + f1 * (sn / w - tau * cs));
                    W_in -= c * I;
                    E_f += F_D * fabs(xn - x);
                    if (ev_kind == 0)
                        tn = (he >= hr) ? te : tc + he;
                    else
                        tn = tc + tau;
                } else {
                    /* ---- sloped range, eq (20): x'' linear in time ---- */
                    int64_t sg = zone;
                    double sgd = (double)sg;
                    double a0 = (-sd * F_D - c * f0 - K0 * sgd) / M;
                    double a1 = -c * f1 / M;
                    if (v == 0.0 && sd * a0 < 0.0)
                        a0 = 0.0; /* as in the arc range: round-off at breakaway */
                    double umin = (v == 0.0) ? 1e-13 * hr : 0.0;
                    double tau_v = first_root(v, a0, 0.5 * a1, umin, hr);
                    double tau = (tau_v >= 0.0) ? tau_v : hr;
                    if (s == -sg) {
                        double xe = x_slope(tau, x, v, a0, a1);
                        if (sgd * xe < d) {
                            tau = solve_crossing(0, sgd * d, 0.0, tau, x, v, a0, a1,
                                                 0.0, 0.0, 0.0, 0.0, 1.0);
                            ev_kind = 2;
                        } else if (tau_v >= 0.0) {
                            ev_kind = 1;
                        }
                    } else if (tau_v >= 0.0) {
                        ev_kind = 1;
                    }
                    xn = x_slope(tau, x, v, a0, a1);
                    vn = v_slope(tau, v, a0, a1);
                    a_left = a0 + a1 * tau + f0 + f1 * tau;
                    double I = tau * (f0 * v + tau * (0.5 * (f0 * a0 + f1 * v)
                                                      + tau * ((0.5 * f0 * a1 + f1 * a0) / 3.0
                                                               + tau * f1 * a1 / 8.0)));
                    W_in -= c * I;
                    E_f += F_D * fabs(xn - x);
                    if (ev_kind == 0)
                        tn = te;
                    else
                        tn = tc + tau;
                }
            }

            /* ---- advance to the end of the sub-step (left limits) ---- */
            if (ev_kind == 2)
                xn = (zone == 0) ? (double)mode * d : (double)zone * d;
            if (ev_kind == 1)
                vn = 0.0;
            if (tn > te)
                tn = te;
            x = xn;
            v = vn;
            tc = tn;
            if (fabs(a_left) > peak_a) {
                peak_a = fabs(a_left);
                t_pa = tc;
            }
            if (fabs(x) > peak_x) {
                peak_x = fabs(x);
                t_px = tc;
            }
            if (store && !push_row(Ht, Hx, Hv, Ha, cap, &nh, tc, x, v, a_left)) {
                status = STATUS_FULL;
                break;
            }
            if (ev_kind == 0)
                continue;

            /* ---- event: new regime and its right-limit acceleration ---- */
            double fe = ag[i] + f1 * (tc - ti);
            if (zone == 0)
                Fr = k * x;
            else
                Fr = K0 * (double)zone;
            int64_t kind = 0;
            if (ev_kind == 1) {
                double H = c * fe + Fr;
                snew = 0;
                if (H > F_D)
                    snew = -1;
                else if (H < -F_D)
                    snew = 1;
                if (snew != 0 && snew == -mode) {
                    kind = EV_REVERSAL;
                    mode = snew;
                } else {
                    kind = EV_STICK;
                    mode = 0;
                }
            } else if (ev_kind == 2) {
                if (zone == 0) {
                    zone = mode;
                    kind = EV_ENTER_SLOPE;
                } else {
                    zone = 0;
                    kind = EV_ENTER_ARC;
                }
                if (zone == 0)
                    Fr = k * x;
                else
                    Fr = K0 * (double)zone;
            } else { /* breakaway */
                if (ne > 0 && Ek[ne - 1] == EV_STICK && Et[ne - 1] == tc) {
                    /* stuck for no time at all: it was a reversal */
                    Ek[ne - 1] = EV_REVERSAL;
                    kind = 0;
                } else {
                    kind = EV_BREAKAWAY;
                }
                mode = snew;
            }
            if (kind != 0 && !push_event(Et, Ek, Ex, Ev, ecap, &ne, tc, kind, x, v)) {
                status = STATUS_FULL;
                break;
            }
            double a_right;
            if (mode == 0)
                a_right = fe;
            else
                a_right = -((double)mode * F_D + c * fe + Fr) / M + fe;
            if (fabs(a_right) > peak_a) {
                peak_a = fabs(a_right);
                t_pa = tc;
            }
            if (store && a_right != a_left && !push_row(Ht, Hx, Hv, Ha, cap, &nh, tc, x, v, a_right)) {
                status = STATUS_FULL;
                break;
            }
        }
        if (status != STATUS_OK)
            break;
    }

    scalars[0] = peak_a;
    scalars[1] = t_pa;
    scalars[2] = peak_x;
    scalars[3] = t_px;
    scalars[4] = x;
    scalars[5] = v;
    scalars[6] = W_in;
    scalars[7] = E_f;
    scalars[8] = (double)nsteps;
    counts[0] = nh;
    counts[1] = ne;
    return status;
}

/* Minimal CPython module (no methods): lets setuptools build this file as an Extension and
 * importlib.util.find_spec("srbdesign.core._ckernel") locate the library for ctypes. */
static struct PyModuleDef ckernel_module = {
    PyModuleDef_HEAD_INIT,
    "_ckernel",
    "C kernel of the srbdesign integrator (called through ctypes: see srbdesign.core._kernel).",
    -1,   /* m_size */
    NULL, /* m_methods */
    NULL, /* m_slots */
    NULL, /* m_traverse */
    NULL, /* m_clear */
    NULL, /* m_free */
};

PyMODINIT_FUNC PyInit__ckernel(void)
{
    return PyModule_Create(&ckernel_module);
}
