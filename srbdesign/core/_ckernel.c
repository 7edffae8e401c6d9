/*
 * Event-driven closed-form integrator for the SRB / IRM-SRB / ARI-SRB equation of motion.
 *
 * C99 translation of the former numba kernel (same branch order, same tolerances, same event
 * and status codes); srbdesign/core/_pykernel.py runs the same algorithm in plain Python when
 * this file could not be compiled. It uses no Python C API: srbdesign/core/_kernel.py loads
 * it with ctypes and passes two structs, srb_problem (bearing, excitation) and srb_result
 * (output buffers, peaks, energies), mirrored there by ctypes.Structure classes.
 *
 * The equation (see srbdesign.core.models; eqs 10-15 and 20-22 of the paper):
 *
 *     M x'' = -F_D s - c f(t) - F_r(x),    s = sgn(x'),   f = x_g''
 *
 * is integrated exactly for a ground acceleration f that is piecewise linear between the
 * sample times t[i]. Within one regime (stick, or slip with a fixed sign s in one range)
 * the equation is linear with linear forcing, so each step is closed form:
 *
 * - sloped range (eq 20): x'' is linear in time, x a cubic (slope_step);
 * - arc range (eqs 21/22): M x'' + k x = -s F_D - c f: a line plus a sinusoid of w = sqrt(k/M)
 *   (arc_step);
 * - stick (Sections 2.2, 3.1): x'' = 0 while the holding force |c f + F_r(x)| <= F_D
 *   (stick_step).
 *
 * Events are located in closed form or by a bracketed Newton iteration to round-off, and the
 * regime restarts there (apply_event): velocity zero (reversal or stick), breakaway (|H| = F_D,
 * a linear equation), and arc/slope transitions (|x| = d). Coulomb friction is never smoothed.
 *
 * Peaks are exact for the piecewise-linear forcing: |x| peaks at velocity zeros or step ends;
 * |x'' + f| and |x''| are linear in time in the sloped range and in stick, and in the arc
 * range their interior extrema are found in closed form, as are those of |x'| (which is
 * quadratic in the sloped range). At every event both one-sided accelerations count.
 *
 * The work done by the ground W_in = -c \int f x' dt and the friction dissipation
 * \int F_D |x'| dt are accumulated in closed form for the energy-balance check.
 *
 * Floating-point contract: IEEE double arithmetic, evaluated in double (FLT_EVAL_METHOD 0),
 * with no contraction of a*b+c into a fused multiply-add and no -ffast-math: the event logic
 * relies on NaN tests, signed zeros and exact comparisons, and the Python kernel reproduces
 * this one bit for bit only under these rules. The pragmas below state the contract for each
 * compiler; setup.py passes the matching flags as well.
 */

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>

#if defined(_MSC_VER) && !defined(__clang__)
#pragma float_control(precise, on)
#pragma fp_contract(off)
#elif defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off") /* GCC ignores STDC FP_CONTRACT */
#endif

#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0
#error "the kernel needs double arithmetic evaluated in double (SSE2, not x87): FLT_EVAL_METHOD 0"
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
#define EV_STOP_IMPACT 6    /* end stop: arrival at |x| = D_s (contact begins) */
#define EV_STOP_RELEASE 7   /* end stop: contact ends (|x| = D_s or F_s = 0) */
#define EV_STOP_RECONTACT 8 /* end stop: contact resumes beyond D_s after a release at F_s = 0 */

#define STATUS_OK 0
#define STATUS_STOPPED 1
#define STATUS_STALLED 2
#define STATUS_FULL 3
#define STATUS_LIFT_OFF 4 /* vertical ground motion: g_eff reached 0 (_ckernel_vertical.inc.c) */
#define STATUS_BUDGET 5   /* the sub-steps taken and the fewest still needed pass p->max_steps */

