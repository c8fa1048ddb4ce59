/*
 * solitary_wave: the paper's striker-launched solitary wave in a straight
 * chain of Hertz spheres. Prints the wave's amplitude v_max/v_imp at grain
 * 30, the time t30 its peak reaches grain 30, its speed, its width and the
 * energy fraction carried by the leading wave (docs/solitary-wave.md).
 *
 *   solitary_wave [--n N] [--vimp V] [--k K] [--dt S|auto] [--csv] [--trace FILE]
 *                 [--launch striker|wave]
 *
 * --launch wave places the exact solitary wave (solitary.h) that carries the
 * striker's energy m v_imp^2 / 2, its peak WAVE_BACK grains from grain N,
 * moving toward grain 1, instead of striking grain N.
 *
 * --dt auto takes the step the library advises for an error of AUTO_TARGET
 * in v_max/v_imp (grn_stepsize_advise(), docs/work-precision.md).
 *
 * --trace FILE writes the velocities of grains 40, 30, 20 and 10 every
 * 10 steps until the wave has passed grain 10 (columns: t_s v40 v30 v20
 * v10, m/s toward grain 1).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <granular/granular.h>

#include "cli.h"

#define PROG "solitary_wave"

#define GRAIN_D 5.0e-3   /* m, paper */
#define GRAIN_M 0.517e-3 /* kg, paper */
#define PROBE 30         /* the paper's timing grain */
#define TAIL 10          /* grains beyond PROBE + TAIL are the striker's residual tail */
#define WIDTH_LEVEL 1e-3 /* width: grains moving faster than this fraction of v_max */
#define AUTO_TARGET 1e-6 /* --dt auto: largest error of v_max/v_imp */
#define WAVE_BACK 6      /* --launch wave: the peak this many grains from grain N (tail 5.1) */
#define WAVE_N_MIN (PROBE + 10 + WAVE_BACK) /* the peak starts at grain 40 or beyond */

enum { LAW_HERTZ, LAW_TSUJI, LAW_KK };
static const char *const law_names[] = {"hertz", "tsuji", "kk"};
#define DECAY_STEP 10 /* --decay: every 10th grain */

typedef struct options {
    size_t n;
    double vimp, k, dt;
    int csv;
    const char *trace;
    int dt_auto;
    int law;
    double e, A;         /* --e (tsuji), --A (kk, s) */
    const char *decay;   /* --decay FILE */
    int wave;            /* --launch wave */
} options;

#define TRACE_STRIDE 10
static const size_t trace_grains[] = {40, 30, 20, 10};
#define N_TRACE (sizeof trace_grains / sizeof trace_grains[0])

typedef struct result {
    double vmax_ratio, t30, speed, width_d, leading_fraction, energy_error;
    double dissipated_fraction; /* the ledger's D over the striker's energy */
} result;

/* --dt auto: velocity Verlet's step for AUTO_TARGET in v_max/v_imp. */
static int advised_step(options *o)
{
    grn_force_law law;
    double tau;
    int rc = grn_force_law_hertz(o->k, &law);
    if (rc == GRN_OK)
        rc = grn_stepsize_tau(&law, GRAIN_M, o->vimp, &tau);
    if (rc == GRN_OK)
        rc = grn_stepsize_advise(grn_integrator_verlet, GRN_STEPSIZE_AMPLITUDE, tau, AUTO_TARGET,
                                 &o->dt);
    return rc == GRN_OK ? 0 : cli_bad_value(PROG, "--dt", "auto", grn_strerror(rc));
}

