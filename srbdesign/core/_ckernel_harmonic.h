/*
 * Exact harmonic forcing (eq 16) for the kernel of _ckernel.c, which includes this file once at
 * its end and shares its state, event and peak helpers.
 *
 * f(t) = A(t) sin(W t), W = 2 pi / T_g, A = A_g t / T_0 during the ramp and A_g after it. Within
 * one regime the equation stays linear,
 *
 *     x'' + w^2 x = p0 - (c/M) f(t)    (w^2 = k/M in the arc range, 0 in the sloped one),
 *
 * and its solution is an entire function of time: a line plus sinusoids of w and W (with t sin
 * terms for the ramp and at resonance w = W; polynomial-times-sinusoid terms in the sloped range).
 * Written as sinusoids it cancels catastrophically near resonance and as w -> 0, so each
 * sub-step evaluates that same solution by its Taylor series about the sub-step's start, from
 * the recurrence x_{n+2} = (p_n - w^2 x_n) / ((n+1)(n+2)). A sub-step runs from the start, or
 * from the last event, for at most h = min(h_max, 1 / max(w, W)) (the caller's knots t[], the
 * start, the ramp end T_0 and the end, always end one), so the series is cut where its terms,
 * bounded by rho^n / n! with rho = max(w, W) h <= 1, fall below 2e-17 relative (taylor_terms;
 * where an event ends the sub-step at tau < h, the terms for rho = max(w, W) tau): no sampling
 * of the forcing, no discretization error (the result does not depend on h_max beyond
 * round-off); the resonant, flat-surface and ramp cases need no special formulas.
 *
 * Events are the first roots of smooth functions on the sub-step (velocity, |x| - d, F_D -+ H
 * with the sinusoidal holding force H = c f + F_r in stick), found by safe steps from a bound
 * L on |g''| over the sub-step: from a point where g > 0 either g stays positive for
 * (g' + sqrt(g'^2 + 2 L g)) / L, or g' < 0 keeps g monotone for |g'| / L, where one sign test
 * finds its only root; a pair of roots can never be stepped over, and steps that shrink to
 * round-off mark a grazing root. |x| = d needs no stepping: up to the velocity's first zero the
 * motion is monotone, so d - |x| has one root there or none (one sign test at the end). Each
 * root is refined to round-off by safeguarded Newton.
 * Peaks: |x| at events and sub-step ends, |x'' + f|, |x'| and |x''| also at the interior roots
 * of their derivatives, found the same way where one can exceed both ends and the running peak
 * (an extremum within a of an end differs from it by at most L a^2 / 2: poly_peak's window
 * test). The work of the ground is integrated exactly (a polynomial product, to the degree where
 * its terms, below (2 rho)^m / m!, reach round-off). History rows (the caller's grid, finer than
 * the sub-steps) are the sub-step's polynomials evaluated at the row times, x'' + f from eq (10)
 * there: keeping histories changes neither the sub-steps nor any peak or event.
 */

#define HN_MAX 26 /* Taylor terms at most (rho <= 1: 1/22! < 1e-21) */

/* 1/(m+1) and 1/((m+1)(m+2)) (a division costs more than the rest of a term) */
static const double inv1[2 * HN_MAX + 4] = {
    1.0 / 1.0, 1.0 / 2.0, 1.0 / 3.0, 1.0 / 4.0, 1.0 / 5.0, 1.0 / 6.0, 1.0 / 7.0, 1.0 / 8.0,
    1.0 / 9.0, 1.0 / 10.0, 1.0 / 11.0, 1.0 / 12.0, 1.0 / 13.0, 1.0 / 14.0, 1.0 / 15.0, 1.0 /
    16.0, 1.0 / 17.0, 1.0 / 18.0, 1.0 / 19.0, 1.0 / 20.0, 1.0 / 21.0, 1.0 / 22.0, 1.0 /
    23.0, 1.0 / 24.0, 1.0 / 25.0, 1.0 / 26.0, 1.0 / 27.0, 1.0 / 28.0, 1.0 / 29.0, 1.0 /
    30.0, 1.0 / 31.0, 1.0 / 32.0, 1.0 / 33.0, 1.0 / 34.0, 1.0 / 35.0, 1.0 / 36.0, 1.0 /
    37.0, 1.0 / 38.0, 1.0 / 39.0, 1.0 / 40.0, 1.0 / 41.0, 1.0 / 42.0, 1.0 / 43.0, 1.0 /
    44.0, 1.0 / 45.0, 1.0 / 46.0, 1.0 / 47.0, 1.0 / 48.0, 1.0 / 49.0, 1.0 / 50.0, 1.0 /
    51.0, 1.0 / 52.0, 1.0 / 53.0, 1.0 / 54.0, 1.0 / 55.0, 1.0 / 56.0
};
static const double inv2[HN_MAX + 2] = {
    1.0 / 2.0, 1.0 / 6.0, 1.0 / 12.0, 1.0 / 20.0, 1.0 / 30.0, 1.0 / 42.0, 1.0 / 56.0, 1.0 /
    72.0, 1.0 / 90.0, 1.0 / 110.0, 1.0 / 132.0, 1.0 / 156.0, 1.0 / 182.0, 1.0 / 210.0, 1.0 /
    240.0, 1.0 / 272.0, 1.0 / 306.0, 1.0 / 342.0, 1.0 / 380.0, 1.0 / 420.0, 1.0 / 462.0, 1.0
    / 506.0, 1.0 / 552.0, 1.0 / 600.0, 1.0 / 650.0, 1.0 / 702.0, 1.0 / 756.0, 1.0 / 812.0
};


