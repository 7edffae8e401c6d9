/*
 * End stops for the kernel of _ckernel.c, which includes this file once at its end (after
 * _ckernel_harmonic.inc.c, whose polynomial tools it uses); docs/end-stops.md states the model.
 *
 * A stop at |x| = D_s on each side (p->stop_D > 0). With delta = s x - D_s (s the side) the
 * bearing is in contact while delta > 0 and the Kelvin-Voigt force k_s delta + c_s delta'
 * pushes (it never pulls): F_s = k_s (x - s D_s) + c_s x' joins the restoring force of eqs
 * (20)-(22) (restoring() adds it), so that in contact
 *
 *     M x'' + c_s x' + (k + k_s) x = -F_D sgn(x') - c f(t) + k_s s D_s    (k = 0 in a sloped range,
 *                                                                   F_r = F_slope sgn x there)
 *
 * a damped linear oscillator with the forcing of the rest of the kernel. Contact begins where
 * the free motion (arc_step, slope_step) reaches |x| = D_s (END_STOP_EDGE: an impact) and ends
 * at the first of |x| = D_s and F_s = 0 (END_STOP_FORCE); after a release at F_s = 0 (only with
 * c_s > 0) the bearing moves free beyond D_s until it leaves the stop zone (|x| = D_s, no
 * event logged) or until k_s delta + c_s delta' rises through zero again (a re-contact). Stick
 * inside contact is the kernel's stick step with the stop's spring force in the holding force.
 *
 * The motion in the stop zone (state.stop != 0) is the closed-form solution of that oscillator
 * evaluated by its Taylor series about the sub-step's start, from the recurrence
 *
 *     (n+1)(n+2) X_{n+2} = p_n - (c_s/M) (n+1) X_{n+1} - ((k + k_s)/M) X_n,
 *
 * on sub-steps of at most h = 1/lambda, lambda = max |root of M l^2 + c_s l + k + k_s|, with
 * the terms cut where rho = lambda h gives rho^n/n! < 2e-17 (taylor_terms, as on the exact
 * harmonic path): one formula for under-, critically and over-damped contact and for the free
 * motion beyond D_s (c_s = k_s = 0 there), with no discretization error. Events are first
 * roots of polynomials (poly_first_root, poly_monotone_root) refined to round-off; peaks of
 * |x'' + f|, |x'|, |x''| and |F_s| at the interior roots of their derivatives (poly_peak); the
 * work of the ground and the work done on the stop, \int F_s x' dt, are polynomial products
 * integrated exactly.
 */

/* The event at the end of a stop sub-step (END_STOP_EDGE or END_STOP_FORCE) changes the
 * contact state; returns the event to log (0: none). */
static int64_t stop_event(const srb_problem *p, state *s, srb_result *r, const step_end *e)
{
    (void)p;
    if (e->kind == END_STOP_EDGE) {
        if (s->stop == 0) { /* arrival at |x| = D_s: an impact */
            s->stop = s->mode;
            s->stop_on = 1;
            r->n_impacts += 1;
            note_max(&r->peak_v_impact, s->v);
            return EV_STOP_IMPACT;
        }
        int64_t was_on = s->stop_on; /* back at |x| = D_s: the stop zone is left */
        s->stop = 0;
        s->stop_on = 0;
        return was_on ? EV_STOP_RELEASE : 0;
    }
    if (s->stop_on) { /* F_s falls to zero beyond D_s: released */
        s->stop_on = 0;
        return EV_STOP_RELEASE;
    }
    s->stop_on = 1; /* k_s delta + c_s delta' rises through zero beyond D_s */
    return EV_STOP_RECONTACT;
}

/* An event at tau = 0 for a function that starts at g0 with slope g1 and must stay >= 0:
 * below zero, or within round-off tol0 of it and falling faster than round-off tol1 (as the
 * stick test; a slope within tol1 is a grazing zero, which stop_motion searches past). */
static inline int starts_negative(double g0, double g1, double tol0, double tol1)
{
    return g0 < -tol0 || (g0 <= tol0 && g1 < -tol1);
}

/* int_0^tau A(u) B(u) du of two polynomials (na, nb terms; na + nb <= 2 HN_MAX + 5), their
 * product formed exactly and integrated term by term. */
