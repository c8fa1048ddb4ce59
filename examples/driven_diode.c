/*
 * driven_diode: the granular diode of Boechler, Theocharis & Daraio (Nature
 * Materials 10, 665 (2011)) with the library: a precompressed chain between
 * two fixed spheres, a light grain (the defect) near one end, a harmonic
 * drive of the first fixed sphere near the defect mode's frequency (above
 * the chain's cutoff). Forward, the defect is near the driven end; reverse,
 * the same chain turned round, near the far end. Prints the dynamic force
 * on the far fixed sphere against the drive amplitude in both directions
 * (docs/precompressed.md, "A driven granular diode").
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <granular/granular.h>

#include "cli.h"

#define PROG "driven_diode"
#define PI 3.14159265358979323846
#define MAX_AMPLITUDES 64
/* The run: the drive's amplitude ramps in as sin^2 over RAMP_PERIODS
 * periods, the chain settles for SETTLE_PERIODS more, then the far sphere's
 * force is sampled SAMPLES_PER_PERIOD times a period for WINDOW_PERIODS.
 * Velocity Verlet (the damped law needs velocities) with STEP_OVER_OMEGA /
 * omega_max: phase errors (omega dt)^2 / 24 below 1e-4. */
#define RAMP_PERIODS 100.0
#define SETTLE_PERIODS 1000.0
#define WINDOW_PERIODS 200
#define SAMPLES_PER_PERIOD 16
#define STEP_OVER_OMEGA 0.03

typedef struct options {
    size_t n, defect_at;
    double defect_ratio, omega_ratio, f0, alpha;
    double amplitudes[MAX_AMPLITUDES];
    int n_amplitudes, csv;
    const char *spectrum; /* NULL, or the file of the forward runs' force spectra */
} options;

#define HELP                                                                                 \
    "usage: driven_diode [--n N] [--defect-ratio R] [--defect-at J] [--omega-ratio X]\n"     \
    "                    [--F0 NEWTON] [--alpha A] [--amplitudes A1,A2,...] [--csv]\n"       \
    "                    [--spectrum FILE]\n"                                                 \
    "A driven granular diode: a precompressed chain with a light defect near one end.\n"     \
    "\n"                                                                                     \
    "Spheres 0 and N+1 (the paper's steel, 5 mm) are fixed, spheres 1..N free, every contact\n" \
    "pressed to the static force F0 by the layout (equilibrium.h confirms it). Sphere J (or\n" \
    "N+1-J, reversed) has R times the others' mass. Sphere 0 is driven with\n"              \
    "u0 = a sin(omega t), omega = X omega_d, omega_d the defect mode's frequency of the\n"  \
    "linearised chain (above the cutoff 2 sqrt(K2/m), so the drive alone is evanescent).\n" \
    "Contacts follow Tsuji's damped Hertz law (alpha). For each amplitude a (over the\n"    \
    "static overlap delta0) the program prints the root-mean-square dynamic force on\n"    \
    "sphere N+1 over F0, forward (defect near the drive) and reverse (defect near the\n"   \
    "far end), their ratio, and the share of each force's power below the cutoff (the\n"  \
    "pass band: frequencies the drive alone cannot carry through).\n"                      \
    "\n"                                                                                     \
    "Options:\n"                                                                             \
    "  --n N              free spheres, a whole number from 4 to 1000; 20\n"                 \
    "  --defect-ratio R   the defect's mass over the others', 0 < R < 1; 0.35\n"             \
    "  --defect-at J      the defect's place from the driven end, 1 <= J <= N/2; 2\n"        \
    "  --omega-ratio X    the drive frequency over the defect mode's, > 0; 0.97\n"           \
    "  --F0 NEWTON        static force, N, > 0; 10\n"                                        \
    "  --alpha A          Tsuji's damping constant, >= 0; 0.02\n"                            \
    "  --amplitudes LIST  drive amplitudes over delta0, comma-separated, > 0, at most 64;\n" \
    "                     0.001,0.003,0.01,0.02,0.03,0.05,0.07,0.1,0.15,0.2,0.3\n"          \
    "  --csv              the header amplitude_over_delta0,forward_over_F0,reverse_over_F0,\n" \
    "                     ratio,forward_passband,reverse_passband and one row per amplitude\n" \
    "  --spectrum FILE    write the forward runs' far-sphere force spectra to FILE: per\n"   \
    "                     amplitude a block '# a/delta0 A' of lines 'omega/omega_c |F_k|/F0'\n" \
    "                     (one-sided amplitude spectrum), blocks apart by two blank lines\n" \
    "  -h, --help         print this help and exit\n"                                        \
    "\n" CLI_HELP_EXIT_STATUS

