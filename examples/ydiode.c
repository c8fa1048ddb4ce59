/*
 * ydiode: rectification of solitary waves by the symmetric Y-shaped chain.
 * Measures the energy partition over branch angles and directions and
 * compares with the quasi-particle theory: by default with the converged
 * protocol (transmission.h, docs/transmission.md), with --protocol paper
 * with the paper's (scene.h, docs/yjunction.md).
 *
 *   ydiode                       the converged sweep: alpha = 30..85 step 5, "+" and "-"
 *   ydiode --protocol paper      the paper's setting (N = 50, energies 75 tau after t0)
 *   ydiode --alpha 60 --direction single --model planar
 *   ydiode --csv > gamma.csv
 *
 * Options: --alpha DEG | --sweep FROM:TO:STEP, --direction plus|minus|both|single,
 * --model axial|planar|auto, --dt S|auto, --integrator NAME, --n N, --vimp V, --k K,
 * --csv, --trace FILE, --junction-trace FILE, --help (the help explains them and the
 * table's columns). Exit status as every example program (cli.h): 0 done, 1 a run
 * failed (with the failure's details), 2 a bad command line.
 *
 * --dt auto: the step the library advises for the integrator and an error of
 * AUTO_TARGET in gamma_T, the largest over the paper's sweep
 * (grn_stepsize_advise(), docs/work-precision.md).
 *
 * --trace FILE: velocities of TBC 15, BBC 15 and MC 15 against time (the
 * paper's Figs 2-4). --junction-trace FILE: displacements of grain 0, MC 1-2,
 * TBC 1-2 and BBC 1-2 against time (Fig 5), with the opening and closing of
 * gaps between neighbours as comment lines. Both files hold one block per
 * run (alpha, direction), blocks separated by two blank lines; chain-grain
 * velocities and displacements are signed along the way the wave travels in
 * that chain: toward the junction in a struck chain, away from it otherwise.
 */
#define _POSIX_C_SOURCE 200809L /* isatty, fileno */

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <granular/granular.h>

#include "cli.h"

#define PROG "ydiode"
#define MAX_ANGLES 10000
#define MIN_GRAINS 41        /* the protocol's 40 leading grains plus the striker */
#define MAX_GRAINS 1000000
#define TRACE_GRAIN 15       /* the paper's Figs 2-4 */
#define TRACE_PER_TAU 50.0   /* trace samples per time unit tau */
#define DRIFT_WARN 1e-3      /* gamma_T still moving by more than this: "not settled" */
#define CLEAN_WARN 1e-6      /* far-end or tail energy fraction worth a warning */
#define AUTO_TARGET 1e-6     /* --dt auto: largest error of gamma_T */
#define CLAIMED_ACCURACY 1e-5 /* the tables' 5 decimals and the converged tolerance */
#define FAST_TARGET 5e-6     /* --fast: the advised step's error of gamma_T (a margin of 2) */
#define EXIT_FLAGGED 3       /* the table is printed, but a row is flagged */
#define CONVERGED_N_OUT 100  /* converged: grains of each output chain at the first try */
#define CONVERGED_N_MAX 25600 /* converged: longest chain the growth goes to */
#define GROWTH 4             /* converged: how much longer a spoiled run's chains get */

enum { DIR_PLUS = 1, DIR_MINUS = 2, DIR_SINGLE = 4 };

typedef struct args {
    double alpha_from, alpha_to, alpha_step;
    unsigned directions;
    grn_scene_model model;
    double dt, vimp, k;
    const grn_integrator_type *integrator;
    size_t n;
    int csv;
    const char *trace, *junction_trace;
    unsigned threads;
    size_t shard_k, shard_n; /* run rows (k-1) n_rows / n .. k n_rows / n - 1 */
    int dt_auto;
    int dense;     /* --dense: step every grain (no sleeping grains) */
    double settle; /* --settle: t_end - t0 in tau */
    int law;       /* LAW_HERTZ, LAW_TSUJI or LAW_KK */
    double e, A;   /* --e (tsuji's restitution), --A (kk's constant, s) */
    int protocol;  /* PROTOCOL_CONVERGED or PROTOCOL_PAPER */
    size_t n_out;  /* converged: output chain grains at the first try */
    double cap;    /* converged: longest run after t0, tau */
    int fast;      /* --fast: method and step from the library's advice */
    int dt_given, integrator_given; /* --dt, --integrator on the command line */
    int settle_given, converged_given; /* --settle; --cap, --n-out or --final-state */
    int final_state; /* --final-state */
} args;

enum { PROTOCOL_CONVERGED, PROTOCOL_PAPER };

enum { LAW_HERTZ, LAW_TSUJI, LAW_KK };
static const char *const law_names[] = {"hertz", "tsuji", "kk"};

/* The contacts' law: Hertz with k, or a damped law with the same elastic
 * part (Tsuji's m_eff is half a grain's mass: every pair of the Y is of
 * equal grains). */
static int make_law(const args *a, grn_force_law *law)
{
    const grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    if (a->law == LAW_TSUJI)
        return grn_force_law_tsuji_restitution(a->k, a->e, 0.5 * yo.mass, law);
    if (a->law == LAW_KK)
        return grn_force_law_kuwabara_kono(a->k, a->A, law);
    return grn_force_law_hertz(a->k, law);
}

/* ---- argument parsing ------------------------------------------------------------ */

static void print_help(void)
{
    printf("usage: " PROG " [--alpha DEG | --sweep FROM:TO:STEP] [--direction plus|minus|both|single]\n"
           "              [--model axial|planar|auto] [--dt S|auto] [--integrator NAME] [--n N]\n"
           "              [--vimp V] [--k K] [--law hertz|tsuji|kk] [--e E] [--A SECONDS]\n"
           "              [--protocol converged|paper] [--cap TAU] [--n-out N] [--fast]\n"
           "              [--settle TAU] [--threads N] [--shard K/N] [--dense]\n"
           "              [--csv] [--trace FILE] [--junction-trace FILE]\n"
           "Solitary waves through the symmetric Y-shaped granular chain, against the quasi-particle theory.\n"
           "\n"
           "Measures, on the Y of Liu et al. for each branch angle and direction, how the\n"
           "incident wave's energy divides between the chains, beside the quasi-particle\n"
           "theory. Without options: alpha = 30..85 step 5, both directions, the converged\n"
           "protocol (docs/transmission.md: each run until the partition is steady to 1e-5 of\n"
           "E^I over 10 tau, chains long enough that nothing returns, the planar model), the\n"
           "paper's grains (v_imp = 1 m/s, k = 1.58e11 N/m^1.5, velocity Verlet, dt = 1e-9 s).\n"
           "--protocol paper: the paper's protocol (docs/yjunction.md: N = 50 grains per chain,\n"
           "energies 75 tau after t0, model auto).\n"
           "\n");
    printf("Options:\n"
           "  --alpha DEG            one branch angle, degrees, 30 <= DEG < 90\n"
           "  --sweep FROM:TO:STEP   the angles FROM, FROM + STEP, ... up to TO, degrees\n"
           "                         (default 30:85:5)\n"
           "  --direction DIR        plus (both branches struck, the wave runs into the main\n"
           "                         chain), minus (the main chain struck), both (default) or\n"
           "                         single (the top branch struck alone)\n"
           "  --model M              axial, planar or auto (default: axial while its\n"
           "                         linearisation error stays below 1e-3, else planar)\n"
           "  --dt S|auto            time step, s (default 1e-9); auto: the step the library\n"
           "                         advises for an error of %g in gT\n"
           "  --integrator NAME      the time integrator (default verlet); a wrong name lists them\n"
           "  --n N                  grains per chain, %d (the protocol's 40 leading grains plus\n"
           "                         the striker) to %d (default 50)\n"
           "  --vimp V               impact speed, m/s, > 0 (default 1)\n"
           "  --k K                  Hertz constant, N/m^1.5, > 0 (default 1.58e11)\n"
           "  --law LAW              contact law: hertz (default), tsuji or kk (Kuwabara-Kono),\n"
           "                         damped laws of the same elastic part (docs/physics.md)\n"
           "  --e E                  tsuji: the restitution coefficient, 0 < E <= 1 (default 0.9)\n"
           "  --A SECONDS            kk: the dissipative constant A, s, >= 0 (default 1e-7)\n"
           "  --protocol P           converged (default) or paper (above)\n"
           "  --cap TAU              converged: the longest run after t0, in tau, > 10 (default\n"
           "                         2000); a row not settled by then is marked\n"
           "  --n-out N              converged: output chain grains at the first try, 2 to 25600\n"
           "                         (default 100; --n sets the incident chains'); a run that\n"
           "                         reaches a far end is repeated with chains 4 times longer\n"
           "  --final-state          converged: after the table, the displacements and velocities\n"
           "                         of J0, MC 1, TBC 1 and BBC 1 when each run ended\n"
           "  --fast                 converged: the method and step the library advises for an\n"
           "                         error of 5e-6 in gT (the header names them)\n"
           "  --settle TAU           paper: measure the energies TAU time units tau after t0, > %g\n"
           "                         (the drift window; default %g); longer windows need longer\n"
           "                         chains (--n) before waves return\n"
           "  --threads N            paper: measure N runs at once, 1 to %u (default 1)\n"
           "  --shard K/N            run only the K-th of N equal slices of the runs (with --csv\n"
           "                         only slice 1 prints the header, so the slices' outputs\n"
           "                         concatenate into the whole table)\n"
           "  --dense                step every grain instead of letting grains at rest sleep\n"
           "                         (the same numbers to round-off, slower)\n"
           "  --csv                  print CSV, one row per run (columns: docs/yjunction.md)\n"
           "  --trace FILE           paper: write the velocities of TBC 15, BBC 15 and MC 15\n"
           "                         against time\n"
           "  --junction-trace FILE  paper: write the displacements of the junction grain and its\n"
           "                         neighbours against time, and the gaps opening and closing\n"
           "  -h, --help             print this help and exit\n",
           AUTO_TARGET, MIN_GRAINS, MAX_GRAINS, GRN_SCENE_DRIFT_TAU, GRN_SCENE_SETTLE_TAU,
           GRN_SWEEP_MAX_THREADS);
    printf("\n"
           "Table:\n"
           "  alpha                  branch angle to the main chain's axis, degrees\n"
           "  gT, gR, gJ             fractions of the incident energy E^I transmitted into the\n"
           "                         output chains, reflected into the struck chains and left\n"
           "                         in the junction grain (* after gT: not settled; ! after gT:\n"
           "                         an energy error above the table's accuracy of 1e-5)\n"
           "  th, theory             the quasi-particle theory's value (n/a where it has none:\n"
           "                         the single scene)\n"
           "  gT-/gT+, eta           the rectification: the ratio of the two directions'\n"
           "                         transmissions and eta = (gT- - gT+) / (gT- + gT+)\n"
           "  E_MC/E^I, ...          energy of each chain over E^I\n"
           "  gD                     damped laws: 1 - gT - gR - gJ, the energy dissipated while\n"
           "                         the partition was measured (the striker's tail included)\n"
           "  model                  the geometric model the numbers come from\n"
           "  MC, TBC, BBC           main chain, top and bottom branch chains\n"
           "\n" CLI_HELP_EXIT_STATUS
           "  3   the table was printed, but a row is flagged: its energy error exceeds the\n"
           "      table's accuracy (1e-5; '!' after gT), or a converged row did not settle\n"
           "      ('*' after gT)\n");
}

