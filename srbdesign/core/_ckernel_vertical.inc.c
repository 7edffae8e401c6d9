/*
 * Vertical ground motion for the record kernel of _ckernel.c, which includes this file once at
 * its end (after _ckernel_taylor.inc.c, _ckernel_harmonic.inc.c and _ckernel_stop.inc.c, whose polynomial tools it uses);
 * docs/vertical-model.md states the model. srbdesign/core/_pyvertical.py is its Python twin.
 *
 * Gravity becomes g_eff(t) = g + z_g''(t) (up positive), piecewise linear between the samples
 * like the horizontal x_g''; with s(t) = g_eff / g (given at the samples, s[i] = 1 + z_g''/g)
 * every term of eqs (10)-(15), (20)-(22) that gravity makes scales with it:
 *
 *     M x'' = -F_D(t) sgn(x') - c x_g''(t) - s(t) F_r(x),
 *
 * F_r the restoring force of eqs (20)-(22) (the roller-mass terms of eqs 13-15 included: the
 * sloped range's F_slope sgn x and the arc range's k x, both plates sloped or one flat), and
 * F_D(t) = F_D s(t) with friction proportional to the normal force (vt->normal), F_D with a
 * preloaded damper. M and c (inertia, the inerter of eq 19) do not involve gravity. Within one
 * sub-step f = f0 + f1 tau, s = s0 + s1 tau, F_D(t) = fd0 + fd1 tau:
 *
 * - stick (Sections 2.2, 3.1): x'' = 0 while |c f + s F_r(x)| <= F_D(t); both sides are linear
 *   in time, so breakaway is the first root of one of two linear functions (vertical_stick);
 * - sloped range (eq 20): x'' = a0 + a1 tau stays linear in time, x a cubic, the closed form
 *   of slope_step with those coefficients (vertical_slope);
 * - arc range (eqs 21/22): x'' + w^2 (s0 + s1 tau) x = P0 + P1 tau, an Airy-type equation whose
 *   solution is entire: evaluated by its Taylor series about the sub-step's start from
 *   (n+1)(n+2) X_{n+2} = p_n - w^2 (s0 X_n + s1 X_{n-1}), on sub-steps of at most
 *   h = 1 / (w sqrt(2 s_max)) (s_max the larger of s at the interval's ends), where
 *   A = w^2 h^2 max(s0, |s1| h) <= 1/2, so every later term is at most 2A/((n+1)(n+2)) < 1/2
 *   of the larger of the two before it: the series is cut after the first term b_k =
 *   |X_k| h^k that, with the recurrence's bounds on the next two, is below 1e-17 of the largest
 *   (and so k (k-1) b_k, the acceleration's): every later term is smaller still, the rest of
 *   the series below 2e-17 of the largest; sub-steps that do not get there in NV_TERMS terms
 *   are halved (vertical_arc; never on the 29 shared records, which took 7-17 terms). Events (velocity zero, |x| = d) are first roots of these
 *   polynomials refined to round-off (poly_first_root, poly_monotone_root), peaks at the
 *   interior roots of their derivatives (poly_peak), as on the exact harmonic path.
 *
 * Everything at an instant (the restoring force, the stick/reversal decision at a velocity
 * zero, the right-limit acceleration after an event) is the record kernel's own code run on the
 * problem scaled to that instant (scaled_problem: k, F_slope and, with vt->normal, F_D times
 * s(t)); slip_restart's test of a start from rest sees the holding force's whole rate.
 *
 * Lift-off: where g_eff <= 0 the rollers unload and the model does not hold. The run ends at
 * the first time s = 0, on its linear piece (t_i + s_i (t_{i+1} - t_i) / (s_i - s_{i+1})),
 * with STATUS_LIFT_OFF and vt->t_lift; nothing past it is computed.
 *
 * Energies: the work of the ground -c \int f x' dt and the friction dissipation
 * \int F_D(t) |x'| dt as in the kernel, and the work of the vertical motion on the restoring
 * force, W_v = \int s'(t) V(x) dt with V = \int_0^x F_r the potential of eqs (20)-(22): then
 * W_in + W_v = E_f + M v^2/2 + s V(x) at every time (tests/verification/test_vertical.py).
 * In the arc range W_v needs \int x^2: the square of the series without its last term and
 * without the products of two terms below sqrt(1e-17) of the largest (all round-off),
 * integrated exactly. W_v is a diagnostic (no motion depends on it): it is accumulated only
 * where vt->energy asks for it (simulate: with histories or energy_terms), since the integral
 * of x^2 costs about a sixth of a vertical run.
 * No end stops (refused by simulate): the stop is horizontal and its model is not scaled here.
 */

