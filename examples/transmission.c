/*
 * transmission: the steady response of a precompressed chain to a harmonic
 * drive. Grain 0 is a fixed sphere moved by u0(t) = a sin(omega t), grains
 * 1..N are free, a static force F0 pushes grain N toward grain 0. Prints
 * the amplitude and phase of every grain, u_i(t) = A_i sin(omega t + phi_i),
 * from the linear solve (frequency domain) or from a driven run of the
 * nonlinear Hertz chain whose steady motion is fitted
 * (docs/precompressed.md).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <granular/granular.h>

#include "cli.h"

#define PROG "transmission"
#define PI 3.14159265358979323846
#define MAX_N 100000.0

/* The driven run (--method time): the drive's amplitude grows as
 * sin^2(pi t / (2 T_r)) (so that the chain's own modes are barely
 * excited), then a window of T_f is sampled SAMPLES_PER_PERIOD times a
 * period and the component at omega is measured with a Hann window (other
 * frequencies leak in as 1 / (delta omega T_f)^3). Both spans are whole
 * periods, at least RAMP_PERIODS and FIT_PERIODS, and at least
 * RAMP_SPAN / delta omega and FIT_SPAN / delta omega, delta omega the
 * distance from omega to the nearest mode of the chain held at grain 0: a
 * free mode that close beats with the drive over 2 pi / delta omega. A
 * window longer than MAX_FIT_PERIODS is refused (too close to a
 * resonance). The step is STEP_OVER_CUTOFF / omega_c of Yoshida's
 * sixth-order method, whose phase error (omega dt)^6 is then far below the
 * fit's. */
#define RAMP_PERIODS 100.0
#define FIT_PERIODS 200.0
#define RAMP_SPAN 40.0
#define FIT_SPAN 80.0
#define MAX_FIT_PERIODS 20000.0
#define SAMPLES_PER_PERIOD 16
#define STEP_OVER_CUTOFF 0.1

typedef enum method { METHOD_LINEAR, METHOD_TIME } method;

typedef struct options {
    size_t n;
    double f0, omega_ratio, amplitude;
    method how;
    grn_material mat;
    double d;
    int csv;
} options;

#define HELP                                                                                 \
    "usage: transmission [--n N] [--F0 NEWTON] [--omega-ratio X] [--amplitude A]\n"          \
    "                    [--method linear|time] [--E PA] [--nu NU] [--density KG_M3]\n"      \
    "                    [--d M] [--csv]\n"                                                  \
    "Steady response of a precompressed chain to a harmonic drive at its first grain.\n"     \
    "\n"                                                                                     \
    "Grain 0, a fixed sphere like the others, is moved by u0(t) = a sin(omega t); grains\n"  \
    "1..N are free and a static force F0 pushes grain N toward grain 0, so every contact\n"  \
    "carries F0 and is, for small motions, a spring K2 = (3/2) k^(2/3) F0^(1/3). The drive\n" \
    "frequency is given against the cutoff omega_c = 2 sqrt(K2/m); the amplitude a against\n" \
    "the static overlap delta0 = (F0/k)^(2/3). Each grain moves as\n"                        \
    "u_i(t) = A_i sin(omega t + phi_i) about its place at rest. Below the cutoff waves\n"    \
    "pass (standing waves of the finite chain); above it A_i falls by e^(-kappa) per\n"      \
    "grain, kappa = 2 arccosh(omega/omega_c) (docs/precompressed.md).\n"                     \
    "\n"                                                                                     \
    "--method linear solves the chain of springs in the frequency domain. --method time\n"  \
    "runs the nonlinear Hertz chain from its static equilibrium (equilibrium.h), the\n"     \
    "drive's amplitude growing smoothly over at least 100 periods, and fits the component\n" \
    "at omega over at least the next 200 periods (Hann window, the library's DFT); both\n"  \
    "spans grow as 1/delta omega near a mode of the chain (delta omega the distance to it)\n" \
    "and a drive that would need more than 20000 periods fails. The two agree when a is\n"  \
    "small next to delta0; a resonance (omega one of the chain's modes) has no linear\n"    \
    "answer.\n"                                                                              \
    "\n"                                                                                     \
    "Options:\n"                                                                             \
    "  --n N             free grains, a whole number from 1 to 1e5; 60\n"                    \
    "  --F0 NEWTON       static force on grain N, N, > 0; 10\n"                              \
    "  --omega-ratio X   drive frequency over the cutoff omega_c, > 0; 0.5\n"                \
    "  --amplitude A     drive amplitude over the static overlap, > 0; 1e-3\n"               \
    "  --method NAME     linear or time; linear\n"                                           \
    "  --E PA            Young's modulus of the spheres, Pa; 193e9 (the paper's steel)\n"    \
    "  --nu NU           Poisson ratio, -1 < NU < 0.5; 0.3\n"                                \
    "  --density KG_M3   density; 7899 (0.517 g for a 5 mm sphere)\n"                        \
    "  --d M             diameter of the spheres, m; 5e-3\n"                                 \
    "  --csv             the header grain,amplitude_m,phase_rad and one row per grain\n"     \
    "                    (0..N)\n"                                                           \
    "  -h, --help        print this help and exit\n"                                         \
    "\n" CLI_HELP_EXIT_STATUS

