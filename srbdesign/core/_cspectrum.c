/*
 * Response spectra of a history given as rows (t_i, a_i): an exact recursive filter.
 *
 * The input a(t) is piecewise linear between consecutive rows; two rows at one time are the
 * left and the right limit of a jump (the integrator's rows at friction reversals and stick).
 * For each circular frequency w and damping ratio zeta the relative displacement u of
 *
 *     u'' + 2 zeta w u' + w^2 u = -a(t)
 *
 * is advanced over each interval of length h > 0 by the closed-form step solution (free
 * vibration plus the particular solution of a linear load, Nigam & Jennings 1969):
 *
 *     [u, v]_{i+1} = A(h) [u, v]_i + B(h) [a_i^+, a_{i+1}^-]
 *
 * with a_i^+ the value at the start of the interval (the right limit) and a_{i+1}^- the one at
 * its end (the left limit). A zero-length interval is the jump itself: u and v are continuous
 * across it and nothing is done. So the recurrence has no time-step error for this input, for
 * any h w. The peaks max |u| and max |u'' + a| = max |2 zeta w v + w^2 u| are taken at the
 * rows, where the recurrence is exact.
 *
 * A and B depend on h: they are computed for the interval's own length, and kept while the
 * next interval is as long to within the round-off of the times themselves (rows at sample
 * times k dt differ from dt by a few ulps of t; the same length to ``h_tol``), so that a record's
 * regular rows cost one multiply-add chain each and only the intervals an event splits
 * evaluate exp, cos and sin. Periods are the inner loop: their recurrences are independent.
 *
 * Floating-point contract as _ckernel.c (IEEE double, no fused multiply-add); this file is
 * loaded with ctypes by srbdesign/core/platform_spectrum.py, which runs the same steps in numpy
 * where it was not built.
 */

#include <math.h>
#include <stdint.h>

#if defined(_MSC_VER) && !defined(__clang__)
#pragma float_control(precise, on)
#pragma fp_contract(off)
#elif defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off", "tree-vectorize") /* the periods loop: independent lanes */
#endif

#if defined(_WIN32)
#define SRB_EXPORT __declspec(dllexport)
#else
#define SRB_EXPORT
#endif

#define SRB_SPECTRUM_ABI 3

SRB_EXPORT int64_t srb_spectrum_abi(void) { return SRB_SPECTRUM_ABI; }

/*
 * The eight coefficients k[0], k[np], ..., k[7 np] (one column of the period-major table) of [u, v]_{i+1} = A [u, v]_i + B [a0, a1] for a step h (load
 * f = -a, linear from -a0 to -a1): A is free vibration, e = exp(-zeta w h), wd = w sqrt(1 -
 * zeta^2); a column of B is the particular solution u_p = alpha + beta tau of the load
 * (beta = (f1 - f0) / (h w^2), alpha = (f0 - 2 zeta w beta) / w^2) plus the free vibration
 * from (-alpha, -beta).
 */
static void coefficients(double w, double zeta, double h, double *k, int64_t np)
{
    double wd = w * sqrt(1.0 - zeta * zeta), zw = zeta * w, w2 = w * w;
    double e = exp(-zw * h), c = cos(wd * h), s = sin(wd * h);
    double a00 = e * (c + zw / wd * s), a01 = e * s / wd;
    double a10 = -e * (w2 / wd * s), a11 = e * (c - zw / wd * s);
    int col;
    k[0] = a00;
    k[np] = a01;
    k[4 * np] = a10;
    k[5 * np] = a11;
    for (col = 0; col < 2; col++) {
        double f0 = col == 0 ? -1.0 : 0.0, f1 = col == 0 ? 0.0 : -1.0;
        double beta = (f1 - f0) / h / w2;
        double alpha = (f0 - 2.0 * zw * beta) / w2;
        k[(2 + col) * np] = -(a00 * alpha + a01 * beta) + alpha + beta * h;
        k[(6 + col) * np] = -(a10 * alpha + a11 * beta) + beta;
    }
}

/* The step coefficients of every period for parts h / m of an interval: one set kept for the
 * main length h_main, one for the last other length (intervals as long to within h_tol share). */