/* k and k (k - 1) as doubles, for derivatives of the Taylor polynomials (HN_MAX + 2 terms) */
static const double kd[HN_MAX + 4] = {
    0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0, 16.0,
    17.0, 18.0, 19.0, 20.0, 21.0, 22.0, 23.0, 24.0, 25.0, 26.0, 27.0, 28.0, 29.0
};
static const double kk1[HN_MAX + 4] = {
    0.0, 0.0, 2.0, 6.0, 12.0, 20.0, 30.0, 42.0, 56.0, 72.0, 90.0, 110.0, 132.0, 156.0, 182.0,
    210.0, 240.0, 272.0, 306.0, 342.0, 380.0, 420.0, 462.0, 506.0, 552.0, 600.0, 650.0, 702.0,
    756.0, 812.0
};

static inline double poly_at(const double *g, int n, double tau)
{
    double y = 0.0;
    for (int k = n - 1; k >= 0; k--)
        y = y * tau + g[k];
    return y;
}

/* poly_at and its derivative in one loop (the two chains overlap), n >= 1, with the
 * derivative's coefficients dg_k = k g_k given (k >= 1) */
static inline double poly_and_slope(const double *g, const double *dg, int n, double tau,
                                    double *dy)
{
    double y = 0.0, d = 0.0;
    for (int k = n - 1; k >= 1; k--) {
        y = y * tau + g[k];
        d = d * tau + dg[k];
    }
    *dy = d;
    return y * tau + g[0];
}

typedef struct {
    double A_g;            /* amplitude [m/s^2] */
    double T_g;            /* period [s] */
    double T_0;            /* ramp duration [s] (0: none) */
    const double *row_t;   /* history grid [s], increasing, from t[0] (read when store) */
    const double *row_ag;  /* eq (16) at row_t [m/s^2] */
    int64_t n_rows;
    double h_max;          /* longest sub-step [s] (capped at 1 / max(w, 2 pi / T_g)) */
} srb_harmonic;

/* The history rows still to be written: row_t[j], row_t[j + 1], ... */
typedef struct {
    const double *t, *ag;
    int64_t n, j;
} row_cursor;

#define ROW_BLOCK 8 /* rows evaluated together: independent Horner chains overlap */

/* poly_at at ROW_BLOCK points at once (the same operations for each, in an order that lets
 * them overlap and vectorize) */
static inline void poly_block(const double *g, int n, const double *tau, double *y)
{
    for (int j = 0; j < ROW_BLOCK; j++)
        y[j] = 0.0;
    for (int k = n - 1; k >= 0; k--)
        for (int j = 0; j < ROW_BLOCK; j++)
            y[j] = y[j] * tau[j] + g[k];
}

/* The rows strictly inside the sub-step (s->tc, tn): x and x' from the sub-step's Taylor
 * polynomials X and V (nx and nx - 1 terms) at row_t - tc and x'' + f from eq (10) there with
 * f = row_ag (as apply_event takes it), or at rest when X is NULL (stick, where x'' + f = f).
 * Rows at or before tc are passed over. 0 when the history arrays are full. */