/* what ends a sub-step */
#define END_NONE 0
#define END_VELOCITY_ZERO 1
#define END_BOUNDARY 2
#define END_BREAKAWAY 3
#define END_STOP_EDGE 4  /* end stop: |x| = D_s */
#define END_STOP_FORCE 5 /* end stop: the contact force k_s delta + c_s delta' crosses zero */
#define END_ELASTIC_RANGE 6 /* pre-slip friction: |x| = d in the elastic regime */

static const double HALF_PI = 0.5 * 3.14159265358979323846;

#include "_ckernel_closed_form.inc.c"

/* ---- the interface (mirrored by _Problem and _Result in srbdesign/core/_kernel.py) ---- */

/* What the caller gives: the bearing (eqs 10-15), the excitation and whether to keep histories. */
typedef struct {
    double M;          /* inertia [kg] */
    double c;          /* ground-inertia coefficient [kg] */
    double F_D;        /* friction force [N] */
    double k;          /* arc-range stiffness [N/m] */
    double F_slope;    /* sloped-range restoring force [N] */
    double d;          /* half-width of the arc range [m] */
    const double *t;   /* sample times [s], n_points of them */
    const double *ag;  /* ground acceleration at t [m/s^2], linear in between */
    int64_t n_points;
    int64_t store;     /* nonzero: keep the histories */
    double stop_above; /* > 0: stop once max |x'' + f| exceeds it [m/s^2] (0 or inf: never) */
    double stop_D;     /* end stop at |x| = stop_D [m] (0: none; see _ckernel_stop.inc.c) */
    double stop_k;     /* its contact stiffness k_s [N/m] */
    double stop_c;     /* its contact damping c_s [N s/m] */
    /* The state at t[0] (srb_integrate only; all zero: from rest, stuck at x = 0): a previous
     * run's end state (srb_result x_end, v_end, mode_end, zone_end, stop_side_end, and
     * stop_end != 0 for stop_on0) continues that run bit for bit over further samples. */
    double x0, v0;     /* [m], [m/s] */
    int64_t mode0;     /* 0 stick, +1/-1 slip direction */
    int64_t zone0;     /* 0 arc range, +1/-1 sloped range on that side */
    int64_t stop0;     /* end stop: the side while |x| >= D_s there, else 0 */
    int64_t stop_on0;  /* 1 while in contact with it */
    double k0;         /* pre-slip friction stiffness k_0 [N/m] (0: ideal Coulomb; _ckernel_preslip.inc.c) */
    double xa0, fa0;   /* its anchor at t[0]: where it last stuck [m], its force there [N] */
    /* The work budget in sub-steps (srb_integrate with an end stop or pre-slip, and
     * srb_integrate_harmonic; <= 0: none): the run ends with STATUS_BUDGET at the first sub-step
     * where those taken and the fewest the rest of the run needs exceed it (an end stop's
     * contact and pre-slip's elastic regime cut sub-steps to 1/fastest_rate, which no estimate
     * before the run can count: docs/end-stops.md). */
    int64_t max_steps;
} srb_problem;

/* Output buffers, preallocated by the caller (capacities hcap, ecap), and the results. */
typedef struct {
    double *Ht, *Hx, *Hv, *Ha;     /* histories: t [s], x [m], x' [m/s], x'' + f [m/s^2] */
    int64_t hcap, n_history;
    double *Et;                    /* event log: t [s], kind (EV_*), x [m], x' [m/s] */
    int64_t *Ek;
    double *Ex, *Ev;
    int64_t ecap, n_events;
    double peak_a, t_peak_a;       /* max |x'' + f| [m/s^2] and its time [s] */
    double peak_x, t_peak_x;       /* max |x| [m] and its time [s] */
    double peak_v;                 /* max |x'| [m/s] */
    double peak_rel_a;             /* max |x''| [m/s^2] */
    double x_end, v_end;           /* state at the end [m], [m/s] */
    double W_in, E_f;              /* work of the ground, friction dissipation [J] */
    int64_t n_steps;               /* sub-steps taken */
    int64_t n_impacts;             /* end stop: arrivals at |x| = D_s */
    double peak_v_impact;          /* max |x'| at an arrival [m/s] */
    double peak_F_stop;            /* max |F_s| [N] */
    double W_stop;                 /* work done on the stop, \int F_s x' dt [J] */
    int64_t stop_end;              /* in contact at the end: the side (+1/-1), else 0 */
    int64_t mode_end, zone_end;    /* regime at the end: stick/slip direction, range */
    int64_t stop_side_end;         /* end stop: the side while |x| >= D_s at the end, else 0 */
    double xa_end, fa_end;         /* pre-slip friction: the element's anchor at the end [m], [N] */
    double t_end;                  /* the time the run reached [s] (the last of t[] when it finished) */
} srb_result;