static int alpha_in_range(double a)
{
    return a >= GRN_YJUNCTION_ALPHA_MIN_DEG && a < GRN_YJUNCTION_ALPHA_MAX_DEG;
}

static int parse_alpha(const char *s, args *a)
{
    double x;
    if (cli_number(s, &x) != 0 || !alpha_in_range(x))
        return cli_bad_value(PROG, "--alpha", s,
                             "the branch angle must be a number of degrees, 30 <= DEG < 90 "
                             "(below 30 the first grains of the two branches overlap)");
    a->alpha_from = a->alpha_to = x;
    a->alpha_step = 1.0;
    return 0;
}

/* FROM:TO:STEP into v[3]; 0, or -1. */
static int split_sweep(const char *s, double v[3])
{
    char buf[256];
    if (strlen(s) >= sizeof buf)
        return -1;
    strcpy(buf, s);
    char *p = buf;
    for (int k = 0; k < 3; k++) {
        char *colon = strchr(p, ':');
        if ((k < 2) != (colon != NULL))
            return -1;
        if (colon)
            *colon = '\0';
        if (cli_number(p, &v[k]) != 0)
            return -1;
        p = colon ? colon + 1 : p;
    }
    return 0;
}

static int parse_sweep(const char *s, args *a)
{
    double v[3];
    if (split_sweep(s, v) != 0 || !alpha_in_range(v[0]) || !alpha_in_range(v[1]) ||
        v[1] < v[0] || !(v[2] > 0.0) || (v[1] - v[0]) / v[2] >= MAX_ANGLES)
        return cli_bad_value(PROG, "--sweep", s,
                             "needs FROM:TO:STEP, degrees, with 30 <= FROM <= TO < 90, STEP > 0 "
                             "and at most 10000 angles");
    a->alpha_from = v[0];
    a->alpha_to = v[1];
    a->alpha_step = v[2];
    return 0;
}

static int parse_direction(const char *s, unsigned *dirs)
{
    static const struct {
        const char *name;
        unsigned dirs;
    } table[] = {{"plus", DIR_PLUS}, {"minus", DIR_MINUS}, {"both", DIR_PLUS | DIR_MINUS},
                 {"single", DIR_SINGLE}};
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++)
        if (strcmp(s, table[k].name) == 0) {
            *dirs = table[k].dirs;
            return 0;
        }
    return cli_bad_value(PROG, "--direction", s, "must be plus, minus, both or single");
}

/* K/N with 1 <= K <= N <= 3 MAX_ANGLES. */
static int parse_shard(const char *s, args *a)
{
    const char *slash = strchr(s, '/');
    char k_text[32];
    double k, n;
    if (!slash || (size_t)(slash - s) >= sizeof k_text)
        return cli_bad_value(PROG, "--shard", s, "needs K/N, whole numbers with 1 <= K <= N <= 30000");
    memcpy(k_text, s, (size_t)(slash - s));
    k_text[slash - s] = '\0';
    if (cli_whole(slash + 1, 1, MAX_ANGLES * 3, &n) != 0 || cli_whole(k_text, 1, n, &k) != 0)
        return cli_bad_value(PROG, "--shard", s, "needs K/N, whole numbers with 1 <= K <= N <= 30000");
    a->shard_k = (size_t)k;
    a->shard_n = (size_t)n;
    return 0;
}

static int parse_integrator(const char *s, args *a)
{
    if (grn_integrator_find(s, &a->integrator) == GRN_OK)
        return 0;
    char rule[512] = "not a registered integrator; they are:";
    for (size_t i = 0; i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *t;
        size_t used = strlen(rule);
        if (grn_integrator_type_at(i, &t) == GRN_OK)
            snprintf(rule + used, sizeof rule - used, " %s", t->name);
    }
    return cli_bad_value(PROG, "--integrator", s, rule);
}

/* A number > 0 for opt; rule says what it is. */
static int parse_positive(const char *opt, const char *s, const char *rule, double *out)
{
    return cli_positive(s, out) == 0 ? 0 : cli_bad_value(PROG, opt, s, rule);
}

static int parse_settle(const char *s, args *a)
{
    if (cli_number(s, &a->settle) == 0 && a->settle > GRN_SCENE_DRIFT_TAU)
        return 0;
    char rule[128];
    snprintf(rule, sizeof rule,
             "the settle time must be a number of time units tau above the %g tau of the "
             "drift window", GRN_SCENE_DRIFT_TAU);
    return cli_bad_value(PROG, "--settle", s, rule);
}

static int parse_count(const char *opt, const char *s, double lo, double hi, const char *rule,
                       double *out)
{
    return cli_whole(s, lo, hi, out) == 0 ? 0 : cli_bad_value(PROG, opt, s, rule);
}