/* 0 to run, 1 after --help, or CLI_EXIT_USAGE. */
static int parse_options(int argc, char **argv, options *o)
{
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *val = i + 1 < argc ? argv[i + 1] : NULL;
        int rc = 0, takes = 1;
        double x;
        if (cli_is_help(a)) {
            fputs(HELP, stdout);
            return 1;
        } else if (strcmp(a, "--csv") == 0) {
            o->csv = 1, takes = 0;
        } else if (strcmp(a, "--n") == 0) {
            if (!val)
                return cli_missing_value(PROG, a, "a whole number from 1 to 1e5");
            if (cli_whole(val, 1.0, MAX_N, &x) != 0)
                return cli_bad_value(PROG, a, val, "free grains must be a whole number from 1 to 1e5");
            o->n = (size_t)x;
        } else if (strcmp(a, "--method") == 0) {
            if (!val)
                return cli_missing_value(PROG, a, "linear or time");
            if (strcmp(val, "linear") == 0)
                o->how = METHOD_LINEAR;
            else if (strcmp(val, "time") == 0)
                o->how = METHOD_TIME;
            else
                return cli_bad_value(PROG, a, val, "must be linear or time");
        } else if (strcmp(a, "--F0") == 0) {
            rc = cli_positive_option(PROG, a, val, "a static force must be a finite number of newtons > 0",
                                     &o->f0);
        } else if (strcmp(a, "--omega-ratio") == 0) {
            rc = cli_positive_option(PROG, a, val, "the frequency over the cutoff must be a finite number > 0",
                                &o->omega_ratio);
        } else if (strcmp(a, "--amplitude") == 0) {
            rc = cli_positive_option(PROG, a, val, "the amplitude over the static overlap must be a finite number > 0",
                                &o->amplitude);
        } else if (strcmp(a, "--E") == 0) {
            rc = cli_positive_option(PROG, a, val, "Young's modulus must be a finite number of pascals > 0",
                                     &o->mat.E);
        } else if (strcmp(a, "--density") == 0) {
            rc = cli_positive_option(PROG, a, val, "a density must be a finite number > 0",
                                     &o->mat.density);
        } else if (strcmp(a, "--d") == 0) {
            rc = cli_positive_option(PROG, a, val, "a diameter must be a finite number of metres > 0",
                                     &o->d);
        } else if (strcmp(a, "--nu") == 0) {
            if (!val)
                return cli_missing_value(PROG, a, "a Poisson ratio in (-1, 0.5)");
            if (cli_number(val, &x) != 0 || !(x > -1.0 && x < 0.5))
                return cli_bad_value(PROG, a, val, "a Poisson ratio must be a number in (-1, 0.5)");
            o->mat.nu = x;
        } else {
            return cli_unknown(PROG, a);
        }
        if (rc != 0)
            return rc;
        i += takes;
    }
    return 0;
}

