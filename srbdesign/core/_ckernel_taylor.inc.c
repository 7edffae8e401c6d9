/*
 * The Taylor machinery of the exact harmonic path (_ckernel_harmonic.inc.c) and of the fragments
 * after it (end stops, vertical, pre-slip): the coefficient tables, polynomial evaluation, the
 * safe-step first-root search and its Newton refinement, the velocity zero of a step, interior
 * peaks, the end of a step (the series at its end and the peaks inside, series_end), and the
 * number of terms. _ckernel.c includes this fragment once, before _ckernel_harmonic.inc.c.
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

/* Velocity zero of a Taylor step: the first root in (0, h] of s x'(tau), x' given by its series
 * V[0..nx-2] and s = sd the direction of motion, divided by tau while it starts at zero (its
 * leading zero coefficients, at most two, skipped); the series written into g; -1 when there is
 * none (a root at 0 counts as none). */
static double velocity_zero(const double *V, int nx, double sd, double h, double *g)
{
    int lead = 0;
    while (lead < 2 && V[lead] == 0.0)
        lead++;
    for (int k = 0; k + lead < nx - 1; k++)
        g[k] = sd * V[k + lead];
    double tau_v = poly_first_root(g, nx - 1 - lead, 0.0, h);
    return (tau_v == 0.0) ? -1.0 : tau_v;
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

/* The end of a Taylor step at tau: x, x', x'' and x'' + f there from their series X (nx terms),
 * V (nx - 1), Rl and Aa (nx - 2) into e->xn, vn, r_left and a_left, then the running peaks of
 * |x'' + f| (and its time tc + tau), |x'| and |x''| inside [0, tau] (poly_peak, in that order);
 * with xint, also sum_k V_k tau^k / (k + 2) into *xint (int_0^tau u x' du = tau^2 *xint, which
 * the vertical step needs; a caller passing NULL, inlined, computes none of it). The Horner
 * chains and the curv_bound of x'' + f, x' and x'' run in one loop, the shorter ones padded with
 * leading zeros (written into V[nx - 1], Rl[nx - 2..nx - 1] and Aa[nx - 2..nx - 1]), which leave
 * each exactly as poly_at and curv_bound make it. */
static inline void series_end(const double *X, double *V, double *Rl, double *Aa, int nx, double tau,
                              double tc, srb_result *r, step_end *e, double *xint)
{
    V[nx - 1] = Rl[nx - 2] = Rl[nx - 1] = Aa[nx - 2] = Aa[nx - 1] = 0.0;
    double yx = 0.0, yv = 0.0, yr = 0.0, ya = 0.0, La = 0.0, Lv = 0.0, Lr = 0.0, yi = 0.0;
    for (int k = nx - 1; k >= 0; k--) {
        yx = yx * tau + X[k];
        yi = yi * tau + V[k] * inv1[k + 1];
        yv = yv * tau + V[k];
        yr = yr * tau + Rl[k];
        ya = ya * tau + Aa[k];
        if (k >= 2) {
            La = La * tau + kk1[k] * fabs(Aa[k]);
            Lv = Lv * tau + kk1[k] * fabs(V[k]);
            Lr = Lr * tau + kk1[k] * fabs(Rl[k]);
        }
    }
    e->xn = yx;
    e->vn = yv;
    e->r_left = yr;
    e->a_left = ya;
    if (xint != NULL)
        *xint = yi;
    poly_peak(Aa, nx - 2, tau, e->a_left, tc, &r->peak_a, &r->t_peak_a, La);
    double unused = 0.0;
    poly_peak(V, nx - 1, tau, e->vn, tc, &r->peak_v, &unused, Lv);
    poly_peak(Rl, nx - 2, tau, e->r_left, tc, &r->peak_rel_a, &unused, Lr);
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

