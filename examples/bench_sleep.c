/*
 * bench_sleep: cost of a velocity-Verlet step on a straight Hertz chain
 * carrying one solitary wave, stepping every grain (dense) against stepping
 * only the awake ones (sleeping grains, the default). A benchmark, not a
 * test.
 *
 *   bench_sleep [--csv] [--sizes N,N,...] [--steps S]
 *
 * Each size starts from the struck chain and first takes 2000 steps (2 us,
 * untimed) so that the wave has formed; then the sleeping run is timed over
 * S steps (default 50000: the wave crosses ~25 grains) and the dense run over
 * enough steps for about 3e7 grain-steps (its cost per step does not depend
 * on where the wave is). The fastest of three repeats of each is kept.
 * Prints CSV: n,ns_per_step_dense,ns_per_step_sleeping
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <granular/granular.h>

#define WARMUP_STEPS 2000ULL
#define DENSE_WORK 3e7
#define REPEATS 3

static double now(void)
{
    struct timespec ts;
    /* processor time of this thread: time the machine gives to others
     * (these machines are shared) does not count */
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void die(const char *what, int rc, const grn_sim *sim)
{
    fprintf(stderr, "bench_sleep: %s: %s %s\n", what, grn_strerror(rc),
            sim ? grn_sim_last_error(sim) : "");
    exit(1);
}

/* Seconds per step of `steps` steps after the warm-up. */
static double time_steps(const grn_network *net, int sleep, unsigned long long steps)
{
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.sleep = sleep;
    grn_sim *sim = NULL;
    int rc = grn_sim_create(&sim, net, &o);
    if (rc != GRN_OK)
        die("creating the simulation", rc, NULL);
    if ((rc = grn_sim_strike_chain(sim, 0, 1.0)) != GRN_OK ||
        (rc = grn_sim_step(sim, WARMUP_STEPS)) != GRN_OK)
        die("warm-up", rc, sim);
    double t0 = now();
    if ((rc = grn_sim_step(sim, steps)) != GRN_OK)
        die("stepping", rc, sim);
    double per_step = (now() - t0) / (double)steps;
    grn_sim_destroy(sim);
    return per_step;
}

static int parse_sizes(const char *s, size_t *sizes, int max)
{
    int count = 0;
    while (*s && count < max) {
        char *end;
        double x = strtod(s, &end);
        if (end == s || x < 2 || x > 1e8 || x != floor(x) || (*end && *end != ','))
            return -1;
        sizes[count++] = (size_t)x;
        s = *end ? end + 1 : end;
    }
    return count;
}

int main(int argc, char **argv)
{
    size_t sizes[16] = {1000, 10000, 100000, 1000000};
    int n_sizes = 4, csv = 0;
    double steps = 50000;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            printf("usage: bench_sleep [--csv] [--sizes N,N,...] [--steps S]\n");
            return 0;
        }
        if (strcmp(argv[i], "--csv") == 0)
            csv = 1;
        else if (strcmp(argv[i], "--sizes") == 0 && i + 1 < argc)
            n_sizes = parse_sizes(argv[++i], sizes, 16);
        else if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc)
            steps = strtod(argv[++i], NULL);
        else
            n_sizes = -1;
        if (n_sizes <= 0 || !(steps >= 1 && steps <= 1e9)) {
            fprintf(stderr, "usage: bench_sleep [--csv] [--sizes N,N,...] [--steps S]\n");
            return 2;
        }
    }
    if (csv)
        printf("n,ns_per_step_dense,ns_per_step_sleeping\n");
    else
        printf("%10s %18s %21s %8s\n", "grains", "dense (ns/step)", "sleeping (ns/step)", "speed-up");
    for (int k = 0; k < n_sizes; k++) {
        grn_network *net = NULL;
        grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
        spec.n = sizes[k];
        int rc = grn_network_create(&net);
        if (rc == GRN_OK)
            rc = grn_chain_add(net, &spec, NULL);
        if (rc != GRN_OK)
            die("building the chain", rc, NULL);
        unsigned long long dense_steps = (unsigned long long)fmax(10.0, DENSE_WORK / (double)sizes[k]);
        double dense = INFINITY, sleeping = INFINITY;
        for (int r = 0; r < REPEATS; r++) {
            dense = fmin(dense, time_steps(net, 0, dense_steps));
            sleeping = fmin(sleeping, time_steps(net, 1, (unsigned long long)steps));
        }
        grn_network_destroy(net);
        if (csv)
            printf("%zu,%.1f,%.1f\n", sizes[k], dense * 1e9, sleeping * 1e9);
        else
            printf("%10zu %18.1f %21.1f %7.0fx\n", sizes[k], dense * 1e9, sleeping * 1e9,
                   dense / sleeping);
        fflush(stdout);
    }
    return 0;
}