static int parse_amplitudes(const char *s, options *o)
{
    char buf[512];
    if (strlen(s) >= sizeof buf)
        return -1;
    strcpy(buf, s);
    o->n_amplitudes = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        double x;
        if (o->n_amplitudes == MAX_AMPLITUDES || cli_positive(tok, &x) != 0)
            return -1;
        o->amplitudes[o->n_amplitudes++] = x;
    }
    return o->n_amplitudes > 0 && s[strlen(s) - 1] != ',' ? 0 : -1;
}

/* 0 to run, 1 after --help, or CLI_EXIT_USAGE. */
static int parse_options(int argc, char **argv, options *o)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        int takes = 1;
        double x;
        if (cli_is_help(a)) {
            fputs(HELP, stdout);
            return 1;
        } else if (strcmp(a, "--csv") == 0) {
            o->csv = 1, takes = 0;
        } else if (!val && strncmp(a, "--", 2) == 0 && strcmp(a, "--csv") != 0 &&
                   (strcmp(a, "--n") == 0 || strcmp(a, "--defect-ratio") == 0 ||
                    strcmp(a, "--defect-at") == 0 || strcmp(a, "--omega-ratio") == 0 ||
                    strcmp(a, "--F0") == 0 || strcmp(a, "--alpha") == 0 ||
                    strcmp(a, "--amplitudes") == 0 || strcmp(a, "--spectrum") == 0)) {
            return cli_missing_value(PROG, a, "see --help");
        } else if (strcmp(a, "--n") == 0) {
            if (cli_whole(val, 4.0, 1000.0, &x) != 0)
                return cli_bad_value(PROG, a, val, "free spheres must be a whole number from 4 to 1000");
            o->n = (size_t)x;
        } else if (strcmp(a, "--defect-at") == 0) {
            if (cli_whole(val, 1.0, 500.0, &x) != 0)
                return cli_bad_value(PROG, a, val, "the defect's place must be a whole number >= 1");
            o->defect_at = (size_t)x;
        } else if (strcmp(a, "--defect-ratio") == 0) {
            if (cli_positive(val, &x) != 0 || !(x < 1.0))
                return cli_bad_value(PROG, a, val, "a light defect's mass ratio must be in (0, 1)");
            o->defect_ratio = x;
        } else if (strcmp(a, "--omega-ratio") == 0) {
            if (cli_positive(val, &o->omega_ratio) != 0)
                return cli_bad_value(PROG, a, val, "the frequency ratio must be a finite number > 0");
        } else if (strcmp(a, "--F0") == 0) {
            if (cli_positive(val, &o->f0) != 0)
                return cli_bad_value(PROG, a, val, "a static force must be a finite number of newtons > 0");
        } else if (strcmp(a, "--alpha") == 0) {
            if (cli_number(val, &x) != 0 || x < 0.0)
                return cli_bad_value(PROG, a, val, "Tsuji's alpha must be a finite number >= 0");
            o->alpha = x;
        } else if (strcmp(a, "--spectrum") == 0) {
            if (val[0] == '\0')
                return cli_bad_value(PROG, a, val, "a file name must not be empty");
            o->spectrum = val;
        } else if (strcmp(a, "--amplitudes") == 0) {
            if (parse_amplitudes(val, o) != 0)
                return cli_bad_value(PROG, a, val,
                                     "at most 64 numbers > 0 separated by commas");
        } else {
            return cli_unknown(PROG, a);
        }
        i += takes;
    }
    if (2 * o->defect_at > o->n) {
        char buf[32];
        snprintf(buf, sizeof buf, "%zu", o->defect_at);
        return cli_bad_value(PROG, "--defect-at", buf, "the defect must sit in the half of the chain nearer the drive (J <= N/2)");
    }
    return 0;
}