/* One option with its value; returns 0, or the exit status. */
static int parse_valued(const char *opt, const char *val, args *a, int *have_angle)
{
    double x = 0.0;
    int rc;
    if (strcmp(opt, "--alpha") == 0 || strcmp(opt, "--sweep") == 0) {
        if ((*have_angle)++)
            return cli_bad_value(PROG, opt, val, "give one of --alpha and --sweep, once");
        return opt[2] == 'a' ? parse_alpha(val, a) : parse_sweep(val, a);
    }
    if (strcmp(opt, "--direction") == 0)
        return parse_direction(val, &a->directions);
    if (strcmp(opt, "--model") == 0)
        return grn_scene_model_find(val, &a->model) == GRN_OK
                   ? 0
                   : cli_bad_value(PROG, opt, val, "must be axial, planar or auto");
    if (strcmp(opt, "--integrator") == 0) {
        a->integrator_given = 1;
        return parse_integrator(val, a);
    }
    if (strcmp(opt, "--n") == 0) {
        char rule[160];
        snprintf(rule, sizeof rule,
                 "grains per chain must be a whole number from %d (the protocol's 40 leading "
                 "grains plus the striker) to %d", MIN_GRAINS, MAX_GRAINS);
        rc = parse_count(opt, val, MIN_GRAINS, MAX_GRAINS, rule, &x);
        if (rc == 0)
            a->n = (size_t)x;
        return rc;
    }
    if (strcmp(opt, "--dt") == 0) {
        a->dt_given = 1;
        a->dt_auto = strcmp(val, "auto") == 0;
        return a->dt_auto ? 0
                          : parse_positive(opt, val, "the time step must be a number of seconds "
                                                     "> 0, or auto", &a->dt);
    }
    if (strcmp(opt, "--settle") == 0) {
        a->settle_given = 1;
        return parse_settle(val, a);
    }
    if (strcmp(opt, "--vimp") == 0)
        return parse_positive(opt, val, "the impact speed must be a number of m/s > 0", &a->vimp);
    if (strcmp(opt, "--k") == 0)
        return parse_positive(opt, val, "the Hertz constant must be a number of N/m^1.5 > 0",
                              &a->k);
    if (strcmp(opt, "--law") == 0) {
        for (int k = 0; k < 3; k++)
            if (strcmp(val, law_names[k]) == 0) {
                a->law = k;
                return 0;
            }
        return cli_bad_value(PROG, opt, val, "the law must be hertz, tsuji or kk");
    }
    if (strcmp(opt, "--e") == 0) {
        if (cli_number(val, &x) != 0 || !(x > 0.0 && x <= 1.0))
            return cli_bad_value(PROG, opt, val, "a restitution coefficient must be in (0, 1]");
        a->e = x;
        return 0;
    }
    if (strcmp(opt, "--A") == 0) {
        if (cli_number(val, &x) != 0 || x < 0.0)
            return cli_bad_value(PROG, opt, val, "the constant A must be a number of s >= 0");
        a->A = x;
        return 0;
    }
    if (strcmp(opt, "--threads") == 0) {
        rc = parse_count(opt, val, 1, GRN_SWEEP_MAX_THREADS,
                         "the thread count must be a whole number from 1 to 256", &x);
        if (rc == 0)
            a->threads = (unsigned)x;
        return rc;
    }
    if (strcmp(opt, "--shard") == 0)
        return parse_shard(val, a);
    if (strcmp(opt, "--protocol") == 0) {
        if (strcmp(val, "converged") == 0 || strcmp(val, "paper") == 0) {
            a->protocol = val[0] == 'p' ? PROTOCOL_PAPER : PROTOCOL_CONVERGED;
            return 0;
        }
        return cli_bad_value(PROG, opt, val, "the protocol must be converged or paper");
    }
    if (strcmp(opt, "--n-out") == 0 || strcmp(opt, "--cap") == 0)
        a->converged_given = 1;
    if (strcmp(opt, "--n-out") == 0) {
        rc = parse_count(opt, val, 2, CONVERGED_N_MAX,
                         "output chain grains must be a whole number from 2 to 25600", &x);
        if (rc == 0)
            a->n_out = (size_t)x;
        return rc;
    }
    if (strcmp(opt, "--cap") == 0) {
        if (cli_number(val, &x) != 0 || !(x > GRN_TRANSMISSION_WINDOW_TAU) || !isfinite(x))
            return cli_bad_value(PROG, opt, val,
                                 "the cap must be a number of time units tau above the 10 tau "
                                 "of the settling window");
        a->cap = x;
        return 0;
    }
    /* --trace, --junction-trace */
    if (val[0] == '\0')
        return cli_bad_value(PROG, opt, val, "needs a file name");
    *(opt[2] == 't' ? &a->trace : &a->junction_trace) = val;
    return 0;
}

/* --dt auto: the integrator's step for AUTO_TARGET in gamma_T at the Y's time unit. */
static int advised_step(args *a)
{
    const grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    grn_force_law law;
    double tau;
    int rc = grn_force_law_hertz(a->k, &law);
    if (rc == GRN_OK)
        rc = grn_stepsize_tau(&law, yo.mass, a->vimp, &tau);
    if (rc == GRN_OK)
        rc = grn_stepsize_advise(a->integrator, GRN_STEPSIZE_TRANSMISSION, tau, AUTO_TARGET,
                                 &a->dt);
    if (rc == GRN_OK)
        return 0;
    char rule[160];
    snprintf(rule, sizeof rule, "the library has no step-size advice for %s (%s)",
             a->integrator->name,
             rc == GRN_EUNSUPPORTED ? "an adaptive method chooses its own step" : grn_strerror(rc));
    return cli_bad_value(PROG, "--dt", "auto", rule);
}

/* Force evaluations per step of a fixed-step method, counted on two grains
 * in contact. */
static double evals_per_step(const grn_integrator_type *type)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = 2;
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.integrator = type;
    so.sleep = 0;
    grn_integrator_stats st = {0, 0, 0};
    int rc = grn_network_create(&net);
    if (rc == GRN_OK)
        rc = grn_chain_add(net, &spec, NULL);
    if (rc == GRN_OK)
        rc = grn_sim_create(&sim, net, &so);
    if (rc == GRN_OK)
        rc = grn_sim_strike_chain(sim, 0, 1.0);
    if (rc == GRN_OK)
        rc = grn_sim_step(sim, 16);
    if (rc == GRN_OK)
        rc = grn_sim_stats(sim, &st);
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return rc == GRN_OK && st.steps > 0 ? (double)st.force_evals / (double)st.steps : INFINITY;
}

/* --fast: of the fixed-step methods that let grains sleep (long chains stay
 * cheap) and have the library's advice, the one
 * with the fewest force evaluations per unit time at the step it advises
 * for FAST_TARGET in gamma_T and CLAIMED_ACCURACY / 10 in the energy. */
static int fast_choice(args *a)
{
    const grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    grn_force_law law;
    double tau, best_cost = INFINITY;
    int rc = grn_force_law_hertz(a->k, &law);
    if (rc == GRN_OK)
        rc = grn_stepsize_tau(&law, yo.mass, a->vimp, &tau);
    for (size_t i = 0; rc == GRN_OK && i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *t;
        double dt_gamma, dt_energy;
        if (grn_integrator_type_at(i, &t) != GRN_OK || (t->flags & GRN_INTEGRATOR_ADAPTIVE) ||
            !(t->flags & GRN_INTEGRATOR_SPARSE) ||
            grn_stepsize_advise(t, GRN_STEPSIZE_TRANSMISSION, tau, FAST_TARGET, &dt_gamma) != GRN_OK ||
            grn_stepsize_advise(t, GRN_STEPSIZE_ENERGY, tau, 0.1 * CLAIMED_ACCURACY, &dt_energy) !=
                GRN_OK)
            continue;
        const double dt = fmin(dt_gamma, dt_energy), cost = evals_per_step(t) / dt;
        if (cost < best_cost) {
            best_cost = cost;
            a->integrator = t;
            a->dt = dt;
        }
    }
    if (rc == GRN_OK && isfinite(best_cost))
        return 0;
    return cli_bad_value(PROG, "--fast", "", "the library has no step-size advice for this scene");
}

/* What the options that take a value (parse_valued()) need, or NULL for
 * any other argument. */
static const char *value_needed(const char *opt)
{
    static const struct {
        const char *opt, *value;
    } valued[] = {{"--alpha", "a branch angle in degrees, 30 <= DEG < 90"},
                  {"--sweep", "FROM:TO:STEP in degrees"},
                  {"--direction", "plus, minus, both or single"},
                  {"--model", "axial, planar or auto"},
                  {"--integrator", "the name of an integrator"},
                  {"--n", "a number of grains per chain"},
                  {"--dt", "a time step in seconds, or auto"},
                  {"--settle", "a number of time units tau"},
                  {"--vimp", "an impact speed in m/s"},
                  {"--k", "a Hertz constant in N/m^1.5"},
                  {"--law", "hertz, tsuji or kk"},
                  {"--e", "a restitution coefficient in (0, 1]"},
                  {"--A", "a time in seconds >= 0"},
                  {"--threads", "a number of threads"},
                  {"--shard", "K/N"},
                  {"--protocol", "converged or paper"},
                  {"--n-out", "a number of grains per output chain"},
                  {"--cap", "a number of time units tau"},
                  {"--trace", "a file name"},
                  {"--junction-trace", "a file name"}};
    for (size_t k = 0; k < sizeof valued / sizeof valued[0]; k++)
        if (strcmp(opt, valued[k].opt) == 0)
            return valued[k].value;
    return NULL;
}

