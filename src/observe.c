/* Observers of a simulation: see observe.h. */
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "observe.h"

int grn__observers_add(grn__observers *obs, const grn_observer *spec, size_t *id)
{
    if (grn__reserve((void **)&obs->list, &obs->cap, obs->n + 1, sizeof(grn__observer)) != GRN_OK)
        return GRN_ENOMEM;
    grn__observer o;
    o.spec = *spec;
    o.spec.struct_size = sizeof o.spec;
    o.id = obs->next_id++;
    o.countdown = spec->stride;
    obs->list[obs->n++] = o;
    if (id)
        *id = o.id;
    return GRN_OK;
}

int grn__observers_remove(grn__observers *obs, size_t id)
{
    for (size_t k = 0; k < obs->n; k++)
        if (obs->list[k].id == id) {
            memmove(obs->list + k, obs->list + k + 1, (obs->n - k - 1) * sizeof(grn__observer));
            obs->n--;
            return GRN_OK;
        }
    return GRN_ERANGE;
}

int grn__observers_due(const grn__observers *obs)
{
    for (size_t k = 0; k < obs->n; k++)
        if (obs->list[k].countdown == 1)
            return 1;
    return 0;
}

int grn__observers_after_step(grn__observers *obs, const grn_sim *sim, int *stop)
{
    *stop = 0;
    for (size_t k = 0; k < obs->n; k++) {
        grn__observer *o = &obs->list[k];
        if (--o->countdown > 0)
            continue;
        o->countdown = o->spec.stride;
        const int rc = o->spec.step(o->spec.ctx, sim);
        if (rc == GRN_OBSERVER_STOP) {
            *stop = 1;
            continue; /* the others of this step still see it */
        }
        if (rc != GRN_OK)
            return rc;
    }
    return GRN_OK;
}

void grn__observers_restart(const grn__observers *obs, const grn_sim *sim)
{
    for (size_t k = 0; k < obs->n; k++)
        if (obs->list[k].spec.restart)
            obs->list[k].spec.restart(obs->list[k].spec.ctx, sim);
}

void grn__observers_destroy(grn__observers *obs)
{
    /* destroy may free what an earlier observer's context points to, never
     * the list itself: take them from the end */
    while (obs->n > 0) {
        grn__observer *o = &obs->list[--obs->n];
        if (o->spec.destroy)
            o->spec.destroy(o->spec.ctx);
    }
    free(obs->list);
    obs->list = NULL;
    obs->cap = 0;
}
