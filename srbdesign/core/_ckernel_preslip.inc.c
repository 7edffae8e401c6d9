/*
 * Pre-slip friction for the kernel of _ckernel.c, which includes this file once at its end
 * (after _ckernel_harmonic.inc.c and _ckernel_stop.inc.c, whose polynomial tools it uses);
 * srbdesign/core/_pypreslip.py is its Python twin and docs/model.md ("Pre-slip friction")
 * states the model.
 *
 * With p->k0 > 0 the friction element is elastic-perfectly-plastic instead of ideal Coulomb:
 * its force f satisfies |f| <= F_D and, while it does not slip, f = f_a + k_0 (x - x_a), anchored
 * at (x_a, f_a) = (state.xa, state.fa) where it last stuck. In that elastic regime (mode 0, in
 * place of stick) the equation of motion of eqs (20)-(22) with f in place of F_D sgn(x') is
 *
 *     M x'' + (k_0 + k) x = -(f_a - k_0 x_a) - c f(t) - F_slope sgn(x)   (k = 0, F_slope the
 *                                                  force of the sloped range; F_slope = 0 in the arc)
 *
 * a linear oscillator of rate lambda = sqrt((k_0 + k)/M): its closed-form solution is evaluated
 * by its Taylor series about the sub-step's start (the recurrence
 * (n+1)(n+2) X_{n+2} = -(c/M) F_n - ((k_0 + k)/M) X_n, n >= 1, with x''(0) from eq (20)-(22)
 * there) on sub-steps of at most 1/lambda, cut where rho^n/n! < 2e-17 (taylor_terms), as in the
 * stop zone and on the exact harmonic path: exact for the record's piecewise-linear forcing and
 * for eq (16) alike, no discretization error. Its events are first roots of polynomials refined
 * to round-off (poly_first_root): f reaching +F_D or -F_D (x = x_hi or x_lo: slip starts,
 * END_BREAKAWAY, logged "breakaway") and |x| = d (END_ELASTIC_RANGE, logged "enter_slope" /
 * "enter_arc"). Sliding is the kernel's Coulomb slip at F_D sgn(x') (arc_step, slope_step,
 * harmonic_slip, unchanged); its velocity zero re-anchors the element at f = F_D sgn(x'
 * before) (preslip_event, logged "stick"), where the regime is elastic again (no reversal:
 * the element unloads over 2 F_D / k_0 first). The acceleration is continuous at both: the
 * element's force is. The transmitted acceleration in the elastic regime is
 * x'' + f_g = -(f + F_r)/M + (1 - c/M) f_g (eqs 20-22 with the element's force).
 */

/* History rows a record's elastic sub-step keeps inside it (the step is 1/lambda: ~50 rows a period
 * of the element's ringing, so that the rows' linear interpolant, which the platform spectrum
 * filters exactly, is within (2 pi/50)^2/8 = 0.2 % of it); peaks and events do not depend on them. */
#define PRESLIP_ROWS 8

/* where the element force f_a + k_0 (x - x_a) reaches -F_D (x_lo) and +F_D (x_hi) */
static inline void slip_limits(const srb_problem *p, const state *s, double *x_lo, double *x_hi)
{
    *x_lo = s->xa + (-p->F_D - s->fa) / p->k0;
    *x_hi = s->xa + (p->F_D - s->fa) / p->k0;
}

/* the element force at x in the elastic regime, |f| <= F_D */
static inline double element_force(const srb_problem *p, const state *s, double x)
{
    double x_lo, x_hi;
    slip_limits(p, s, &x_lo, &x_hi);
    if (x >= x_hi)
        return p->F_D;
    if (x <= x_lo)
        return -p->F_D;
    return s->fa + p->k0 * (x - s->xa);
}

/* sqrt((k_0 + k)/M): the rate of the elastic regime's motion (k = 0 in a sloped range) */
static inline double preslip_rate(const srb_problem *p, const state *s)
{
    return sqrt((p->k0 + ((s->zone == 0) ? p->k : 0.0)) / p->M);
}

/* Before an elastic step: the range switches where the motion leaves it, and slip starts where
 * the element is at +-F_D and the motion goes on loading it (no time passes; slip_restart's
 * from-rest test, so that the two agree). 1: restart, 0: go on, -1: the event log is full. */
