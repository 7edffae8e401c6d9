/*
 * Exact harmonic forcing (eq 16) for the kernel of _ckernel.c, which includes this fragment once
 * near its end (after _ckernel_taylor.inc.c, the polynomial tools) and shares its state, event
 * and peak helpers.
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
        /* at the limit within round-off and not passing it (|g(0)| <= tol_H, g'(0) >= 0): the
         * root finder takes g(0) >= 0, and a g(0) of -1 ulp would make it find a breakaway at
         * once that slip_restart refuses, a sub-step of 1 ulp each (a stall at a sine's peak
         * with m A_g = F_D) */
        g1[0] = py_max(g1[0], 0.0);
        g2[0] = py_max(g2[0], 0.0);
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
    /* velocity zero: first root of s x'(tau) */
    double tau_v = velocity_zero(V, nx, sd, hr, g);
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
    /* x, x', x'' and x'' + f at tau, and the peaks inside */
    series_end(X, V, Rl, Aa, nx, tau, s->tc, r, e, NULL);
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

/* end stops (_ckernel_stop.inc.c, included after this file) */
static int stop_motion(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                       step_end *e, const double *F, int nf, double wr, row_cursor *rc);
static inline double stop_rate(const srb_problem *p, const state *s);
/* pre-slip friction (_ckernel_preslip.inc.c, included after this file) */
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
 * events. Returns as srb_integrate (p->stop_above and p->max_steps included: the sub-steps a
 * later knot interval needs at least are its length over h_max).
 */
SRB_EXPORT int srb_integrate_harmonic(const srb_problem *p, const srb_harmonic *hm, srb_result *r)
{
    const double *t = p->t, *ag = p->ag;
    int64_t n = p->n_points - 1;
    double w = sqrt(p->k / p->M), w2 = w * w;
    double W = 2.0 * 3.14159265358979323846 / hm->T_g;
    double h_cap = 1.0 / py_max(w, W);
    double h_max = (hm->h_max > 0.0 && hm->h_max < h_cap) ? hm->h_max : h_cap;
    double r_fast = fastest_rate(p);
    state s = {0.0, 0.0, 0, 0, t[0], 0, 0};
    start_result(p, r);
    int status = STATUS_OK;
    double F[HN_MAX + 2];
    row_cursor rc = {hm->row_t, hm->row_ag, p->store ? hm->n_rows : 0, 0};
    for (int64_t i = 0; i < n && status == STATUS_OK; i++) {
        double ti = t[i], tk = t[i + 1];
        substep q;
        s.tc = ti;
        double nominal = (tk - ti) / h_max + (tk - ti) * r_fast; /* sub-steps without events */
        int64_t guard = 0, guard_max = 100000 + (int64_t)py_min(2.0 * nominal, 1e15);
        /* the running budget only where a stop or pre-slip cuts sub-steps (r_fast > 0), as the
         * record loop: without them the count before the run holds the work */
        int64_t allowed = guard_max;
        if (r_fast > 0.0) {
            int64_t rest = (int64_t)py_min((t[n] - tk) / h_max * (1.0 - 1e-9), 1e15);
            allowed = steps_allowed(run_budget(p) - rest - r->n_steps, guard_max);
        }
        while (s.tc < tk) {
            guard += 1;
            r->n_steps += 1;
            if (guard > allowed) {
                status = (guard > guard_max) ? STATUS_STALLED : STATUS_BUDGET;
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
    return result(&s, r, status);
}
