/*
 * junction: the converged energy partition of any star junction
 * (junction.h) built from the command line, measured by the transmission
 * protocol (transmission.h) beside the quasi-particle theory of stars
 * (grn_quasiparticle_star_partition()). docs/junctions.md.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <granular/granular.h>

#include "cli.h"

#define PROG "junction"
#define MAX_BRANCHES GRN_JUNCTION_MAX_BRANCHES
#define MAX_CHAINS GRN_JUNCTION_MAX_CHAINS
/* chains are made this many times longer when a wave reached a far end or
 * the striker's tail spoiled the run, up to N_MAX grains */
#define GROWTH 2
#define N_MAX 3200

typedef enum direction { DIR_PLUS, DIR_MINUS, DIR_BRANCH } direction;

typedef struct args {
    size_t n_branches;
    double angle[MAX_BRANCHES];
    const char *angles_text;
    size_t n_masses, n_diameters;
    double mass[MAX_CHAINS], diameter[MAX_CHAINS];
    size_t n;
    direction dir;
    unsigned branch; /* 1-based, DIR_BRANCH */
    int wave;
    double vimp, dt;
    grn_model model;
    const grn_integrator_type *integrator;
    int csv;
} args;

#define HELP                                                                                 \
    "usage: junction [--angles DEG,DEG,...] [--masses M,M,...] [--diameters D,D,...]\n"      \
    "                [--n N] [--direction plus|minus|branch:K] [--launch striker|wave]\n"    \
    "                [--vimp V] [--model axial|planar] [--integrator NAME] [--dt S] [--csv]\n" \
    "Energy partition of a solitary wave crossing any star junction, beside the theory.\n"   \
    "\n"                                                                                     \
    "A main chain (MC) runs into a junction grain along +x and branches leave it at the\n"   \
    "given angles, in degrees from +x, positive above: the paper's Y at 60 degrees is\n"     \
    "--angles 60,-60, a straight chain --angles 0. Every grain is the paper's steel;\n"     \
    "contacts get their Hertz constants from the two grains' material and radii (SI), so\n" \
    "mixed diameters are a radius interface. The incident chains are struck at their far\n" \
    "end (or carry the exact solitary wave there) and the transmission protocol runs\n"     \
    "until the partition is steady to 1e-5 of E^I over 10 tau (docs/transmission.md); a\n"  \
    "run spoiled by a far end or the striker's tail is repeated with chains twice as\n"     \
    "long, up to 3200 grains. Shares are of E^I, the leading wave's energy: an output\n"    \
    "chain's is what it received, an incident chain's what it reflected (for several\n"    \
    "incident chains the reflected share is split in proportion to the energy each holds\n" \
    "in its grains 1..40 at the end). gamma_theory is the quasi-particle theory of stars\n" \
    "(docs/theory.md), nan where it has no answer.\n"                                       \
    "\n"                                                                                     \
    "Options:\n"                                                                             \
    "  --angles LIST     1 to 8 branch angles, degrees, each in (-180, 180); 60,-60\n"       \
    "  --masses LIST     grain mass of every chain, kg, MC first; the steel's (0.517 g for\n" \
    "                    5 mm)\n"                                                             \
    "  --diameters LIST  grain diameter of every chain, m, MC first; 5e-3 each\n"            \
    "  --n N             grains per chain to start with, 41 to 3200; 100\n"                  \
    "  --direction D     plus (every branch struck at once), minus (the MC) or branch:K\n"   \
    "                    (branch K alone, 1-based in the order of --angles); plus\n"         \
    "  --launch L        striker (grain n struck at V) or wave (the exact solitary wave,\n"  \
    "                    peak grain speed V, near the far end); striker\n"                   \
    "  --vimp V          impact or peak speed, m/s, > 0; 1\n"                                \
    "  --model M         axial or planar; planar\n"                                          \
    "  --integrator NAME any registered integrator; verlet\n"                                \
    "  --dt S            time step, s, > 0; 4e-9 (6.2e-4 tau at 1 m/s, the paper's ratio)\n" \
    "  --csv             CSV: angles,direction,launch,model,port,gamma,gamma_theory,\n"      \
    "                    energy_error,settled,t_end_tau; one row per chain (MC, B1, ...),\n" \
    "                    then transmitted, reflected, junction, dissipated\n"                \
    "  -h, --help        print this help and exit\n"                                                     \
    "\n" CLI_HELP_EXIT_STATUS

