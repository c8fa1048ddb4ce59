/*
 * Quasi-particle theory of a Y junction (docs/theory.md) for branch angles
 * 30..85 degrees in steps of 5.
 *
 * Usage: quasiparticle_table [--csv] [--branches N] [--mass-ratio MU]
 *   --csv           print CSV instead of a table
 *   --branches N    number of branches, >= 1 (default 2, the paper's)
 *   --mass-ratio MU branch grain mass / main-chain grain mass (default 1)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "granular/granular.h"

static int parse_args(int argc, char **argv, int *csv,
                      grn_quasiparticle_params *p)
{
    for (int i = 1; i < argc; i++) {
        char *end = NULL;
        if (strcmp(argv[i], "--csv") == 0) {
            *csv = 1;
        } else if (strcmp(argv[i], "--branches") == 0 && i + 1 < argc) {
            unsigned long n = strtoul(argv[++i], &end, 10);
            if (*end != '\0' || n == 0 || n > 1000)
                return -1;
            p->n_branches = (unsigned)n;
        } else if (strcmp(argv[i], "--mass-ratio") == 0 && i + 1 < argc) {
            p->mass_ratio = strtod(argv[++i], &end);
            if (*end != '\0')
                return -1;
        } else {
            return -1;
        }
    }
    return 0;
}

static void print_header(int csv)
{
    if (csv)
        puts("alpha_deg,beta_plus,beta_minus,gamma_t_plus,gamma_t_minus,"
             "gamma_r_plus,gamma_r_minus,ratio,eta");
    else
        printf("%5s %8s %8s %8s %8s %8s %8s %8s %8s\n", "alpha", "beta+", "beta-",
               "gT+", "gT-", "gR+", "gR-", "gT-/gT+", "eta");
}

static void print_row(int csv, int deg, const grn_quasiparticle_result *r)
{
    if (csv)
        printf("%d,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", deg,
               r->beta_plus, r->beta_minus, r->gamma_t_plus, r->gamma_t_minus,
               r->gamma_r_plus, r->gamma_r_minus, r->ratio, r->eta);
    else
        printf("%5d %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f %8.4f\n", deg,
               r->beta_plus, r->beta_minus, r->gamma_t_plus, r->gamma_t_minus,
               r->gamma_r_plus, r->gamma_r_minus, r->ratio, r->eta);
}

int main(int argc, char **argv)
{
    grn_quasiparticle_params p = GRN_QUASIPARTICLE_PARAMS_INIT;
    int csv = 0;
    const int help = argc == 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0);
    if (help || parse_args(argc, argv, &csv, &p) != 0) {
        fprintf(help ? stdout : stderr, "usage: %s [--csv] [--branches N] [--mass-ratio MU]\n",
                argv[0]);
        return help ? 0 : 2;
    }
    enum { FIRST = 30, STEP = 5, COUNT = 12 }; /* 30, 35, ..., 85 degrees */
    grn_quasiparticle_result rows[COUNT];
    for (int i = 0; i < COUNT; i++) {
        const int deg = FIRST + STEP * i;
        double alpha;
        int status = grn_quasiparticle_deg_to_rad(deg, &alpha);
        if (status == GRN_OK)
            status = grn_quasiparticle_evaluate(alpha, &p, &rows[i]);
        if (status != GRN_OK) {
            fprintf(stderr, "alpha = %d deg: %s\n", deg, grn_strerror(status));
            return 1;
        }
    }
    print_header(csv);
    for (int i = 0; i < COUNT; i++)
        print_row(csv, FIRST + STEP * i, &rows[i]);
    return 0;
}