/* The chain's constants. */
typedef struct scene {
    double m, r, k, delta0, k2, omega_c, omega_d, omega;
} scene;

static double defect_mass(const options *o, const scene *s, size_t i, int reverse)
{
    const size_t j = reverse ? o->n + 1 - o->defect_at : o->defect_at;
    return i == j ? o->defect_ratio * s->m : s->m;
}

/* The defect mode: the highest mode of the chain of springs K2 between the
 * two fixed spheres. */
static int defect_mode(const options *o, scene *s)
{
    double *mass = malloc(o->n * sizeof *mass), *spring = malloc(o->n * sizeof *spring);
    int rc = mass && spring ? GRN_OK : GRN_ENOMEM;
    for (size_t i = 0; rc == GRN_OK && i < o->n; i++) {
        mass[i] = defect_mass(o, s, i + 1, 0);
        spring[i] = s->k2;
    }
    grn_linchain lin = GRN_LINCHAIN_INIT;
    lin.n = o->n;
    lin.mass = mass;
    lin.stiffness = spring;
    lin.wall_stiffness[0] = lin.wall_stiffness[1] = s->k2;
    if (rc == GRN_OK)
        rc = grn_linchain_modes(&lin, o->n - 1, 1, &s->omega_d, NULL);
    free(mass);
    free(spring);
    return rc;
}

static int make_scene(const options *o, scene *s)
{
    const grn_material steel = GRN_MATERIAL_PAPER_STEEL;
    const double d = 5e-3;
    s->r = 0.5 * d;
    int rc = grn_material_sphere_mass(&steel, d, &s->m);
    if (rc == GRN_OK)
        rc = grn_material_hertz_k(&steel, s->r, &steel, s->r, &s->k);
    if (rc == GRN_OK)
        rc = grn_linchain_hertz_stiffness(s->k, o->f0, &s->k2);
    if (rc != GRN_OK)
        return rc;
    s->delta0 = pow(o->f0 / s->k, 2.0 / 3.0);
    s->omega_c = 2.0 * sqrt(s->k2 / s->m);
    rc = defect_mode(o, s);
    s->omega = o->omega_ratio * s->omega_d;
    return rc;
}

/* Spheres 0..N+1 pressed to delta0 by their layout; 0 and N+1 fixed. */
static int build_network(const options *o, const scene *s, int reverse, grn_network **out)
{
    const double axis[2] = {1.0, 0.0};
    grn_network *net = NULL;
    int rc = grn_network_create(&net);
    for (size_t i = 0; rc == GRN_OK && i <= o->n + 1; i++) {
        const double x[2] = {(double)i * (2.0 * s->r - s->delta0), 0.0};
        rc = grn_network_add_grain(net, defect_mass(o, s, i, reverse), s->r, x, axis, NULL);
    }
    if (rc == GRN_OK)
        rc = grn_network_fix_grain(net, 0);
    if (rc == GRN_OK)
        rc = grn_network_fix_grain(net, o->n + 1);
    for (size_t i = 0; rc == GRN_OK && i <= o->n; i++) {
        /* Tsuji's eta = alpha sqrt(m_eff k), m_eff of the two spheres (a
         * fixed sphere counts with its mass) */
        const double mi = defect_mass(o, s, i, reverse), mj = defect_mass(o, s, i + 1, reverse);
        grn_force_law law;
        rc = grn_force_law_tsuji(s->k, o->alpha, mi * mj / (mi + mj), &law);
        if (rc == GRN_OK)
            rc = grn_network_add_contact(net, i, i + 1, &law, NULL);
    }
    *out = net;
    return rc;
}

typedef struct ramp {
    double a, omega, t_ramp;
} ramp;

