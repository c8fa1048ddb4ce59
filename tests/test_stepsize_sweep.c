/*
 * The transmission advice keeps its promise over the paper's whole sweep
 * (stepsize.h, GRN_STEPSIZE_TRANSMISSION): at the step advised for an error
 * of TARGET, every fixed-step method keeps the largest |delta gamma_T| of
 * the 24 runs (alpha = 30 .. 85 degrees, "+" and "-", the protocol's auto
 * model) within TARGET. The steep runs (mostly "-"), with many junction
 * collisions, set that bound; a model fitted on the 60 degree "+" run
 * alone advises steps up to several times too coarse for them. Under
 * valgrind this takes minutes (tests/scripts/valgrind.sh skips it); the
 * sanitizer build runs it.
 */
#include "test_util.h"

#include "granular/scene.h"
#include "granular/stepsize.h"
#include "granular/sweep.h"

#define ANGLES 12
#define POINTS (2 * ANGLES)
#define TARGET 1e-5
#define MAX_TYPES 16

static void sweep_points(grn_sweep_point *points)
{
    for (size_t a = 0; a < ANGLES; a++) {
        points[2 * a] = (grn_sweep_point){30.0 + 5.0 * (double)a, GRN_YJUNCTION_PLUS};
        points[2 * a + 1] = (grn_sweep_point){30.0 + 5.0 * (double)a, GRN_YJUNCTION_MINUS};
    }
}

/* gamma_T of every run of the paper's sweep with a method at a step. */
static void sweep_gammas(const grn_integrator_type *type, double dt, double *gamma)
{
    grn_sweep_point points[POINTS];
    grn_scene_result res[POINTS];
    sweep_points(points);
    for (size_t k = 0; k < POINTS; k++)
        res[k] = (grn_scene_result)GRN_SCENE_RESULT_INIT;
    grn_scene_options so = GRN_SCENE_OPTIONS_INIT;
    so.integrator = type;
    so.dt = dt;
    grn_sweep_options wo = GRN_SWEEP_OPTIONS_INIT;
    wo.threads = 2;
    assert_ok(grn_sweep_run(NULL, &so, POINTS, points, &wo, res, NULL));
    for (size_t k = 0; k < POINTS; k++)
        gamma[k] = res[k].gamma_t;
}

static double largest_difference(const double *a, const double *b)
{
    double d = 0.0;
    for (size_t k = 0; k < POINTS; k++)
        d = fmax(d, fabs(a[k] - b[k]));
    return d;
}

static void test_advised_step_reaches_the_target_over_the_sweep(void **state)
{
    (void)state;
    grn_yjunction_layout y = GRN_YJUNCTION_LAYOUT_INIT;
    grn_network *net = NULL;
    double tau;
    assert_ok(grn_yjunction_build(&net, NULL, &y));
    assert_ok(grn_scene_tau(&y, 1.0, &tau));
    grn_network_destroy(net);

    /* the reference, checked against a second method */
    double ref[POINTS], check[POINTS], gamma[POINTS];
    sweep_gammas(grn_integrator_yoshida6, tau / 128.0, ref);
    sweep_gammas(grn_integrator_forest_ruth, tau / 256.0, check);
    const double spread = largest_difference(ref, check);
    assert_below(spread, 0.05 * TARGET);

    size_t checked = 0;
    for (size_t i = 0; i < grn_integrator_type_count(); i++) {
        const grn_integrator_type *t;
        assert_ok(grn_integrator_type_at(i, &t));
        if (t->flags & GRN_INTEGRATOR_ADAPTIVE)
            continue;
        double dt;
        assert_ok(grn_stepsize_advise(t, GRN_STEPSIZE_TRANSMISSION, tau, TARGET, &dt));
        sweep_gammas(t, dt, gamma);
        const double err = largest_difference(gamma, ref);
        if (!(err + spread <= TARGET)) {
            print_error("%s: dt = %g s, largest error %.3g over the sweep\n", t->name, dt, err);
            fail();
        }
        checked++;
    }
    assert_true(checked == grn_integrator_type_count() - 1); /* all but dopri5 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_advised_step_reaches_the_target_over_the_sweep),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