/* ---- arguments --------------------------------------------------------------------------- */

/* A comma-separated list of at most max numbers, each checked by ok(); the count or -1. */
static int number_list(const char *s, double *out, int max, int (*ok)(double))
{
    char item[64];
    int count = 0;
    for (const char *p = s;; count++) {
        const char *comma = strchr(p, ',');
        const size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (count == max || len == 0 || len >= sizeof item)
            return -1;
        memcpy(item, p, len);
        item[len] = '\0';
        if (cli_number(item, &out[count]) != 0 || !ok(out[count]))
            return -1;
        if (!comma)
            return count + 1;
        p = comma + 1;
    }
}

static int angle_ok(double a) { return a > -180.0 && a < 180.0; }
static int positive_ok(double x) { return x > 0.0; }

static int parse_direction(const char *v, args *a)
{
    if (strcmp(v, "plus") == 0) {
        a->dir = DIR_PLUS;
        return 0;
    }
    if (strcmp(v, "minus") == 0) {
        a->dir = DIR_MINUS;
        return 0;
    }
    double k;
    if (strncmp(v, "branch:", 7) == 0 && cli_whole(v + 7, 1, MAX_BRANCHES, &k) == 0) {
        a->dir = DIR_BRANCH;
        a->branch = (unsigned)k;
        return 0;
    }
    return -1;
}

static int parse_model(const char *v, grn_model *m)
{
    if (strcmp(v, "axial") == 0)
        *m = GRN_MODEL_AXIAL;
    else if (strcmp(v, "planar") == 0)
        *m = GRN_MODEL_PLANAR;
    else
        return -1;
    return 0;
}

static int parse_option(const char *opt, const char *v, args *a)
{
    double x;
    int count;
    if (strcmp(opt, "--angles") == 0) {
        if ((count = number_list(v, a->angle, MAX_BRANCHES, angle_ok)) < 0)
            return cli_bad_value(PROG, opt, v, "1 to 8 angles in degrees, each in (-180, 180)");
        a->n_branches = (size_t)count;
        a->angles_text = v;
    } else if (strcmp(opt, "--masses") == 0) {
        if ((count = number_list(v, a->mass, MAX_CHAINS, positive_ok)) < 0)
            return cli_bad_value(PROG, opt, v, "1 to 9 masses in kg, each finite and > 0");
        a->n_masses = (size_t)count;
    } else if (strcmp(opt, "--diameters") == 0) {
        if ((count = number_list(v, a->diameter, MAX_CHAINS, positive_ok)) < 0)
            return cli_bad_value(PROG, opt, v, "1 to 9 diameters in m, each finite and > 0");
        a->n_diameters = (size_t)count;
    } else if (strcmp(opt, "--n") == 0) {
        if (cli_whole(v, 41, N_MAX, &x) != 0)
            return cli_bad_value(PROG, opt, v, "grains per chain must be a whole number from 41 to 3200");
        a->n = (size_t)x;
    } else if (strcmp(opt, "--direction") == 0) {
        if (parse_direction(v, a) != 0)
            return cli_bad_value(PROG, opt, v, "plus, minus or branch:K with K from 1 to 8");
    } else if (strcmp(opt, "--launch") == 0) {
        if (strcmp(v, "striker") != 0 && strcmp(v, "wave") != 0)
            return cli_bad_value(PROG, opt, v, "striker or wave");
        a->wave = strcmp(v, "wave") == 0;
    } else if (strcmp(opt, "--vimp") == 0) {
        if (cli_positive(v, &a->vimp) != 0)
            return cli_bad_value(PROG, opt, v, "a speed in m/s, finite and > 0");
    } else if (strcmp(opt, "--model") == 0) {
        if (parse_model(v, &a->model) != 0)
            return cli_bad_value(PROG, opt, v, "axial or planar");
    } else if (strcmp(opt, "--integrator") == 0) {
        if (grn_integrator_find(v, &a->integrator) != GRN_OK)
            return cli_bad_value(PROG, opt, v, "the name of a registered integrator (verlet, ...)");
    } else if (strcmp(opt, "--dt") == 0) {
        if (cli_positive(v, &a->dt) != 0)
            return cli_bad_value(PROG, opt, v, "a time step in s, finite and > 0");
    } else {
        return cli_unknown(PROG, opt);
    }
    return 0;
}