static void print_help(void)
{
    printf("usage: solitary_wave [--n N] [--vimp V] [--k K] [--dt S|auto] [--csv] [--trace FILE]\n"
           "                     [--law hertz|tsuji|kk] [--e E] [--A SECONDS] [--decay FILE]\n"
           "                     [--launch striker|wave]\n"
           "The paper's striker-launched solitary wave in a straight chain of Hertz spheres.\n"
           "\n"
           "Strikes grain N of a chain of N steel grains (d = 5.0 mm, m = 0.517 g) toward\n"
           "grain 1, integrates it with velocity Verlet and prints the wave's amplitude\n"
           "v_max/v_imp at grain 30, the time its peak reaches grain 30, its speed and\n"
           "width, the energy the leading wave carries and the energy error\n"
           "(docs/solitary-wave.md).\n"
           "\n"
           "Options:\n"
           "  --n N          grains in the chain, %d (the leading wave's %d grains plus the\n"
           "                 striker) to 10000000 (default 50)\n"
           "  --vimp V       impact speed, m/s, > 0 (default 1)\n"
           "  --k K          Hertz constant, N/m^1.5, > 0 (default 1.58e11)\n"
           "  --dt S|auto    time step, s (default 1e-9); auto: the step the library advises for\n"
           "                 an error of %g in v_max/v_imp\n"
           "  --csv          print one CSV row (columns: docs/solitary-wave.md)\n"
           "  --trace FILE   write the velocities of grains 40, 30, 20 and 10 every %d steps\n"
           "  --law LAW      contact law: hertz (default), tsuji or kk (Kuwabara-Kono), damped\n"
           "                 laws of the same elastic part (docs/physics.md)\n"
           "  --e E          tsuji: the restitution coefficient, 0 < E <= 1 (default 0.9)\n"
           "  --A SECONDS    kk: the dissipative constant A, s, >= 0 (default 1e-7)\n"
           "  --decay FILE   write the wave's peak v_max/v_imp at every 10th grain from the\n"
           "                 striker as it arrives (grain, grains travelled, peak, time)\n"
           "  --launch L     striker (default): grain N struck at V; wave: the exact solitary\n"
           "                 wave with the striker's energy m V^2 / 2, its peak at grain N - %d\n"
           "                 moving toward grain 1 (Hertz only, N >= %d)\n"
           "  -h, --help     print this help and exit\n"
           "\n" CLI_HELP_EXIT_STATUS,
           PROBE + TAIL + 1, PROBE + TAIL, AUTO_TARGET, TRACE_STRIDE, WAVE_BACK, WAVE_N_MIN);
}

/* One option with its value; 0, or the exit status. */
static int parse_valued(const char *opt, const char *val, options *o)
{
    double x;
    if (strcmp(opt, "--trace") == 0) {
        if (val[0] == '\0')
            return cli_bad_value(PROG, opt, val, "needs a file name");
        o->trace = val;
        return 0;
    }
    if (strcmp(opt, "--dt") == 0) {
        o->dt_auto = strcmp(val, "auto") == 0;
        if (o->dt_auto || cli_positive(val, &o->dt) == 0)
            return 0;
        return cli_bad_value(PROG, opt, val, "the time step must be a number of seconds > 0, or auto");
    }
    if (strcmp(opt, "--n") == 0) {
        char rule[160];
        snprintf(rule, sizeof rule,
                 "the chain's grains must be a whole number from %d (the leading wave's %d grains "
                 "plus the striker) to 10000000", PROBE + TAIL + 1, PROBE + TAIL);
        if (cli_whole(val, PROBE + TAIL + 1, 1e7, &x) != 0)
            return cli_bad_value(PROG, opt, val, rule);
        o->n = (size_t)x;
        return 0;
    }
    if (strcmp(opt, "--law") == 0) {
        for (int k = 0; k < 3; k++)
            if (strcmp(val, law_names[k]) == 0) {
                o->law = k;
                return 0;
            }
        return cli_bad_value(PROG, opt, val, "the law must be hertz, tsuji or kk");
    }
    if (strcmp(opt, "--e") == 0) {
        if (cli_number(val, &x) != 0 || !(x > 0.0 && x <= 1.0))
            return cli_bad_value(PROG, opt, val, "a restitution coefficient must be in (0, 1]");
        o->e = x;
        return 0;
    }
    if (strcmp(opt, "--A") == 0) {
        if (cli_number(val, &x) != 0 || x < 0.0)
            return cli_bad_value(PROG, opt, val, "the constant A must be a number of s >= 0");
        o->A = x;
        return 0;
    }
    if (strcmp(opt, "--launch") == 0) {
        if (strcmp(val, "striker") != 0 && strcmp(val, "wave") != 0)
            return cli_bad_value(PROG, opt, val, "the launch must be striker or wave");
        o->wave = strcmp(val, "wave") == 0;
        return 0;
    }
    if (strcmp(opt, "--decay") == 0) {
        if (val[0] == '\0')
            return cli_bad_value(PROG, opt, val, "needs a file name");
        o->decay = val;
        return 0;
    }
    if (strcmp(opt, "--vimp") == 0)
        return cli_positive(val, &o->vimp) == 0
                   ? 0
                   : cli_bad_value(PROG, opt, val, "the impact speed must be a number of m/s > 0");
    return cli_positive(val, &o->k) == 0
               ? 0
               : cli_bad_value(PROG, opt, val, "the Hertz constant must be a number of N/m^1.5 > 0");
}