static int ramped_sine(void *ctx, double t, double *u, double *v, double *acc)
{
    const ramp *r = ctx;
    double s = 1.0, ds = 0.0, dds = 0.0;
    if (t < r->t_ramp) {
        const double w = PI / (2.0 * r->t_ramp), th = w * t;
        s = sin(th) * sin(th);
        ds = w * sin(2.0 * th);
        dds = 2.0 * w * w * cos(2.0 * th);
    }
    const double sn = sin(r->omega * t), cs = cos(r->omega * t), w = r->omega;
    *u = r->a * s * sn;
    *v = r->a * (ds * sn + s * w * cs);
    *acc = r->a * (dds * sn + 2.0 * ds * w * cs - s * w * w * sn);
    return GRN_OK;
}

/* The static state: the layout is the equilibrium (the solver must find
 * u = 0 to round-off), then the simulation starts from it. */
static int start_static(const options *o, grn_network *net, grn_sim *sim)
{
    const size_t n = o->n + 2;
    double *u = malloc(2 * n * sizeof *u);
    grn_equilibrium_report rep;
    int rc = u ? grn_equilibrium_solve(net, NULL, u, &rep) : GRN_ENOMEM;
    if (rc != GRN_OK && u)
        fprintf(stderr, PROG ": %s: the static equilibrium: %s\n", grn_strerror(rc), rep.message);
    if (rc == GRN_OK)
        rc = grn_equilibrium_start(sim, net, NULL, u);
    free(u);
    return rc;
}

/* What the far sphere feels: the RMS of its dynamic force over F0, and
 * the share of that force's power at frequencies below the cutoff (the
 * pass band), from the FFT of the window. */
typedef struct transmitted {
    double rms, passband;
} transmitted;

static int force_spectrum(const scene *s, size_t count, double dt_sample, double *df,
                          transmitted *out, FILE *file, double a)
{
    double *im = calloc(count, sizeof *im);
    if (!im)
        return GRN_ENOMEM;
    int rc = grn_spectrum_fft(count, df, im, GRN_SPECTRUM_FORWARD);
    double total = 0.0, below = 0.0;
    for (size_t k = 1; rc == GRN_OK && k < count; k++) { /* k = 0: the mean, left out */
        const double f = 2.0 * PI * (double)(k <= count / 2 ? k : count - k) / ((double)count * dt_sample);
        const double p = df[k] * df[k] + im[k] * im[k];
        total += p;
        below += f < s->omega_c ? p : 0.0;
    }
    if (rc == GRN_OK && file) {
        fprintf(file, "# a/delta0 %.6g\n", a);
        for (size_t k = 1; k <= count / 2; k++)
            fprintf(file, "%.6f %.6e\n",
                    2.0 * PI * (double)k / ((double)count * dt_sample) / s->omega_c,
                    2.0 * hypot(df[k], im[k]) / (double)count);
        fprintf(file, "\n\n");
    }
    if (rc == GRN_OK) {
        out->rms = sqrt(total) / (double)count; /* Parseval, the mean left out */
        out->passband = total > 0.0 ? below / total : 0.0;
    }
    free(im);
    return rc;
}

static int run_one(const options *o, const scene *s, int reverse, double a, transmitted *out,
                   FILE *file)
{
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    const double period = 2.0 * PI / s->omega, dt_sample = period / SAMPLES_PER_PERIOD;
    const size_t count = (size_t)WINDOW_PERIODS * SAMPLES_PER_PERIOD;
    double *df = malloc(count * sizeof *df);
    int rc = df ? build_network(o, s, reverse, &net) : GRN_ENOMEM;
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.dt = dt_sample / ceil(dt_sample * fmax(s->omega, s->omega_d) / STEP_OVER_OMEGA);
    if (rc == GRN_OK)
        rc = grn_sim_create(&sim, net, &so);
    if (rc == GRN_OK)
        rc = start_static(o, net, sim);
    ramp r = {a * s->delta0, s->omega, RAMP_PERIODS * period};
    grn_drive d = GRN_DRIVE_INIT;
    d.kind = GRN_DRIVE_CALLBACK;
    d.motion = ramped_sine;
    d.ctx = &r;
    if (rc == GRN_OK)
        rc = grn_sim_drive(sim, 0, &d);
    const double t0 = (RAMP_PERIODS + SETTLE_PERIODS) * period;
    for (size_t j = 0; rc == GRN_OK && j < count; j++) {
        double f[2];
        rc = grn_sim_advance_to(sim, t0 + (double)j * dt_sample);
        if (rc == GRN_OK)
            rc = grn_sim_body_force(sim, o->n + 1, f);
        df[j] = (f[0] - o->f0) / o->f0; /* from the static force: no cancellation */
    }
    if (rc == GRN_OK)
        rc = force_spectrum(s, count, dt_sample, df, out, file, a);
    if (rc != GRN_OK)
        fprintf(stderr, PROG ": %s: the %s run at a = %g delta0 failed: %s\n", grn_strerror(rc),
                reverse ? "reverse" : "forward", a,
                sim ? grn_sim_last_error(sim) : net ? grn_network_last_error(net) : "");
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    free(df);
    return rc;
}