static int emit_rows(const srb_problem *p, const state *s, srb_result *r, row_cursor *rc,
                     double tn, const double *X, const double *V, int nx)
{
    double tc = s->tc, sF = (double)s->mode * p->F_D;
    while (rc->j < rc->n && rc->t[rc->j] <= tc)
        rc->j++;
    while (rc->j < rc->n && rc->t[rc->j] < tn) {
        int nb = 0;
        double tau[ROW_BLOCK] = {0.0}, x[ROW_BLOCK], v[ROW_BLOCK];
        while (nb < ROW_BLOCK && rc->j + nb < rc->n && rc->t[rc->j + nb] < tn) {
            tau[nb] = rc->t[rc->j + nb] - tc;
            nb++;
        }
        if (X != NULL) {
            poly_block(X, nx, tau, x);
            poly_block(V, nx - 1, tau, v);
        }
        for (int j = 0; j < nb; j++, rc->j++) {
            double f = rc->ag[rc->j];
            int ok;
            if (X == NULL) {
                ok = push_row(r, rc->t[rc->j], s->x, 0.0, f);
            } else {
                double Fr = (s->zone == 0) ? p->k * x[j] : p->F_slope * (double)s->zone;
                if (s->stop_on) /* end stop in contact */
                    Fr += p->stop_k * (x[j] - (double)s->stop * p->stop_D) + p->stop_c * v[j];
                ok = push_row(r, rc->t[rc->j], x[j], v[j], -(sF + p->c * f + Fr) / p->M + f);
            }
            if (!ok)
                return 0;
        }
    }
    return 1;
}

/* sizeof of the interface structs, 0 srb_problem, 1 srb_result, 2 srb_harmonic (checked by
 * _kernel.py on load with srb_abi_version) */
SRB_EXPORT int64_t srb_struct_size(int64_t which)
{
    return (which == 0) ? (int64_t)sizeof(srb_problem)
         : (which == 1) ? (int64_t)sizeof(srb_result)
         : (which == 2) ? (int64_t)sizeof(srb_harmonic) : -1;
}

/* eq (16) at time t */
static inline double harmonic_f(const srb_harmonic *hm, double t)
{
    double amp = (hm->T_0 > 0.0 && t < hm->T_0) ? hm->A_g * (t / hm->T_0) : hm->A_g;
    return amp * sin(2.0 * 3.14159265358979323846 * t / hm->T_g);
}

/* sum_k>=2 k (k - 1) |g_k| hi^(k-2) >= max |g''| on [0, hi], by Horner */
static inline double curv_bound(const double *g, int n, double hi)
{
    double L = 0.0;
    for (int k = n - 1; k >= 2; k--)
        L = L * hi + kk1[k] * fabs(g[k]);
    return L;
}

/* Root of g in [lo, hi] with g(lo) = glo >= 0 >= g(hi) = gv (and g'(hi) = dg, all known to
 * the caller): safeguarded Newton to round-off. Where the Newton step leaves the bracket, the
 * secant of the bracket is taken instead, and every other time its midpoint (so the bracket at
 * least halves every two such steps). */
static double poly_refine(const double *g, const double *dgk, int n, double lo, double hi,
                          double glo, double gv, double dg)
{
    double tau = hi, ghi = gv;
    int fallbacks = 0;
    for (int it = 0; it < 200; it++) {
        if (it > 0)
            gv = poly_and_slope(g, dgk, n, tau, &dg);
        if (gv == 0.0)
            return tau;
        if (gv > 0.0) {
            lo = tau;
            glo = gv;
        } else {
            hi = tau;
            ghi = gv;
        }
        if (hi - lo <= 4e-16 * py_max(fabs(hi), 1e-300))
            break;
        double tn = (dg != 0.0) ? tau - gv / dg : lo - 1.0;
        if (!(lo < tn && tn < hi)) {
            tn = (fallbacks++ % 2 == 0) ? lo + (hi - lo) * (glo / (glo - ghi)) : lo - 1.0;
            if (!(lo < tn && tn < hi))
                tn = 0.5 * (lo + hi);
        }
        tau = tn;
    }
    return hi;
}

/* First tau in (lo, hi] with g(tau) <= 0, or -1; g(lo) is taken as >= 0.
 * From lo = 0 a cheap test first: g0 + g1 tau - sum_k>=2 |g_k| tau^k <= g(tau) is concave, so
 * where it is positive at both ends (with a margin for round-off) g has no root at all. */