static int check_args(const args *a)
{
    if (a->n_masses && a->n_masses != a->n_branches + 1)
        return cli_refuse(PROG, "--masses: %zu values for %zu chains (the MC and %zu branches)",
                          a->n_masses, a->n_branches + 1, a->n_branches);
    if (a->n_diameters && a->n_diameters != a->n_branches + 1)
        return cli_refuse(PROG, "--diameters: %zu values for %zu chains (the MC and %zu branches)",
                          a->n_diameters, a->n_branches + 1, a->n_branches);
    if (a->dir == DIR_BRANCH && a->branch > a->n_branches)
        return cli_refuse(PROG, "--direction branch:%u: the junction has %zu branches", a->branch,
                          a->n_branches);
    return 0;
}

static int known_option(const char *opt)
{
    static const char *const names[] = {"--angles", "--masses", "--diameters", "--n",
                                        "--direction", "--launch", "--vimp", "--model",
                                        "--integrator", "--dt"};
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++)
        if (strcmp(opt, names[k]) == 0)
            return 1;
    return 0;
}

static int parse_args(int argc, char **argv, args *a)
{
    for (int i = 1; i < argc; i++) {
        if (cli_is_help(argv[i])) {
            fputs(HELP, stdout);
            exit(CLI_EXIT_OK);
        }
        if (strcmp(argv[i], "--csv") == 0) {
            a->csv = 1;
            continue;
        }
        if (!known_option(argv[i]))
            return cli_unknown(PROG, argv[i]);
        if (i + 1 >= argc)
            return cli_missing_value(PROG, argv[i], "see --help");
        const int rc = parse_option(argv[i], argv[i + 1], a);
        if (rc != 0)
            return rc;
        i++;
    }
    return check_args(a);
}

/* ---- the measurement --------------------------------------------------------------------- */

typedef struct run {
    grn_network *net;
    grn_junction_layout l;
    grn_sim *sim;
    grn_transmission_result r;
    int incident[MAX_CHAINS];
    double share[MAX_CHAINS]; /* gamma of each chain */
} run;

static void lay_options(const args *a, size_t n, grn_junction_options *o)
{
    o->n_branches = a->n_branches;
    for (size_t k = 0; k < a->n_branches; k++)
        o->angle_deg[k] = a->angle[k];
    for (size_t c = 0; c <= a->n_branches; c++) {
        o->chain[c].n = n;
        if (a->n_diameters)
            o->chain[c].diameter = a->diameter[c];
        if (a->n_masses)
            o->chain[c].mass = a->mass[c];
    }
}

/* The exact solitary wave near the far end of every incident chain, moving in. */
typedef struct wave_launch {
    const args *a;
    run *w;
} wave_launch;

static int launch_waves(void *ctx, grn_sim *sim)
{
    const wave_launch *wl = ctx;
    grn_solitary *wave = NULL;
    grn_solitary_info info = GRN_SOLITARY_INFO_INIT;
    int rc = grn_solitary_create(&wave, NULL);
    if (rc == GRN_OK)
        rc = grn_solitary_get_info(wave, &info);
    for (size_t c = 0; c < wl->w->l.n_chains && rc == GRN_OK; c++)
        if (wl->w->incident[c]) {
            const double center = (double)wl->w->l.n[c] - ceil(info.tail) - 1.0;
            rc = grn_solitary_place(wave, sim, wl->w->l.chain[c], center,
                                    GRN_SOLITARY_TOWARD_FIRST, wl->a->vimp);
        }
    grn_solitary_destroy(wave);
    return rc;
}

static void fill_protocol(const args *a, run *w, wave_launch *wl, grn_transmission_options *t)
{
    for (size_t c = 0; c < w->l.n_chains; c++) {
        w->incident[c] = a->dir == DIR_PLUS     ? c > 0
                         : a->dir == DIR_MINUS  ? c == 0
                                                : c == a->branch;
        if (w->incident[c])
            t->incident[t->n_incident++] = w->l.chain[c];
        else
            t->port[t->n_ports++] = w->l.region[c];
    }
    t->junction_region = w->l.junction_region;
    t->vimp = a->vimp;
    if (a->wave) {
        wl->a = a;
        wl->w = w;
        t->launch = GRN_TRANSMISSION_LAUNCH_CALLBACK;
        t->launch_fn = launch_waves;
        t->launch_ctx = wl;
    }
}