#define NV_TERMS 28 /* Taylor coefficients of x at most (poly_first_root's arrays) */

/* The vertical ground motion (mirrored by _Vertical in _kernel.py). */
typedef struct {
    const double *s; /* g_eff / g at the sample times p->t [-] (n_points of them) */
    int64_t normal;  /* 1: F_D(t) = F_D s(t) (friction proportional to the normal force) */
    int64_t energy;  /* 1: accumulate W_v (an energy diagnostic only: no motion depends on it) */
    double t_lift;   /* out: the lift-off time (first s = 0) [s], NaN where none */
    double W_v;      /* out: the work of the vertical motion \int s'(t) V(x) dt [J] (0 unless energy) */
    double s_end;    /* out: s where the run ended [-] */
    double t_end;    /* out: where the run ended [s] */
} srb_vertical;

/* The gravity ratio over the sub-step: s = s0 + s1 tau, F_D(t) = fd0 + fd1 tau. */
typedef struct {
    double s0, s1, fd0, fd1;
} vsub;

/* The problem at an instant where the gravity ratio is sv: the record kernel's functions run
 * on it (restoring, slip_restart, overshoot_step, apply_event) see F_r and F_D there. */
static inline srb_problem scaled_problem(const srb_problem *p, double sv, int64_t normal)
{
    srb_problem ps = *p;
    ps.k = p->k * sv;
    ps.F_slope = p->F_slope * sv;
    if (normal)
        ps.F_D = p->F_D * sv;
    return ps;
}

/* The potential V(x) = \int_0^x F_r of eqs (20)-(22) at g (zone 0 the arc range). */
static inline double v_potential(const srb_problem *p, double x, int64_t zone)
{
    if (zone == 0)
        return 0.5 * p->k * x * x;
    return 0.5 * p->k * p->d * p->d + p->F_slope * ((double)zone * x - p->d);
}

/* Stick: x'' = 0 while |H| <= F_D(t), H = c f + s F_r(x), both linear in tau. */
static void vertical_stick(const srb_problem *p, const substep *q, const vsub *g, const state *s,
                           srb_vertical *vt, step_end *e)
{
    double Fr1 = ((s->zone == 0) ? p->k * s->x : p->F_slope * (double)s->zone) * g->s1;
    double H0 = p->c * q->f0 + q->Fr; /* q->Fr = s0 F_r(x) */
    double dH = p->c * q->f1 + Fr1;
    double g1 = g->fd0 - H0, d1 = g->fd1 - dH; /* F_D - H >= 0 */
    double g2 = g->fd0 + H0, d2 = g->fd1 + dH; /* F_D + H >= 0 */
    double tol_H = 1e-12 * (g->fd0 + fabs(p->c * q->f0) + fabs(q->Fr));
    double tau = -1.0;
    e->snew = 0;
    if (g1 < -tol_H) {
        tau = 0.0;
        e->snew = -1;
    } else if (g2 < -tol_H) {
        tau = 0.0;
        e->snew = 1;
    } else {
        /* the first zero of either (a root a round-off before tau = 0 is a breakaway now) */
        double r1 = (d1 < 0.0) ? g1 / -d1 : INFINITY, r2 = (d2 < 0.0) ? g2 / -d2 : INFINITY;
        if (r1 <= q->hr && r1 <= r2) {
            tau = py_max(r1, 0.0);
            e->snew = -1;
        } else if (r2 <= q->hr) {
            tau = py_max(r2, 0.0);
            e->snew = 1;
        }
    }
    stick_end(q, s, e, tau, q->f0 + q->f1 * tau);
    double dt = (tau < 0.0) ? q->hr : py_min(tau, q->hr);
    if (vt->energy)
        vt->W_v += g->s1 * v_potential(p, s->x, s->zone) * dt;
}