/* 0 to run, -1 after --help, else the exit status. */
static int parse_args(int argc, char **argv, args *a)
{
    int have_angle = 0;
    for (int i = 1; i < argc; i++) {
        const char *opt = argv[i];
        if (strcmp(opt, "--csv") == 0) {
            a->csv = 1;
            continue;
        }
        if (strcmp(opt, "--dense") == 0) {
            a->dense = 1;
            continue;
        }
        if (strcmp(opt, "--fast") == 0) {
            a->fast = 1;
            continue;
        }
        if (strcmp(opt, "--final-state") == 0) {
            a->final_state = a->converged_given = 1;
            continue;
        }
        if (cli_is_help(opt)) {
            print_help();
            return -1;
        }
        const char *needed = value_needed(opt);
        if (!needed)
            return cli_unknown(PROG, opt);
        if (i + 1 >= argc)
            return cli_missing_value(PROG, opt, needed);
        int rc = parse_valued(opt, argv[++i], a, &have_angle);
        if (rc != 0)
            return rc;
    }
    if (a->settle_given && a->protocol != PROTOCOL_PAPER)
        return cli_bad_value(PROG, "--settle", "",
                             "the fixed window belongs to the paper's protocol: give --protocol "
                             "paper (the converged protocol settles on its own, --cap bounds it)");
    if (a->protocol == PROTOCOL_CONVERGED && (a->trace || a->junction_trace || a->threads > 1))
        return cli_bad_value(PROG, a->trace ? "--trace" : a->junction_trace ? "--junction-trace"
                                                                              : "--threads",
                             "", "traces and threads belong to the paper's protocol: give "
                                 "--protocol paper");
    if (a->converged_given && a->protocol == PROTOCOL_PAPER)
        return cli_bad_value(PROG, "--protocol", "paper",
                             "--cap, --n-out and --final-state belong to the converged protocol");
    if (a->fast && (a->dt_given || a->integrator_given || a->protocol == PROTOCOL_PAPER))
        return cli_bad_value(PROG, "--fast", "",
                             "--fast chooses the method and the step of the converged protocol: "
                             "give it without --dt, --integrator and --protocol paper");
    if (a->fast)
        return fast_choice(a);
    return a->dt_auto ? advised_step(a) : 0;
}

/* ---- runs ------------------------------------------------------------------------------ */

typedef struct row {
    double alpha;
    grn_yjunction_scene scene;
    grn_scene_result r;
    double gamma_t_theory, gamma_r_theory; /* NaN for the single-branch scene */
    /* the converged protocol: its verdict, and the chains it needed */
    int settled;
    unsigned reasons;
    double t_end_tau;
    size_t n_incident, n_output;
    int converged; /* 1: measured by the converged protocol */
    /* converged: displacement (over d) and velocity (m/s) at t_end of J0, MC 1,
     * TBC 1 and BBC 1 (--final-state) */
    double final_u[4][2], final_v[4][2];
} row;

static int fail_run(const char *what, double alpha, grn_yjunction_scene scene, int rc,
                    const char *msg)
{
    fprintf(stderr, PROG ": alpha %g, %s: %s failed: %s (%s)%s%s\n", alpha,
            grn_yjunction_scene_name(scene), what, grn_strerror(rc), grn_status_name(rc),
            msg && *msg ? ": " : "", msg ? msg : "");
    return CLI_EXIT_FAILED;
}

/* What reading a failure needs beside the library's message: how the grains
 * it names are numbered, and the time step against the integrator's
 * stability limit and the step the library advises. */
static void explain_failure(const args *a, const grn_yjunction_layout *y)
{
    static const char *const names[GRN_YJUNCTION_CHAINS] = {"MC", "TBC", "BBC"};
    fprintf(stderr, PROG ":   grains are numbered 0 (the junction grain)");
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++)
        fprintf(stderr, ", %zu-%zu (%s 1-%zu)", y->first[c], y->first[c] + y->n[c] - 1, names[c],
                y->n[c]);
    fprintf(stderr, "\n");
    double tau, x, advised;
    if (grn_scene_tau(y, a->vimp, &tau) != GRN_OK)
        return;
    fprintf(stderr, PROG ":   dt = %g s is %.3g tau (tau = %.4g s)", a->dt, a->dt / tau, tau);
    if (grn_stepsize_stable_limit(a->integrator, &x) == GRN_OK)
        fprintf(stderr, "; %s is stable up to %.3g tau = %.3g s", a->integrator->name, x,
                x * tau);
    if (grn_stepsize_advise(a->integrator, GRN_STEPSIZE_TRANSMISSION, tau, AUTO_TARGET,
                            &advised) == GRN_OK)
        fprintf(stderr, ";\n" PROG ":   for an error of %g in gT the library advises dt = %.3g s "
                        "(--dt auto)", AUTO_TARGET, advised);
    fprintf(stderr, "\n");
}

static void theory(double alpha, grn_yjunction_scene scene, row *w)
{
    grn_quasiparticle_result q;
    double rad;
    w->gamma_t_theory = w->gamma_r_theory = NAN;
    if (scene == GRN_YJUNCTION_SINGLE || grn_quasiparticle_deg_to_rad(alpha, &rad) != GRN_OK ||
        grn_quasiparticle_evaluate(rad, NULL, &q) != GRN_OK)
        return;
    w->gamma_t_theory = scene == GRN_YJUNCTION_PLUS ? q.gamma_t_plus : q.gamma_t_minus;
    w->gamma_r_theory = scene == GRN_YJUNCTION_PLUS ? q.gamma_r_plus : q.gamma_r_minus;
}

static grn_scene_options scene_options(const args *a, grn_yjunction_scene scene)
{
    grn_scene_options so = GRN_SCENE_OPTIONS_INIT;
    so.scene = scene;
    so.model = a->model;
    so.dt = a->dt;
    so.vimp = a->vimp;
    so.settle_tau = a->settle;
    so.integrator = a->integrator;
    so.sleep = !a->dense;
    return so;
}

/* Sign that turns a chain grain's axis coordinate into "along the wave's travel". */
static double travel_sign(const grn_yjunction_roles *roles, grn_yjunction_chain c)
{
    for (size_t k = 0; k < roles->n_incident; k++)
        if (roles->incident[k] == c)
            return -1.0;
    return 1.0;
}

static const struct {
    grn_yjunction_chain chain;
    size_t i;
} junction_grains[] = {{GRN_YJUNCTION_MC, 0},  {GRN_YJUNCTION_MC, 1},  {GRN_YJUNCTION_MC, 2},
                       {GRN_YJUNCTION_TBC, 1}, {GRN_YJUNCTION_TBC, 2}, {GRN_YJUNCTION_BBC, 1},
                       {GRN_YJUNCTION_BBC, 2}};
#define N_JGRAINS (sizeof junction_grains / sizeof junction_grains[0])
static const grn_yjunction_chain trace_chains[] = {GRN_YJUNCTION_TBC, GRN_YJUNCTION_BBC,
                                                   GRN_YJUNCTION_MC};
#define N_TRACE (sizeof trace_chains / sizeof trace_chains[0])

/* Neighbour pairs whose gaps the junction trace reports (indices into junction_grains). */
static const size_t gap_pairs[][2] = {{0, 1}, {1, 2}, {0, 3}, {3, 4}, {0, 5}, {5, 6}};
#define N_GAPS (sizeof gap_pairs / sizeof gap_pairs[0])

static const char *jgrain_label(size_t k)
{
    static const char *const labels[N_JGRAINS] = {"J0",   "MC1",  "MC2", "TBC1",
                                                  "TBC2", "BBC1", "BBC2"};
    return labels[k];
}

static double axis_component(const double v[2], const double axis[2], double sign)
{
    return sign * (v[0] * axis[0] + v[1] * axis[1]) + 0.0; /* + 0.0: no "-0" */
}

static void write_block_header(FILE *f, const row *w, const char *columns)
{
    fprintf(f, "# alpha_deg %g direction %s model %s tau_s %.6e t0_s %.6e\n", w->alpha,
            grn_yjunction_scene_name(w->scene), w->r.model == GRN_MODEL_AXIAL ? "axial" : "planar",
            w->r.tau, w->r.t0);
    fprintf(f, "%s\n", columns);
}

static void write_velocity_trace(FILE *f, const row *w, const grn_probe *p, const grn_network *net,
                                 const grn_yjunction_layout *y, const grn_yjunction_roles *roles)
{
    size_t ns;
    const double *t, *vel;
    grn_probe_trace_size(p, &ns, NULL);
    grn_probe_trace_data(p, &t, &vel, NULL);
    double axis[N_TRACE][2], sign[N_TRACE];
    for (size_t k = 0; k < N_TRACE; k++) {
        grn_chain_layout(net, y->chain[trace_chains[k]], NULL, axis[k]);
        sign[k] = travel_sign(roles, trace_chains[k]);
    }
    write_block_header(f, w, "t_s v_TBC15_m_s v_BBC15_m_s v_MC15_m_s");
    for (size_t s = 0; s < ns; s++) {
        fprintf(f, "%.9e", t[s]);
        for (size_t k = 0; k < N_TRACE; k++)
            fprintf(f, " %.9e", axis_component(vel + 2 * (s * N_TRACE + k), axis[k], sign[k]));
        fprintf(f, "\n");
    }
    fprintf(f, "\n\n");
}

/* Rest positions of the junction-trace grains. */
static void rest_positions(const grn_network *net, const size_t *grains, double pos[N_JGRAINS][2],
                           double *diameter)
{
    double radius = 0.0;
    for (size_t k = 0; k < N_JGRAINS; k++)
        grn_network_grain(net, grains[k], NULL, &radius, pos[k], NULL);
    *diameter = 2.0 * radius;
}