/* The interface version: raise it with every change to a struct above or in
 * _ckernel_harmonic.inc.c, or to an exported signature. _kernel.py refuses a library whose version
 * (or struct sizes) differ from its own -- a stale build left by an editable install or in a
 * build/ folder -- rather than pass it structs of another layout. */
#define SRB_ABI_VERSION 10

SRB_EXPORT int64_t srb_abi_version(void) { return SRB_ABI_VERSION; }

/* ---- internal state ---- */

/* Derived once: w = sqrt(k/M) and its powers; arc steps span at most a quarter period. */
typedef struct {
    double w, w2, h_arc_max;
} arc_consts;

typedef struct {
    double x, v;       /* displacement [m], velocity [m/s] */
    int64_t mode;      /* 0 stick, +1/-1 slip direction */
    int64_t zone;      /* 0 arc range, +1/-1 sloped range on that side */
    double tc;         /* current time [s] */
    int64_t stop;      /* end stop: the side (+1/-1) while |x| >= D_s there, else 0 */
    int64_t stop_on;   /* 1 while in contact with it (F_s > 0) */
    double xa, fa;     /* pre-slip friction: where the element last stuck [m], its force there [N] */
} state;

/* The forcing over the current sub-step: f(tc + tau) = f0 + f1 tau for 0 <= tau <= hr. */
typedef struct {
    double f0, f1, hr;
    double te;         /* end of the sample interval [s] */
    double ag_end;     /* f at te [m/s^2] */
    double Fr;         /* restoring force at the start [N] */
    double wr;         /* exact harmonic path: max(w, W) of the sub-step's motion [rad/s] */
} substep;

/* How a sub-step ends (left limits at tn). */
typedef struct {
    int kind;          /* END_* */
    double tn, xn, vn;
    double a_left;     /* x'' + f */
    double r_left;     /* x'' */
    int64_t snew;      /* slip direction after a breakaway */
} step_end;

/* eqs (20)-(22): restoring force in the current range */
static inline double restoring(const srb_problem *p, const state *s)
{
    double F = (s->zone == 0) ? p->k * s->x : p->F_slope * (double)s->zone;
    if (s->stop_on) /* end stop in contact: F_s = k_s (x - s D_s) + c_s x' */
        F += p->stop_k * (s->x - (double)s->stop * p->stop_D) + p->stop_c * s->v;
    return F;
}

static inline void note_peak_a(srb_result *r, double a, double t)
{
    if (fabs(a) > r->peak_a) {
        r->peak_a = fabs(a);
        r->t_peak_a = t;
    }
}

static inline void note_max(double *peak, double value)
{
    if (fabs(value) > *peak)
        *peak = fabs(value);
}

/* Append one event (time, kind, x, v); 0 when the arrays are full (the caller retries). */
static inline int push_event(srb_result *r, double t, int64_t kind, double x, double v)
{
    int64_t ne = r->n_events;
    if (ne == r->ecap)
        return 0;
    r->Et[ne] = t;
    r->Ek[ne] = kind;
    r->Ex[ne] = x;
    r->Ev[ne] = v;
    r->n_events = ne + 1;
    return 1;
}