static double poly_first_root(const double *g, int n, double lo, double hi)
{
    double L = 0.0; /* L >= max |g''| on [0, hi], as curv_bound (here beside the tail) */
    if (lo == 0.0 && g[0] > 0.0) {
        double tail = 0.0;
        for (int k = n - 1; k >= 2; k--) {
            double ak = fabs(g[k]);
            tail = tail * hi + ak;
            L = L * hi + kk1[k] * ak;
        }
        double lin = g[0] + g[1] * hi, tail_h = tail * hi * hi;
        if (lin - tail_h > 1e-14 * (g[0] + fabs(g[1]) * hi + tail_h))
            return -1.0;
    } else {
        L = curv_bound(g, n, hi);
    }
    double dgk[HN_MAX + 2]; /* g' (its coefficients k g_k) */
    for (int k = 1; k < n; k++)
        dgk[k] = kd[k] * g[k];
    double da, a = lo, ga; /* g and g' at lo: at 0 its first two coefficients (Horner's bits) */
    if (lo == 0.0) {
        ga = py_max(g[0], 0.0);
        da = (n > 1) ? g[1] : 0.0;
    } else {
        ga = py_max(poly_and_slope(g, dgk, n, lo, &da), 0.0);
    }
    double floor_step = 1e-15 * py_max(hi, 1e-300);
    for (int it = 0; it < 100000; it++) {
        if (L == 0.0) {
            if (da >= 0.0)
                return -1.0;
            double r = a - ga / da;
            return (r <= hi) ? r : -1.0;
        }
        double s_pos = (da >= 0.0) ? (da + sqrt(da * da + 2.0 * L * ga)) / L
                                   : 2.0 * ga / (-da + sqrt(da * da + 2.0 * L * ga));
        double s_mono = (da < 0.0) ? -da / L : 0.0;
        double s = py_max(s_pos, s_mono);
        if (s < floor_step) /* steps shrink to round-off: g grazes zero here */
            return (a > lo) ? a : lo + floor_step;
        double b = py_min(a + s, hi);
        double db, gb = poly_and_slope(g, dgk, n, b, &db);
        if (gb <= 0.0)
            return poly_refine(g, dgk, n, a, b, ga, gb, db);
        if (b >= hi)
            return -1.0;
        a = b;
        ga = gb;
        da = db;
    }
    return -1.0;
}

/* First root of g on (0, hi] where g is non-increasing (g(0) >= 0): none (-1) where g(hi) > 0,
 * else the one root, refined in the bracket [0, hi]. */
static double poly_monotone_root(const double *g, int n, double hi)
{
    double dgk[HN_MAX + 2];
    for (int k = 1; k < n; k++)
        dgk[k] = kd[k] * g[k];
    double db, gb = poly_and_slope(g, dgk, n, hi, &db);
    if (gb > 0.0)
        return -1.0;
    return poly_refine(g, dgk, n, 0.0, hi, py_max(g[0], 0.0), gb, db);
}

/* max |q| over the interior extrema of q on (0, hi) (roots of q'), when it can exceed *peak
 * and both ends (which the caller notes as peaks too): *peak and *t_peak (time tc + tau) are
 * updated. */
static void poly_peak(const double *q, int n, double hi, double q_end, double tc, double *peak,
                      double *t_peak, double L)
{
    /* at an interior extremum tm (q'(tm) = 0) |q(tm)| <= |q(0)| + L tm^2 / 2 and
     * |q(tm)| <= |q(hi)| + L (hi - tm)^2 / 2 with L = curv_bound(q, n, hi) >= max|q''|: one
     * above P = max(*peak, |q(0)|, |q(hi)|) lies in (a0, hi - b0), a0 = sqrt(2 (P - |q(0)|) / L),
     * b0 = sqrt(2 (P - |q(hi)|) / L), so there is none where a0 + b0 >= hi. (The ends are noted
     * by the caller as the same values to round-off: the series at 0 and hi against the state
     * and eq (16) there.) */
    if (n < 3 || !(L > 0.0))
        return;
    double P = py_max(*peak, py_max(fabs(q[0]), fabs(q_end)));
    if (sqrt(2.0 * (P - fabs(q[0])) / L) + sqrt(2.0 * (P - fabs(q_end)) / L) >= hi)
        return;
    double dq[HN_MAX + 2];
    for (int k = 0; k + 1 < n; k++)
        dq[k] = kd[k + 1] * q[k + 1];
    double lo = 0.0;
    double sign = (dq[0] >= 0.0) ? 1.0 : -1.0; /* the sign of q' until its next root */
    for (int found = 0; found < 4 * HN_MAX && lo < hi; found++, sign = -sign) {
        double g[HN_MAX + 2];
        for (int k = 0; k + 1 < n; k++)
            g[k] = sign * dq[k];
        double r = poly_first_root(g, n - 1, lo, hi);
        if (r < 0.0 || r >= hi)
            return;
        double v = fabs(poly_at(q, n, r));
        if (v > *peak) {
            *peak = v;
            *t_peak = tc + r;
        }
        lo = py_max(r, lo + 1e-15 * hi);
    }
}