/* Each chain's share: ports from the protocol; the reflected share split
 * among incident chains by the energy of their grains 1..lead at t_end. */
static int shares(const grn_transmission_options *t, run *w)
{
    size_t port = 0;
    double held[MAX_CHAINS] = {0.0}, total = 0.0;
    for (size_t c = 0; c < w->l.n_chains; c++) {
        if (!w->incident[c]) {
            w->share[c] = w->r.gamma_port[port++];
            continue;
        }
        size_t lead[64];
        for (size_t k = 0; k < t->lead_grains; k++)
            lead[k] = w->l.near[c] + k;
        int rc = grn_probe_grains_energy(w->sim, t->lead_grains, lead, &held[c]);
        if (rc != GRN_OK)
            return rc;
        total += held[c];
    }
    for (size_t c = 0; c < w->l.n_chains; c++)
        if (w->incident[c])
            w->share[c] = w->r.gamma_r * (total > 0.0 ? held[c] / total : 1.0 / (double)t->n_incident);
    return GRN_OK;
}

static void free_run(run *w)
{
    grn_sim_destroy(w->sim);
    grn_network_destroy(w->net);
    w->sim = NULL;
    w->net = NULL;
}

static int measure_once(const args *a, size_t n, run *w)
{
    grn_junction_options o = GRN_JUNCTION_OPTIONS_INIT;
    lay_options(a, n, &o);
    grn_junction_layout l = GRN_JUNCTION_LAYOUT_INIT;
    w->l = l;
    int rc = grn_network_create(&w->net);
    if (rc == GRN_OK && (rc = grn_junction_add(w->net, &o, &w->l)) != GRN_OK) {
        fprintf(stderr, "%s: the junction: %s\n", PROG, grn_network_last_error(w->net));
        return rc;
    }
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.model = a->model;
    so.integrator = a->integrator;
    so.dt = a->dt;
    if (rc == GRN_OK && (rc = grn_sim_create(&w->sim, w->net, &so)) != GRN_OK)
        fprintf(stderr, "%s: the simulation: %s\n", PROG, grn_strerror(rc));
    grn_transmission_options t = GRN_TRANSMISSION_OPTIONS_INIT;
    wave_launch wl;
    if (rc == GRN_OK)
        fill_protocol(a, w, &wl, &t);
    grn_transmission_result r = GRN_TRANSMISSION_RESULT_INIT;
    w->r = r;
    if (rc == GRN_OK && (rc = grn_transmission_measure(w->sim, w->net, &t, &w->r)) != GRN_OK)
        fprintf(stderr, "%s: the measurement: %s\n", PROG, grn_sim_last_error(w->sim));
    if (rc == GRN_OK)
        rc = shares(&t, w);
    return rc;
}

/* Measure; make the chains GROWTH times longer while a far end or the
 * striker's tail spoils the run. */
static int measure(const args *a, run *w)
{
    for (size_t n = a->n;; n *= GROWTH) {
        int rc = measure_once(a, n, w);
        const unsigned spoiled = GRN_TRANSMISSION_FAR_END | GRN_TRANSMISSION_TAIL;
        if (rc != GRN_OK || w->r.settled || !(w->r.reasons & spoiled) || GROWTH * n > N_MAX)
            return rc;
        free_run(w);
    }
}

/* ---- output ------------------------------------------------------------------------------- */

static int theory(const args *a, grn_quasiparticle_partition *p)
{
    grn_quasiparticle_star s = GRN_QUASIPARTICLE_STAR_INIT;
    s.n_branches = (unsigned)a->n_branches;
    for (size_t k = 0; k < a->n_branches; k++)
        s.angle_deg[k] = a->angle[k];
    const grn_material steel = GRN_MATERIAL_PAPER_STEEL;
    for (size_t c = 0; c <= a->n_branches; c++) {
        double m = a->n_masses ? a->mass[c] : 0.0;
        if (!a->n_masses)
            grn_material_sphere_mass(&steel, a->n_diameters ? a->diameter[c] : 5.0e-3, &m);
        s.mass[c] = m;
    }
    const grn_quasiparticle_launch launch = a->dir == DIR_PLUS    ? GRN_QUASIPARTICLE_PLUS
                                            : a->dir == DIR_MINUS ? GRN_QUASIPARTICLE_MINUS
                                                                  : GRN_QUASIPARTICLE_BRANCH;
    return grn_quasiparticle_star_partition(&s, launch, a->branch, p);
}