static double product_integral(const double *A, int na, const double *B, int nb, double tau)
{
    double P[2 * HN_MAX + 4];
    int mp = na + nb - 1;
    for (int m = 0; m < mp; m++)
        P[m] = 0.0;
    for (int i = 0; i < na; i++)
        for (int j = 0; j < nb; j++)
            P[i + j] += A[i] * B[j];
    double I = 0.0;
    for (int m = mp - 1; m >= 0; m--)
        I = I * tau + P[m] * inv1[m];
    return I * tau;
}

/* Slip in the stop zone (in contact, or free beyond D_s after a release) under the forcing
 * f = sum_k F[k] tau^k (nf terms; F[k] = 0 beyond) over the sub-step q, whose forcing has terms
 * at the rate wr (0 for a record's linear forcing, max(w, W) on the exact harmonic path). With
 * rc (the harmonic path), the history rows inside the sub-step; 0 when they are full. */
static int stop_motion(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                       step_end *e, const double *F, int nf, double wr, row_cursor *rc)
{
    double sd = (double)s->mode, sg = (double)s->stop;
    int on = s->stop_on != 0;
    double ks = on ? p->stop_k : 0.0, cs = on ? p->stop_c : 0.0;
    double Km = (((s->zone == 0) ? p->k : 0.0) + ks) / p->M, Cm = cs / p->M;
    double p0 = (-sd * p->F_D - ((s->zone == 0) ? 0.0 : p->F_slope * (double)s->zone)
                 + ks * sg * p->stop_D) / p->M;
    double cm = p->c / p->M;
    double disc = 0.25 * Cm * Cm - Km;
    double lam = (disc > 0.0) ? 0.5 * Cm + sqrt(disc) : sqrt(Km);
    double he = (lam > 0.0 && 1.0 / lam < q->hr) ? 1.0 / lam : q->hr;
    int n = taylor_terms(py_max(lam, wr) * he);
    int nx = n + 2;
    double X[HN_MAX + 2], V[HN_MAX + 2], Rl[HN_MAX + 2], Aa[HN_MAX + 2], Ff[HN_MAX + 2];
    double g[HN_MAX + 2];
    X[0] = s->x;
    X[1] = s->v;
    for (int k = 0; k < n; k++) {
        double pk = (k < nf) ? -cm * F[k] : 0.0;
        if (k == 0)
            pk += p0;
        X[k + 2] = ((pk - Cm * kd[k + 1] * X[k + 1]) - Km * X[k]) * inv2[k];
        if (k == 0 && s->v == 0.0 && sd * X[2] < 0.0)
            X[2] = 0.0; /* from rest x''(0) cannot oppose the motion (round-off at breakaway) */
    }
    for (int k = 0; k + 1 < nx; k++)
        V[k] = kd[k + 1] * X[k + 1];
    V[nx - 1] = 0.0;
    for (int k = 0; k + 2 < nx; k++) {
        Rl[k] = (double)((k + 1) * (k + 2)) * X[k + 2];
        Aa[k] = Rl[k] + ((k < nf) ? F[k] : 0.0);
    }
    /* the contact force k_s delta + c_s delta' (signed as x), with the stop's own constants */
    for (int k = 0; k < nx; k++)
        Ff[k] = p->stop_k * X[k] + p->stop_c * V[k];
    Ff[0] = p->stop_k * (X[0] - sg * p->stop_D) + p->stop_c * V[0];
    /* its round-off: relative, and k_s times a few ulps of x (delta = |x| - D_s is a difference) */
    double tol_F = 1e-12 * (fabs(p->stop_k * (X[0] - sg * p->stop_D)) + fabs(p->stop_c * V[0]))
                   + 1e-15 * p->stop_k * (fabs(X[0]) + p->stop_D);
    double tol_F1 = 1e-12 * (fabs(p->stop_k * V[0]) + fabs(p->stop_c * Rl[0])); /* of its slope */

    /* velocity zero: first root of s x'(tau) */
    double tau_v = velocity_zero(V, nx, sd, he, g);
    double hb = (tau_v >= 0.0) ? tau_v : he;
    /* back at |x| = D_s (moving inwards: s x - D_s non-increasing until the velocity zero) */
    double tau_e = -1.0;
    if (s->mode == -s->stop) {
        for (int k = 0; k < nx; k++)
            g[k] = sg * X[k];
        g[0] = sg * X[0] - p->stop_D;
        tau_e = (g[0] <= 0.0) ? 0.0 : poly_monotone_root(g, nx, hb);
    }
    /* the contact force: s F_s falls to zero (release) or, free, rises through it (re-contact) */
    double tau_f = -1.0;
    if (!on || s->mode == -s->stop) {
        double sf = on ? sg : -sg;
        for (int k = 0; k < nx; k++)
            g[k] = sf * Ff[k];
        if (starts_negative(g[0], g[1], tol_F, tol_F1)) {
            tau_f = 0.0;
        } else if (g[0] <= tol_F) {
            /* starting on the zero (just released or re-contacted, or a grazing touch): the
             * next crossing, past round-off (as the velocity zero from rest in arc_step) */
            tau_f = poly_first_root(g, nx, 1e-13 * he, he);
        } else {
            tau_f = poly_first_root(g, nx, 0.0, he);
        }
    }
    /* the arc/slope boundary |x| = d inside the stop zone (a stop inside the arc range) */
    double tau_b = -1.0;
    if ((s->zone == 0 && s->mode == s->stop) || (s->zone != 0 && s->mode == -s->zone)) {
        double sb = (s->zone == 0) ? -sd : (double)s->zone;
        for (int k = 0; k < nx; k++)
            g[k] = sb * X[k];
        g[0] = (s->zone == 0) ? p->d - sd * X[0] : (double)s->zone * X[0] - p->d;
        tau_b = poly_monotone_root(g, nx, hb);
    }
    /* the first of them (at a tie: boundary, edge, force, velocity zero) */
    double taus[4] = {tau_b, tau_e, tau_f, tau_v};
    const int kinds[4] = {END_BOUNDARY, END_STOP_EDGE, END_STOP_FORCE, END_VELOCITY_ZERO};
    double tau = he;
    e->kind = END_NONE;
    for (int j = 0; j < 4; j++) {
        if (taus[j] >= 0.0 && (e->kind == END_NONE || taus[j] < tau)) {
            tau = taus[j];
            e->kind = kinds[j];
        }
    }
    /* x, x', x'' and x'' + f at tau, and the peaks inside */
    series_end(X, V, Rl, Aa, nx, tau, s->tc, r, e, NULL);
    int nv = nx - 1;
    /* work of the ground: -c int f x' dtau */
    r->W_in -= p->c * product_integral(F, (nf < n) ? nf : n, V, nv, tau);
    r->E_f += p->F_D * fabs(e->xn - s->x);
    if (on) {
        /* the stop force: its peaks and the work done on the stop int F_s x' dtau */
        double F_end = poly_at(Ff, nx, tau);
        note_max(&r->peak_F_stop, Ff[0]);
        note_max(&r->peak_F_stop, F_end);
        double unused = 0.0;
        poly_peak(Ff, nx, tau, F_end, s->tc, &r->peak_F_stop, &unused, curv_bound(Ff, nx, tau));
        r->W_stop += product_integral(Ff, nx, V, nv, tau);
    }
    if (e->kind == END_NONE)
        e->tn = (he >= q->hr) ? q->te : s->tc + he;
    else
        e->tn = event_time(s->tc, tau, q->te);
    return (rc == NULL) ? 1 : emit_rows(p, s, r, rc, py_min(e->tn, q->te), X, V, nx);
}

/* The record kernel's stop step: f = q->f0 + q->f1 tau. */
static void stop_slip(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                      step_end *e)
{
    double F[2] = {q->f0, q->f1};
    stop_motion(p, q, s, r, e, F, 2, 0.0, NULL);
}

/* The rate max |root| of M l^2 + c_s l + k + k_s of the motion in the stop zone (on the exact
 * harmonic path, a bound on the rate of its Taylor terms beside W). */
static inline double stop_rate(const srb_problem *p, const state *s)
{
    double ks = s->stop_on ? p->stop_k : 0.0, cs = s->stop_on ? p->stop_c : 0.0;
    double Km = (((s->zone == 0) ? p->k : 0.0) + ks) / p->M, Cm = cs / p->M;
    double disc = 0.25 * Cm * Cm - Km;
    return (disc > 0.0) ? 0.5 * Cm + sqrt(disc) : sqrt(Km);
}