typedef struct {
    double *k_main, *k_other;
    double h_main, h_other, h_tol;
    const double *w;
    int64_t np, m;
    double zeta;
} coef_cache;

static void cache_start(coef_cache *cc, double *work, const double *w, int64_t np, double zeta,
                        double h_main, double h_tol, int64_t m)
{
    int64_t j;
    cc->k_main = work;
    cc->k_other = work + 8 * np;
    cc->h_main = h_main;
    cc->h_other = -1.0;
    cc->h_tol = h_tol;
    cc->w = w;
    cc->np = np;
    cc->m = m;
    cc->zeta = zeta;
    if (h_main > 0.0)
        for (j = 0; j < np; j++)
            coefficients(w[j], zeta, h_main / (double)m, cc->k_main + j, np);
}

static const double *coefficients_for(coef_cache *cc, double h)
{
    int64_t j;
    if (cc->h_main > 0.0 && fabs(h - cc->h_main) <= cc->h_tol)
        return cc->k_main;
    if (!(fabs(h - cc->h_other) <= cc->h_tol)) {
        for (j = 0; j < cc->np; j++)
            coefficients(cc->w[j], cc->zeta, h / (double)cc->m, cc->k_other + j, cc->np);
        cc->h_other = h;
    }
    return cc->k_other;
}

/* One interval for every period: the state [u, v] and the running peaks (no aliasing: the
 * periods are independent lanes, which the compiler may vectorise without changing a bit). */
static void advance(int64_t np, double a0, double a1, const double *restrict k,
                    const double *restrict c, const double *restrict d, double *restrict u,
                    double *restrict v, double *restrict sd, double *restrict sa)
{
    int64_t j;
    for (j = 0; j < np; j++) {
        double uj = u[j], vj = v[j];
        double un = k[j] * uj + k[np + j] * vj + k[2 * np + j] * a0 + k[3 * np + j] * a1;
        double vn = k[4 * np + j] * uj + k[5 * np + j] * vj + k[6 * np + j] * a0 + k[7 * np + j] * a1;
        double an = fabs(c[j] * vn + d[j] * un), ua = fabs(un);
        u[j] = un;
        v[j] = vn;
        sd[j] = ua > sd[j] ? ua : sd[j];
        sa[j] = an > sa[j] ? an : sa[j];
    }
}

/*
 * t[n] (non-decreasing), a[n]: the rows; w[np] > 0 circular frequencies [rad/s]; zeta in [0, 1);
 * h_main [s]: the length most intervals have (a record's dt), h_tol [s]: intervals this close
 * in length share coefficients (one set kept for h_main, one for the last other length);
 * m >= 1: each interval is taken in m equal parts (the input linear on each: the same input,
 * the peaks sampled m times as densely). Out: sd[np] = max |u| [m], sa[np] = max |u'' + a|
 * [m/s^2]. work: 20 np doubles. Returns 0, or 1 on a decreasing time.
 */
SRB_EXPORT int srb_history_spectrum(const double *t, const double *a, int64_t n, const double *w,
                                    int64_t np, double zeta, double h_main, double h_tol, int64_t m,
                                    double *sd, double *sa, double *work)
{
    double *u = work + 16 * np, *v = work + 17 * np;
    double *c = work + 18 * np, *d = work + 19 * np; /* 2 zeta w, w^2 */
    coef_cache cc;
    int64_t i, j;
    for (j = 0; j < np; j++) {
        u[j] = v[j] = sd[j] = sa[j] = 0.0;
        c[j] = 2.0 * zeta * w[j];
        d[j] = w[j] * w[j];
    }
    cache_start(&cc, work, w, np, zeta, h_main, h_tol, m);
    for (i = 0; i + 1 < n; i++) {
        double h = t[i + 1] - t[i], a0 = a[i], a1 = a[i + 1];
        if (h < 0.0)
            return 1;
        if (h == 0.0)
            continue; /* a jump: left and right limit at one time, u and v continuous */
        const double *k = coefficients_for(&cc, h);
        for (int64_t sub = 0; sub < m; sub++) /* m equal parts of the interval, a linear on each */
            advance(np, a0 + (a1 - a0) * ((double)sub / (double)m),
                    sub + 1 == m ? a1 : a0 + (a1 - a0) * ((double)(sub + 1) / (double)m), k, c, d, u, v, sd, sa);
    }
    return 0;
}