/* rho_n = (2e-17 n!)^(1/n) (to 17 digits, n >= 4): rho^n / n! < 2e-17 for rho < rho_n */
static const double rho_terms[HN_MAX + 1] = {
    0.0, 0.0, 0.0, 0.0, 0.00014801656089845705, 0.0011913578981670916, 0.0049324241486609402,
    0.013910780714804479, 0.03078355801572517, 0.05785092887164149, 0.096845468146142934,
    0.14891072359220596, 0.21467455927994268, 0.29435405568156881, 0.38785926282834514,
    0.49488236006138392, 0.61496882354020539, 0.74757170201143553, 0.89209170444118178,
    1.0479060512750956, 1.2143887369312413, 1.3909243797689896, 1.5769173656387399,
    1.7717975850014432, 1.9750237361287328, 2.1860849127779164, 2.4045010020791058
};

/* Taylor terms for a step of rho = max(w, W) h: the first n >= 4 with rho < rho_n, that is
 * rho^n / n! < 2e-17 (HN_MAX at most). rho_n increases with n: the scan starts at 16 where
 * rho is not below rho_15 (most sub-steps). */
static inline int taylor_terms(double rho)
{
    int n = (rho < rho_terms[15]) ? 4 : 16;
    while (n < HN_MAX && !(rho < rho_terms[n]))
        n++;
    return n;
}

/* Terms of a product of two such series (rho2 = 2 rho): taylor_terms, at most np (all of
 * them where rho2 is beyond the table) */
static inline int product_terms(double rho2, int np)
{
    int m = (rho2 < rho_terms[HN_MAX - 1]) ? taylor_terms(rho2) : np;
    return (m < np) ? m : np;
}

/* The first n Taylor coefficients of eq (16) about tc (ti: the knot the sub-step follows). */
static void harmonic_coeffs(const srb_harmonic *hm, double ti, double tc, int n, double *F)
{
    double W = 2.0 * 3.14159265358979323846 / hm->T_g;
    int ramp = hm->T_0 > 0.0 && ti < hm->T_0;
    double beta = ramp ? hm->A_g / hm->T_0 : 0.0;
    double base = ramp ? beta * tc : hm->A_g;
    double ph = W * tc;
    double S = sin(ph), C = cos(ph);
    double cyc[4] = {S, C, -S, -C};
    double sprev = 0.0, sn = 1.0; /* W^k / k! */
    for (int k = 0; k < n; k++) {
        double sk = sn * cyc[k & 3];
        F[k] = base * sk + beta * sprev;
        sprev = sk;
        sn *= W * inv1[k];
    }
}

/* Stick with the sinusoidal holding force H = c f + F_r: breakaway at the first |H| = F_D. */
static int harmonic_stick(const srb_problem *p, const double *F, int n, const substep *q,
                          const state *s, srb_result *r, step_end *e, row_cursor *rc)
{
    double g1[HN_MAX + 2], g2[HN_MAX + 2];
    for (int k = 0; k < n; k++) {
        g1[k] = -p->c * F[k];
        g2[k] = p->c * F[k];
    }
    double H0 = p->c * F[0] + q->Fr;
    g1[0] = p->F_D - H0; /* F_D - H >= 0 */
    g2[0] = p->F_D + H0; /* F_D + H >= 0 */
    double tol_H = 1e-12 * (p->F_D + fabs(p->c * F[0]) + fabs(q->Fr));
    double tau = -1.0;
    e->snew = 0;
    if (g1[0] < -tol_H || (g1[0] <= tol_H && g1[1] < 0.0)) {
        tau = 0.0;
        e->snew = -1;
    } else if (g2[0] < -tol_H || (g2[0] <= tol_H && g2[1] < 0.0)) {
        tau = 0.0;
        e->snew = 1;
    } else {
        double r1 = poly_first_root(g1, n, 0.0, q->hr);
        double r2 = poly_first_root(g2, n, 0.0, q->hr);
        if (r1 >= 0.0 && (r2 < 0.0 || r1 <= r2)) {
            tau = r1;
            e->snew = -1;
        } else if (r2 >= 0.0) {
            tau = r2;
            e->snew = 1;
        }
    }
    double te = (tau < 0.0) ? q->hr : tau;
    poly_peak(F, n, te, poly_at(F, n, te), s->tc, &r->peak_a, &r->t_peak_a, curv_bound(F, n, te));
    stick_end(q, s, e, tau, (tau < 0.0) ? 0.0 : poly_at(F, n, tau));
    return emit_rows(p, s, r, rc, py_min(e->tn, q->te), NULL, NULL, 0);
}

