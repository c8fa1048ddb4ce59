#!/usr/bin/env bash
# The example programs' command lines: --help prints the usage on stdout and
# exits 0; an unknown option, a missing value or a bad value is reported on
# stderr with exit status 2 and nothing on stdout; and a few cheap runs print
# what the docs say they print (docs/yjunction.md, docs/performance.md).
#
#   check_cli.sh EXAMPLES_DIR WORK_DIR
set -euo pipefail
. "$(dirname "$0")/common.sh"

bin=$(canonical "$1")
work=$2
rm -rf -- "$work"
mkdir -p -- "$work"
out=$work/out
err=$work/err

# run STATUS PROGRAM ARGS...: PROGRAM must exit with STATUS.
run()
{
    local want=$1 status=0
    shift
    "$bin/$1" "${@:2}" >"$out" 2>"$err" || status=$?
    [ "$status" -eq "$want" ] || die "$* exited $status, not $want: $(head -c 300 "$err")"
}

# refused PROGRAM ARGS...: exit 2, a message on stderr, nothing on stdout.
refused()
{
    run 2 "$@"
    [ -s "$err" ] || die "$* printed no message"
    [ ! -s "$out" ] || die "$* wrote to stdout: $(head -c 300 "$out")"
}

for program in ydiode solitary_wave quasiparticle_table work_precision bench_sleep bench_chain; do
    run 0 "$program" --help
    grep -q '^usage: ' "$out" || die "$program --help printed no usage line"
    [ ! -s "$err" ] || die "$program --help wrote to stderr"
    refused "$program" --no-such-option
done

# ydiode: every kind of bad argument, and the messages that name it
refused ydiode --no-such-option
grep -q "unknown option '--no-such-option'" "$err" || die "ydiode: no 'unknown option' message"
refused ydiode --alpha
grep -q -- "--alpha needs a value" "$err" || die "ydiode: no 'needs a value' message"
refused ydiode --alpha 95
refused ydiode --alpha 60 --sweep 30:40:5
refused ydiode --sweep 40:30:5
refused ydiode --direction sideways
refused ydiode --model cubic
refused ydiode --integrator euler
refused ydiode --dt -1
refused ydiode --n 3
refused ydiode --threads 0
refused ydiode --shard 3/2
refused ydiode --settle 5
grep -q "must exceed the 10 tau" "$err" || die "ydiode --settle 5: no drift-window message"
refused ydiode --trace ''

# ydiode: the header states the window asked for, the CSV its documented columns
run 0 ydiode --alpha 60 --direction plus --settle 80
grep -q "energies 80 tau after t0" "$out" || die "ydiode --settle 80: the header does not say 80 tau"
run 0 ydiode --alpha 60 --direction plus --csv
header=alpha_deg,direction,model,integrator,dt_s,gamma_T,gamma_R,gamma_J,gamma_T_theory
header=$header,leading_fraction,energy_error,junction_disp_over_d,steps,cpu_s
[ "$(head -n 1 "$out")" = "$header" ] || die "ydiode --csv header: $(head -n 1 "$out")"
[ "$(wc -l <"$out")" -eq 2 ] || die "ydiode --csv: not one row for one run"

# solitary_wave: bad values
refused solitary_wave --n 5
refused solitary_wave --dt -1
refused solitary_wave --trace

# bench_sleep: exactly the documented CSV header, one row per size
run 0 bench_sleep --csv --sizes 1000 --steps 100
[ "$(head -n 1 "$out")" = "n,ns_per_step_dense,ns_per_step_sleeping" ] ||
    die "bench_sleep --csv header: $(head -n 1 "$out")"
[ "$(sed -n 2p "$out" | cut -d, -f1)" = 1000 ] || die "bench_sleep --csv: no row for 1000 grains"
echo "check_cli.sh: the example programs' command lines behave as documented"