/* Overlap of junction-trace grains a and b at sample s. */
static double pair_overlap(double pos[N_JGRAINS][2], const double *disp, size_t s, size_t a,
                           size_t b, double d)
{
    const double *ua = disp + 2 * (s * N_JGRAINS + a), *ub = disp + 2 * (s * N_JGRAINS + b);
    return d - hypot(pos[b][0] + ub[0] - pos[a][0] - ua[0], pos[b][1] + ub[1] - pos[a][1] - ua[1]);
}

typedef struct gap_event {
    double t;
    size_t pair;
    int opens;
} gap_event;

static int by_time(const void *a, const void *b)
{
    double ta = ((const gap_event *)a)->t, tb = ((const gap_event *)b)->t;
    return (ta > tb) - (ta < tb);
}

/* Gap events: a contact opens when its overlap falls below -eps and closes
 * when it rises above +eps (eps a small fraction of the wave's overlap, so
 * that round-off around a bare touch is no event); times interpolated
 * between samples, listed in time order. */
static int write_gap_events(FILE *f, const row *w, const double *t, const double *disp, size_t ns,
                            double pos[N_JGRAINS][2], double d)
{
    const double eps = 1e-4 * w->r.z_wave;
    gap_event *ev = NULL;
    size_t n_ev = 0, cap = 0;
    for (size_t g = 0; g < N_GAPS; g++) {
        size_t a = gap_pairs[g][0], b = gap_pairs[g][1];
        int open = 0;
        double z_prev = pair_overlap(pos, disp, 0, a, b, d);
        for (size_t s = 1; s < ns; s++) {
            double z = pair_overlap(pos, disp, s, a, b, d);
            if (open ? z > eps : z < -eps) {
                double level = open ? eps : -eps;
                if (n_ev == cap) {
                    cap = cap ? 2 * cap : 64;
                    gap_event *grown = realloc(ev, cap * sizeof *ev);
                    if (!grown) {
                        free(ev);
                        return -1;
                    }
                    ev = grown;
                }
                open = !open;
                ev[n_ev].t = t[s - 1] + (t[s] - t[s - 1]) * (z_prev - level) / (z_prev - z);
                ev[n_ev].pair = g;
                ev[n_ev++].opens = open;
            }
            z_prev = z;
        }
    }
    if (n_ev)
        qsort(ev, n_ev, sizeof *ev, by_time);
    for (size_t k = 0; k < n_ev; k++)
        fprintf(f, "# gap %s %s-%s t_s %.9e\n", ev[k].opens ? "opens " : "closes",
                jgrain_label(gap_pairs[ev[k].pair][0]), jgrain_label(gap_pairs[ev[k].pair][1]),
                ev[k].t);
    free(ev);
    return 0;
}

static int write_junction_trace(FILE *f, const row *w, const grn_probe *p, const grn_network *net,
                                 const grn_yjunction_layout *y, const grn_yjunction_roles *roles,
                                 const size_t *grains)
{
    size_t ns;
    const double *t, *disp;
    grn_probe_trace_size(p, &ns, NULL);
    grn_probe_trace_data(p, &t, NULL, &disp);
    double axis[N_JGRAINS][2], sign[N_JGRAINS], pos[N_JGRAINS][2], d;
    for (size_t k = 1; k < N_JGRAINS; k++) {
        grn_chain_layout(net, y->chain[junction_grains[k].chain], NULL, axis[k]);
        sign[k] = travel_sign(roles, junction_grains[k].chain);
    }
    rest_positions(net, grains, pos, &d);
    write_block_header(f, w, "t_s ux_J0_m uy_J0_m u_MC1_m u_MC2_m u_TBC1_m u_TBC2_m "
                             "u_BBC1_m u_BBC2_m");
    if (write_gap_events(f, w, t, disp, ns, pos, d) != 0)
        return GRN_ENOMEM;
    for (size_t s = 0; s < ns; s++) {
        const double *u = disp + 2 * s * N_JGRAINS;
        fprintf(f, "%.9e %.9e %.9e", t[s], u[0], u[1]);
        for (size_t k = 1; k < N_JGRAINS; k++)
            fprintf(f, " %.9e", axis_component(u + 2 * k, axis[k], sign[k]));
        fprintf(f, "\n");
    }
    fprintf(f, "\n\n");
    return GRN_OK;
}

typedef struct outputs {
    FILE *trace, *junction;
} outputs;

/* Run again in the model the measurement used, with trace probes attached. */
static int traced_run(const args *a, const grn_network *net, const grn_yjunction_layout *y,
                      row *w, const outputs *out)
{
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.model = w->r.model;
    so.dt = a->dt;
    so.integrator = a->integrator;
    so.sleep = !a->dense;
    grn_sim *sim = NULL;
    grn_probe *vp = NULL, *jp = NULL;
    grn_yjunction_roles roles;
    grn_yjunction_scene_roles(w->scene, &roles);
    size_t vg[N_TRACE], jg[N_JGRAINS];
    for (size_t k = 0; k < N_TRACE; k++)
        grn_yjunction_grain(y, trace_chains[k], TRACE_GRAIN, &vg[k]);
    for (size_t k = 0; k < N_JGRAINS; k++)
        grn_yjunction_grain(y, junction_grains[k].chain, junction_grains[k].i, &jg[k]);
    long long stride = llround(w->r.tau / (TRACE_PER_TAU * a->dt));
    stride = stride > 0 ? stride : 1;
    int rc = grn_sim_create(&sim, net, &so);
    if (rc == GRN_OK && out->trace)
        rc = grn_probe_trace_create(&vp, sim, N_TRACE, vg, (size_t)stride);
    if (rc == GRN_OK && out->junction)
        rc = grn_probe_trace_create(&jp, sim, N_JGRAINS, jg, (size_t)stride);
    grn_scene_options opts = scene_options(a, w->scene);
    grn_scene_result r = GRN_SCENE_RESULT_INIT;
    if (rc == GRN_OK)
        rc = grn_scene_measure_sim(sim, y, &opts, &r);
    if (rc == GRN_OK && vp)
        write_velocity_trace(out->trace, w, vp, net, y, &roles);
    if (rc == GRN_OK && jp)
        rc = write_junction_trace(out->junction, w, jp, net, y, &roles, jg);
    if (rc != GRN_OK) {
        fail_run("the traced run", w->alpha, w->scene, rc, sim ? grn_sim_last_error(sim) : NULL);
        explain_failure(a, y);
    }
    grn_sim_destroy(sim); /* destroys the probes too */
    return rc == GRN_OK ? 0 : 1;
}

static int build_y(const args *a, double alpha, grn_network **net, grn_yjunction_layout *y)
{
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = alpha;
    yo.n_main = yo.n_branch = a->n;
    int rc = make_law(a, &yo.law);
    if (rc == GRN_OK)
        rc = grn_network_create(net);
    if (rc == GRN_OK)
        rc = grn_yjunction_add(*net, &yo, y);
    if (rc != GRN_OK) {
        fprintf(stderr, PROG ": alpha %g: building the Y: %s: %s\n", alpha, grn_strerror(rc),
                *net ? grn_network_last_error(*net) : "");
        return 1;
    }
    return 0;
}

/* Measure one row on its own Y, a failure reported with its details; then,
 * with out, rerun it with the trace probes. */
static int measure_row(const args *a, row *w, const outputs *out)
{
    grn_network *net = NULL;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    int status = build_y(a, w->alpha, &net, &y);
    if (status == 0) {
        grn_scene_options so = scene_options(a, w->scene);
        char msg[256];
        int rc = grn_scene_measure(net, &y, &so, &w->r, msg, sizeof msg);
        if (rc != GRN_OK) {
            status = fail_run("the measurement", w->alpha, w->scene, rc, msg);
            explain_failure(a, &y);
        } else if (out)
            status = traced_run(a, net, &y, w, out);
    }
    grn_network_destroy(net);
    return status;
}

/* ---- the converged protocol (transmission.h) -------------------------------------------- */


/* The model of a converged run: planar (exact) unless axial is asked for. */
static grn_model converged_model(const args *a)
{
    return a->model == GRN_SCENE_MODEL_AXIAL ? GRN_MODEL_AXIAL : GRN_MODEL_PLANAR;
}

static int build_y_sized(const args *a, double alpha, size_t n_main, size_t n_branch,
                         grn_network **net, grn_yjunction_layout *y)
{
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = alpha;
    yo.n_main = n_main;
    yo.n_branch = n_branch;
    int rc = make_law(a, &yo.law);
    if (rc == GRN_OK)
        rc = grn_network_create(net);
    if (rc == GRN_OK)
        rc = grn_yjunction_add(*net, &yo, y);
    if (rc != GRN_OK)
        fprintf(stderr, PROG ": alpha %g: building the Y: %s: %s\n", alpha, grn_strerror(rc),
                *net ? grn_network_last_error(*net) : "");
    return rc;
}

/* The transmission options of a Y's scene: its incident chains, its output
 * chains as ports and grain 0 as the junction. */