/* Sloped range, eq (20) with s(t): x'' = a0 + a1 tau (slope_step's closed form). */
static void vertical_slope(const srb_problem *p, const substep *q, const vsub *g, const state *s,
                           srb_result *r, srb_vertical *vt, step_end *e)
{
    double sd = (double)s->mode, sgd = (double)s->zone;
    double f0 = q->f0, f1 = q->f1, x = s->x, v = s->v;
    double a0 = (-sd * g->fd0 - p->c * f0 - p->F_slope * g->s0 * sgd) / p->M;
    double a1 = (-sd * g->fd1 - p->c * f1 - p->F_slope * g->s1 * sgd) / p->M;
    if (v == 0.0 && sd * a0 < 0.0)
        a0 = 0.0; /* round-off at breakaway, as slope_step */
    /* slope_motion: the event, x, x' there, the peak |x'| and the ground's work (no end stops
     * under a vertical: simulate refuses them, so p->stop_D is 0) */
    double tau = slope_motion(p, q, s, r, a0, a1, e);
    double t2 = tau * tau, dx = e->xn - x;
    /* int tau x' = v tau^2/2 + a0 tau^3/3 + a1 tau^4/8; int x = x tau + v tau^2/2 + ... */
    double Itx = t2 * (0.5 * v + tau * (a0 / 3.0 + tau * a1 / 8.0));
    r->E_f += fabs(g->fd0 * dx + g->fd1 * Itx);
    double Ix = tau * (x + tau * (0.5 * v + tau * (a0 / 6.0 + tau * a1 / 24.0)));
    if (vt->energy)
        vt->W_v += g->s1 * ((0.5 * p->k * p->d * p->d - p->F_slope * p->d) * tau + p->F_slope * sgd * Ix);
    e->tn = (e->kind == END_NONE) ? q->te : event_time(s->tc, tau, q->te);
}

/* int_0^tau x(u)^2 du of x = sum_{k<K} X_k u^k, the square formed with each cross term once and
 * without the products of two terms from m1 on (each below sqrt(1e-17) of the largest term:
 * their products are round-off). */
static double square_integral(const double *X, int K, int m1, double tau)
{
    double P[2 * NV_TERMS];
    int mp = m1 + K - 1;
    for (int m = 0; m < mp; m++)
        P[m] = 0.0;
    for (int i = 0; i < m1; i++) {
        P[2 * i] += X[i] * X[i];
        double xi2 = 2.0 * X[i];
        for (int j = i + 1; j < K; j++)
            P[i + j] += xi2 * X[j];
    }
    double I = 0.0;
    for (int m = mp - 1; m >= 0; m--)
        I = I * tau + P[m] * inv1[m];
    return I * tau;
}

/* The Taylor coefficients X[0..nx) of the arc-range motion over [0, h]; 0 where NV_TERMS do not
 * reach round-off (the caller halves h). */
static int vertical_series(double w2, const vsub *g, double P0, double P1, double sd, double x,
                           double v, double h, double *X, int *nx, double *reach, int *m1)
{
    double a = w2 * g->s0, b = w2 * g->s1;
    X[0] = x;
    X[1] = v;
    X[2] = (P0 - a * x) * inv2[0];
    if (v == 0.0 && sd * X[2] < 0.0)
        X[2] = 0.0; /* from rest x''(0) cannot oppose the motion (round-off at breakaway) */
    X[3] = (P1 - a * v - b * x) * inv2[1];
    double hk = 1.0, B = 0.0, C = 0.0, sum = 0.0, bt[NV_TERMS]; /* hk = h^k, bt[k] = |X_k| h^k */
    for (int k = 0; k < 4; k++, hk *= h) {
        bt[k] = fabs(X[k]) * hk;
        B = py_max(B, bt[k]);
        C = py_max(C, kk1[k] * bt[k]);
        sum += (k > 0) ? bt[k] : 0.0;
    }
    double ah = fabs(a) * h * h, bh = fabs(b) * h * h * h; /* b_{k+2} <= (ah b_k + bh b_{k-1}) inv2[k] */
    for (int k = 4; k < NV_TERMS; k++, hk *= h) {
        X[k] = -(a * X[k - 2] + b * X[k - 3]) * inv2[k - 2];
        bt[k] = fabs(X[k]) * hk;
        sum += bt[k];
        B = py_max(B, bt[k]);
        C = py_max(C, kk1[k] * bt[k]);
        if (bt[k] <= 1e-17 * B && kk1[k] * bt[k] <= 1e-17 * C) {
            /* the two terms after it, bounded by the recurrence, small too: then every later one is */
            double e1 = (ah * bt[k - 1] + bh * bt[k - 2]) * inv2[k - 1];
            double e2 = (ah * bt[k] + bh * bt[k - 1]) * inv2[k];
            if (e1 <= 1e-17 * B && e2 <= 1e-17 * B && kk1[k + 1] * e1 <= 1e-17 * C && kk1[k + 2] * e2 <= 1e-17 * C) {
                *nx = k + 1;
                *reach = sum + e1 + e2 + 1e-17 * B; /* >= sum_k>=1 |X_k| h^k >= |x(tau) - x| on [0, h] */
                int m = k;
                while (m > 0 && bt[m - 1] <= 3.2e-9 * B)
                    m--;
                *m1 = m;
                return 1;
            }
        }
    }
    return 0;
}