/* 0 to run, -1 after --help, else the exit status. */
static int parse_options(int argc, char **argv, options *o)
{
    static const struct {
        const char *opt, *value;
    } valued[] = {{"--n", "a number of grains"},
                  {"--vimp", "an impact speed in m/s"},
                  {"--k", "a Hertz constant in N/m^1.5"},
                  {"--dt", "a time step in seconds, or auto"},
                  {"--trace", "a file name"},
                  {"--law", "hertz, tsuji or kk"},
                  {"--e", "a restitution coefficient in (0, 1]"},
                  {"--A", "a time in seconds >= 0"},
                  {"--decay", "a file name"},
                  {"--launch", "striker or wave"}};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (cli_is_help(a)) {
            print_help();
            return -1;
        }
        if (strcmp(a, "--csv") == 0) {
            o->csv = 1;
            continue;
        }
        const char *needed = NULL;
        for (size_t k = 0; k < sizeof valued / sizeof valued[0]; k++)
            if (strcmp(a, valued[k].opt) == 0)
                needed = valued[k].value;
        if (!needed)
            return cli_unknown(PROG, a);
        if (i + 1 >= argc)
            return cli_missing_value(PROG, a, needed);
        const int rc = parse_valued(a, argv[++i], o);
        if (rc != 0)
            return rc;
    }
    if (o->wave && o->law != LAW_HERTZ)
        return cli_refuse(PROG, "--launch wave: the exact solitary wave needs --law hertz "
                                "(a damped chain has none)");
    if (o->wave && o->n < WAVE_N_MIN)
        return cli_refuse(PROG, "--launch wave: --n must be at least %d (the peak starts at grain "
                                "N - %d, beyond grain %d)", WAVE_N_MIN, WAVE_BACK, PROBE + TAIL);
    return o->dt_auto ? advised_step(o) : 0;
}

static int fail(const char *what, int rc, const char *msg)
{
    fprintf(stderr, PROG ": %s: %s%s%s\n", what, grn_strerror(rc), msg ? ": " : "",
            msg ? msg : "");
    return CLI_EXIT_FAILED;
}

/* Grains moving faster than WIDTH_LEVEL * vmax among chain grains 1..last. */
static double wave_width(const grn_sim *sim, const grn_network *net, size_t last, double vmax)
{
    size_t count = 0;
    for (size_t k = 1; k <= last; k++) {
        size_t g;
        double v[2];
        grn_chain_grain(net, 0, k, &g);
        grn_sim_velocity(sim, g, v);
        count += hypot(v[0], v[1]) > WIDTH_LEVEL * vmax;
    }
    return (double)count;
}

/* Write the trace probe's samples: time and the speed along -axis. */
static int write_trace(const char *path, const grn_probe *probe)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, PROG ": --trace: cannot write %s: %s\n", path, strerror(errno));
        return CLI_EXIT_FAILED;
    }
    size_t ns;
    const double *t, *v;
    grn_probe_trace_size(probe, &ns, NULL);
    grn_probe_trace_data(probe, &t, &v, NULL);
    fprintf(f, "# t_s v40 v30 v20 v10 (m/s, toward grain 1)\n");
    for (size_t s = 0; s < ns; s++) {
        fprintf(f, "%.9e", t[s]);
        for (size_t k = 0; k < N_TRACE; k++)
            fprintf(f, " %.9e", 0.0 - v[(s * N_TRACE + k) * 2]);
        fprintf(f, "\n");
    }
    return fclose(f) == 0 ? 0 : 1;
}

static int attach_trace(const options *o, grn_network *net, grn_sim *sim, grn_probe **probe)
{
    size_t grains[N_TRACE];
    for (size_t k = 0; k < N_TRACE; k++)
        grn_chain_grain(net, 0, trace_grains[k], &grains[k]);
    int rc = o->trace ? grn_probe_trace_create(probe, sim, N_TRACE, grains, TRACE_STRIDE) : GRN_OK;
    return rc == GRN_OK ? 0 : fail("trace", rc, grn_sim_last_error(sim));
}

/* Start the wave: strike grain N, or place the exact wave of the striker's
 * energy: E = m (a/T)^2 E~ (solitary.h), so a/T = v_imp / sqrt(2 E~) and
 * v_peak = W(0) v_imp / sqrt(2 E~). */