static int preslip_restart(const srb_problem *p, const substep *q, state *s, srb_result *r)
{
    double K = p->k0 + ((s->zone == 0) ? p->k : 0.0);
    double a0 = -(element_force(p, s, s->x) + p->c * q->f0 + q->Fr) / p->M;
    double j0 = -(p->c * q->f1 + K * s->v) / p->M;
    double tol_a = 1e-12 * (p->F_D + fabs(p->c * q->f0) + fabs(q->Fr)) / p->M;
    int64_t dirn;
    if (s->v != 0.0)
        dirn = (s->v > 0.0) ? 1 : -1;
    else if (a0 > tol_a)
        dirn = 1;
    else if (a0 < -tol_a)
        dirn = -1;
    else
        dirn = (j0 > 0.0) ? 1 : ((j0 < 0.0) ? -1 : 0);
    int64_t sx = (s->x > 0.0) ? 1 : -1;
    if (s->zone == 0 && fabs(s->x) >= p->d && dirn == sx) {
        s->zone = sx;
        return push_event(r, s->tc, EV_ENTER_SLOPE, s->x, s->v) ? 1 : -1;
    }
    if (s->zone != 0 && (double)s->zone * s->x <= p->d && dirn == -s->zone) {
        s->zone = 0;
        return push_event(r, s->tc, EV_ENTER_ARC, s->x, s->v) ? 1 : -1;
    }
    double x_lo, x_hi;
    slip_limits(p, s, &x_lo, &x_hi);
    if ((dirn > 0 && s->x >= x_hi) || (dirn < 0 && s->x <= x_lo)) {
        s->mode = dirn;
        return push_event(r, s->tc, EV_BREAKAWAY, s->x, s->v) ? 1 : -1;
    }
    return 0;
}

/* first root of g on (0, he] (g(0) >= 0), past round-off where it starts on zero */
static inline double first_crossing(const double *g, int nx, double he)
{
    return poly_first_root(g, nx, (g[0] <= 0.0) ? 1e-13 * he : 0.0, he);
}

/* The harmonic path's rows strictly inside (s->tc, tn) of an elastic sub-step (as emit_rows,
 * x'' + f with the element force); 0 when the history arrays are full. */
static int preslip_rows(const srb_problem *p, const state *s, srb_result *r, row_cursor *rc,
                        double tn, const double *X, const double *V, int nx)
{
    double tc = s->tc;
    while (rc->j < rc->n && rc->t[rc->j] <= tc)
        rc->j++;
    while (rc->j < rc->n && rc->t[rc->j] < tn) {
        double tau = rc->t[rc->j] - tc;
        double x = poly_at(X, nx, tau), v = poly_at(V, nx - 1, tau), f = rc->ag[rc->j];
        double Fr = (s->zone == 0) ? p->k * x : p->F_slope * (double)s->zone;
        double fel = s->fa + p->k0 * (x - s->xa);
        if (!push_row(r, rc->t[rc->j], x, v, -(fel + p->c * f + Fr) / p->M + f))
            return 0;
        rc->j++;
    }
    return 1;
}

/* The elastic regime under f = sum_k F[k] tau^k (nf terms) over the sub-step q (wr: the rate of
 * the forcing's terms, 0 for a record); with rc (the harmonic path) the history rows inside it.
 * 0 when they are full. */
static int preslip_motion(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                          step_end *e, const double *F, int nf, double wr, row_cursor *rc)
{
    double Km = (p->k0 + ((s->zone == 0) ? p->k : 0.0)) / p->M;
    double lam = sqrt(Km);
    double he = (1.0 / lam < q->hr) ? 1.0 / lam : q->hr;
    int n = taylor_terms(py_max(lam, wr) * he);
    int nx = n + 2;
    double x = s->x, v = s->v;
    double Fr = (s->zone == 0) ? p->k * x : p->F_slope * (double)s->zone;
    double cm = p->c / p->M;
    double X[HN_MAX + 2], V[HN_MAX + 2], Rl[HN_MAX + 2], Aa[HN_MAX + 2], g[HN_MAX + 2];
    X[0] = x;
    X[1] = v;
    /* eqs (20)-(22) with the element force: M x'' = -f - c x_g'' - F_r, f = f_a + k_0 (x - x_a) */
    X[2] = (-(element_force(p, s, x) + p->c * F[0] + Fr) / p->M) * inv2[0];
    for (int k = 1; k < n; k++)
        X[k + 2] = (-cm * ((k < nf) ? F[k] : 0.0) - Km * X[k]) * inv2[k];
    for (int k = 0; k + 1 < nx; k++)
        V[k] = kd[k + 1] * X[k + 1];
    V[nx - 1] = 0.0;
    for (int k = 0; k + 2 < nx; k++) {
        Rl[k] = (double)((k + 1) * (k + 2)) * X[k + 2];
        Aa[k] = Rl[k] + ((k < nf) ? F[k] : 0.0);
    }
    double x_lo, x_hi;
    slip_limits(p, s, &x_lo, &x_hi);
    /* the range boundary |x| = d, then the element at +F_D and at -F_D */
    double tau = he, x_ev = 0.0;
    e->kind = END_NONE;
    e->snew = 0;
    for (int j = 0; j < 4; j++) {
        double sg, g0, xj;
        int kj = END_ELASTIC_RANGE;
        int64_t sj = 0;
        if (j == 0 && s->zone == 0) {
            sg = -1.0, g0 = p->d - x, xj = p->d;
        } else if (j == 0) {
            sg = (double)s->zone, g0 = (double)s->zone * x - p->d, xj = (double)s->zone * p->d;
        } else if (j == 1) {
            if (s->zone != 0)
                continue;
            sg = 1.0, g0 = p->d + x, xj = -p->d;
        } else if (j == 2) {
            sg = -1.0, g0 = x_hi - x, xj = x_hi, kj = END_BREAKAWAY, sj = 1;
        } else {
            sg = 1.0, g0 = x - x_lo, xj = x_lo, kj = END_BREAKAWAY, sj = -1;
        }
        g[0] = g0;
        for (int k = 1; k < nx; k++)
            g[k] = sg * X[k];
        double tj = first_crossing(g, nx, he);
        if (tj >= 0.0 && (e->kind == END_NONE || tj < tau)) {
            tau = tj;
            e->kind = kj;
            x_ev = xj;
            e->snew = sj;
        }
    }
    /* x, x', x'' and x'' + f at tau, and the peaks inside; x at an event is the crossing's
     * level, and |x| (which here need not peak at an end) has its interior peaks too, last */
    series_end(X, V, Rl, Aa, nx, tau, s->tc, r, e, NULL);
    if (e->kind != END_NONE)
        e->xn = x_ev;
    poly_peak(X, nx, tau, e->xn, s->tc, &r->peak_x, &r->t_peak_x, curv_bound(X, nx, tau));
    /* work of the ground: -c int f x' dtau (the element dissipates nothing while elastic) */
    r->W_in -= p->c * product_integral(F, (nf < n) ? nf : n, V, nx - 1, tau);
    if (e->kind == END_NONE)
        e->tn = (he >= q->hr) ? q->te : s->tc + he;
    else
        e->tn = event_time(s->tc, tau, q->te);
    if (rc == NULL && p->store) { /* a record's rows inside the sub-step */
        for (int j = 1; j < PRESLIP_ROWS; j++) {
            double tj = tau * (double)j / (double)PRESLIP_ROWS;
            if (!push_row(r, s->tc + tj, poly_at(X, nx, tj), poly_at(V, nx - 1, tj), poly_at(Aa, nx - 2, tj)))
                return 0;
        }
    }
    return (rc == NULL) ? 1 : preslip_rows(p, s, r, rc, py_min(e->tn, q->te), X, V, nx);
}