/* Slip in the arc (zone 0) or a sloped range: the Taylor series of the closed-form motion. */
static int harmonic_slip(const srb_problem *p, double w2, const double *F, int n,
                         const substep *q, const state *s, srb_result *r, step_end *e,
                         row_cursor *rc)
{
    double sd = (double)s->mode;
    double X[HN_MAX + 2], V[HN_MAX + 2], Rl[HN_MAX + 2], Aa[HN_MAX + 2], g[HN_MAX + 2];
    double cm = p->c / p->M;
    double p0 = (s->zone == 0) ? -sd * p->F_D / p->M
                               : (-sd * p->F_D - p->F_slope * (double)s->zone) / p->M;
    X[0] = s->x;
    X[1] = s->v;
    for (int k = 0; k < n; k++) {
        double pk = -cm * F[k] + (k == 0 ? p0 : 0.0);
        X[k + 2] = (pk - w2 * X[k]) * inv2[k];
        if (k == 0 && s->v == 0.0 && sd * X[2] < 0.0)
            X[2] = 0.0; /* from rest x''(0) cannot oppose the motion (round-off at breakaway) */
    }
    int nx = n + 2;
    for (int k = 0; k + 1 < nx; k++)
        V[k] = kd[k + 1] * X[k + 1];
    for (int k = 0; k + 2 < nx; k++) {
        Rl[k] = (double)((k + 1) * (k + 2)) * X[k + 2];
        Aa[k] = Rl[k] + (k < n ? F[k] : 0.0);
    }
    double hr = q->hr;
    /* velocity zero: first root of s x'(tau) (divided by tau while it starts at zero) */
    int lead = 0;
    while (lead < 2 && V[lead] == 0.0)
        lead++;
    for (int k = 0; k + lead < nx - 1; k++)
        g[k] = sd * V[k + lead];
    double tau_v = poly_first_root(g, nx - 1 - lead, 0.0, hr);
    if (tau_v == 0.0)
        tau_v = -1.0;
    /* arc/slope boundary: d - s x (arc range) or zone x - d (moving back towards the arc),
     * non-increasing until the velocity's first zero (s x' >= 0 there). (The first root is
     * never 0: g(0) > 0 above, from s v > 0, the clamp of X[2] at breakaway or slip_restart's
     * jerk test; and g(0) > 0 for the boundary too, since slip_restart changes the range first
     * where s x >= d or zone x <= d.) */
    double tau_b = -1.0;
    if (s->zone == 0 || s->mode == -s->zone) {
        double sg = (s->zone == 0) ? -sd : (double)s->zone;
        for (int k = 0; k < nx; k++)
            g[k] = sg * X[k];
        g[0] = (s->zone == 0) ? p->d - sd * X[0] : (double)s->zone * X[0] - p->d;
        double hb = (tau_v >= 0.0) ? tau_v : hr;
        tau_b = poly_monotone_root(g, nx, hb);
    }
    /* end stop: |x| = D_s reached moving out (non-increasing D_s - s x, as above) */
    double tau_s = -1.0;
    if (p->stop_D > 0.0 && (s->zone == 0 || s->mode == s->zone)) {
        for (int k = 0; k < nx; k++)
            g[k] = -sd * X[k];
        g[0] = p->stop_D - sd * X[0];
        tau_s = poly_monotone_root(g, nx, (tau_v >= 0.0) ? tau_v : hr);
    }
    double tau = hr;
    e->kind = END_NONE;
    if (tau_b >= 0.0) {
        tau = tau_b;
        e->kind = END_BOUNDARY;
    } else if (tau_v >= 0.0) {
        tau = tau_v;
        e->kind = END_VELOCITY_ZERO;
    }
    if (tau_s >= 0.0 && (e->kind == END_NONE || tau_s <= tau)) {
        tau = tau_s;
        e->kind = END_STOP_EDGE;
    }
    /* from here on only [0, tau] counts: the terms that reach round-off there (an event ends
     * the sub-step early: fewer) */
    if (tau < hr) {
        int nt = taylor_terms(q->wr * tau);
        n = (nt < n) ? nt : n;
        nx = n + 2;
    }
    /* x, x', x'' and x'' + f at tau: four Horner chains in one loop (the shorter ones padded
     * with leading zeros, which leave them exactly as poly_at would make them) */
    V[nx - 1] = Rl[nx - 2] = Rl[nx - 1] = Aa[nx - 2] = Aa[nx - 1] = 0.0;
    double yx = 0.0, yv = 0.0, yr = 0.0, ya = 0.0;
    for (int k = nx - 1; k >= 0; k--) {
        yx = yx * tau + X[k];
        yv = yv * tau + V[k];
        yr = yr * tau + Rl[k];
        ya = ya * tau + Aa[k];
    }
    e->xn = yx;
    e->vn = yv;
    e->r_left = yr;
    e->a_left = ya;
    /* curv_bound of x'' + f, x' and x'' on [0, tau] in one loop (zero-padded as above) */
    double La = 0.0, Lv = 0.0, Lr = 0.0;
    for (int k = nx - 1; k >= 2; k--) {
        La = La * tau + kk1[k] * fabs(Aa[k]);
        Lv = Lv * tau + kk1[k] * fabs(V[k]);
        Lr = Lr * tau + kk1[k] * fabs(Rl[k]);
    }
    poly_peak(Aa, nx - 2, tau, e->a_left, s->tc, &r->peak_a, &r->t_peak_a, La);
    double unused = 0.0;
    poly_peak(V, nx - 1, tau, e->vn, s->tc, &r->peak_v, &unused, Lv);
    poly_peak(Rl, nx - 2, tau, e->r_left, s->tc, &r->peak_rel_a, &unused, Lr);
    /* work of the ground: -c int f x' dtau, a polynomial product integrated exactly, to the
     * degree mp that reaches round-off: terms below rho^i / i! and rho^j / j! (rho = wr tau)
     * give products below (2 rho)^m / m! in degree m */
    double P[2 * HN_MAX + 4];
    int nv = nx - 1;
    int mp = product_terms(2.0 * q->wr * tau, n + nv - 1);
    for (int m = 0; m < mp; m++)
        P[m] = 0.0;
    /* rows i and i + 1 in one pass (row i's degrees up to mp - 1, so row i + 1 has one term
     * fewer where mp cuts it), each P_m still summed in increasing i (the same bits as
     * _pyharmonic's row by row) */
    int i = 0;
    for (; i + 1 < n && i + 1 < mp; i += 2) {
        int len = (mp - i < nv) ? mp - i : nv;
        double a = F[i], b = F[i + 1];
        P[i] += a * V[0];
        for (int j = 1; j < len; j++)
            P[i + j] = (P[i + j] + a * V[j]) + b * V[j - 1];
        if (i + nv < mp)
            P[i + nv] += b * V[nv - 1];
    }
    for (; i < n && i < mp; i++)
        for (int j = 0; j < nv && i + j < mp; j++)
            P[i + j] += F[i] * V[j];
    double I = 0.0;
    for (int m = mp - 1; m >= 0; m--)
        I = I * tau + P[m] * inv1[m];
    I *= tau;
    r->W_in -= p->c * I;
    r->E_f += p->F_D * fabs(e->xn - s->x);
    e->tn = (e->kind == END_NONE) ? q->te : event_time(s->tc, tau, q->te);
    return emit_rows(p, s, r, rc, py_min(e->tn, q->te), X, V, nx);
}