/* One interval for every period, two components (the layers of a pair) on common rows: the
 * states and the running peaks of |u| = sqrt(u1^2 + u2^2) and of |u'' + a| as vectors. */
static void advance_pair(int64_t np, double a0, double a1, double b0, double b1,
                         const double *restrict k, const double *restrict c,
                         const double *restrict d, double *restrict u, double *restrict v,
                         double *restrict p, double *restrict q, double *restrict sd2,
                         double *restrict sa2)
{
    int64_t j;
    for (j = 0; j < np; j++) {
        double uj = u[j], vj = v[j], pj = p[j], qj = q[j];
        double un = k[j] * uj + k[np + j] * vj + k[2 * np + j] * a0 + k[3 * np + j] * a1;
        double vn = k[4 * np + j] * uj + k[5 * np + j] * vj + k[6 * np + j] * a0 + k[7 * np + j] * a1;
        double pn = k[j] * pj + k[np + j] * qj + k[2 * np + j] * b0 + k[3 * np + j] * b1;
        double qn = k[4 * np + j] * pj + k[5 * np + j] * qj + k[6 * np + j] * b0 + k[7 * np + j] * b1;
        double e1 = c[j] * vn + d[j] * un, e2 = c[j] * qn + d[j] * pn;
        double r2 = un * un + pn * pn, s2 = e1 * e1 + e2 * e2;
        u[j] = un;
        v[j] = vn;
        p[j] = pn;
        q[j] = qn;
        sd2[j] = r2 > sd2[j] ? r2 : sd2[j];
        sa2[j] = s2 > sa2[j] ? s2 : sa2[j];
    }
}

/*
 * RotD100 of two components a[n], b[n] on common rows t[n] (as srb_history_spectrum):
 * sd2[np] = max_t (u1^2 + u2^2) [m^2], sa2[np] = max_t |u'' + a|^2 as a vector [m^2/s^4].
 * By linearity the response to the input turned to angle theta is e_theta . (u1, u2), whose
 * peak over theta and t is max_t |(u1, u2)| (Cauchy-Schwarz). work: 22 np doubles.
 */
SRB_EXPORT int srb_history_rotd100(const double *t, const double *a, const double *b, int64_t n,
                                   const double *w, int64_t np, double zeta, double h_main,
                                   double h_tol, int64_t m, double *sd2, double *sa2, double *work)
{
    double *u = work + 16 * np, *v = work + 17 * np;
    double *p = work + 18 * np, *q = work + 19 * np, *c = work + 20 * np, *d = work + 21 * np;
    coef_cache cc;
    int64_t i, j;
    for (j = 0; j < np; j++) {
        u[j] = v[j] = p[j] = q[j] = sd2[j] = sa2[j] = 0.0;
        c[j] = 2.0 * zeta * w[j];
        d[j] = w[j] * w[j];
    }
    cache_start(&cc, work, w, np, zeta, h_main, h_tol, m);
    for (i = 0; i + 1 < n; i++) {
        double h = t[i + 1] - t[i];
        if (h < 0.0)
            return 1;
        if (h == 0.0)
            continue;
        const double *k = coefficients_for(&cc, h);
        for (int64_t sub = 0; sub < m; sub++) {
            double fs = (double)sub / (double)m, fe = (double)(sub + 1) / (double)m;
            int last = sub + 1 == m;
            advance_pair(np, a[i] + (a[i + 1] - a[i]) * fs, last ? a[i + 1] : a[i] + (a[i + 1] - a[i]) * fe,
                         b[i] + (b[i + 1] - b[i]) * fs, last ? b[i + 1] : b[i] + (b[i + 1] - b[i]) * fe,
                         k, c, d, u, v, p, q, sd2, sa2);
        }
    }
    return 0;
}
