/* Loads and drivers (see loads.h). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "kernel.h"
#include "loads.h"

int grn__loads_setup(grn_sim *s)
{
    const size_t nd = s->n_dof ? s->n_dof : 1, ng = s->n_grains ? s->n_grains : 1;
    s->loads.restless = calloc(nd, 1);
    s->loads.f_ext = calloc(nd, sizeof(double));
    s->loads.q_ref = calloc(nd, sizeof(double));
    s->loads.ext_dofs = malloc(nd * sizeof(size_t));
    s->loads.force_grain = calloc(2 * ng, sizeof(double));
    return s->loads.restless && s->loads.f_ext && s->loads.q_ref && s->loads.ext_dofs && s->loads.force_grain ? GRN_OK
                                                                             : GRN_ENOMEM;
}

void grn__loads_free(grn_sim *s)
{
    free(s->loads.restless);
    free(s->loads.f_ext);
    free(s->loads.q_ref);
    free(s->loads.ext_dofs);
    free(s->loads.force_grain);
    free(s->loads.drives);
}

/* Grain g's share of a plane force F on its dofs: the component along its
 * axis for a grain that moves along one, both components otherwise. */
static void grain_components(const grn_sim *s, size_t g, const double F[2], double *out)
{
    if (s->ndof[g] == 2) {
        out[0] = F[0];
        out[1] = F[1];
    } else {
        out[0] = F[0] * s->axis[2 * g] + F[1] * s->axis[2 * g + 1];
    }
}

/* f_ext and the restless flags from the point forces, the body
 * acceleration and the drives. */
static void rebuild(grn_sim *s)
{
    memset(s->loads.f_ext, 0, s->n_dof * sizeof(double));
    memset(s->loads.restless, 0, s->n_dof);
    s->loads.n_ext_dofs = 0;
    for (size_t g = 0; g < s->n_grains; g++) {
        if (s->kinematic[g])
            continue;
        const double F[2] = {s->loads.force_grain[2 * g] + s->mass[g] * s->loads.body_accel[0],
                             s->loads.force_grain[2 * g + 1] + s->mass[g] * s->loads.body_accel[1]};
        double comp[2] = {0.0, 0.0};
        grain_components(s, g, F, comp);
        for (unsigned k = 0; k < s->ndof[g]; k++) {
            const size_t d = s->dof0[g] + k;
            s->loads.f_ext[d] = comp[k];
            if (comp[k] != 0.0) {
                s->loads.restless[d] = 1;
                s->loads.ext_dofs[s->loads.n_ext_dofs++] = d;
            }
        }
    }
    for (size_t k = 0; k < s->loads.n_drives; k++) {
        const size_t g = s->loads.drives[k].body;
        for (unsigned c = 0; c < s->ndof[g]; c++)
            s->loads.restless[s->dof0[g] + c] = 1;
    }
}

int grn__loads_set_force(grn_sim *s, size_t g, const double force[2])
{
    if (g == SIZE_MAX) {
        s->loads.body_accel[0] = force[0];
        s->loads.body_accel[1] = force[1];
    } else {
        s->loads.force_grain[2 * g] = force[0];
        s->loads.force_grain[2 * g + 1] = force[1];
    }
    rebuild(s);
    return GRN_OK;
}

/* Motion u, u', u'' of a drive at time t. */
static int motion(const grn_drive *d, double t, double *u, double *v, double *a)
{
    const double pi = 3.14159265358979323846;
    switch (d->kind) {
    case GRN_DRIVE_HARMONIC: {
        const double arg = d->omega * t + d->phase;
        *u = d->amplitude * sin(arg);
        *v = d->amplitude * d->omega * cos(arg);
        *a = -d->omega * d->omega * *u;
        return GRN_OK;
    }
    case GRN_DRIVE_HALF_SINE: {
        const double w = pi / d->duration, tau = t - d->start;
        const int on = tau >= 0.0 && tau <= d->duration;
        *u = on ? d->amplitude * sin(w * tau) : 0.0;
        *v = on ? d->amplitude * w * cos(w * tau) : 0.0;
        *a = on ? -w * w * *u : 0.0;
        return GRN_OK;
    }
    case GRN_DRIVE_CALLBACK:
        return d->motion(d->ctx, t, u, v, a);
    }
    return GRN_EINVAL;
}