/* The chain's constants: sphere mass, Hertz constant, static overlap,
 * contact spring, cutoff, and the drive (rad/s, m). */
typedef struct scene {
    double m, k, delta0, k2, omega_c, omega, a;
} scene;

static int make_scene(const options *o, scene *s)
{
    const double r = 0.5 * o->d;
    int rc = grn_material_sphere_mass(&o->mat, o->d, &s->m);
    if (rc == GRN_OK)
        rc = grn_material_hertz_k(&o->mat, r, &o->mat, r, &s->k);
    if (rc == GRN_OK)
        rc = grn_linchain_hertz_stiffness(s->k, o->f0, &s->k2);
    if (rc != GRN_OK)
        return rc;
    s->delta0 = pow(o->f0 / s->k, 2.0 / 3.0);
    s->omega_c = 2.0 * sqrt(s->k2 / s->m);
    s->omega = o->omega_ratio * s->omega_c;
    s->a = o->amplitude * s->delta0;
    return isfinite(s->omega) && isfinite(s->a) && s->a > 0.0 ? GRN_OK : GRN_EDOMAIN;
}

/* Wrap an angle into (-pi, pi]. */
static double wrap(double phi)
{
    phi = remainder(phi, 2.0 * PI);
    return phi <= -PI ? phi + 2.0 * PI : phi;
}

/* The linear solve: the N + 1 grains as a chain of springs, grain 0's
 * displacement prescribed. A drive a cos(omega t) gives U_i with
 * u_i = |U_i| cos(omega t + arg U_i); the drive a sin(omega t) is the same
 * delayed by a quarter period, so u_i = |U_i| sin(omega t + arg U_i). */
static int solve_linear(const options *o, const scene *s, double *amp, double *phase)
{
    const size_t n = o->n + 1;
    double *mass = malloc(n * sizeof *mass), *spring = malloc(o->n * sizeof *spring);
    double *re = malloc(n * sizeof *re), *im = malloc(n * sizeof *im);
    int rc = mass && spring && re && im ? GRN_OK : GRN_ENOMEM;
    if (rc == GRN_OK) {
        for (size_t i = 0; i < n; i++)
            mass[i] = s->m;
        for (size_t i = 0; i < o->n; i++)
            spring[i] = s->k2;
        grn_linchain lin = GRN_LINCHAIN_INIT;
        lin.n = n;
        lin.mass = mass;
        lin.stiffness = spring;
        rc = grn_linchain_response(&lin, s->omega, GRN_LINCHAIN_DISPLACEMENT, 0, s->a, re, im);
        if (rc == GRN_EDOMAIN)
            fprintf(stderr, PROG ": omega = %.9g rad/s is a resonance of the chain: no steady answer\n",
                    s->omega);
    }
    for (size_t i = 0; rc == GRN_OK && i < n; i++) {
        amp[i] = hypot(re[i], im[i]);
        phase[i] = wrap(atan2(im[i], re[i]));
    }
    free(mass);
    free(spring);
    free(re);
    free(im);
    return rc;
}

/* The drive of the run: a sin(omega t) with the envelope
 * s(t) = sin^2(pi t / (2 T_r)) for t < T_r, 1 after. */
