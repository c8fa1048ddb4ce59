/*
 * spectrum: the normal modes of a precompressed chain. Grain 0 is a fixed
 * sphere of the same kind as the others, grains 1..N are free and a static
 * force F0 pushes grain N toward grain 0 (fixed-free), so every contact
 * carries F0 and has the linear stiffness K2 = (3/2) k^(2/3) F0^(1/3).
 * Prints the N angular frequencies in increasing order, beside the closed
 * form 2 sqrt(K2/m) sin((2j - 1) pi / (2 (2N + 1))) of the monatomic chain,
 * or the band edges of the diatomic one (docs/precompressed.md).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <granular/granular.h>

#include "cli.h"

#define PROG "spectrum"
#define PI 3.14159265358979323846
/* Largest chain: the frequencies cost O(N^2) (1e4 grains in about half a
 * second), so 1e5 grains take about a minute. */
#define MAX_N 100000.0

typedef struct options {
    size_t n;
    double f0, mass_ratio;
    grn_material mat;
    double d;
    int csv;
} options;

#define HELP                                                                                 \
    "usage: spectrum [--n N] [--F0 NEWTON] [--mass-ratio R] [--E PA] [--nu NU]\n"            \
    "                [--density KG_M3] [--d M] [--csv]\n"                                    \
    "Normal modes of a precompressed chain of spheres, grain 0 fixed, grains 1..N free.\n"   \
    "\n"                                                                                     \
    "A static force F0 pushes grain N toward grain 0, so every contact carries F0 and,\n"    \
    "for small motions, is a spring K2 = (3/2) k^(2/3) F0^(1/3), k = (4/3) E* sqrt(R*) the\n" \
    "Hertz constant of two spheres of the material (docs/precompressed.md). The N angular\n" \
    "frequencies of the fixed-free chain of springs come from the library's tridiagonal\n"  \
    "eigensolver. A monatomic chain's are printed beside the closed form\n"                  \
    "2 sqrt(K2/m) sin((2j - 1) pi / (2 (2N + 1))), j = 1..N; a diatomic chain's beside the\n" \
    "band edges of the infinite chain.\n"                                                    \
    "\n"                                                                                     \
    "Options:\n"                                                                             \
    "  --n N             free grains, a whole number from 1 to 1e5; 50\n"                    \
    "  --F0 NEWTON       static force on grain N, N, > 0; 10\n"                              \
    "  --mass-ratio R    R != 1: grains alternate m, R m, starting with m at grain 1\n"      \
    "                    (same radius and Hertz constant), R > 0; 1\n"                       \
    "  --E PA            Young's modulus of the spheres, Pa; 193e9 (the paper's steel)\n"    \
    "  --nu NU           Poisson ratio, -1 < NU < 0.5; 0.3\n"                                \
    "  --density KG_M3   density; 7899 (0.517 g for a 5 mm sphere)\n"                        \
    "  --d M             diameter of the spheres, m; 5e-3\n"                                 \
    "  --csv             the header mode,omega_rad_s and one row per mode (mode = 1..N)\n"   \
    "                    in increasing frequency\n"                                          \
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
        } else if (strcmp(a, "--F0") == 0) {
            rc = cli_positive_option(PROG, a, val, "a static force must be a finite number of newtons > 0",
                                     &o->f0);
        } else if (strcmp(a, "--mass-ratio") == 0) {
            rc = cli_positive_option(PROG, a, val, "a mass ratio must be a finite number > 0",
                                     &o->mass_ratio);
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

/* The chain of springs of the N free grains: the contact with the fixed
 * grain 0 is the wall spring at its first end, the last end is free (the
 * static force does not change the stiffness). */
typedef struct chain {
    double m, k, k2;
    double *mass, *stiffness;
    grn_linchain lin;
} chain;

static int build_chain(const options *o, chain *c)
{
    const double r = 0.5 * o->d;
    int rc = grn_material_sphere_mass(&o->mat, o->d, &c->m);
    if (rc == GRN_OK)
        rc = grn_material_hertz_k(&o->mat, r, &o->mat, r, &c->k);
    if (rc == GRN_OK)
        rc = grn_linchain_hertz_stiffness(c->k, o->f0, &c->k2);
    if (rc != GRN_OK)
        return rc;
    c->mass = malloc(o->n * sizeof *c->mass);
    c->stiffness = malloc((o->n > 1 ? o->n - 1 : 1) * sizeof *c->stiffness);
    if (!c->mass || !c->stiffness)
        return GRN_ENOMEM;
    for (size_t i = 0; i < o->n; i++)
        c->mass[i] = i % 2 == 0 ? c->m : o->mass_ratio * c->m;
    for (size_t i = 0; i + 1 < o->n; i++)
        c->stiffness[i] = c->k2;
    grn_linchain lin = GRN_LINCHAIN_INIT;
    lin.n = o->n;
    lin.mass = c->mass;
    lin.stiffness = o->n > 1 ? c->stiffness : NULL;
    lin.wall_stiffness[0] = c->k2;
    c->lin = lin;
    return GRN_OK;
}

/* The fixed-free monatomic chain's j-th frequency (j = 1..n). */
static double closed_form(double k2, double m, size_t n, size_t j)
{
    return 2.0 * sqrt(k2 / m) * sin((2.0 * (double)j - 1.0) * PI / (2.0 * (2.0 * (double)n + 1.0)));
}

static void print_text(const options *o, const chain *c, const double *omega)
{
    const int mono = o->mass_ratio == 1.0;
    printf("fixed-free chain of %zu free grains, F0 = %g N, m = %.6g kg, k = %.6g N/m^1.5\n", o->n,
           o->f0, c->m, c->k);
    printf("static overlap (F0/k)^(2/3) = %.6e m, K2 = %.6e N/m, cutoff 2 sqrt(K2/m) = %.6e rad/s\n",
           pow(o->f0 / c->k, 2.0 / 3.0), c->k2, 2.0 * sqrt(c->k2 / c->m));
    if (mono) {
        double worst = 0.0;
        printf("%6s %22s %22s %10s\n", "mode", "omega_rad_s", "closed_form", "rel_diff");
        for (size_t j = 1; j <= o->n; j++) {
            const double w = closed_form(c->k2, c->m, o->n, j);
            const double rel = fabs(omega[j - 1] - w) / w;
            worst = fmax(worst, rel);
            printf("%6zu %22.15e %22.15e %10.2e\n", j, omega[j - 1], w, rel);
        }
        printf("largest relative difference from the closed form: %.2e\n", worst);
        return;
    }
    const double big = fmax(c->m, o->mass_ratio * c->m), small = fmin(c->m, o->mass_ratio * c->m);
    printf("%6s %22s\n", "mode", "omega_rad_s");
    for (size_t j = 1; j <= o->n; j++)
        printf("%6zu %22.15e\n", j, omega[j - 1]);
    printf("infinite diatomic chain (masses %.6g and %.6g kg): acoustic band up to sqrt(2K2/M) = %.6e,\n",
           small, big, sqrt(2.0 * c->k2 / big));
    printf("optical band from sqrt(2K2/m) = %.6e to sqrt(2K2(1/m+1/M)) = %.6e rad/s\n",
           sqrt(2.0 * c->k2 / small), sqrt(2.0 * c->k2 * (1.0 / small + 1.0 / big)));
}

int main(int argc, char **argv)
{
    options o;
    memset(&o, 0, sizeof o);
    o.n = 50;
    o.f0 = 10.0;
    o.mass_ratio = 1.0;
    o.mat = (grn_material)GRN_MATERIAL_PAPER_STEEL;
    o.d = 5.0e-3;
    int prc = parse_options(argc, argv, &o);
    if (prc == 1)
        return CLI_EXIT_OK;
    if (prc != 0)
        return CLI_EXIT_USAGE;
    chain c;
    memset(&c, 0, sizeof c);
    double *omega = NULL;
    int rc = build_chain(&o, &c);
    if (rc == GRN_OK) {
        omega = malloc(o.n * sizeof *omega);
        rc = omega ? grn_linchain_modes(&c.lin, 0, o.n, omega, NULL) : GRN_ENOMEM;
    }
    if (rc == GRN_OK && o.csv) {
        printf("mode,omega_rad_s\n");
        for (size_t j = 0; j < o.n; j++)
            printf("%zu,%.17g\n", j + 1, omega[j]);
    } else if (rc == GRN_OK) {
        print_text(&o, &c, omega);
    } else {
        fprintf(stderr, PROG ": %s: the modes of the chain could not be computed\n", grn_strerror(rc));
    }
    free(omega);
    free(c.mass);
    free(c.stiffness);
    return rc == GRN_OK ? CLI_EXIT_OK : CLI_EXIT_FAILED;
}
