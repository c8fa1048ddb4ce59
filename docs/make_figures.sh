#!/bin/sh
# Regenerates the figures of docs/validation.md (the paper's Figs 2-6) from
# ydiode's output, those of docs/physics.md (damping) from ydiode's and
# solitary_wave's, and those of docs/precompressed.md from spectrum's,
# transmission's and driven_diode's:
#   docs/figures/fig2_alpha30.svg, fig3_alpha60.svg, fig4_alpha45.svg,
#   fig5_junction_alpha30.svg, fig6_gamma.svg, damping_decay.svg, damping_y.svg,
#   dispersion.svg, response.svg, diode_sweep.svg, diode_spectrum.svg
#
# usage: docs/make_figures.sh [BUILD_DIR]
#
# Builds ydiode in BUILD_DIR (default: build in the repository) if it is
# missing or out of date, configuring BUILD_DIR first if it has no build
# system yet; runs it into a temporary directory and calls gnuplot on
# docs/validation_fig*.gp. Set KEEP_DATA=DIR to write the data to DIR and keep
# it. Relative paths are taken from the current directory. gnuplot is needed
# only here; the library does not depend on it.
set -eu

absolute() {
    case $1 in
    /*) printf '%s\n' "$1" ;;
    *) printf '%s\n' "$PWD/$1" ;;
    esac
}

root=$(cd "$(dirname "$0")/.." && pwd)
build=$(absolute "${1:-$root/build}")
keep=${KEEP_DATA:-}
[ -z "$keep" ] || keep=$(absolute "$keep")
cd "$root"

command -v gnuplot >/dev/null 2>&1 || { echo "make_figures.sh: gnuplot not found" >&2; exit 1; }
if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S . -B "$build" >/dev/null
fi
cmake --build "$build" --target ydiode solitary_wave spectrum transmission driven_diode >/dev/null
ydiode="$build/examples/ydiode"
solitary="$build/examples/solitary_wave"
examples="$build/examples"

if [ -n "$keep" ]; then
    data=$keep
    mkdir -p "$data"
else
    data=$(mktemp -d)
    trap 'rm -rf "$data"' EXIT
fi
mkdir -p docs/figures

# The paper's study in its protocol (N = 50, the fixed window): Figs 2-4:
# velocity traces; Fig 5: junction traces at 30 degrees.
for alpha in 30 60 45; do
    for dir in plus minus; do
        "$ydiode" --protocol paper --alpha "$alpha" --direction "$dir" \
            --trace "$data/trace_${alpha}_$dir.dat" \
            --junction-trace "$data/junction_${alpha}_$dir.dat" >"$data/table_${alpha}_$dir.txt"
    done
done
# Fig 6: the paper's sweep, as CSV and as the table (which marks unsettled runs).
"$ydiode" --protocol paper --csv >"$data/gamma.csv"
"$ydiode" --protocol paper >"$data/gamma_table.txt"

fig=2
for alpha in 30 60 45; do
    gnuplot -e "plus='$data/trace_${alpha}_plus.dat'; minus='$data/trace_${alpha}_minus.dat'; \
                alpha=$alpha; out='docs/figures/fig${fig}_alpha$alpha.svg'" docs/validation_fig24.gp
    fig=$((fig + 1))
done
gnuplot -e "plus='$data/junction_30_plus.dat'; minus='$data/junction_30_minus.dat'; \
            alpha=30; out='docs/figures/fig5_junction_alpha30.svg'" docs/validation_fig5.gp
gnuplot -e "data='$data/gamma.csv'; table='$data/gamma_table.txt'; \
            out='docs/figures/fig6_gamma.svg'" docs/validation_fig6.gp

# Damping: the solitary wave's decay along 200 grains, and the Y's partition
# against the Tsuji restitution coefficient (e = 1: the Hertz law).
"$solitary" --n 200 --decay "$data/decay_1.dat" >/dev/null
for e in 0.99 0.95 0.9; do
    "$solitary" --n 200 --law tsuji --e "$e" --decay "$data/decay_$e.dat" >/dev/null
done
gnuplot -e "dir='$data'; out='docs/figures/damping_decay.svg'" docs/damping_decay.gp
: >"$data/damping_y.dat"
for e in 1 0.99 0.95 0.9; do
    law="--law tsuji --e $e"
    [ "$e" = 1 ] && law=
    # shellcheck disable=SC2086
    "$ydiode" --protocol paper $law --sweep 45:75:15 --csv |
        awk -F, -v e="$e" 'NR > 1 { g[$1 "," $2] = $6; d[$1 "," $2] = 1 - $6 - $7 - $8; a[$1] = 1 }
            END { for (x in a) print e, x, g[x ",plus"], g[x ",minus"], d[x ",plus"], d[x ",minus"] }' |
        sort -n -k2 >>"$data/damping_y.dat"
done
gnuplot -e "data='$data/damping_y.dat'; out='docs/figures/damping_y.svg'" docs/damping_y.gp

# Precompressed chains: modes against the dispersion, the steady response
# (linear and driven), the driven diode's sweep and spectra.
"$examples/spectrum" --n 100 --csv >"$data/modes_1.csv"
"$examples/spectrum" --n 200 --mass-ratio 3 --csv >"$data/modes_3.csv"
for r in 0.5 1.5; do
    "$examples/transmission" --csv --omega-ratio "$r" >"$data/lin_$r.csv"
    "$examples/transmission" --csv --method time --omega-ratio "$r" >"$data/time_$r.csv"
done
gnuplot -e "dir='$data'; out='docs/figures/dispersion.svg'; out2='docs/figures/response.svg'" \
    docs/precompressed_linear.gp
"$examples/driven_diode" --csv \
    --amplitudes 0.001,0.003,0.01,0.03,0.1,0.2,0.24,0.26,0.27,0.28,0.3,0.35,0.4,0.5,0.7,1 >"$data/diode.csv"
"$examples/driven_diode" --amplitudes 0.26,0.3 --spectrum "$data/diode_spectrum.dat" >/dev/null
gnuplot -e "data='$data/diode.csv'; spectrum='$data/diode_spectrum.dat'; \
            out='docs/figures/diode_sweep.svg'; out2='docs/figures/diode_spectrum.svg'" docs/precompressed_diode.gp

echo "wrote docs/figures/fig2_alpha30.svg fig3_alpha60.svg fig4_alpha45.svg fig5_junction_alpha30.svg fig6_gamma.svg damping_decay.svg damping_y.svg dispersion.svg response.svg diode_sweep.svg diode_spectrum.svg"