/* The Hertz chain: grains 0..N touching along x, grain 0 fixed. */
static int build_network(const options *o, grn_network **out)
{
    const double axis[2] = {1.0, 0.0}, r = 0.5 * o->d;
    grn_network *net = NULL;
    int rc = grn_network_create(&net);
    double m = 0.0;
    if (rc == GRN_OK)
        rc = grn_material_sphere_mass(&o->mat, o->d, &m);
    for (size_t i = 0; rc == GRN_OK && i <= o->n; i++) {
        const double x[2] = {(double)i * o->d, 0.0};
        rc = grn_network_add_grain(net, m, r, x, axis, NULL);
        if (rc == GRN_OK)
            rc = grn_network_set_material(net, i, &o->mat);
    }
    if (rc == GRN_OK)
        rc = grn_network_fix_grain(net, 0);
    for (size_t i = 0; rc == GRN_OK && i < o->n; i++) {
        grn_force_law law;
        rc = grn_network_hertz_law(net, i, i + 1, &law);
        if (rc == GRN_OK)
            rc = grn_network_add_contact(net, i, i + 1, &law, NULL);
    }
    if (rc != GRN_OK)
        fprintf(stderr, PROG ": %s: %s\n", grn_strerror(rc),
                net ? grn_network_last_error(net) : "making the network");
    *out = net;
    return rc;
}

/* The static state from the library's solver (every contact carries F0:
 * grain i sits i delta0 closer to grain 0 than at first touch), and the
 * simulation started from it with the static force on grain N. */
static int load_chain(const options *o, const grn_network *net, grn_sim *sim)
{
    const size_t n = o->n + 1;
    double *force = calloc(2 * n, sizeof *force), *u = malloc(2 * n * sizeof *u);
    int rc = force && u ? GRN_OK : GRN_ENOMEM;
    grn_equilibrium_options eo = GRN_EQUILIBRIUM_OPTIONS_INIT;
    grn_equilibrium_report rep;
    if (rc == GRN_OK) {
        force[2 * o->n] = -o->f0;
        eo.force = force;
        rc = grn_equilibrium_solve(net, &eo, u, &rep);
        if (rc != GRN_OK)
            fprintf(stderr, PROG ": %s: the static equilibrium: %s\n", grn_strerror(rc), rep.message);
    }
    if (rc == GRN_OK)
        rc = grn_equilibrium_start(sim, net, &eo, u);
    free(force);
    free(u);
    return rc;
}

/* Sample every grain's displacement from its static place at t_j. */
static int sample_run(const options *o, const scene *s, grn_sim *sim, double t0, double dt_sample,
                      size_t count, double *t, double *x)
{
    const size_t n = o->n + 1;
    int rc = grn_sim_advance_to(sim, t0);
    for (size_t j = 0; rc == GRN_OK && j < count; j++) {
        t[j] = t0 + (double)j * dt_sample;
        rc = grn_sim_advance_to(sim, t[j]);
        for (size_t i = 0; rc == GRN_OK && i < n; i++) {
            double u[2];
            rc = grn_sim_displacement(sim, i, u);
            x[i * count + j] = u[0] + (double)i * s->delta0;
        }
    }
    return rc;
}

/* The distance from omega to the nearest mode of the chain of springs
 * whose grain 0 is held (the drive's grain at rest), rad/s. */
static int nearest_mode(const options *o, const scene *s, double *distance)
{
    double *mass = malloc(o->n * sizeof *mass), *spring = malloc(o->n * sizeof *spring);
    double *omega = malloc(o->n * sizeof *omega);
    int rc = mass && spring && omega ? GRN_OK : GRN_ENOMEM;
    for (size_t i = 0; rc == GRN_OK && i < o->n; i++)
        mass[i] = s->m, spring[i] = s->k2;
    grn_linchain lin = GRN_LINCHAIN_INIT;
    lin.n = o->n;
    lin.mass = mass;
    lin.stiffness = spring;
    lin.wall_stiffness[0] = s->k2;
    if (rc == GRN_OK)
        rc = grn_linchain_modes(&lin, 0, o->n, omega, NULL);
    *distance = INFINITY;
    for (size_t j = 0; rc == GRN_OK && j < o->n; j++)
        *distance = fmin(*distance, fabs(omega[j] - s->omega));
    free(mass);
    free(spring);
    free(omega);
    return rc;
}