static int check_drive(grn_sim *s, const grn_drive *d)
{
    if (d->struct_size != sizeof(grn_drive))
        return grn__fail(s->err, GRN_EVERSION, "grn_drive size %zu, expected %zu", d->struct_size,
                         sizeof(grn_drive));
    switch (d->kind) {
    case GRN_DRIVE_HARMONIC:
        if (!isfinite(d->amplitude) || !isfinite(d->phase) || !isfinite(d->omega) || d->omega < 0.0)
            return grn__fail(s->err, GRN_EINVAL,
                             "a harmonic drive needs a finite amplitude and phase and omega >= 0");
        return GRN_OK;
    case GRN_DRIVE_HALF_SINE:
        if (!isfinite(d->amplitude) || !grn__positive(d->duration) || !isfinite(d->start))
            return grn__fail(s->err, GRN_EINVAL,
                             "a half-sine drive needs a finite amplitude and start and a duration > 0");
        return GRN_OK;
    case GRN_DRIVE_CALLBACK:
        if (!d->motion)
            return grn__fail(s->err, GRN_EINVAL, "a callback drive needs its motion function");
        return GRN_OK;
    }
    return grn__fail(s->err, GRN_EINVAL, "unknown drive kind %d", (int)d->kind);
}

/* The components of the drive's direction on the body's dofs. */
static int drive_components(grn_sim *s, size_t body, const grn_drive *d, double comp[2])
{
    double dir[2] = {d->direction[0], d->direction[1]};
    if (!grn__finite2(dir))
        return grn__fail(s->err, GRN_EINVAL, "a drive's direction must be finite");
    if (dir[0] == 0.0 && dir[1] == 0.0) {
        dir[0] = s->axis[2 * body];
        dir[1] = s->axis[2 * body + 1];
        if (dir[0] == 0.0 && dir[1] == 0.0)
            return grn__fail(s->err, GRN_EINVAL,
                             "grain %zu moves in the plane: give the drive a direction", body);
    } else if (!grn__unit_vector(d->direction, dir)) {
        return grn__fail(s->err, GRN_EINVAL, "a drive's direction must be finite and non-zero");
    }
    comp[0] = comp[1] = 0.0;
    if (s->ndof[body] == 2) {
        comp[0] = dir[0];
        comp[1] = dir[1];
        return GRN_OK;
    }
    const double ax = s->axis[2 * body], ay = s->axis[2 * body + 1];
    const double along = dir[0] * ax + dir[1] * ay;
    if (fabs(fabs(along) - 1.0) > 1e-12)
        return grn__fail(s->err, GRN_EINVAL,
                         "grain %zu moves along (%g, %g) in the axial model: the drive must too",
                         body, ax, ay);
    comp[0] = along > 0.0 ? 1.0 : -1.0;
    return GRN_OK;
}

static size_t find_drive(const grn_sim *s, size_t body)
{
    for (size_t k = 0; k < s->loads.n_drives; k++)
        if (s->loads.drives[k].body == body)
            return k;
    return SIZE_MAX;
}

int grn__loads_set_drive(grn_sim *s, size_t body, const grn_drive *d)
{
    const size_t at = find_drive(s, body);
    if (!d) {
        if (at != SIZE_MAX) {
            for (unsigned c = 0; c < s->ndof[body]; c++)
                s->v[s->dof0[body] + c] = 0.0; /* stays where it is */
            s->loads.drives[at] = s->loads.drives[--s->loads.n_drives];
        }
        rebuild(s);
        return GRN_OK;
    }
    int rc = check_drive(s, d);
    grn__drive entry = {body, *d, {0.0, 0.0}, 0.0, 0.0};
    if (rc == GRN_OK)
        rc = drive_components(s, body, d, entry.comp);
    if (rc != GRN_OK)
        return rc;
    if (at != SIZE_MAX) {
        s->loads.drives[at] = entry;
    } else {
        grn__drive *grown = realloc(s->loads.drives, (s->loads.n_drives + 1) * sizeof *grown);
        if (!grown)
            return grn__fail(s->err, GRN_ENOMEM, "out of memory for a drive");
        s->loads.drives = grown;
        s->loads.drives[s->loads.n_drives++] = entry;
    }
    rebuild(s);
    return GRN_OK;
}

