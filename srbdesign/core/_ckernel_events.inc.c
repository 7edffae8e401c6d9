/*
 * Events of the kernel of _ckernel.c, which includes this fragment once after its stepping
 * functions: the regime restarts at an event (apply_event), and every sub-step of both
 * integrators ends in end_substep (advance, the event, the stop test).
 */

/* ---- end stops (_ckernel_stop.inc.c, included at the end) ---- */
static int64_t stop_event(const srb_problem *p, state *s, srb_result *r, const step_end *e);
static void stop_slip(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                      step_end *e);
/* ---- pre-slip friction (_ckernel_preslip.inc.c, included at the end) ---- */
static int preslip_event(const srb_problem *p, state *s, srb_result *r, const step_end *e, double fe);
static int preslip_record(const srb_problem *p, const substep *q, state *s, srb_result *r,
                          step_end *e);
static void preslip_start(const srb_problem *p, const state *s, srb_result *r);

/* The new regime after an event at s->tc, and its right-limit acceleration (fe = f there);
 * 0 when an output array is full. */
static int apply_event(const srb_problem *p, state *s, srb_result *r, const step_end *e, double fe)
{
    if (p->k0 > 0.0) /* pre-slip friction: its own rule */
        return preslip_event(p, s, r, e, fe);
    double Fr = restoring(p, s);
    int64_t kind = 0;
    if (e->kind == END_VELOCITY_ZERO) {
        double H = p->c * fe + Fr;
        int64_t snew = 0;
        if (H > p->F_D)
            snew = -1;
        else if (H < -p->F_D)
            snew = 1;
        if (snew != 0 && snew == -s->mode) {
            kind = EV_REVERSAL;
            s->mode = snew;
        } else {
            kind = EV_STICK;
            s->mode = 0;
        }
    } else if (e->kind == END_BOUNDARY) {
        if (s->zone == 0) {
            s->zone = s->mode;
            kind = EV_ENTER_SLOPE;
        } else {
            s->zone = 0;
            kind = EV_ENTER_ARC;
        }
        Fr = restoring(p, s);
    } else if (e->kind >= END_STOP_EDGE) {
        kind = stop_event(p, s, r, e);
        Fr = restoring(p, s);
    } else { /* breakaway */
        int64_t ne = r->n_events;
        if (ne > 0 && r->Ek[ne - 1] == EV_STICK && r->Et[ne - 1] == s->tc) {
            r->Ek[ne - 1] = EV_REVERSAL; /* stuck for no time at all: it was a reversal */
            kind = 0;
        } else {
            kind = EV_BREAKAWAY;
        }
        s->mode = e->snew;
    }
    if (kind != 0 && !push_event(r, s->tc, kind, s->x, s->v))
        return 0;
    double r_right = (s->mode == 0) ? 0.0 : -((double)s->mode * p->F_D + p->c * fe + Fr) / p->M;
    double a_right = (s->mode == 0) ? fe : r_right + fe;
    note_peak_a(r, a_right, s->tc);
    note_max(&r->peak_rel_a, r_right);
    return !p->store || a_right == e->a_left || push_row(r, s->tc, s->x, s->v, a_right);
}

/* The running peak acceleration has passed p->stop_above (a caller that only asks whether the
 * peak stays at or below it needs no more). */
static inline int stopped(const srb_problem *p, const srb_result *r)
{
    return p->stop_above > 0.0 && r->peak_a > p->stop_above;
}

/* The end of every sub-step of both integrators: advance to te (a row there when push), the
 * new regime at an event (fe = f at the event time min(e->tn, te), read only at an event),
 * and the stop test. STATUS_OK to go on, else the run's status. */
static int end_substep(const srb_problem *p, state *s, srb_result *r, step_end *e, double te,
                       int push, double fe)
{
    if (!advance(p, s, r, e, te, push))
        return STATUS_FULL;
    if (e->kind != END_NONE && !apply_event(p, s, r, e, fe))
        return STATUS_FULL;
    return stopped(p, r) ? STATUS_STOPPED : STATUS_OK;
}
