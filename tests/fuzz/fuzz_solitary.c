/*
 * Fuzz target: solitary.h. Each input makes a profile from fuzzed options
 * (exponents kept where a profile costs milliseconds, 1.2 .. 6, or
 * anything), samples and scales it with fuzzed arguments, and places it on
 * a chain of fuzzed length, law, axis and model at a fuzzed centre,
 * direction and peak speed. Checked: documented statuses only (the
 * defaults never give GRN_EUNSTABLE); a failed call writes no output and
 * leaves the chain's state as it was; an accepted profile has a positive
 * peak no smaller than any sample, a residual within its tolerance and a
 * finite tail inside its window; units are positive and finite with
 * speed = 1/T; a placed wave is finite, its grains' speeds at most v_peak
 * (to 1e-12), and the grains beyond the tail at rest.
 */
#include "fuzz_check.h"
#include "fuzz_input.h"

#include <granular/granular.h>

#include <math.h>
#include <string.h>

enum { MAX_GRAINS = 48 };

static double exponent(fuzz_input *in)
{
    const uint8_t b = fuzz_byte(in);
    if (b < 200)
        return 1.2 + 4.8 * b / 200.0;
    return fuzz_double(in, 1.5);
}

static grn_solitary *fuzz_create(fuzz_input *in, double *p)
{
    grn_solitary_options o = GRN_SOLITARY_OPTIONS_INIT;
    const uint8_t which = fuzz_byte(in);
    o.exponent = exponent(in);
    if (which & 1)
        o.points_per_grain = (unsigned)(fuzz_byte(in) & 0x3f); /* 0 .. 63: odd, small, automatic */
    if (which & 2)
        o.half_width = (unsigned)(fuzz_byte(in) & 0x1f);
    if (which & 4)
        o.tolerance = fuzz_near(in, 1e-13);
    if (which & 8)
        o.max_iterations = (unsigned)fuzz_u16(in);
    if (which & 16)
        o.struct_size = fuzz_index(in, sizeof o);
    grn_solitary *w = FUZZ_NOT_NULL;
    int rc = grn_solitary_create(&w, &o);
    FUZZ_EXPECT("grn_solitary_create", rc, GRN_OK, GRN_EINVAL, GRN_EVERSION, GRN_EDOMAIN,
                GRN_EUNSTABLE);
    if (rc != GRN_OK) {
        if (w != NULL)
            fuzz_fail("grn_solitary_create failed (%d) and left *out set", rc);
        return NULL;
    }
    grn_solitary_info info = GRN_SOLITARY_INFO_INIT;
    if (grn_solitary_get_info(w, &info) != GRN_OK)
        fuzz_fail("grn_solitary_get_info refused a valid call");
    if (!(info.peak_strain > 0.0 && info.peak_velocity > 0.0 && info.energy > 0.0 &&
          isfinite(info.peak_strain) && isfinite(info.energy)))
        fuzz_fail("profile p = %.17g: peaks %g, %g, energy %g", o.exponent, info.peak_strain,
                  info.peak_velocity, info.energy);
    if (!(info.residual <= o.tolerance) || !(info.tail >= 0.0 && info.tail <= info.half_width))
        fuzz_fail("profile p = %.17g: residual %g (tolerance %g), tail %g of %g", o.exponent,
                  info.residual, o.tolerance, info.tail, info.half_width);
    *p = o.exponent;
    return w;
}

static void fuzz_sample_and_scale(fuzz_input *in, const grn_solitary *w)
{
    grn_solitary_info info = GRN_SOLITARY_INFO_INIT;
    (void)grn_solitary_get_info(w, &info);
    for (int i = 0; i < 4; i++) {
        const double x = fuzz_near(in, 2.0) * ((fuzz_byte(in) & 1) ? -1.0 : 1.0);
        double r = FUZZ_UNSET, v = FUZZ_UNSET;
        int rc = grn_solitary_sample(w, x, &r, &v);
        FUZZ_EXPECT("grn_solitary_sample", rc, GRN_OK, GRN_EINVAL);
        if (rc != GRN_OK) {
            if (r != FUZZ_UNSET || v != FUZZ_UNSET)
                fuzz_fail("grn_solitary_sample wrote its outputs on failure");
            continue;
        }
        if (!(fabs(r) <= info.peak_strain * (1.0 + 1e-12)) ||
            !(fabs(v) <= info.peak_velocity * (1.0 + 1e-12)))
            fuzz_fail("sample at %.17g: R %.17g, W %.17g above the peaks", x, r, v);
    }
    const double m = fuzz_near(in, 5e-4), k = fuzz_near(in, 1e10), vp = fuzz_near(in, 1.0);
    double a = FUZZ_UNSET, T = FUZZ_UNSET, c = FUZZ_UNSET;
    int rc = grn_solitary_scale(w, m, k, vp, &a, &T);
    int rc_c = grn_solitary_speed(w, m, k, vp, &c);
    FUZZ_EXPECT("grn_solitary_scale", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN);
    if (rc != rc_c)
        fuzz_fail("scale and speed of (%g, %g, %g) gave %d and %d", m, k, vp, rc, rc_c);
    if (rc != GRN_OK) {
        if (a != FUZZ_UNSET || T != FUZZ_UNSET || c != FUZZ_UNSET)
            fuzz_fail("grn_solitary_scale or _speed wrote its outputs on failure");
        return;
    }
    if (!(a > 0.0 && T > 0.0 && isfinite(a) && isfinite(T)) || c != 1.0 / T)
        fuzz_fail("units a %g, T %g, speed %g for (%g, %g, %g)", a, T, c, m, k, vp);
}