/* At t[0] in the elastic regime the transmitted acceleration is eq (20)-(22)'s with the element
 * force, not the ground's (start_result's, for stick): the first peak and history row. */
static void preslip_start(const srb_problem *p, const state *s, srb_result *r)
{
    double a0 = -(element_force(p, s, s->x) + p->c * p->ag[0] + restoring(p, s)) / p->M + p->ag[0];
    r->peak_a = fabs(a0);
    if (p->store)
        r->Ha[0] = a0;
}

/* The record kernel's elastic step: f = q->f0 + q->f1 tau. 1: restart, 0: done, -1: full. */
static int preslip_record(const srb_problem *p, const substep *q, state *s, srb_result *r,
                          step_end *e)
{
    int restart = preslip_restart(p, q, s, r);
    if (restart != 0)
        return restart;
    double F[2] = {q->f0, q->f1};
    return preslip_motion(p, q, s, r, e, F, 2, 0.0, NULL) ? 0 : -1;
}

/* The new regime after an event at s->tc with pre-slip friction (in place of apply_event's
 * stick/reversal rule; fe = f there); 0 when an output array is full. */
static int preslip_event(const srb_problem *p, state *s, srb_result *r, const step_end *e, double fe)
{
    int64_t kind;
    if (e->kind == END_VELOCITY_ZERO) { /* the element sticks: f = F_D sgn(x' before) */
        s->xa = s->x;
        s->fa = (double)s->mode * p->F_D;
        s->mode = 0;
        kind = EV_STICK;
    } else if (e->kind == END_BOUNDARY) {
        kind = (s->zone == 0) ? EV_ENTER_SLOPE : EV_ENTER_ARC;
        s->zone = (s->zone == 0) ? s->mode : 0;
    } else if (e->kind == END_ELASTIC_RANGE) {
        kind = (s->zone == 0) ? EV_ENTER_SLOPE : EV_ENTER_ARC;
        s->zone = (s->zone == 0) ? ((s->x > 0.0) ? 1 : -1) : 0;
    } else { /* END_BREAKAWAY: the element reached +-F_D */
        s->mode = e->snew;
        kind = EV_BREAKAWAY;
    }
    if (!push_event(r, s->tc, kind, s->x, s->v))
        return 0;
    double Fr = restoring(p, s);
    double f_el = (s->mode == 0) ? element_force(p, s, s->x) : (double)s->mode * p->F_D;
    double r_right = -(f_el + p->c * fe + Fr) / p->M;
    double a_right = r_right + fe;
    note_peak_a(r, a_right, s->tc);
    note_max(&r->peak_rel_a, r_right);
    return !p->store || a_right == e->a_left || push_row(r, s->tc, s->x, s->v, a_right);
}