static grn_transmission_options converged_options(const args *a, const grn_yjunction_layout *y,
                                                  grn_yjunction_scene scene)
{
    grn_yjunction_roles roles;
    grn_yjunction_scene_roles(scene, &roles);
    grn_transmission_options to = GRN_TRANSMISSION_OPTIONS_INIT;
    to.n_incident = roles.n_incident;
    for (size_t k = 0; k < roles.n_incident; k++)
        to.incident[k] = y->chain[roles.incident[k]];
    to.n_ports = roles.n_output;
    for (size_t k = 0; k < roles.n_output; k++)
        to.port[k] = y->region[roles.output[k]];
    to.junction_region = y->junction_region;
    to.vimp = a->vimp;
    to.cap_tau = a->cap;
    return to;
}

/* The scene result's fields the tables print, from a transmission result and
 * the simulation at its end. */
static void converged_fill(const args *a, grn_sim *sim, const grn_yjunction_layout *y,
                           const grn_transmission_result *t, row *w)
{
    grn_yjunction_roles roles;
    grn_yjunction_scene_roles(w->scene, &roles);
    grn_scene_result *r = &w->r;
    r->scene = w->scene;
    grn_sim_model(sim, &r->model);
    r->gamma_t = t->gamma_t;
    r->gamma_r = t->gamma_r;
    r->gamma_j = t->gamma_j;
    r->e_incident = t->e_incident;
    r->e_striker = 0.0;
    for (size_t k = 0; k < roles.n_incident; k++)
        r->e_striker += 0.5 * y->mass[roles.incident[k]] * a->vimp * a->vimp;
    r->leading_fraction = t->e_incident / r->e_striker;
    for (int c = 0; c < GRN_YJUNCTION_CHAINS; c++)
        grn_probe_region_energy(sim, y->region[c], &r->e_chain[c]);
    r->e_junction = t->gamma_j * t->e_incident;
    r->energy_error = t->energy_error;
    grn_sim_junction_displacement(sim, &r->junction_disp_over_d);
    r->gamma_t_drift = t->drift;
    r->approaching_fraction = t->approaching_fraction;
    r->far_end_fraction = t->far_end_fraction;
    r->tail_exchange = t->tail_exchange;
    r->tau = t->tau;
    r->t0 = t->t0;
    r->t_end = t->t_end;
    r->steps += t->steps;
    r->cpu_s += t->cpu_s;
    r->runs++;
    const size_t grains[4] = {y->junction, y->first[GRN_YJUNCTION_MC], y->first[GRN_YJUNCTION_TBC],
                              y->first[GRN_YJUNCTION_BBC]};
    for (int k = 0; k < 4; k++) {
        grn_sim_displacement(sim, grains[k], w->final_u[k]);
        grn_sim_velocity(sim, grains[k], w->final_v[k]);
        w->final_u[k][0] /= y->diameter;
        w->final_u[k][1] /= y->diameter;
    }
    w->converged = 1;
    w->settled = t->settled;
    w->reasons = t->reasons;
    w->t_end_tau = t->t_end_tau;
}

/* One converged measurement on a Y with incident chains of n_in grains and
 * output chains of n_out. */
