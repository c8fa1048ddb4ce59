/*
 * bench_ab: two builds of the library, side by side in one process. It loads
 * two libgranular shared objects (dlopen, each with its own symbols) and
 * times the paper's 24-run sweep (alpha = 30..85 step 5, "+" and "-",
 * velocity Verlet at dt = 1e-9 s unless told otherwise) with each, alternating run by run (each
 * library going first in turn), for several passes; each run keeps its
 * fastest time per library. On a shared machine whose speed drifts from
 * minute to minute this compares two builds within seconds of each other,
 * run for run, which separate processes cannot. It prints the two sums and
 * their ratio. A benchmark, not a test.
 *
 *   bench_ab LIB_A LIB_B [--passes N] [--model axial|planar|auto] [--dense]
 *            [--integrator NAME] [--dt S]
 *
 * e.g. bench_ab old/libgranular.so build/libgranular.so --passes 5
 */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <granular/granular.h>

#define N_ANGLES 12
#define N_RUNS (2 * N_ANGLES)

typedef int (*build_fn)(grn_network **, const grn_yjunction_options *, grn_yjunction_layout *);
typedef int (*measure_fn)(const grn_network *, const grn_yjunction_layout *,
                          const grn_scene_options *, grn_scene_result *, char *, size_t);
typedef void (*destroy_fn)(grn_network *);
typedef int (*find_fn)(const char *, const grn_integrator_type **);

/* What each run is measured with (the integrator is looked up in each
 * library: its type object lives there). */
typedef struct setting {
    grn_scene_model model;
    int sleep;
    const char *integrator; /* NULL: the default, velocity Verlet */
    double dt;
} setting;

typedef struct library {
    const char *path;
    build_fn build;
    measure_fn measure;
    destroy_fn destroy;
    find_fn find;
    double best[N_RUNS]; /* fastest processor time of each run */
} library;

static void die(const char *what, const char *detail)
{
    fprintf(stderr, "bench_ab: %s: %s\n", what, detail);
    exit(1);
}

/* Look a symbol up; a data pointer converted to a function pointer through
 * memcpy, as POSIX dlsym() requires. */
static void symbol(void *handle, const char *name, void *fn, size_t size)
{
    void *p = dlsym(handle, name);
    if (!p)
        die(name, "not found");
    memcpy(fn, &p, size);
}

static void load(library *lib, const char *path)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h)
        die(path, dlerror());
    lib->path = path;
    symbol(h, "grn_yjunction_build", &lib->build, sizeof lib->build);
    symbol(h, "grn_scene_measure", &lib->measure, sizeof lib->measure);
    symbol(h, "grn_network_destroy", &lib->destroy, sizeof lib->destroy);
    symbol(h, "grn_integrator_find", &lib->find, sizeof lib->find);
}

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Processor seconds of run k (angle k / 2, "+" for even k) with lib. */
static double time_run(const library *lib, int k, const setting *set)
{
    grn_yjunction_options yo = GRN_YJUNCTION_OPTIONS_INIT;
    yo.alpha_deg = 30.0 + 5.0 * (k / 2);
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *net = NULL;
    if (lib->build(&net, &yo, &y) != GRN_OK)
        die(lib->path, "building the Y failed");
    grn_scene_options so = GRN_SCENE_OPTIONS_INIT;
    so.scene = k % 2 ? GRN_YJUNCTION_MINUS : GRN_YJUNCTION_PLUS;
    so.model = set->model;
    so.sleep = set->sleep;
    so.dt = set->dt;
    if (set->integrator && lib->find(set->integrator, &so.integrator) != GRN_OK)
        die(set->integrator, "no such integrator");
    grn_scene_result r = GRN_SCENE_RESULT_INIT;
    char message[256];
    const double t0 = cpu_now();
    const int rc = lib->measure(net, &y, &so, &r, message, sizeof message);
    const double t = cpu_now() - t0;
    lib->destroy(net);
    if (rc != GRN_OK)
        die(lib->path, message);
    return t;
}

static void keep_best(library *lib, int k, int pass, double t)
{
    if (pass == 0 || t < lib->best[k])
        lib->best[k] = t;
}

static double total(const library *lib)
{
    double s = 0.0;
    for (int k = 0; k < N_RUNS; k++)
        s += lib->best[k];
    return s;
}

static int parse_model(const char *s, grn_scene_model *m)
{
    if (strcmp(s, "axial") == 0)
        *m = GRN_SCENE_MODEL_AXIAL;
    else if (strcmp(s, "planar") == 0)
        *m = GRN_SCENE_MODEL_PLANAR;
    else if (strcmp(s, "auto") == 0)
        *m = GRN_SCENE_MODEL_AUTO;
    else
        return 0;
    return 1;
}

static void usage(void)
{
    fprintf(stderr, "usage: bench_ab LIB_A LIB_B [--passes N] [--model axial|planar|auto] "
                    "[--dense] [--integrator NAME] [--dt S]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    if (argc < 3)
        usage();
    int passes = 3;
    setting set = {GRN_SCENE_MODEL_AXIAL, 1, NULL, 1e-9};
    for (int i = 3; i < argc; i++) {
        if (strcmp(argv[i], "--passes") == 0 && i + 1 < argc) {
            char *end;
            const long n = strtol(argv[++i], &end, 10);
            if (*end != '\0' || n < 1 || n > 1000)
                usage();
            passes = (int)n;
        } else if (strcmp(argv[i], "--model") == 0 && i + 1 < argc) {
            if (!parse_model(argv[++i], &set.model))
                usage();
        } else if (strcmp(argv[i], "--dense") == 0) {
            set.sleep = 0;
        } else if (strcmp(argv[i], "--integrator") == 0 && i + 1 < argc) {
            set.integrator = argv[++i];
        } else if (strcmp(argv[i], "--dt") == 0 && i + 1 < argc) {
            char *end;
            set.dt = strtod(argv[++i], &end);
            if (*end != '\0' || !(set.dt > 0.0))
                usage();
        } else {
            usage();
        }
    }
    static library a, b;
    load(&a, argv[1]);
    load(&b, argv[2]);
    for (int pass = 0; pass < passes; pass++)
        for (int k = 0; k < N_RUNS; k++) {
            library *first = (pass + k) % 2 ? &b : &a, *second = first == &a ? &b : &a;
            keep_best(first, k, pass, time_run(first, k, &set));
            keep_best(second, k, pass, time_run(second, k, &set));
        }
    const double ta = total(&a), tb = total(&b);
    printf("A %s: %.4f s\nB %s: %.4f s\nA / B = %.3f (24 runs, fastest of %d passes each)\n",
           a.path, ta, b.path, tb, ta / tb, passes);
    return 0;
}