/* end stops (_ckernel_stop.h, included after this file) */
static int stop_motion(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                       step_end *e, const double *F, int nf, double wr, row_cursor *rc);
static inline double stop_rate(const srb_problem *p, const state *s);
/* pre-slip friction (_ckernel_preslip.h, included after this file) */
static int preslip_restart(const srb_problem *p, const substep *q, state *s, srb_result *r);
static int preslip_motion(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                          step_end *e, const double *F, int nf, double wr, row_cursor *rc);
static inline double preslip_rate(const srb_problem *p, const state *s);

/*
 * Integrate p under eq (16) from rest at t[0]: t[] are the knots every sub-step ends at (the
 * ramp end T_0 and the last time among them), ag[] eq (16) there. Between knots a sub-step runs
 * from the start or the last event for at most h = min(hm->h_max, 1 / max(w, W)): an event
 * starts a full sub-step rather than the rest of a fixed one. With p->store, history rows are
 * kept at the times hm->row_t (each evaluated inside the sub-step that covers it) and at
 * events. Returns as srb_integrate (p->stop_above included).
 */
SRB_EXPORT int srb_integrate_harmonic(const srb_problem *p, const srb_harmonic *hm, srb_result *r)
{
    const double *t = p->t, *ag = p->ag;
    int64_t n = p->n_points - 1;
    double w = sqrt(p->k / p->M), w2 = w * w;
    double W = 2.0 * 3.14159265358979323846 / hm->T_g;
    double h_cap = 1.0 / py_max(w, W);
    double h_max = (hm->h_max > 0.0 && hm->h_max < h_cap) ? hm->h_max : h_cap;
    state s = {0.0, 0.0, 0, 0, t[0], 0, 0};
    start_result(p, r);
    int status = STATUS_OK;
    double F[HN_MAX + 2];
    row_cursor rc = {hm->row_t, hm->row_ag, p->store ? hm->n_rows : 0, 0};
    for (int64_t i = 0; i < n && status == STATUS_OK; i++) {
        double ti = t[i], tk = t[i + 1];
        substep q;
        s.tc = ti;
        double nominal = (tk - ti) / h_max; /* sub-steps without events */
        int64_t guard = 0, guard_max = 100000 + (int64_t)py_min(2.0 * nominal, 1e15);
        while (s.tc < tk) {
            guard += 1;
            r->n_steps += 1;
            if (guard > guard_max) {
                status = STATUS_STALLED;
                break;
            }
            /* f at a sub-step end only serves a stick step that ends there */
            if (tk - s.tc > h_max) {
                q.te = s.tc + h_max;
                q.ag_end = (s.mode == 0) ? harmonic_f(hm, q.te) : 0.0;
            } else {
                q.te = tk;
                q.ag_end = ag[i + 1];
            }
            q.hr = q.te - s.tc;
            q.wr = py_max((s.mode != 0 && s.zone == 0) ? w : 0.0, W);
            if (s.stop != 0 && s.mode != 0) /* end stop: the contact's rate as well */
                q.wr = py_max(q.wr, stop_rate(p, &s));
            if (p->k0 > 0.0 && s.mode == 0) /* pre-slip friction: the elastic regime's rate */
                q.wr = py_max(q.wr, preslip_rate(p, &s));
            int nf = taylor_terms(q.wr * q.hr);
            harmonic_coeffs(hm, ti, s.tc, nf, F);
            q.f0 = F[0];
            q.f1 = F[1];
            q.Fr = restoring(p, &s);
            step_end e = {END_NONE, 0.0, 0.0, 0.0, 0.0, 0.0, 0};
            int rows_ok = 1;
            if (s.mode == 0 && p->k0 > 0.0) { /* pre-slip friction: the elastic regime */
                int restart = preslip_restart(p, &q, &s, r);
                if (restart < 0) {
                    status = STATUS_FULL;
                    break;
                }
                if (restart > 0)
                    continue;
                rows_ok = preslip_motion(p, &q, &s, r, &e, F, nf, q.wr, &rc);
            } else if (s.mode == 0) {
                rows_ok = harmonic_stick(p, F, nf, &q, &s, r, &e, &rc);
            } else {
                int restart = slip_restart(p, &q, &s, r);
                if (restart < 0) {
                    status = STATUS_FULL;
                    break;
                }
                if (restart > 0)
                    continue;
                if ((double)s.mode * s.v < 0.0)
                    overshoot_step(p, &q, &s, &e);
                else if (s.stop != 0)
                    rows_ok = stop_motion(p, &q, &s, r, &e, F, nf, q.wr, &rc);
                else
                    rows_ok = harmonic_slip(p, (s.zone == 0) ? w2 : 0.0, F, nf, &q, &s, r, &e, &rc);
            }
            /* a row at the end of the sub-step at an event, or where the grid has one */
            int on_row = rc.j < rc.n && rc.t[rc.j] == py_min(e.tn, q.te);
            rc.j += on_row;
            if (!rows_ok) {
                status = STATUS_FULL;
                break;
            }
            double fe = (e.kind != END_NONE) ? harmonic_f(hm, py_min(e.tn, q.te)) : 0.0;
            status = end_substep(p, &s, r, &e, q.te, p->store && (on_row || e.kind != END_NONE), fe);
            if (status != STATUS_OK)
                break;
        }
    }
    r->x_end = s.x;
    r->v_end = s.v;
    r->stop_end = s.stop_on ? s.stop : 0;
    r->mode_end = s.mode;
    r->zone_end = s.zone;
    r->stop_side_end = s.stop;
    r->xa_end = s.xa;
    r->fa_end = s.fa;
    return status;
}