static int converged_once(const args *a, row *w, size_t n_in, size_t n_out)
{
    const int minus = w->scene == GRN_YJUNCTION_MINUS, plus = w->scene == GRN_YJUNCTION_PLUS;
    const size_t n_main = minus ? n_in : n_out, n_branch = plus ? n_in : n_out;
    grn_network *net = NULL;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_sim *sim = NULL;
    int rc = build_y_sized(a, w->alpha, n_main, n_branch, &net, &y);
    if (rc != GRN_OK) {
        grn_network_destroy(net);
        return CLI_EXIT_FAILED;
    }
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.model = converged_model(a);
    so.integrator = a->integrator;
    so.dt = a->dt;
    so.sleep = !a->dense;
    rc = grn_sim_create(&sim, net, &so);
    int status = 0;
    if (rc != GRN_OK)
        status = fail_run("creating the simulation", w->alpha, w->scene, rc, NULL);
    grn_transmission_options to = converged_options(a, &y, w->scene);
    grn_transmission_result t = GRN_TRANSMISSION_RESULT_INIT;
    if (status == 0 && (rc = grn_transmission_measure(sim, net, &to, &t)) != GRN_OK) {
        status = fail_run("the measurement", w->alpha, w->scene, rc, grn_sim_last_error(sim));
        explain_failure(a, &y);
    }
    if (status == 0) {
        converged_fill(a, sim, &y, &t, w);
        w->n_incident = n_in;
        w->n_output = n_out;
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    return status;
}

/* Converged: measure, and where a far end or the striker's tail spoiled the
 * run before it settled, make the chains concerned GROWTH times longer and
 * measure again (a wave needs about a tau per grain, so the next run may
 * go GROWTH times further). */
static int converged_row(const args *a, row *w)
{
    size_t n_in = a->n, n_out = a->n_out;
    w->r.steps = 0;
    w->r.cpu_s = 0.0;
    w->r.runs = 0;
    for (;;) {
        int status = converged_once(a, w, n_in, n_out);
        if (status != 0 || w->settled)
            return status;
        const int far = (w->reasons & GRN_TRANSMISSION_FAR_END) != 0;
        const int tail = (w->reasons & GRN_TRANSMISSION_TAIL) != 0;
        if ((!far && !tail) || (far && GROWTH * n_out > CONVERGED_N_MAX) ||
            (tail && GROWTH * n_in > CONVERGED_N_MAX))
            return 0;
        n_out = far ? GROWTH * n_out : n_out;
        n_in = tail ? GROWTH * n_in : n_in;
    }
}

/* ---- output ---------------------------------------------------------------------------- */

static const char *model_of(const row *w)
{
    return w->r.model == GRN_MODEL_AXIAL ? "axial" : "planar";
}

/* Damped laws: the share of E^I dissipated while the partition was
 * measured, 1 - gT - gR - gJ (the energy error, from the ledger, counts the
 * dissipation: it is the integrator's error alone). */
static double dissipated_share(const grn_scene_result *r)
{
    return 1.0 - r->gamma_t - r->gamma_r - r->gamma_j;
}

/* A '*' after gamma_T when it had not settled. */
static int unsettled(const grn_scene_result *r)
{
    return fabs(r->gamma_t_drift) > DRIFT_WARN || r->approaching_fraction > DRIFT_WARN;
}


static int row_unsettled(const row *w) { return w->converged ? !w->settled : unsettled(&w->r); }

/* The reasons a converged row is not settled, joined by ';' ("" if none;
 * "-" for the paper protocol, whose verdict has no reasons). */
static const char *reason_list(const row *w, char *buf, size_t size)
{
    snprintf(buf, size, "%s", w->converged ? "" : "-");
    for (unsigned bit = 1; w->converged && bit <= GRN_TRANSMISSION_ENERGY_ERROR; bit <<= 1)
        if (w->reasons & bit) {
            size_t used = strlen(buf);
            snprintf(buf + used, size - used, "%s%s", used ? ";" : "",
                     grn_transmission_reason_name(bit));
        }
    return buf;
}

static void print_csv(const args *a, const row *rows, size_t n)
{
    if (a->shard_k == 1)
        printf("alpha_deg,direction,model,integrator,dt_s,gamma_T,gamma_R,gamma_J,gamma_T_theory,"
               "leading_fraction,energy_error,junction_disp_over_d,steps,cpu_s%s,protocol,"
               "settled,reasons,t_end_tau,n_incident,n_output\n",
               a->law != LAW_HERTZ ? ",gamma_D" : "");
    for (size_t k = 0; k < n; k++) {
        const row *w = &rows[k];
        printf("%g,%s,%s,%s,%g,%.9f,%.9f,%.9f,%.9f,%.9f,%.3e,%.6e,%llu,%.4f", w->alpha,
               grn_yjunction_scene_name(w->scene), model_of(w), a->integrator->name, a->dt,
               w->r.gamma_t, w->r.gamma_r, w->r.gamma_j, w->gamma_t_theory,
               w->r.leading_fraction, w->r.energy_error, w->r.junction_disp_over_d,
               w->r.steps, w->r.cpu_s);
        if (a->law != LAW_HERTZ)
            printf(",%.9f", dissipated_share(&w->r));
        char reasons[128];
        printf(",%s,%d,%s,%.2f,%zu,%zu\n", w->converged ? "converged" : "paper",
               !row_unsettled(w), reason_list(w, reasons, sizeof reasons),
               w->converged ? w->t_end_tau : (w->r.t_end - w->r.t0) / w->r.tau,
               w->converged ? w->n_incident : a->n, w->converged ? w->n_output : a->n);
    }
}

static void print_header(const args *a, const row *first)
{
    printf("Solitary waves through the symmetric Y-shaped chain (quasi-particle theory beside)\n");
    if (a->protocol == PROTOCOL_CONVERGED)
        printf("  converged protocol: energies once the partition is steady to %g of E^I over %g "
               "tau\n  (at most %g tau after t0); incident chains of %zu grains, output chains "
               "of %zu, made 4 times\n  longer where a far end or the striker's tail is reached; d = 5.0 mm, "
               "m = 0.517 g,\n  k = %.4g N/m^1.5, v_imp = %g m/s\n",
               GRN_TRANSMISSION_TOLERANCE, GRN_TRANSMISSION_WINDOW_TAU, a->cap, a->n, a->n_out,
               a->k, a->vimp);
    else
        printf("  N = %zu grains per chain, d = 5.0 mm, m = 0.517 g, k = %.4g N/m^1.5, "
               "v_imp = %g m/s\n",
               a->n, a->k, a->vimp);
    if (a->law == LAW_TSUJI)
        printf("  damped contacts: Tsuji, restitution e = %g\n", a->e);
    else if (a->law == LAW_KK)
        printf("  damped contacts: Kuwabara-Kono, A = %g s\n", a->A);
    if (a->protocol == PROTOCOL_CONVERGED)
        printf("  integrator %s, dt = %g s%s, model %s; tau = %.4g us\n\n", a->integrator->name,
               a->dt, a->fast ? " (--fast: the library's advice)" : "",
               first->r.model == GRN_MODEL_AXIAL ? "axial" : "planar", first->r.tau * 1e6);
    else
        printf("  integrator %s, dt = %g s, model %s; tau = %.4g us, energies %g tau after t0 "
               "(paper protocol)\n\n",
               a->integrator->name, a->dt, grn_scene_model_name(a->model), first->r.tau * 1e6,
               a->settle);
}

static double eta_of(double tm, double tp) { return (tm - tp) / (tm + tp); }

/* Whether a row's energy error exceeds the accuracy the table claims. */
static int energy_flagged(const row *w) { return w->r.energy_error > CLAIMED_ACCURACY; }

/* After gamma_T: '!' for an energy error above the claimed accuracy, '*'
 * for a row that has not settled. */
static char settled_mark(const row *w)
{
    return energy_flagged(w) ? '!' : row_unsettled(w) ? '*' : ' ';
}

static void print_pair_table(const row *rows, size_t n)
{
    printf("       | \"+\": branches -> MC                            "
           "| \"-\": MC -> branches                            "
           "| gT-/gT+         | eta\n");
    printf(" alpha | gT       gT th   gR      gR th   gJ      model  "
           "| gT       gT th   gR      gR th   gJ      model  "
           "| sim     theory  | sim     theory\n");
    for (size_t k = 0; k + 1 < n; k += 2) {
        const row *p = &rows[k], *m = &rows[k + 1];
        printf(" %5g | %7.5f%c %7.5f %7.5f %7.5f %7.5f %-6s | %7.5f%c %7.5f %7.5f %7.5f %7.5f %-6s "
               "| %7.4f %7.4f | %7.4f %7.4f\n",
               p->alpha, p->r.gamma_t, settled_mark(p), p->gamma_t_theory, p->r.gamma_r,
               p->gamma_r_theory, p->r.gamma_j, model_of(p), m->r.gamma_t, settled_mark(m),
               m->gamma_t_theory, m->r.gamma_r, m->gamma_r_theory, m->r.gamma_j, model_of(m),
               m->r.gamma_t / p->r.gamma_t, m->gamma_t_theory / p->gamma_t_theory,
               eta_of(m->r.gamma_t, p->r.gamma_t), eta_of(m->gamma_t_theory, p->gamma_t_theory));
    }
}

/* A theory value in a field of width w with p decimals, or "n/a" where the
 * theory has none (the single scene). */
static const char *theory_cell(char *buf, size_t size, int w, int p, double x)
{
    if (isnan(x))
        snprintf(buf, size, "%*s", w, "n/a");
    else
        snprintf(buf, size, "%*.*f", w, p, x);
    return buf;
}

/* What the columns of the table above are. */
static void print_legend(int pairs, int any_na)
{
    printf("\n  alpha: branch angle to the main chain's axis, degrees. gT, gR, gJ: fractions of the\n"
           "  incident energy E^I transmitted into the output chains, reflected into the struck\n"
           "  chains and left in the junction grain (th: the quasi-particle theory's value;\n"
           "  * after gT: not settled, below; ! after gT: the energy error exceeds the table's\n"
           "  accuracy of 1e-5).");
    if (pairs)
        printf(" gT-/gT+ and eta = (gT- - gT+) / (gT- + gT+): the\n"
               "  rectification, simulated and in theory.");
    else
        printf(" E_MC/E^I, E_TBC/E^I, E_BBC/E^I: each chain's\n"
               "  energy over E^I.");
    if (any_na)
        printf(" n/a: the theory covers no single struck branch.");
    printf("\n  MC, TBC, BBC: main, top and bottom branch chains. model: the geometric model the\n"
           "  numbers come from.\n");
}

static void print_run_table(const row *rows, size_t n)
{
    printf(" alpha  direction  gT        gT th    gR       gR th    gJ        "
           "E_MC/E^I  E_TBC/E^I E_BBC/E^I  model\n");
    for (size_t k = 0; k < n; k++) {
        const row *w = &rows[k];
        double ei = w->r.e_incident;
        char gt_th[16], gr_th[16];
        printf(" %5g  %-9s %8.5f%c %s %8.5f %s %9.2e %9.5f %9.5f %9.5f  %s\n", w->alpha,
               grn_yjunction_scene_name(w->scene), w->r.gamma_t, settled_mark(w),
               theory_cell(gt_th, sizeof gt_th, 8, 5, w->gamma_t_theory), w->r.gamma_r,
               theory_cell(gr_th, sizeof gr_th, 8, 5, w->gamma_r_theory), w->r.gamma_j,
               w->r.e_chain[GRN_YJUNCTION_MC] / ei, w->r.e_chain[GRN_YJUNCTION_TBC] / ei,
               w->r.e_chain[GRN_YJUNCTION_BBC] / ei, model_of(w));
    }
}

/* Damped laws: the dissipated share of every run. */
static void print_dissipation(const row *rows, size_t n)
{
    printf("\n alpha  direction  gD (dissipated while measured)\n");
    for (size_t k = 0; k < n; k++)
        printf(" %5g  %-9s %9.5f\n", rows[k].alpha, grn_yjunction_scene_name(rows[k].scene),
               dissipated_share(&rows[k].r));
}

static void print_summary(const row *rows, size_t n)
{
    double err = 0.0, disp = 0.0, lin = 0.0, drift = 0.0, clean = 0.0, cpu = 0.0;
    size_t n_unsettled = 0, planar = 0, n_flagged = 0;
    double approaching = 0.0;
    for (size_t k = 0; k < n; k++) {
        const grn_scene_result *r = &rows[k].r;
        err = fmax(err, r->energy_error);
        disp = fmax(disp, r->junction_disp_over_d);
        lin = fmax(lin, r->model == GRN_MODEL_AXIAL ? r->linearisation_error : 0.0);
        drift = fmax(drift, fabs(r->gamma_t_drift));
        if (!rows[k].converged) /* a converged row's verdict covers both */
            clean = fmax(clean, fmax(r->far_end_fraction, fabs(r->tail_exchange)));
        n_unsettled += row_unsettled(&rows[k]);
        n_flagged += energy_flagged(&rows[k]);
        approaching = fmax(approaching, r->approaching_fraction);
        planar += r->model == GRN_MODEL_PLANAR;
        cpu += r->cpu_s;
    }
    printf("\n  %zu %s, %.2f s of CPU; %zu in the planar model\n", n, n == 1 ? "run" : "runs", cpu,
           planar);
    printf("  largest relative energy error %.1e, junction displacement %.2e d", err, disp);
    if (planar < n)
        printf(", axial linearisation error %.1e (axial runs)", lin);
    printf("\n");
    if (n_unsettled && rows[0].converged)
        printf("  * not settled (%zu runs): the reasons are on stderr\n", n_unsettled);
    else if (n_unsettled)
        printf("  * not settled (%zu runs): gamma_T still moved by up to %.1e over the last %g "
               "tau, or up to %.1e of E^I was still flying into the junction\n", n_unsettled,
               drift, GRN_SCENE_DRIFT_TAU, approaching);
    if (n_flagged)
        printf("  ! energy error above the table's accuracy %g (%zu runs): a shorter --dt\n",
               CLAIMED_ACCURACY, n_flagged);
    if (clean > CLEAN_WARN)
        printf("  warning: energy reached a far end or the striker's tail (up to %.1e of E^I); "
               "use a longer chain (--n)\n", clean);
}

/* --final-state: where the grains around the junction are, and how they
 * move, when the converged measurement ends. */
static void print_final_state(const row *rows, size_t n)
{
    static const char *const names[4] = {"J0", "MC1", "TBC1", "BBC1"};
    printf("\n  at t_end: displacement / d (x, y) and velocity, m/s (x, y)\n");
    for (size_t k = 0; k < n; k++) {
        printf(" %5g %-6s %7.1f tau", rows[k].alpha, grn_yjunction_scene_name(rows[k].scene),
               rows[k].t_end_tau);
        for (int g = 0; g < 4; g++)
            printf("  %s (%+.4f, %+.4f) (%+.4f, %+.4f)", names[g], rows[k].final_u[g][0] + 0.0,
                   rows[k].final_u[g][1] + 0.0, rows[k].final_v[g][0] + 0.0,
                   rows[k].final_v[g][1] + 0.0);
        printf("\n");
    }
}

/* Rows whose numbers do not hold what the table claims: an energy error
 * above CLAIMED_ACCURACY, or a converged row that did not settle. Named on
 * stderr; EXIT_FLAGGED if there is one. */
static int report_flags(const args *a, const row *rows, size_t n)
{
    size_t flagged = 0;
    for (size_t k = 0; k < n; k++) {
        const row *w = &rows[k];
        const int energy = energy_flagged(w), open = w->converged && !w->settled;
        if (!energy && !open)
            continue;
        flagged++;
        char reasons[128];
        if (energy)
            fprintf(stderr, PROG ": alpha %g, %s: the energy error %.1e exceeds the table's "
                            "accuracy %g (a shorter --dt)\n", w->alpha,
                    grn_yjunction_scene_name(w->scene), w->r.energy_error, CLAIMED_ACCURACY);
        if (open)
            fprintf(stderr, PROG ": alpha %g, %s: not settled after %.0f tau (%s)\n", w->alpha,
                    grn_yjunction_scene_name(w->scene), w->t_end_tau,
                    reason_list(w, reasons, sizeof reasons));
    }
    (void)a;
    return flagged ? EXIT_FLAGGED : 0;
}

/* ---- main ------------------------------------------------------------------------------ */

static int open_outputs(const args *a, outputs *out)
{
    out->trace = out->junction = NULL;
    if (a->trace && !(out->trace = fopen(a->trace, "w"))) {
        fprintf(stderr, PROG ": --trace: cannot write %s: %s\n", a->trace, strerror(errno));
        return CLI_EXIT_FAILED;
    }
    if (a->junction_trace && !(out->junction = fopen(a->junction_trace, "w"))) {
        fprintf(stderr, PROG ": --junction-trace: cannot write %s: %s\n", a->junction_trace,
                strerror(errno));
        return CLI_EXIT_FAILED;
    }
    return 0;
}

static int close_outputs(const args *a, outputs *out)
{
    int status = 0;
    if (out->trace && fclose(out->trace) != 0) {
        fprintf(stderr, PROG ": error writing %s\n", a->trace);
        status = 1;
    }
    if (out->junction && fclose(out->junction) != 0) {
        fprintf(stderr, PROG ": error writing %s\n", a->junction_trace);
        status = 1;
    }
    return status;
}

/* The rows of the whole sweep, in table order. */
static size_t plan_rows(const args *a, row *rows)
{
    const grn_yjunction_scene scenes[] = {GRN_YJUNCTION_PLUS, GRN_YJUNCTION_MINUS,
                                          GRN_YJUNCTION_SINGLE};
    const unsigned bits[] = {DIR_PLUS, DIR_MINUS, DIR_SINGLE};
    size_t n_angles = (size_t)floor((a->alpha_to - a->alpha_from) / a->alpha_step + 1e-9) + 1;
    size_t n = 0;
    for (size_t i = 0; i < n_angles; i++)
        for (int s = 0; s < 3; s++)
            if (a->directions & bits[s]) {
                row *w = &rows[n++];
                w->alpha = a->alpha_from + (double)i * a->alpha_step;
                w->scene = scenes[s];
                w->r = (grn_scene_result)GRN_SCENE_RESULT_INIT;
                theory(w->alpha, w->scene, w);
            }
    return n;
}

static void show_progress(void *ctx, size_t done, size_t total)
{
    (void)ctx;
    fprintf(stderr, "\r" PROG ": run %zu of %zu   ", done, total);
}

/* Measure the rows through the library's sweep (threads, no traces). */
static int sweep_rows(const args *a, row *rows, size_t n)
{
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.n_main = yo.n_branch = a->n;
    grn_scene_options so = scene_options(a, GRN_YJUNCTION_PLUS);
    grn_sweep_options wo = GRN_SWEEP_OPTIONS_INIT;
    wo.threads = a->threads;
    int progress = isatty(fileno(stderr));
    wo.progress = progress ? show_progress : NULL;
    grn_sweep_point *points = malloc(n * sizeof *points);
    grn_scene_result *results = malloc(n * sizeof *results);
    int *codes = malloc(n * sizeof *codes);
    int status = !points || !results || !codes;
    if (status)
        fprintf(stderr, PROG ": out of memory\n");
    int rc = status ? GRN_ENOMEM : make_law(a, &yo.law);
    for (size_t k = 0; k < n && !status; k++) {
        points[k].alpha_deg = rows[k].alpha;
        points[k].scene = rows[k].scene;
        results[k] = rows[k].r;
    }
    if (!status && rc == GRN_OK)
        rc = grn_sweep_run(&yo, &so, n, points, &wo, results, codes);
    if (progress)
        fprintf(stderr, "\r%60s\r", "");
    size_t failed = 0;
    for (size_t k = 0; k < n && !status; k++)
        rows[k].r = results[k];
    for (size_t k = 0; k < n && !status; k++)
        if (codes[k] != GRN_OK && failed++ == 0)
            measure_row(a, &rows[k], NULL); /* the first failure again, for its details */
        else if (codes[k] != GRN_OK)
            fail_run("the measurement", rows[k].alpha, rows[k].scene, codes[k], NULL);
    status = status ? status : failed ? CLI_EXIT_FAILED : 0;
    free(points);
    free(results);
    free(codes);
    return status;
}

static int run_all(const args *a, row *rows, size_t *n_rows, const outputs *out)
{
    if (a->protocol == PROTOCOL_CONVERGED) {
        for (size_t i = 0; i < *n_rows; i++)
            if (converged_row(a, &rows[i]) != 0)
                return CLI_EXIT_FAILED;
        return 0;
    }
    if (!out->trace && !out->junction)
        return sweep_rows(a, rows, *n_rows);
    int progress = isatty(fileno(stderr));
    for (size_t i = 0; i < *n_rows; i++) {
        row *w = &rows[i];
        if (progress)
            fprintf(stderr, "\r" PROG ": run %zu of %zu   ", i + 1, *n_rows);
        if (measure_row(a, w, out) != 0)
            return 1;
    }
    if (progress)
        fprintf(stderr, "\r%60s\r", "");
    return 0;
}

int main(int argc, char **argv)
{
    args a = {30.0, 85.0, 5.0, DIR_PLUS | DIR_MINUS, GRN_SCENE_MODEL_AUTO, 1e-9, 1.0,
              GRN_PAPER_HERTZ_K, grn_integrator_verlet, 50, 0, NULL, NULL, 1, 1, 1, 0, 0,
              GRN_SCENE_SETTLE_TAU, LAW_HERTZ, 0.9, 1e-7, PROTOCOL_CONVERGED, CONVERGED_N_OUT,
              GRN_TRANSMISSION_CAP_TAU, 0, 0, 0, 0, 0, 0};
    int rc = parse_args(argc, argv, &a);
    if (rc != 0)
        return rc < 0 ? CLI_EXIT_OK : rc;
    size_t n_angles = (size_t)floor((a.alpha_to - a.alpha_from) / a.alpha_step + 1e-9) + 1;
    row *rows = calloc(3 * n_angles, sizeof *rows);
    if (!rows) {
        fprintf(stderr, PROG ": out of memory\n");
        return 1;
    }
    outputs out;
    size_t n_all = plan_rows(&a, rows);
    size_t first = (a.shard_k - 1) * n_all / a.shard_n, end = a.shard_k * n_all / a.shard_n;
    size_t n_rows = end - first;
    row *mine = rows + first;
    int status = open_outputs(&a, &out);
    if (status == 0 && n_rows > 0)
        status = run_all(&a, mine, &n_rows, &out);
    int closed = close_outputs(&a, &out);
    status = status ? status : closed;
    if (status == 0 && a.csv)
        print_csv(&a, mine, n_rows);
    else if (status == 0 && n_rows > 0) {
        print_header(&a, &mine[0]);
        const int pairs = a.directions == (DIR_PLUS | DIR_MINUS) && a.shard_n == 1;
        if (pairs)
            print_pair_table(mine, n_rows);
        else
            print_run_table(mine, n_rows);
        if (a.law != LAW_HERTZ)
            print_dissipation(mine, n_rows);
        print_legend(pairs, (a.directions & DIR_SINGLE) != 0);
        print_summary(mine, n_rows);
        if (a.final_state)
            print_final_state(mine, n_rows);
    }
    if (status == 0)
        status = report_flags(&a, mine, n_rows);
    free(rows);
    return status;
}
