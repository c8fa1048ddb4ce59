#!/usr/bin/env bash
# The layers written on top of the simulation core use only the public API,
# as a user's own code would: none of them includes a header of the core's
# state (the simulation's, the network's, the kernel's, the sleep
# bookkeeping's, the loads', the observers', the integrators'). The generic
# helpers of src/internal.h (status messages, number checks) are allowed.
#
#   check_layers.sh SOURCE_DIR
set -euo pipefail
. "$(dirname "$0")/common.sh"

src=$(canonical "$1")/src
# The layer modules: probes that observe, event search on the observer,
# measurements, builders, launches.
layers="trace.c peak.c scene.c transmission.c solitary.c equilibrium.c junction.c yjunction.c"
state_headers='(sim_internal|network_internal|yjunction_internal|kernel|sleep|loads|observe|integrator_internal|integrator_symplectic|hubs)\.h'

found=0
for file in $layers; do
    [ -f "$src/$file" ] || die "layer module src/$file is missing"
    if grep -En "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"$state_headers\"" "$src/$file" >&2; then
        echo "src/$file includes a header of the core's state (above)" >&2
        found=1
    fi
done
[ "$found" -eq 0 ] || die "a layer module reaches into the core"
echo "check_layers.sh: $(echo $layers | wc -w) layer modules use only the public API"