/* Append one history row (t, x, v, a); 0 when the arrays are full (the caller retries). */
static inline int push_row(srb_result *r, double t, double x, double v, double a)
{
    int64_t nh = r->n_history;
    if (nh == r->hcap)
        return 0;
    r->Ht[nh] = t;
    r->Hx[nh] = x;
    r->Hv[nh] = v;
    r->Ha[nh] = a;
    r->n_history = nh + 1;
    return 1;
}

/* The time of an event found tau > 0 after tc: tc + tau, but never tc itself. An event closer
 * than half an ulp of tc (a breakaway whose holding force is a few nN short of F_D while it
 * changes by MN/s, a grazing root) would round back to tc, where the same forcing finds it
 * again and the integrator stalls; it is taken at the next representable time instead, where
 * the regime it starts holds (an error below one ulp of the time). */
static inline double event_time(double tc, double tau, double te)
{
    double tn = tc + tau;
    return (tau > 0.0 && tn <= tc) ? nextafter(tc, te) : tn;
}

/* How a stick sub-step ends: still at rest, at the breakaway tau >= 0 after s->tc (x'' + f =
 * a_tau there), or at q->te where tau < 0 (f = q->ag_end there); e->snew is the caller's. */
static inline void stick_end(const substep *q, const state *s, step_end *e, double tau, double a_tau)
{
    e->xn = s->x;
    e->vn = 0.0;
    e->r_left = 0.0;
    if (tau < 0.0) {
        e->kind = END_NONE;
        e->tn = q->te;
        e->a_left = q->ag_end;
    } else {
        e->kind = END_BREAKAWAY;
        e->tn = (tau >= q->hr) ? q->te : event_time(s->tc, tau, q->te);
        e->a_left = a_tau;
    }
}

/* ---- stick: x'' = 0 while |c f + F_r(x)| <= F_D (Sections 2.2, 3.1) ---- */
static void stick_step(const srb_problem *p, const substep *q, const state *s, step_end *e)
{
    double H0 = p->c * q->f0 + q->Fr;
    double dH = p->c * q->f1;
    double tau = -1.0;
    /* |H0| within round-off of F_D: the direction dH decides (breakaway only if |H| grows) */
    double tol_H = 1e-12 * (p->F_D + fabs(p->c * q->f0) + fabs(q->Fr));
    e->snew = 0;
    if (H0 > p->F_D + tol_H) {
        tau = 0.0;
        e->snew = -1;
    } else if (H0 < -p->F_D - tol_H) {
        tau = 0.0;
        e->snew = 1;
    } else if (dH > 0.0) {
        double r = (p->F_D - H0) / dH;
        if (r <= q->hr) {
            tau = py_max(r, 0.0);
            e->snew = -1;
        }
    } else if (dH < 0.0) {
        double r = (-p->F_D - H0) / dH;
        if (r <= q->hr) {
            tau = py_max(r, 0.0);
            e->snew = 1;
        }
    }
    stick_end(q, s, e, tau, q->f0 + q->f1 * tau);
}

/* Before a slip step: a regime that starts on the arc/slope boundary switches range first, and
 * one that starts from rest without being pushed in its direction stops (no time passes).
 * Returns 1 when the sub-step is to be restarted, 0 to go on, -1 when the event log is full.
 * (inline: each loop calls it every sub-step, and GCC stops inlining it unasked beside
 * series_end; out of line the vertical kernel ran 5 % more instructions) */