int main(int argc, char **argv)
{
    static const double sweep[] = {0.001, 0.003, 0.01, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3};
    options o;
    memset(&o, 0, sizeof o);
    o.n = 20;
    o.defect_at = 2;
    o.defect_ratio = 0.35;
    o.omega_ratio = 0.97;
    o.f0 = 10.0;
    o.alpha = 0.02;
    o.n_amplitudes = (int)(sizeof sweep / sizeof sweep[0]);
    memcpy(o.amplitudes, sweep, sizeof sweep);
    int prc = parse_options(argc, argv, &o);
    if (prc == 1)
        return CLI_EXIT_OK;
    if (prc != 0)
        return CLI_EXIT_USAGE;
    scene s;
    int rc = make_scene(&o, &s);
    if (rc != GRN_OK) {
        fprintf(stderr, PROG ": %s: the chain's constants or modes\n", grn_strerror(rc));
        return CLI_EXIT_FAILED;
    }
    FILE *file = NULL;
    if (o.spectrum && !(file = fopen(o.spectrum, "w"))) {
        fprintf(stderr, PROG ": --spectrum: cannot write %s\n", o.spectrum);
        return CLI_EXIT_FAILED;
    }
    if (o.csv)
        printf("amplitude_over_delta0,forward_over_F0,reverse_over_F0,ratio,forward_passband,"
               "reverse_passband\n");
    else
        printf("chain of %zu free spheres, defect %.3g m at sphere %zu, F0 = %g N, Tsuji alpha %g\n"
               "cutoff %.6e rad/s, defect mode %.6e rad/s, drive %.6e rad/s (%g of it, %.4f of the "
               "cutoff)\n"
               "F/F0: RMS dynamic force on the far sphere over F0; pass: its power's share below the "
               "cutoff\n"
               "%10s %14s %14s %11s %9s %9s\n",
               o.n, o.defect_ratio, o.defect_at, o.f0, o.alpha, s.omega_c, s.omega_d, s.omega,
               o.omega_ratio, s.omega / s.omega_c, "a/delta0", "forward F/F0", "reverse F/F0",
               "fwd/rev", "fwd pass", "rev pass");
    for (int k = 0; k < o.n_amplitudes && rc == GRN_OK; k++) {
        transmitted fwd, rev;
        rc = run_one(&o, &s, 0, o.amplitudes[k], &fwd, file);
        if (rc == GRN_OK)
            rc = run_one(&o, &s, 1, o.amplitudes[k], &rev, NULL);
        if (rc != GRN_OK)
            break;
        if (o.csv)
            printf("%.17g,%.17g,%.17g,%.17g,%.6f,%.6f\n", o.amplitudes[k], fwd.rms, rev.rms,
                   fwd.rms / rev.rms, fwd.passband, rev.passband);
        else
            printf("%10.4g %14.6e %14.6e %11.4g %9.4f %9.4f\n", o.amplitudes[k], fwd.rms, rev.rms,
                   fwd.rms / rev.rms, fwd.passband, rev.passband);
        fflush(stdout);
    }
    if (file && fclose(file) != 0 && rc == GRN_OK) {
        fprintf(stderr, PROG ": --spectrum: writing %s failed\n", o.spectrum);
        rc = GRN_EINVAL;
    }
    return rc == GRN_OK ? CLI_EXIT_OK : CLI_EXIT_FAILED;
}