/* A chain of n grains with a power law of exponent p (Hertz for 1.5). */
static grn_network *chain_of(fuzz_input *in, size_t n, double p, double axis[2])
{
    grn_network *net = NULL;
    grn_chain_spec spec = GRN_CHAIN_SPEC_INIT;
    spec.n = n;
    const double angle = fuzz_byte(in) * (6.283185307179586 / 256.0);
    spec.axis[0] = axis[0] = cos(angle);
    spec.axis[1] = axis[1] = sin(angle);
    int rc = p == 1.5 ? grn_force_law_hertz(fuzz_near(in, 1e10), &spec.law)
                      : grn_force_law_power(fuzz_near(in, 1e10), p, &spec.law);
    if (rc != GRN_OK || grn_network_create(&net) != GRN_OK)
        return NULL;
    if (grn_chain_add(net, &spec, NULL) != GRN_OK) {
        grn_network_destroy(net);
        return NULL;
    }
    return net;
}

static void read_chain_state(const grn_sim *sim, size_t n, double *state)
{
    for (size_t g = 0; g < n; g++)
        if (grn_sim_velocity(sim, g, state + 4 * g) != GRN_OK ||
            grn_sim_displacement(sim, g, state + 4 * g + 2) != GRN_OK)
            fuzz_fail("grain %zu of a stable simulation cannot be read", g);
}

static void fuzz_place(fuzz_input *in, const grn_solitary *w, double p)
{
    const size_t n = 1 + fuzz_byte(in) % MAX_GRAINS;
    double axis[2];
    grn_network *net = chain_of(in, n, (fuzz_byte(in) & 7) ? p : exponent(in), axis);
    if (!net)
        return;
    grn_sim_options o = GRN_SIM_OPTIONS_INIT;
    o.model = (fuzz_byte(in) & 1) ? GRN_MODEL_PLANAR : GRN_MODEL_AXIAL;
    grn_sim *sim = NULL;
    if (grn_sim_create(&sim, net, &o) != GRN_OK) {
        grn_network_destroy(net);
        return;
    }
    double before[4 * MAX_GRAINS], after[4 * MAX_GRAINS];
    read_chain_state(sim, n, before);
    const double center = fuzz_near(in, 0.5 * (double)n);
    const grn_solitary_direction dir = (grn_solitary_direction)((int)(fuzz_byte(in) % 3) - 1);
    const double v_peak = fuzz_near(in, 1.0);
    const int launch = fuzz_byte(in) & 1;
    int rc = launch ? grn_solitary_launch(sim, 0, center, dir, v_peak)
                    : grn_solitary_place(w, sim, 0, center, dir, v_peak);
    FUZZ_EXPECT("grn_solitary_place", rc, GRN_OK, GRN_EINVAL, GRN_EDOMAIN, GRN_EUNSTABLE);
    read_chain_state(sim, n, after);
    if (rc != GRN_OK) {
        if (grn_sim_last_error(sim)[0] == '\0')
            fuzz_fail("a failed launch (%d) left no message", rc);
        if (!fuzz_same_bytes(before, after, 4 * n * sizeof before[0]))
            fuzz_fail("a failed launch (%d) changed the chain", rc);
    } else {
        grn_solitary_info info = GRN_SOLITARY_INFO_INIT;
        (void)grn_solitary_get_info(w, &info);
        for (size_t g = 0; g < n; g++) {
            const double speed = hypot(after[4 * g], after[4 * g + 1]);
            if (!(speed <= v_peak * (1.0 + 1e-12)))
                fuzz_fail("grain %zu moves at %.17g, above v_peak %.17g", g + 1, speed, v_peak);
            if (!launch && fabs((double)(g + 1) - center) > info.tail && speed != 0.0)
                fuzz_fail("grain %zu beyond the tail moves at %g", g + 1, speed);
        }
    }
    grn_sim_destroy(sim);
    grn_network_destroy(net);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_input in = {data, size, 0};
    double p = 1.5;
    grn_solitary *w = fuzz_create(&in, &p);
    if (w) {
        fuzz_sample_and_scale(&in, w);
        fuzz_place(&in, w, p);
    }
    grn_solitary_destroy(w);
    return 0;
}