static inline int slip_restart(const srb_problem *p, const substep *q, state *s, srb_result *r)
{
    int64_t sg = s->mode;
    double sd = (double)sg;
    if (s->zone == 0 && sd * s->x >= p->d) {
        s->zone = sg;
        return push_event(r, s->tc, EV_ENTER_SLOPE, s->x, s->v) ? 1 : -1;
    }
    if (s->zone != 0 && sg == -s->zone && (double)s->zone * s->x <= p->d) {
        s->zone = 0;
        return push_event(r, s->tc, EV_ENTER_ARC, s->x, s->v) ? 1 : -1;
    }
    if (s->v != 0.0)
        return 0;
    /* From rest the bearing moves in direction s only if x''(0) pushes that way, or is zero and
     * about to: where |H| only touches F_D and turns back (a breakaway or reversal found at a
     * sample where the forcing kinks) it stays. */
    double a_start = -(sd * p->F_D + p->c * q->f0 + q->Fr) / p->M; /* q->Fr = restoring() */
    double jerk = -p->c * q->f1 / p->M;
    double tol_a = 1e-12 * (p->F_D + fabs(p->c * q->f0) + fabs(q->Fr)) / p->M;
    if (sd * a_start > tol_a || (sd * a_start >= -tol_a && sd * jerk > 0.0))
        return 0;
    int64_t ne = r->n_events;
    if (ne > 0 && r->Et[ne - 1] == s->tc && r->Ek[ne - 1] == EV_BREAKAWAY) {
        r->n_events = ne - 1; /* it never broke away */
    } else if (ne > 0 && r->Et[ne - 1] == s->tc && r->Ek[ne - 1] == EV_REVERSAL) {
        r->Ek[ne - 1] = EV_STICK; /* it stopped rather than reversed */
    } else if (!push_event(r, s->tc, EV_STICK, s->x, s->v)) {
        return -1;
    }
    if (p->k0 > 0.0) { /* pre-slip friction: the element sticks here at sd F_D */
        s->xa = s->x;
        s->fa = sd * p->F_D;
    }
    s->mode = 0;
    return 1;
}

/* ---- arc range, eqs (21)/(22): M x'' + k x = -s F_D - c f ---- */
static void arc_step(const srb_problem *p, const arc_consts *ac, const substep *q, const state *s,
                     srb_result *r, step_end *e)
{
    double sd = (double)s->mode;
    double w = ac->w, w2 = ac->w2;
    double f0 = q->f0, f1 = q->f1, x = s->x, v = s->v;
    double he = py_min(q->hr, ac->h_arc_max);
    double a0 = (-sd * p->F_D - p->c * f0 - p->k * x) / p->M; /* x''(0) */
    double j0 = -p->c * f1 / p->M - w2 * v;                     /* x'''(0) */
    if (v == 0.0 && sd * a0 < 0.0) {
        /* starting from rest the motion is in direction s: x''(0) cannot oppose it (round-off
         * at breakaway, where x''(0) = 0) */
        a0 = 0.0;
    }
    /* velocity zero, with u = tan(w tau / 2) and z = 2 u / w (z -> tau as w -> 0):
     * x' (1 + u^2) = v + a0 z + (v w^2/4 + j0/2) z^2 */
    double q4 = 0.25 * w2;
    double zmax = z_of_tau(he, w);
    double zmin = (v == 0.0) ? 1e-13 * zmax : 0.0;
    double z = first_root(v, a0, v * q4 + 0.5 * j0, zmin, zmax);
    double tau_v = (z >= 0.0) ? py_min(z_to_tau(z, w), he) : -1.0;
    double tau = (tau_v >= 0.0) ? tau_v : he;
    double xe = x_arc(tau, x, v, a0, j0, w);
    e->kind = END_NONE;
    double xb = p->d;
    int kb = END_BOUNDARY;
    if (p->stop_D > 0.0 && p->stop_D <= xb) { /* an end stop inside the arc range */
        xb = p->stop_D;
        kb = END_STOP_EDGE;
    }
    if (sd * xe > xb) {
        tau = solve_crossing(1, sd * xb, 0.0, tau, x, v, a0, j0, w);
        e->kind = kb;
    } else if (tau_v >= 0.0) {
        e->kind = END_VELOCITY_ZERO;
    }
    double th = w * tau;
    double S1 = tau * sinc(th), C2 = c2_of(tau, w);
    double C3 = tau * tau * tau * g3_of(th), C4 = tau * tau * tau * tau * g4_of(th);
    double dx = v * tau + a0 * C2 + j0 * C3;
    e->xn = x + dx;
    e->vn = v + a0 * S1 + j0 * C2;
    e->r_left = a0 * cos(th) + j0 * S1;
    e->a_left = e->r_left + f0 + f1 * tau;
    double zt = z_of_tau(tau, w);
    double rr[2];
    /* interior extrema of |x'' + f|: (j0 + f1) - a0 w^2 z + (f1 - j0) w^2/4 z^2 = 0 */
    quad_roots(j0 + f1, -a0 * w2, (f1 - j0) * q4, &rr[0], &rr[1]);
    for (int j = 0; j < 2; j++) {
        if (rr[j] == rr[j] && 0.0 < rr[j] && rr[j] < zt) {
            double tm = z_to_tau(rr[j], w);
            note_peak_a(r, r_arc(tm, a0, j0, w) + f0 + f1 * tm, s->tc + tm);
        }
    }
    /* interior extrema of |x'| (x'' = 0): a0 + j0 z - a0 w^2/4 z^2 = 0 */
    quad_roots(a0, j0, -a0 * q4, &rr[0], &rr[1]);
    for (int j = 0; j < 2; j++) {
        if (rr[j] == rr[j] && 0.0 < rr[j] && rr[j] < zt)
            note_max(&r->peak_v, v_arc(z_to_tau(rr[j], w), v, a0, j0, w));
    }
    /* interior extrema of |x''| (x''' = 0): j0 - a0 w^2 z - j0 w^2/4 z^2 = 0 */
    quad_roots(j0, -a0 * w2, -j0 * q4, &rr[0], &rr[1]);
    for (int j = 0; j < 2; j++) {
        if (rr[j] == rr[j] && 0.0 < rr[j] && rr[j] < zt)
            note_max(&r->peak_rel_a, r_arc(z_to_tau(rr[j], w), a0, j0, w));
    }
    /* work of the ground -c int (f0 + f1 tau) x' dtau, with int x' = dx and
     * int tau x' = v tau^2/2 + a0 (tau C2 - C3) + j0 (tau C3 - C4) */
    double I = f0 * dx + f1 * (0.5 * v * tau * tau + a0 * (tau * C2 - C3) + j0 * (tau * C3 - C4));
    r->W_in -= p->c * I;
    r->E_f += p->F_D * fabs(dx);
    if (e->kind == END_NONE)
        e->tn = (he >= q->hr) ? q->te : s->tc + he;
    else
        e->tn = event_time(s->tc, tau, q->te);
}

