/*
 * The record loop of the kernel of _ckernel.c, which includes this fragment once after
 * _ckernel_events.inc.c: srb_integrate, the ground acceleration piecewise linear between the
 * sample times t[i] (the exported entry point of the record kernel); and the start and the end
 * of the result that every loop (record, exact harmonic, vertical) shares.
 */

/* Empty output, at x0, v0 at t[0] (the first history row). */
static void start_result(const srb_problem *p, srb_result *r)
{
    r->n_history = 0;
    r->n_events = 0;
    r->W_in = 0.0;
    r->E_f = 0.0;
    r->peak_a = fabs(p->ag[0]);
    r->t_peak_a = p->t[0];
    r->peak_x = 0.0;
    r->t_peak_x = p->t[0];
    r->peak_v = 0.0;
    r->peak_rel_a = 0.0;
    r->n_steps = 0;
    r->n_impacts = 0;
    r->peak_v_impact = 0.0;
    r->peak_F_stop = 0.0;
    r->W_stop = 0.0;
    r->stop_end = 0;
    if (p->store)
        push_row(r, p->t[0], p->x0, p->v0, p->ag[0]);
}

/* The end of a run (as Result.result in Python): the state s at its end into r (x_end, v_end,
 * stop_end, mode_end, zone_end, stop_side_end, xa_end, fa_end: where a run from this end state
 * continues bit for bit; t_end, the time reached); returns status. */
static int result(const state *s, srb_result *r, int status)
{
    r->t_end = s->tc;
    r->x_end = s->x;
    r->v_end = s->v;
    r->stop_end = s->stop_on ? s->stop : 0;
    r->mode_end = s->mode;
    r->zone_end = s->zone;
    r->stop_side_end = s->stop;
    r->xa_end = s->xa;
    r->fa_end = s->fa;
    return status;
}

/* The fastest rate [1/s] a sub-step is cut to besides the sample's or knot's interval and 1/h_max
 * (0 with neither): an end stop's contact (stop_rate: 0.5 c_s/M + sqrt(c_s^2/(4 M^2) - K/M) or
 * sqrt(K/M), K = k + k_s in the arc range, k_s beyond it, so at most c_s/M + sqrt((k + k_s)/M))
 * and the pre-slip elastic regime (preslip_rate, at most sqrt((k_0 + k)/M)). The stall guards
 * count sub-steps at it too: a stiff, heavily damped stop held for most of an interval takes
 * (tk - ti) c_s/M of them; that work is the budget's (p->max_steps, STATUS_BUDGET). */
static inline double fastest_rate(const srb_problem *p)
{
    double r = 0.0;
    if (p->stop_D > 0.0)
        r = p->stop_c / p->M + sqrt((p->k + p->stop_k) / p->M);
    if (p->k0 > 0.0)
        r = py_max(r, sqrt((p->k0 + p->k) / p->M));
    return r;
}

/* The work budget of the run in sub-steps: p->max_steps (<= 0: none). */
static inline int64_t run_budget(const srb_problem *p)
{
    return (p->max_steps > 0) ? p->max_steps : INT64_MAX;
}

/* How many sub-steps an interval may take before the loop ends: its stall guard guard_max, or
 * left where fewer (the budget less the sub-steps taken and the fewest the later intervals
 * need). One past it ends the run: STATUS_STALLED beyond guard_max, else STATUS_BUDGET. */
static inline int64_t steps_allowed(int64_t left, int64_t guard_max)
{
    return (left < guard_max) ? left : guard_max;
}

/* A record sample interval's sub-step past *allowed (at first the lesser of 100000 and the
 * budget's left; the stall guard's sub-steps at the fastest rate, fast = (te - ti) r_fast, are
 * added only here, where a stop or pre-slip may need them): STATUS_BUDGET where the run's
 * n_steps pass cap_i (the budget less the later intervals' one each), STATUS_STALLED past the
 * guard 100000 + 2 fast, else STATUS_OK with *allowed raised to the lesser of the two. */