/* The driven run and its fit: u_i = A cos(omega t + phi) from the DFT is
 * A sin(omega t + phi + pi/2). */
static int run_time(const options *o, const scene *s, double *amp, double *phase)
{
    const double period = 2.0 * PI / s->omega, dt_sample = period / SAMPLES_PER_PERIOD;
    double gap;
    int rc = nearest_mode(o, s, &gap);
    if (rc != GRN_OK)
        return rc;
    const double ramp_periods = ceil(fmax(RAMP_PERIODS, RAMP_SPAN / gap / period));
    const double fit_periods = ceil(fmax(FIT_PERIODS, FIT_SPAN / gap / period));
    if (!(fit_periods <= MAX_FIT_PERIODS)) {
        fprintf(stderr,
                PROG ": omega = %.9g rad/s is %.3g rad/s from a mode of the chain: its steady state"
                     " would take more than %g periods to measure (--method linear answers)\n",
                s->omega, gap, MAX_FIT_PERIODS);
        return GRN_EDOMAIN;
    }
    const size_t count = (size_t)fit_periods * SAMPLES_PER_PERIOD + 1, n = o->n + 1;
    const double t_ramp = ramp_periods * period;
    grn_network *net = NULL;
    grn_sim *sim = NULL;
    double *t = malloc(count * sizeof *t), *x = malloc(n * count * sizeof *x);
    rc = t && x ? build_network(o, &net) : GRN_ENOMEM;
    grn_sim_options so = GRN_SIM_OPTIONS_INIT;
    so.integrator = grn_integrator_yoshida6;
    so.dt = dt_sample / ceil(dt_sample / (STEP_OVER_CUTOFF / s->omega_c));
    if (rc == GRN_OK)
        rc = grn_sim_create(&sim, net, &so);
    if (rc == GRN_OK)
        rc = load_chain(o, net, sim);
    /* a sin(omega t), its amplitude ramped up as sin^2(pi t / (2 T_r)) */
    grn_drive drive = GRN_DRIVE_INIT;
    drive.amplitude = s->a;
    drive.omega = s->omega;
    drive.ramp = t_ramp;
    if (rc == GRN_OK)
        rc = grn_sim_drive(sim, 0, &drive);
    if (rc == GRN_OK)
        rc = sample_run(o, s, sim, t_ramp, dt_sample, count, t, x);
    for (size_t i = 0; rc == GRN_OK && i < n; i++) {
        double c_amp, c_phase;
        rc = grn_spectrum_dft(count, t, x + i * count, GRN_SPECTRUM_HANN, 1, &s->omega, &c_amp,
                              &c_phase);
        amp[i] = c_amp;
        phase[i] = wrap(c_phase + 0.5 * PI);
    }
    if (rc != GRN_OK)
        fprintf(stderr, PROG ": %s: the driven run failed: %s\n", grn_strerror(rc),
                sim ? grn_sim_last_error(sim) : net ? grn_network_last_error(net) : "out of memory");
    grn_sim_destroy(sim);
    grn_network_destroy(net);
    free(t);
    free(x);
    return rc;
}

/* The linear answer's nonlinear error estimate (grn_linchain_nonlinear_error()):
 * the strain eps and E, or -1 for both where there is none (a resonance). */