/* ---- sloped range, eq (20): x'' linear in time ---- */
/* The sloped range's motion x'' = a0 + a1 tau over the sub-step (eq 20; slope_step and, with
 * s(t) in a0 and a1, vertical_slope): the event (a velocity zero, the arc boundary, an end stop's
 * edge), x, x' and the accelerations there, the peak |x'| inside, and the ground's work
 * -c int (f0 + f1 tau) x'. Returns the sub-step's length tau. */
static double slope_motion(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                           double a0, double a1, step_end *e)
{
    int64_t sg = s->zone;
    double sgd = (double)sg;
    double f0 = q->f0, f1 = q->f1, x = s->x, v = s->v;
    double umin = (v == 0.0) ? 1e-13 * q->hr : 0.0;
    double tau_v = first_root(v, a0, 0.5 * a1, umin, q->hr);
    double tau = (tau_v >= 0.0) ? tau_v : q->hr;
    e->kind = END_NONE;
    if (s->mode == -sg) {
        double xe = x_slope(tau, x, v, a0, a1);
        if (sgd * xe < p->d) {
            tau = solve_crossing(0, sgd * p->d, 0.0, tau, x, v, a0, a1, 0.0);
            e->kind = END_BOUNDARY;
        } else if (tau_v >= 0.0) {
            e->kind = END_VELOCITY_ZERO;
        }
    } else if (p->stop_D > 0.0 && sgd * x_slope(tau, x, v, a0, a1) > p->stop_D) {
        /* moving out onto the end stop */
        tau = solve_crossing(0, sgd * p->stop_D, 0.0, tau, x, v, a0, a1, 0.0);
        e->kind = END_STOP_EDGE;
    } else if (tau_v >= 0.0) {
        e->kind = END_VELOCITY_ZERO;
    }
    e->xn = x_slope(tau, x, v, a0, a1);
    e->vn = v_slope(tau, v, a0, a1);
    e->a_left = a0 + a1 * tau + f0 + f1 * tau;
    e->r_left = a0 + a1 * tau;
    /* interior extremum of |x'| (x'' = a0 + a1 tau = 0) */
    if (a1 != 0.0) {
        double tm = -a0 / a1;
        if (0.0 < tm && tm < tau)
            note_max(&r->peak_v, v_slope(tm, v, a0, a1));
    }
    double I = tau * (f0 * v + tau * (0.5 * (f0 * a0 + f1 * v)
                                      + tau * ((0.5 * f0 * a1 + f1 * a0) / 3.0
                                               + tau * f1 * a1 / 8.0)));
    r->W_in -= p->c * I;
    return tau;
}