static int start_wave(const options *o, grn_sim *sim)
{
    if (!o->wave)
        return grn_sim_strike_chain(sim, 0, o->vimp);
    grn_solitary *w = NULL;
    grn_solitary_info info = GRN_SOLITARY_INFO_INIT;
    int rc = grn_solitary_create(&w, NULL);
    if (rc == GRN_OK)
        rc = grn_solitary_get_info(w, &info);
    if (rc == GRN_OK)
        rc = grn_solitary_place(w, sim, 0, (double)(o->n - WAVE_BACK), GRN_SOLITARY_TOWARD_FIRST,
                                info.peak_velocity * o->vimp / sqrt(2.0 * info.energy));
    grn_solitary_destroy(w);
    return rc;
}

static int measure(const options *o, grn_network *net, grn_sim *sim, result *r)
{
    grn_probe *probe = NULL;
    if (attach_trace(o, net, sim, &probe) != 0)
        return 1;
    size_t g35, g30, g25;
    grn_chain_grain(net, 0, PROBE + 5, &g35);
    grn_chain_grain(net, 0, PROBE, &g30);
    grn_chain_grain(net, 0, PROBE - 5, &g25);
    int rc = start_wave(o, sim);
    if (rc != GRN_OK)
        return fail(o->wave ? "launch" : "strike", rc, grn_sim_last_error(sim));
    /* time unit tau = (m / (k sqrt(v)))^(2/5); the wave needs ~ 3 tau per grain */
    double tau = pow(GRAIN_M / (o->k * sqrt(o->vimp)), 0.4);
    double limit = 100.0 * (double)o->n * tau, t35, t30, t25, vpeak;
    rc = grn_sim_advance_to_peak(sim, g35, limit, &t35, NULL);
    if (rc == GRN_OK)
        rc = grn_sim_advance_to_peak(sim, g30, limit, &t30, &vpeak);
    if (rc != GRN_OK)
        return fail("waiting for the peak", rc, grn_sim_last_error(sim));
    size_t leading[PROBE + TAIL];
    for (size_t k = 1; k <= PROBE + TAIL; k++)
        grn_chain_grain(net, 0, k, &leading[k - 1]);
    double e_lead;
    rc = grn_probe_grains_energy(sim, PROBE + TAIL, leading, &e_lead);
    if (rc != GRN_OK)
        return fail("energy", rc, grn_sim_last_error(sim));
    r->width_d = wave_width(sim, net, PROBE + TAIL, vpeak);
    rc = grn_sim_advance_to_peak(sim, g25, limit, &t25, NULL);
    if (rc == GRN_OK)
        rc = grn_probe_energy_error(sim, &r->energy_error);
    grn_ledger ledger;
    if (rc == GRN_OK)
        rc = grn_sim_ledger(sim, &ledger);
    if (rc != GRN_OK)
        return fail("waiting for the peak at grain 25", rc, grn_sim_last_error(sim));
    r->dissipated_fraction = ledger.dissipated / (0.5 * GRAIN_M * o->vimp * o->vimp);
    r->vmax_ratio = vpeak / o->vimp;
    r->t30 = t30;
    r->speed = 10.0 * GRAIN_D / (t25 - t35);
    r->leading_fraction = e_lead / (0.5 * GRAIN_M * o->vimp * o->vimp);
    if (!probe)
        return 0;
    /* 15 more grains at the measured pace, plus the wave's duration */
    rc = grn_sim_advance_to(sim, t25 + 2.0 * (t25 - t35));
    if (rc != GRN_OK)
        return fail("tracing", rc, grn_sim_last_error(sim));
    return write_trace(o->trace, probe);
}

/* The chain's law: Hertz with k, or a damped law with that elastic part. */
static int make_law(const options *o, grn_force_law *law)
{
    if (o->law == LAW_TSUJI)
        return grn_force_law_tsuji_restitution(o->k, o->e, 0.5 * GRAIN_M, law);
    if (o->law == LAW_KK)
        return grn_force_law_kuwabara_kono(o->k, o->A, law);
    return grn_force_law_hertz(o->k, law);
}

/* --decay: the wave's peak v_max / v_imp at every DECAY_STEP-th grain from
 * the striker, as it arrives (grain, grains travelled, peak, time). */