static int past_allowed(int64_t guard, int64_t n_steps, int64_t cap_i, double fast, int64_t *allowed)
{
    if (n_steps > cap_i)
        return STATUS_BUDGET;
    int64_t guard_max = 100000 + (int64_t)py_min(2.0 * fast, 1e15);
    if (guard > guard_max)
        return STATUS_STALLED;
    *allowed = steps_allowed(cap_i - (n_steps - guard), guard_max);
    return STATUS_OK;
}

/*
 * Integrate p from rest at t[0] into r; returns STATUS_OK, STATUS_STOPPED (the running peak
 * acceleration exceeded p->stop_above: the output so far is that of the full run up to the
 * sub-step that crossed it), STATUS_STALLED (no progress), STATUS_BUDGET (the work budget
 * p->max_steps is spent), or STATUS_FULL (an output array is full: the caller retries with
 * larger ones).
 */
SRB_EXPORT int srb_integrate(const srb_problem *p, srb_result *r)
{
    const double *t = p->t, *ag = p->ag;
    int64_t n = p->n_points - 1;
    arc_consts ac;
    ac.w = sqrt(p->k / p->M);
    ac.w2 = ac.w * ac.w;
    ac.h_arc_max = HALF_PI / ac.w;

    state s = {p->x0, p->v0, p->mode0, p->zone0, t[0], p->stop0, p->stop_on0, p->xa0, p->fa0};
    start_result(p, r);
    if (p->k0 > 0.0 && s.mode == 0)
        preslip_start(p, &s, r);
    double r_fast = fastest_rate(p);
    int64_t cap = run_budget(p) - (n > 0 ? n - 1 : 0); /* less the later intervals' one sub-step each */
    int status = STATUS_OK;

    for (int64_t i = 0; i < n && status == STATUS_OK; i++) {
        double ti = t[i];
        substep q;
        q.te = t[i + 1];
        q.ag_end = ag[i + 1];
        q.f1 = (ag[i + 1] - ag[i]) / (q.te - ti);
        s.tc = ti;
        /* the stall guard and, where an end stop or pre-slip can cut sub-steps below the
         * samples, the budget (each later sample interval needs one sub-step at least: n - 1 - i
         * of them; without, the sub-steps are the samples and events, which the callers count
         * before the run); past_allowed decides at 1e5 (per interval this costs 2 % more) */
        int64_t guard = 0, allowed = 100000;
        if (r_fast > 0.0)
            allowed = steps_allowed(cap + i - r->n_steps, 100000);
        while (s.tc < q.te) {
            guard += 1;
            r->n_steps += 1;
            if (guard > allowed) {
                status = past_allowed(guard, r->n_steps, cap + i, (q.te - ti) * r_fast, &allowed);
                if (status != STATUS_OK)
                    break;
            }
            q.hr = q.te - s.tc;
            q.f0 = ag[i] + q.f1 * (s.tc - ti);
            q.Fr = restoring(p, &s);
            step_end e = {END_NONE, 0.0, 0.0, 0.0, 0.0, 0.0, 0};
            if (s.mode == 0 && p->k0 > 0.0) { /* pre-slip friction: the elastic regime */
                int restart = preslip_record(p, &q, &s, r, &e);
                if (restart < 0) {
                    status = STATUS_FULL;
                    break;
                }
                if (restart > 0)
                    continue;
            } else if (s.mode == 0) {
                stick_step(p, &q, &s, &e);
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
                    stop_slip(p, &q, &s, r, &e);
                else if (s.zone == 0)
                    arc_step(p, &ac, &q, &s, r, &e);
                else
                    slope_step(p, &q, &s, r, &e);
            }
            double fe = ag[i] + q.f1 * (py_min(e.tn, q.te) - ti);
            status = end_substep(p, &s, r, &e, q.te, (int)p->store, fe);
            if (status != STATUS_OK)
                break;
        }
    }
    return result(&s, r, status);
}