/* Arc range, eqs (21)/(22) with s(t): the Taylor series of the Airy-type motion. */
static void vertical_arc(const srb_problem *p, const substep *q, const vsub *g, const state *s,
                         srb_result *r, srb_vertical *vt, step_end *e, double w, double s_max)
{
    double sd = (double)s->mode, w2 = p->k / p->M;
    double h_cap = 1.0 / (w * sqrt(2.0 * s_max)); /* inf where w = 0 */
    double X[NV_TERMS + 2], V[NV_TERMS + 2], Rl[NV_TERMS + 2], Aa[NV_TERMS + 2], gg[NV_TERMS + 2];
    double P0 = (-sd * g->fd0 - p->c * q->f0) / p->M, P1 = (-sd * g->fd1 - p->c * q->f1) / p->M;
    double hr = py_min(q->hr, h_cap);
    int nx = NV_TERMS, m1 = NV_TERMS;
    double reach = INFINITY;
    for (int halve = 0; halve < 64 && !vertical_series(w2, g, P0, P1, sd, s->x, s->v, hr, X, &nx, &reach, &m1);
         halve++)
        hr *= 0.5;
    for (int k = 0; k + 1 < nx; k++)
        V[k] = kd[k + 1] * X[k + 1];
    for (int k = 0; k + 2 < nx; k++)
        Aa[k] = Rl[k] = (double)((k + 1) * (k + 2)) * X[k + 2];
    Aa[0] += q->f0;
    Aa[1] += q->f1;
    /* velocity zero: first root of s x'(tau) */
    double tau_v = velocity_zero(V, nx, sd, hr, gg);
    /* |x| = d: d - s x is non-increasing up to the velocity's first zero (none where x cannot
     * get there, by the sum of the series' terms with a margin far beyond round-off) */
    double tau_b = -1.0;
    if (sd * X[0] + reach >= p->d * (1.0 - 1e-12)) {
        for (int k = 0; k < nx; k++)
            gg[k] = -sd * X[k];
        gg[0] = p->d - sd * X[0];
        tau_b = poly_monotone_root(gg, nx, (tau_v >= 0.0) ? tau_v : hr);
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
    /* x, x', x'' and x'' + f at tau, the peaks inside, and yi: int_0^tau u x' du = tau^2 yi */
    double yi;
    series_end(X, V, Rl, Aa, nx, tau, s->tc, r, e, &yi);
    double Itx = yi * (tau * tau);
    double dx = e->xn - s->x;
    r->W_in -= p->c * (q->f0 * dx + q->f1 * Itx);
    r->E_f += fabs(g->fd0 * dx + g->fd1 * Itx);
    /* the last term is below 1e-17 of the largest: its products are round-off */
    if (vt->energy && g->s1 != 0.0)
        vt->W_v += g->s1 * 0.5 * p->k * square_integral(X, nx - 1, (m1 < nx - 1) ? m1 : nx - 1, tau);
    if (e->kind == END_NONE)
        e->tn = (hr >= q->hr) ? q->te : s->tc + hr;
    else
        e->tn = event_time(s->tc, tau, q->te);
}

/* s from the samples at time t of interval i (as f: the sample plus the slope times the time). */
static inline double s_at(const double *S, int64_t i, double s1, double ti, double t)
{
    return S[i] + s1 * (t - ti);
}

/*
 * Integrate p from rest at t[0] (or from p's start state) under the horizontal p->ag and the
 * vertical vt->s; returns as srb_integrate, or STATUS_LIFT_OFF where s reached 0 (vt->t_lift).
 */
SRB_EXPORT int srb_integrate_vertical(const srb_problem *p, srb_vertical *vt, srb_result *r)
{
    const double *t = p->t, *ag = p->ag, *S = vt->s;
    int64_t n = p->n_points - 1, normal = vt->normal;
    double w = sqrt(p->k / p->M);
    state s = {p->x0, p->v0, p->mode0, p->zone0, t[0], p->stop0, p->stop_on0};
    start_result(p, r);
    vt->t_lift = NAN;
    vt->W_v = 0.0;
    vt->s_end = S[0];
    int status = STATUS_OK;
    if (!(S[0] > 0.0)) {
        status = STATUS_LIFT_OFF;
        vt->t_lift = t[0];
        n = 0;
    }
    for (int64_t i = 0; i < n && status == STATUS_OK; i++) {
        double ti = t[i];
        substep q;
        q.te = t[i + 1];
        q.ag_end = ag[i + 1];
        q.f1 = (ag[i + 1] - ag[i]) / (q.te - ti);
        double s1 = (S[i + 1] - S[i]) / (q.te - ti);
        int lift = !(S[i + 1] > 0.0);
        if (lift) { /* the first s = 0, on the linear piece */
            q.te = ti + (q.te - ti) * (S[i] / (S[i] - S[i + 1]));
            q.ag_end = ag[i] + q.f1 * (q.te - ti);
        }
        double s_max = py_max(S[i], lift ? 0.0 : S[i + 1]);
        s.tc = ti;
        int64_t guard = 0;
        while (s.tc < q.te) {
            guard += 1;
            r->n_steps += 1;
            if (guard > 100000) {
                status = STATUS_STALLED;
                break;
            }
            q.hr = q.te - s.tc;
            q.f0 = ag[i] + q.f1 * (s.tc - ti);
            vsub g;
            g.s0 = s_at(S, i, s1, ti, s.tc);
            g.s1 = s1;
            g.fd0 = normal ? p->F_D * g.s0 : p->F_D;
            g.fd1 = normal ? p->F_D * s1 : 0.0;
            /* restoring() on the problem scaled to tc (no end stops) */
            q.Fr = (s.zone == 0) ? (p->k * g.s0) * s.x : (p->F_slope * g.s0) * (double)s.zone;
            step_end e = {END_NONE, 0.0, 0.0, 0.0, 0.0, 0.0, 0};
            if (s.mode == 0) {
                vertical_stick(p, &q, &g, &s, vt, &e);
            } else {
                srb_problem ps = scaled_problem(p, g.s0, normal);
                /* slip_restart tests a start from rest by the jerk -c f1 / M: the holding
                 * force's whole rate, c f1 + s' F_r + sgn F_D', in its place */
                substep qr = q;
                double Fr1 = ((s.zone == 0) ? p->k * s.x : p->F_slope * (double)s.zone) * s1;
                qr.f1 = q.f1 + ((double)s.mode * g.fd1 + Fr1) / p->c;
                int restart = slip_restart(&ps, &qr, &s, r);
                if (restart < 0) {
                    status = STATUS_FULL;
                    break;
                }
                if (restart > 0)
                    continue;
                if ((double)s.mode * s.v < 0.0)
                    overshoot_step(&ps, &q, &s, &e);
                else if (s.zone == 0)
                    vertical_arc(p, &q, &g, &s, r, vt, &e, w, s_max);
                else
                    vertical_slope(p, &q, &g, &s, r, vt, &e);
            }
            double tev = py_min(e.tn, q.te);
            double fe = ag[i] + q.f1 * (tev - ti);
            if (e.kind == END_NONE) { /* no event: only the arc range and the output sizes are read */
                status = end_substep(p, &s, r, &e, q.te, (int)p->store, fe);
            } else {
                srb_problem pe = scaled_problem(p, s_at(S, i, s1, ti, tev), normal);
                status = end_substep(&pe, &s, r, &e, q.te, (int)p->store, fe);
            }
            if (status != STATUS_OK)
                break;
        }
        vt->s_end = (lift && s.tc >= q.te) ? 0.0 : s_at(S, i, s1, ti, s.tc);
        if (lift && status == STATUS_OK) {
            status = STATUS_LIFT_OFF;
            vt->t_lift = q.te;
        }
    }
    vt->t_end = s.tc;
    return result(&s, r, status); /* s.xa, s.fa stay 0: no pre-slip under a vertical */
}

/* sizeof(srb_vertical), checked by _kernel.py on load */
SRB_EXPORT int64_t srb_vertical_struct_size(void) { return (int64_t)sizeof(srb_vertical); }