/* Drive k's motion u, u', u'' at time t: GRN_OK, GRN_EUNSTABLE (not finite)
 * or the callback's error. */
static int drive_motion(const grn_sim *s, size_t k, double t, double *u, double *v, double *a)
{
    int rc = motion(&s->loads.drives[k].spec, t, u, v, a);
    if (rc == GRN_OK && !(isfinite(*u) && isfinite(*v) && isfinite(*a)))
        rc = GRN_EUNSTABLE;
    return rc;
}

int grn__loads_accel(grn_sim *s, double t, double *a)
{
    for (size_t k = 0; k < s->loads.n_ext_dofs; k++) {
        const size_t d = s->loads.ext_dofs[k];
        a[d] += s->loads.f_ext[d] * s->im[d];
    }
    for (size_t k = 0; k < s->loads.n_drives; k++) {
        const grn__drive *dr = &s->loads.drives[k];
        double u, v, acc;
        int rc = drive_motion(s, k, t, &u, &v, &acc);
        if (rc != GRN_OK)
            return rc;
        for (unsigned c = 0; c < s->ndof[dr->body]; c++)
            a[s->dof0[dr->body] + c] = acc * dr->comp[c];
    }
    return GRN_OK;
}

int grn__loads_set_state(grn_sim *s, double t)
{
    for (size_t k = 0; k < s->loads.n_drives; k++) {
        const grn__drive *dr = &s->loads.drives[k];
        double u, v, acc;
        int rc = drive_motion(s, k, t, &u, &v, &acc);
        if (rc != GRN_OK)
            return rc;
        for (unsigned c = 0; c < s->ndof[dr->body]; c++) {
            s->q[s->dof0[dr->body] + c] = u * dr->comp[c];
            s->v[s->dof0[dr->body] + c] = v * dr->comp[c];
        }
    }
    return GRN_OK;
}

/* Power drive k delivers to the grains now: - F_on_body . v_body. */
static double drive_power(const grn_sim *s, size_t k)
{
    const size_t body = s->loads.drives[k].body;
    double vb[2], F[2] = {0.0, 0.0};
    grn__sim_grain_velocity(s, body, vb);
    for (size_t m = 0; m < s->n_kin_contacts; m++) {
        const size_t c = s->kin_contacts[m];
        if (s->ci[c] == body || s->cj[c] == body)
            grn__kernel_force_on(s, c, body, F);
    }
    return -(F[0] * vb[0] + F[1] * vb[1]);
}

void grn__loads_reference(grn_sim *s)
{
    for (size_t k = 0; k < s->loads.n_ext_dofs; k++)
        s->loads.q_ref[s->loads.ext_dofs[k]] = s->q[s->loads.ext_dofs[k]];
    for (size_t k = 0; k < s->loads.n_drives; k++) {
        s->loads.drives[k].work = 0.0;
        s->loads.drives[k].power = drive_power(s, k);
    }
}

void grn__loads_account(grn_sim *s, double h)
{
    for (size_t k = 0; k < s->loads.n_drives; k++) {
        const double p = drive_power(s, k);
        s->loads.drives[k].work += 0.5 * (s->loads.drives[k].power + p) * h;
        s->loads.drives[k].power = p;
    }
}

/* Work of the loads on the dofs flagged in in_set (NULL: all) since the reference. */
static double force_work(const grn_sim *s, const unsigned char *in_set)
{
    double w = 0.0;
    for (size_t k = 0; k < s->loads.n_ext_dofs; k++) {
        const size_t d = s->loads.ext_dofs[k];
        if (!in_set || in_set[d])
            w += s->loads.f_ext[d] * (s->q[d] - s->loads.q_ref[d]);
    }
    return w;
}

double grn__loads_work(const grn_sim *s, const unsigned char *in_set)
{
    double w = force_work(s, in_set);
    for (size_t k = 0; k < s->loads.n_drives; k++) {
        const grn__drive *dr = &s->loads.drives[k];
        if (!in_set || in_set[s->dof0[dr->body]])
            w += dr->work;
    }
    return w;
}