static int write_decay(const options *o, grn_network *net, grn_sim *sim)
{
    FILE *f = fopen(o->decay, "w");
    if (!f) {
        fprintf(stderr, PROG ": --decay: cannot write %s: %s\n", o->decay, strerror(errno));
        return CLI_EXIT_FAILED;
    }
    int rc = grn_sim_reset(sim);
    if (rc == GRN_OK)
        rc = start_wave(o, sim);
    const double tau = pow(GRAIN_M / (o->k * sqrt(o->vimp)), 0.4);
    fprintf(f, "# grain travelled_grains vmax_over_vimp t_s (%s)\n", law_names[o->law]);
    for (size_t k = o->n - DECAY_STEP; rc == GRN_OK && k >= DECAY_STEP; k -= DECAY_STEP) {
        size_t g;
        double t, v;
        grn_chain_grain(net, 0, k, &g);
        rc = grn_sim_advance_to_peak(sim, g, 1000.0 * (double)o->n * tau, &t, &v);
        if (rc == GRN_OK)
            fprintf(f, "%zu %zu %.9f %.9e\n", k, o->n - k, v / o->vimp, t);
        if (k < 2 * DECAY_STEP)
            break;
    }
    const int closed = fclose(f);
    if (rc != GRN_OK)
        return fail("--decay", rc, grn_sim_last_error(sim));
    return closed == 0 ? 0 : CLI_EXIT_FAILED;
}

static int run(const options *o, result *r)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = o->n;
    spec.mass = GRAIN_M;
    spec.diameter = GRAIN_D;
    int status = 1, rc = grn_network_create(&net);
    if (rc == GRN_OK)
        rc = make_law(o, &spec.law);
    if (rc == GRN_OK)
        rc = grn_chain_add(net, &spec, NULL);
    if (rc != GRN_OK) {
        fail("building the chain", rc, net ? grn_network_last_error(net) : NULL);
        goto done;
    }
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.dt = o->dt;
    rc = grn_sim_create(&sim, net, &so);
    if (rc != GRN_OK) {
        fail("creating the simulation", rc, NULL);
        goto done;
    }
    status = measure(o, net, sim, r);
    if (status == 0 && o->decay)
        status = write_decay(o, net, sim);
done:
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return status;
}

int main(int argc, char **argv)
{
    options o = {50, 1.0, GRN_PAPER_HERTZ_K, 1e-9, 0, NULL, 0, LAW_HERTZ, 0.9, 1e-7, NULL, 0};
    result r;
    const int parsed = parse_options(argc, argv, &o);
    if (parsed != 0)
        return parsed < 0 ? CLI_EXIT_OK : parsed;
    if (run(&o, &r) != 0)
        return CLI_EXIT_FAILED;
    if (o.csv) {
        printf("n,vimp,k,dt,vmax_ratio,t30_s,speed_m_s,width_d,leading_fraction,energy_error\n");
        printf("%zu,%.17g,%.17g,%.17g,%.9f,%.9e,%.9g,%.0f,%.9f,%.3e\n", o.n, o.vimp, o.k, o.dt,
               r.vmax_ratio, r.t30, r.speed, r.width_d, r.leading_fraction, r.energy_error);
        return 0;
    }
    printf("solitary wave in a chain of %zu Hertz grains (d = %.1f mm, m = %.3f g)\n", o.n,
           GRAIN_D * 1e3, GRAIN_M * 1e3);
    printf("  k = %.4g N/m^1.5, v_imp = %g m/s, dt = %g s%s (velocity Verlet)\n", o.k, o.vimp, o.dt,
           o.dt_auto ? " (--dt auto)" : "");
    if (o.wave)
        printf("  launch: the exact solitary wave with the striker's energy, peak at grain %zu\n",
               o.n - WAVE_BACK);
    if (o.law == LAW_TSUJI)
        printf("  damped contacts: Tsuji, restitution e = %g\n", o.e);
    else if (o.law == LAW_KK)
        printf("  damped contacts: Kuwabara-Kono, A = %g s\n", o.A);
    printf("  v_max / v_imp at grain %d      %.6f   %s\n", PROBE, r.vmax_ratio,
           o.wave ? "(the exact wave of energy m v_imp^2 / 2)" : "(paper: 0.682)");
    printf("  peak reaches grain %d at       %.6f us\n", PROBE, r.t30 * 1e6);
    printf("  wave speed (grains 35 -> 25)   %.3f m/s\n", r.speed);
    printf("  width, speed > 1e-3 v_max      %.0f d        (paper: 11 d, grains 25-35, the ones at rest "
           "on either side)\n", r.width_d);
    printf("  leading-wave energy fraction   %.6f\n", r.leading_fraction);
    printf("  relative energy error          %.2e\n", r.energy_error);
    if (o.law != LAW_HERTZ)
        printf("  dissipated by grain 25 (ledger) %.6f of the striker's energy\n",
               r.dissipated_fraction);
    return 0;
}