static void direction_name(const args *a, char *out, size_t size)
{
    if (a->dir == DIR_BRANCH)
        snprintf(out, size, "branch:%u", a->branch);
    else
        snprintf(out, size, "%s", a->dir == DIR_PLUS ? "plus" : "minus");
}

typedef struct row_context {
    const args *a;
    const run *w;
    char angles[160], direction[24];
} row_context;

static void print_row(const row_context *x, const char *port, double gamma, double theory_value)
{
    const run *w = x->w;
    if (x->a->csv)
        printf("%s,%s,%s,%s,%s,%.9f,%.9f,%.3e,%d,%.2f\n", x->angles, x->direction,
               x->a->wave ? "wave" : "striker", x->a->model == GRN_MODEL_AXIAL ? "axial" : "planar",
               port, gamma, theory_value, w->r.energy_error, w->r.settled, w->r.t_end_tau);
    else
        printf("  %-12s %10.6f %12.6f\n", port, gamma, theory_value);
}

static void report(const args *a, const run *w, const grn_quasiparticle_partition *p, int have_theory)
{
    row_context x = {a, w, {0}, {0}};
    size_t used = 0;
    for (size_t k = 0; k < a->n_branches && used < sizeof x.angles - 16; k++)
        used += (size_t)snprintf(x.angles + used, sizeof x.angles - used, "%s%g", k ? ";" : "",
                                 a->angle[k]);
    direction_name(a, x.direction, sizeof x.direction);
    const double nan_value = nan("");
    if (a->csv)
        puts("angles,direction,launch,model,port,gamma,gamma_theory,energy_error,settled,t_end_tau");
    else
        printf("junction {%s}, %s, %s launch, %s model: %s after %.1f tau, energy error %.1e\n"
               "  %-12s %10s %12s\n",
               x.angles, x.direction, a->wave ? "wave" : "striker",
               a->model == GRN_MODEL_AXIAL ? "axial" : "planar",
               w->r.settled ? "settled" : "NOT settled", w->r.t_end_tau, w->r.energy_error, "port",
               "gamma", "theory");
    for (size_t c = 0; c < w->l.n_chains; c++) {
        char name[24];
        if (c == 0)
            snprintf(name, sizeof name, "MC");
        else
            snprintf(name, sizeof name, "B%zu", c);
        print_row(&x, name, w->share[c], have_theory ? p->gamma[c] : nan_value);
    }
    print_row(&x, "transmitted", w->r.gamma_t, have_theory ? p->gamma_t : nan_value);
    print_row(&x, "reflected", w->r.gamma_r, have_theory ? p->gamma_r : nan_value);
    print_row(&x, "junction", w->r.gamma_j, have_theory ? 0.0 : nan_value);
    print_row(&x, "dissipated", w->r.gamma_d, have_theory ? 0.0 : nan_value);
    if (!a->csv && !w->r.settled)
        for (unsigned bit = 1; bit <= GRN_TRANSMISSION_ENERGY_ERROR; bit <<= 1)
            if (w->r.reasons & bit)
                printf("  not settled: %s\n", grn_transmission_reason_name(bit));
}

int main(int argc, char **argv)
{
    args a;
    memset(&a, 0, sizeof a);
    a.n_branches = 2;
    a.angle[0] = 60.0;
    a.angle[1] = -60.0;
    a.angles_text = "60,-60";
    a.n = 100;
    a.dir = DIR_PLUS;
    a.vimp = 1.0;
    a.dt = 4e-9;
    a.model = GRN_MODEL_PLANAR;
    a.integrator = grn_integrator_verlet;
    const int usage = parse_args(argc, argv, &a);
    if (usage != 0)
        return usage;
    run w;
    memset(&w, 0, sizeof w);
    const int rc = measure(&a, &w);
    if (rc != GRN_OK) {
        free_run(&w);
        fprintf(stderr, "%s: the run failed: %s\n", PROG, grn_strerror(rc));
        return CLI_EXIT_FAILED;
    }
    grn_quasiparticle_partition p = GRN_QUASIPARTICLE_PARTITION_INIT;
    const int have_theory = theory(&a, &p) == GRN_OK;
    report(&a, &w, &p, have_theory);
    free_run(&w);
    return CLI_EXIT_OK;
}