static void nonlinear_error(const options *o, const scene *s, double *eps, double *estimate)
{
    const size_t n = o->n + 1;
    double *mass = malloc(n * sizeof *mass), *spring = malloc(o->n * sizeof *spring);
    double *overlap = malloc((n + 1) * sizeof *overlap);
    *eps = *estimate = -1.0;
    if (mass && spring && overlap) {
        for (size_t i = 0; i < n; i++)
            mass[i] = s->m;
        for (size_t i = 0; i < o->n; i++)
            spring[i] = s->k2;
        for (size_t i = 0; i <= n; i++)
            overlap[i] = s->delta0;
        grn_linchain lin = GRN_LINCHAIN_INIT;
        lin.n = n;
        lin.mass = mass;
        lin.stiffness = spring;
        if (grn_linchain_nonlinear_error(&lin, s->omega, GRN_LINCHAIN_DISPLACEMENT, 0, s->a, overlap,
                                         eps, estimate) != GRN_OK)
            *eps = *estimate = -1.0;
    }
    free(mass);
    free(spring);
    free(overlap);
}

static void print_text(const options *o, const scene *s, const double *amp, const double *phase)
{
    double strain, estimate;
    nonlinear_error(o, s, &strain, &estimate);
    printf("chain of %zu free grains after a driven grain 0, F0 = %g N, %s\n", o->n, o->f0,
           o->how == METHOD_LINEAR ? "linear solve" : "driven Hertz chain, fitted");
    printf("static overlap delta0 = %.6e m, K2 = %.6e N/m, cutoff omega_c = %.6e rad/s\n",
           s->delta0, s->k2, s->omega_c);
    printf("drive a = %.6e m (%g delta0), omega = %.6e rad/s (%g omega_c)\n", s->a, o->amplitude,
           s->omega, o->omega_ratio);
    if (o->omega_ratio > 1.0)
        printf("above the cutoff: decay per grain e^(-kappa), kappa = 2 arccosh(omega/omega_c) = %.6f\n",
               2.0 * acosh(o->omega_ratio));
    if (strain >= 0.0)
        printf("largest contact strain over delta0 eps = %.3e; the linear amplitudes' nonlinear\n"
               "error estimate (3/32) eps^2 S = %.3e (grn_linchain_nonlinear_error())\n",
               strain, estimate);
    printf("%6s %22s %12s\n", "grain", "amplitude_m", "phase_rad");
    for (size_t i = 0; i <= o->n; i++)
        printf("%6zu %22.15e %12.8f\n", i, amp[i], phase[i]);
}

int main(int argc, char **argv)
{
    options o;
    memset(&o, 0, sizeof o);
    o.n = 60;
    o.f0 = 10.0;
    o.omega_ratio = 0.5;
    o.amplitude = 1e-3;
    o.how = METHOD_LINEAR;
    o.mat = (grn_material)GRN_MATERIAL_PAPER_STEEL;
    o.d = 5.0e-3;
    int prc = parse_options(argc, argv, &o);
    if (prc == 1)
        return CLI_EXIT_OK;
    if (prc != 0)
        return CLI_EXIT_USAGE;
    scene s;
    int rc = make_scene(&o, &s);
    if (rc != GRN_OK) {
        fprintf(stderr, PROG ": %s: the chain's constants are out of range\n", grn_strerror(rc));
        return CLI_EXIT_FAILED;
    }
    double *amp = malloc((o.n + 1) * sizeof *amp), *phase = malloc((o.n + 1) * sizeof *phase);
    if (!amp || !phase)
        rc = GRN_ENOMEM;
    else if (o.how == METHOD_LINEAR)
        rc = solve_linear(&o, &s, amp, phase);
    else
        rc = run_time(&o, &s, amp, phase);
    if (rc == GRN_OK && o.csv) {
        printf("grain,amplitude_m,phase_rad\n");
        for (size_t i = 0; i <= o.n; i++)
            printf("%zu,%.17g,%.17g\n", i, amp[i], phase[i]);
    } else if (rc == GRN_OK) {
        print_text(&o, &s, amp, phase);
    } else if (rc == GRN_ENOMEM) {
        fprintf(stderr, PROG ": out of memory\n");
    }
    free(amp);
    free(phase);
    return rc == GRN_OK ? CLI_EXIT_OK : CLI_EXIT_FAILED;
}