static void slope_step(const srb_problem *p, const substep *q, const state *s, srb_result *r,
                       step_end *e)
{
    double sd = (double)s->mode, sgd = (double)s->zone;
    double a0 = (-sd * p->F_D - p->c * q->f0 - p->F_slope * sgd) / p->M;
    double a1 = -p->c * q->f1 / p->M;
    if (s->v == 0.0 && sd * a0 < 0.0)
        a0 = 0.0; /* as in the arc range: round-off at breakaway */
    double tau = slope_motion(p, q, s, r, a0, a1, e);
    r->E_f += p->F_D * fabs(e->xn - s->x);
    e->tn = (e->kind == END_NONE) ? q->te : event_time(s->tc, tau, q->te);
}

/* Round-off carried the velocity past zero: a velocity zero now. */
static void overshoot_step(const srb_problem *p, const substep *q, state *s, step_end *e)
{
    double sd = (double)s->mode;
    s->v = 0.0;
    e->kind = END_VELOCITY_ZERO;
    e->tn = s->tc;
    e->xn = s->x;
    e->vn = 0.0;
    e->a_left = -(sd * p->F_D + p->c * q->f0 + q->Fr) / p->M + q->f0;
    e->r_left = -(sd * p->F_D + p->c * q->f0 + q->Fr) / p->M;
}

/* Advance to the end of the sub-step (left limits), keeping a history row there when push;
 * 0 when the history arrays are full. */
static int advance(const srb_problem *p, state *s, srb_result *r, step_end *e, double te, int push)
{
    if (e->kind == END_BOUNDARY)
        e->xn = (s->zone == 0) ? (double)s->mode * p->d : (double)s->zone * p->d;
    if (e->kind == END_VELOCITY_ZERO)
        e->vn = 0.0;
    if (e->kind == END_STOP_EDGE)
        e->xn = (double)(s->stop != 0 ? s->stop : s->mode) * p->stop_D;
    if (e->tn > te)
        e->tn = te;
    s->x = e->xn;
    s->v = e->vn;
    s->tc = e->tn;
    note_peak_a(r, e->a_left, s->tc);
    if (fabs(s->x) > r->peak_x) {
        r->peak_x = fabs(s->x);
        r->t_peak_x = s->tc;
    }
    note_max(&r->peak_v, s->v);
    note_max(&r->peak_rel_a, e->r_left);
    return !push || push_row(r, s->tc, s->x, s->v, e->a_left);
}

/* ---- the included fragments: definitions of this one translation unit (docs/kernel.md) ---- */
#include "_ckernel_events.inc.c"
#include "_ckernel_record.inc.c"
#include "_ckernel_taylor.inc.c"
#include "_ckernel_harmonic.inc.c"
#include "_ckernel_stop.inc.c"
#include "_ckernel_vertical.inc.c"
#include "_ckernel_preslip.inc.c"
