#!/usr/bin/env bash
# The command lines of every example program and benchmark, against the one
# convention of examples/cli.h (README.md, "Command lines"):
# - --help and -h print the help on stdout (nothing on stderr) and exit 0;
#   the help has the form the man pages are made from: "usage: PROGRAM"
#   first, a one-line summary, an "Options:" section with -h, --help, and
#   the "Exit status:" section with 0, 1 and 2;
# - a bad command line exits 2 with nothing on stdout and a message on
#   stderr that names the argument, the value given and the rule it breaks;
# - a run that fails exits 1 with a message saying what failed (where one can
#   be provoked cheaply);
# and a few cheap runs print what the docs say they print
# (docs/yjunction.md, docs/solitary-wave.md, docs/performance.md).
#
#   check_cli.sh EXAMPLES_DIR BENCH_DIR WORK_DIR
set -euo pipefail
. "$(dirname "$0")/common.sh"

examples=$(canonical "$1")
bench=$(canonical "$2")
work=$3
rm -rf -- "$work"
mkdir -p -- "$work"
out=$work/out
err=$work/err

# path PROGRAM: the program's file, in EXAMPLES_DIR or BENCH_DIR.
path()
{
    if [ -x "$examples/$1" ]; then echo "$examples/$1"; else echo "$bench/$1"; fi
}

# run STATUS PROGRAM ARGS...: PROGRAM must exit with STATUS.
run()
{
    local want=$1 status=0
    shift
    "$(path "$1")" "${@:2}" >"$out" 2>"$err" || status=$?
    [ "$status" -eq "$want" ] || die "$* exited $status, not $want: $(head -c 400 "$err")"
}

# help PROGRAM: --help and -h as the convention says.
help()
{
    local flag
    for flag in --help -h; do
        run 0 "$1" "$flag"
        [ ! -s "$err" ] || die "$1 $flag wrote to stderr: $(head -c 300 "$err")"
        head -n 1 "$out" | grep -q "^usage: $1\\b" || die "$1 $flag: the first line is not 'usage: $1 ...'"
        # the summary: the first line after the usage lines, not indented, not empty
        awk 'NR > 1 && !/^ / { exit !(length($0) > 0) }' "$out" ||
            die "$1 $flag: no one-line summary after the usage line"
        grep -qx 'Options:' "$out" || die "$1 $flag: no 'Options:' section"
        grep -Eq '^  -h, --help +print this help' "$out" || die "$1 $flag: Options: lack '-h, --help'"
        grep -qx 'Exit status:' "$out" || die "$1 $flag: no 'Exit status:' section"
        for status in 0 1 2; do
            grep -Eq "^  $status +[a-z]" "$out" || die "$1 $flag: the exit status $status is not explained"
        done
    done
}

# refused PROGRAM ARGS...: a bad command line: exit 2, a message, nothing on stdout.
refused()
{
    run 2 "$@"
    [ -s "$err" ] || die "$* printed no message"
    [ ! -s "$out" ] || die "$* wrote to stdout: $(head -c 300 "$out")"
    last="$*"
}

# failed PROGRAM ARGS...: a failed run: exit 1 and a message.
failed()
{
    run 1 "$@"
    [ -s "$err" ] || die "$* failed without a message"
    last="$*"
}

# says TEXT...: the last refused or failed command's message holds every TEXT.
says()
{
    local text
    for text in "$@"; do
        grep -qF -- "$text" "$err" || die "$last: the message lacks \"$text\": $(head -c 600 "$err")"
    done
}

programs="ydiode solitary_wave quasiparticle_table work_precision bench_chain bench_sleep restitution"
programs="$programs bench_ab bench_awake bench_modes bench_network bench_sweep lib_peer spectrum transmission driven_diode junction"
for program in $programs; do
    [ -x "$(path "$program")" ] || die "$program was not built"
    help "$program"
    refused "$program" --no-such-option
    says "$program: unknown option '--no-such-option'" "'$program --help' lists the options"
done

# ---- bench_chain: damping ------------------------------------------------------------
refused bench_chain --law rubber
says "--law 'rubber'" "hertz, tsuji or kk"

# ---- solitary_wave: damping ---------------------------------------------------------
refused solitary_wave --law rubber
says "--law 'rubber'" "hertz, tsuji or kk"
refused solitary_wave --e 2
says "--e '2'" "(0, 1]"
refused solitary_wave --decay ''
says "--decay ''" "file name"

# ---- restitution -----------------------------------------------------------------
refused restitution --law rubber
says "--law 'rubber'" "hertz, tsuji, kk or linear"
refused restitution --e 1.5
says "--e '1.5'" "(0, 1]"
refused restitution --e 0.5 --alpha 0.1
says "--e and --alpha"
refused restitution --nu 0.7
says "--nu '0.7'" "(-1, 0.5)"
refused restitution --v -1
says "--v '-1'" "> 0"
refused restitution --integrator euler
says "--integrator 'euler'" "not a method"
failed restitution --law tsuji --integrator yoshida6
says "positions alone"
run 0 restitution --law tsuji --e 0.8 --csv
[ "$(head -n 1 "$out")" = "law,v_in,e,contact_time_s,max_overlap_m,dissipated_J,ledger_error,v1_out,v2_out" ] ||
    die "restitution --csv: header $(head -n 1 "$out")"
awk -F, 'NR == 2 { e = $3 + 0; if (e < 0.79999 || e > 0.80001) exit 1 }' "$out" ||
    die "restitution --law tsuji --e 0.8: e $(sed -n 2p "$out" | cut -d, -f3)"

# ---- spectrum, transmission -------------------------------------------------------
refused spectrum --n 0
says "--n '0'" "whole number from 1 to 1e5"
refused spectrum --F0 -1
says "--F0 '-1'" "newtons > 0"
refused spectrum --mass-ratio 0
says "--mass-ratio '0'" "> 0"
refused spectrum --nu 0.5
says "--nu '0.5'" "(-1, 0.5)"
refused spectrum --d
says "--d needs a value"
run 0 spectrum --csv --n 5
[ "$(head -n 1 "$out")" = "mode,omega_rad_s" ] || die "spectrum --csv header: $(head -n 1 "$out")"
[ "$(wc -l <"$out")" -eq 6 ] || die "spectrum --csv --n 5: not one row per mode"
sort -t, -k2,2g -c <(tail -n +2 "$out") || die "spectrum --csv: modes not in increasing frequency"
refused transmission --method fem
says "--method 'fem'" "linear or time"
refused transmission --omega-ratio 0
says "--omega-ratio '0'" "> 0"
refused transmission --amplitude nan
says "--amplitude 'nan'" "> 0"
refused transmission --n 1.5
says "--n '1.5'" "whole number"
run 0 transmission --csv --n 10 --omega-ratio 1.5
[ "$(head -n 1 "$out")" = "grain,amplitude_m,phase_rad" ] || die "transmission --csv header: $(head -n 1 "$out")"
[ "$(wc -l <"$out")" -eq 12 ] || die "transmission --csv --n 10: not one row per grain 0..10"
run 0 transmission --csv --n 10 --omega-ratio 1.5 --method time
[ "$(wc -l <"$out")" -eq 12 ] || die "transmission --method time --csv: not one row per grain"
failed transmission --n 2 --omega-ratio 0.30901699437494745 --method time
says "from a mode of the chain" "--method linear answers"

refused driven_diode --defect-ratio 1
says "--defect-ratio '1'" "(0, 1)"
refused driven_diode --n 3
says "--n '3'" "from 4 to 1000"
refused driven_diode --amplitudes 0.1,
says "--amplitudes '0.1,'" "separated by commas"
refused driven_diode --defect-at 15
says "--defect-at '15'" "J <= N/2"
refused driven_diode --alpha
says "--alpha needs a value"
run 0 driven_diode --csv --n 6 --amplitudes 0.01
[ "$(head -n 1 "$out")" = "amplitude_over_delta0,forward_over_F0,reverse_over_F0,ratio,forward_passband,reverse_passband" ] ||
    die "driven_diode --csv header: $(head -n 1 "$out")"
[ "$(wc -l <"$out")" -eq 2 ] || die "driven_diode --csv: not one row for one amplitude"

# ---- junction ---------------------------------------------------------------------
refused junction --angles 200
says "--angles '200'" "(-180, 180)"
refused junction --angles 60,,-60
says "--angles '60,,-60'"
refused junction --masses 1e-3
says "--masses: 1 values for 3 chains"
refused junction --diameters 5e-3,5e-3,-1
says "--diameters '5e-3,5e-3,-1'" "> 0"
refused junction --direction branch:3
says "branch:3" "2 branches"
refused junction --direction up
says "--direction 'up'" "plus, minus or branch:K"
refused junction --launch rocket
says "--launch 'rocket'" "striker or wave"
refused junction --n 10
says "--n '10'" "41 to 3200"
refused junction --model cubic
says "--model 'cubic'" "axial or planar"
refused junction --integrator none
says "--integrator 'none'"
failed junction --angles 20,-20
says "overlap"
run 0 junction --csv --n 60 --direction minus --model axial
[ "$(head -n 1 "$out")" = "angles,direction,launch,model,port,gamma,gamma_theory,energy_error,settled,t_end_tau" ] ||
    die "junction --csv header: $(head -n 1 "$out")"
[ "$(cut -d, -f5 "$out" | tr '\n' ' ')" = "port MC B1 B2 transmitted reflected junction dissipated " ] ||
    die "junction --csv ports: $(cut -d, -f5 "$out" | tr '\n' ' ')"

# ---- ydiode ----------------------------------------------------------------------
refused ydiode extra
says "unexpected argument 'extra'"
refused ydiode --alpha
says "--alpha needs a value" "degrees"
refused ydiode --alpha 95
says "--alpha '95'" "30 <= DEG < 90"
refused ydiode --alpha 60 --sweep 30:40:5
says "--sweep '30:40:5'" "one of --alpha and --sweep"
refused ydiode --sweep 40:30:5
says "--sweep '40:30:5'" "FROM <= TO"
refused ydiode --direction sideways
says "--direction 'sideways'" "plus, minus, both or single"
refused ydiode --model cubic
says "--model 'cubic'" "axial, planar or auto"
refused ydiode --integrator euler
says "--integrator 'euler'" "verlet" "dopri5"
refused ydiode --dt -1
says "--dt '-1'" "seconds > 0"
refused ydiode --n 0
says "--n '0'" "from 41 (the protocol's 40 leading grains plus the striker) to 1000000"
refused ydiode --n 3.5
says "--n '3.5'" "whole number"
refused ydiode --vimp 0
says "--vimp '0'" "m/s > 0"
refused ydiode --k nan
says "--k 'nan'" "N/m^1.5 > 0"
refused ydiode --law rubber
says "--law 'rubber'" "hertz, tsuji or kk"
refused ydiode --law tsuji
says "--law 'tsuji'" "need --protocol paper"
refused ydiode --e 0
says "--e '0'" "(0, 1]"
refused ydiode --A -1
says "--A '-1'" "s >= 0"
refused ydiode --threads 0
says "--threads '0'" "from 1 to 256"
refused ydiode --shard 3/2
says "--shard '3/2'" "1 <= K <= N"
refused ydiode --protocol paper --settle 5
says "--settle '5'" "above the 10 tau of the drift window"
refused ydiode --settle 80
says "--settle" "--protocol paper"
refused ydiode --protocol classic
says "--protocol 'classic'" "converged or paper"
refused ydiode --protocol paper --cap 100
says "--cap, --n-out, --launch and --final-state belong to the converged"
refused ydiode --protocol paper --final-state
says "--final-state belong to the converged protocol"
refused ydiode --launch cannon
says "--launch 'cannon'" "striker or wave"
refused ydiode --protocol paper --launch wave
says "--launch and --final-state belong to the converged"
refused ydiode --cap 5
says "--cap '5'" "above the 10 tau"
refused ydiode --n-out 1
says "--n-out '1'" "from 2 to 25600"
refused ydiode --fast --dt 1e-9
says "--fast" "without --dt, --integrator and --protocol paper"
refused ydiode --trace t.txt
says "--protocol paper"

# an energy error above the table's accuracy: the table, a '!', exit 3
run 3 ydiode --protocol paper --alpha 60 --direction minus --dt 5e-7
grep -qF "energy error above the table's accuracy" "$out" || die "ydiode --dt 5e-7: no '!' note"
grep -qF "exceeds the table's accuracy" "$err" || die "ydiode --dt 5e-7: no message on stderr"
refused ydiode --trace ''
says "--trace ''" "file name"
refused ydiode --dt auto --integrator dopri5
says "--dt 'auto'" "no step-size advice for dopri5"

# a failed point: the library's message (step, grain), how grains are
# numbered, and the step against the stability limit and the advice; for one
# run, and for the first failed point of a sweep (the others in a line each)
details=("GRN_EUNSTABLE" "unstable at step" "is not finite" "grains are numbered 0 (the junction grain)"
         "51-100 (TBC 1-50)" "verlet is stable up to" "the library advises dt =" "(--dt auto)")
failed ydiode --protocol paper --alpha 60 --direction plus --dt 3e-6
says "alpha 60, plus: the measurement failed" "${details[@]}"
failed ydiode --protocol paper --sweep 55:60:5 --direction plus --dt 3e-6
says "alpha 55, plus: the measurement failed" "${details[@]}" "alpha 60, plus: the measurement failed"
failed ydiode --alpha 60 --direction plus --dt 3e-6
says "alpha 60, plus: the measurement failed" "GRN_EUNSTABLE" "101-150 (TBC 1-50)"
failed ydiode --protocol paper --alpha 60 --direction plus --trace "$work/no-such-dir/trace.txt"
says "--trace: cannot write $work/no-such-dir/trace.txt"

# the header states the window asked for, the CSV its documented columns
run 0 ydiode --protocol paper --alpha 60 --direction plus --settle 80
grep -q "energies 80 tau after t0" "$out" || die "ydiode --settle 80: the header does not say 80 tau"
run 0 ydiode --alpha 60 --direction plus --csv
header=alpha_deg,direction,model,integrator,dt_s,gamma_T,gamma_R,gamma_J,gamma_T_theory
header=$header,leading_fraction,energy_error,junction_disp_over_d,steps,cpu_s
header=$header,protocol,settled,reasons,t_end_tau,n_incident,n_output
[ "$(head -n 1 "$out")" = "$header" ] || die "ydiode --csv header: $(head -n 1 "$out")"
[ "$(wc -l <"$out")" -eq 2 ] || die "ydiode --csv: not one row for one run"

# the tables say what their columns are; the single scene's theory is n/a
run 0 ydiode --alpha 60 --direction single
row=$(grep -E '^ +60 +single ' "$out") || die "ydiode --direction single: no row for 60 degrees"
[ "$(grep -o 'n/a' <<<"$row" | wc -l)" -eq 2 ] || die "ydiode --direction single: theory columns not n/a: $row"
! grep -qi nan "$out" || die "ydiode --direction single prints nan"
for text in "alpha: branch angle to the main chain's axis, degrees" "gT, gR, gJ: fractions of the" \
            "incident energy E^I transmitted" "n/a: the theory covers no single struck branch" \
            "MC, TBC, BBC: main, top and bottom branch chains"; do
    grep -qF -- "$text" "$out" || die "ydiode --direction single: the legend lacks \"$text\""
done
run 0 ydiode --alpha 60
for text in "gT-/gT+ and eta = (gT- - gT+) / (gT- + gT+)" "model: the geometric model"; do
    grep -qF -- "$text" "$out" || die "ydiode --alpha 60: the legend lacks \"$text\""
done

# ---- solitary_wave --------------------------------------------------------------------
refused solitary_wave --n 5
says "--n '5'" "from 41 (the leading wave's 40 grains plus the striker)"
refused solitary_wave --dt -1
says "--dt '-1'" "seconds > 0, or auto"
refused solitary_wave --dt
says "--dt needs a value"
refused solitary_wave --vimp 0
says "--vimp '0'" "m/s > 0"
refused solitary_wave --trace
says "--trace needs a value" "file name"
failed solitary_wave --dt 1e-5
says "unstable at step"
refused solitary_wave --launch cannon
says "--launch 'cannon'" "striker or wave"
refused solitary_wave --launch wave --n 45
says "--n must be at least 46"
refused solitary_wave --launch wave --law tsuji
says "needs --law hertz"
run 0 solitary_wave --launch wave --csv
grep -Eq '^50,1,158000000000,.*,0\.6838[0-9]*,.*,5,1\.000000000,' "$out" ||
    die "solitary_wave --launch wave: not the exact wave of the striker's energy: $(tail -1 "$out")"
run 0 solitary_wave
grep -Eq '^  width, speed > 1e-3 v_max +5 d +\(paper: 11 d, grains 25-35, the ones at rest on either side\)$' \
    "$out" || die "solitary_wave: the width line does not say what each width measures: $(grep width "$out")"

# ---- quasiparticle_table --------------------------------------------------------------
refused quasiparticle_table --branches 0
says "--branches '0'" "whole number from 1 to 1000"
refused quasiparticle_table --branches
says "--branches needs a value"
refused quasiparticle_table --mass-ratio -1
says "--mass-ratio '-1'" "mass ratio must be a number > 0"
failed quasiparticle_table --mass-ratio 1e-308
says "mass ratio 1e-308" "beta+ = n mu cos^2(alpha)" "[DBL_MIN, 1/DBL_MIN]"

# ---- work_precision -------------------------------------------------------------------
refused work_precision --scene moon
says "--scene 'moon'" "chain or y60plus"
refused work_precision --integrator euler
says "--integrator 'euler'" "verlet"
refused work_precision --scene
says "--scene needs a value"
refused work_precision --calibrate --quick
says "--calibrate needs the full chart"

# ---- bench_chain, bench_sleep ---------------------------------------------------------------
refused bench_chain --sizes abc
says "--sizes 'abc'" "whole numbers from 2 to 1e8 separated by commas"
refused bench_chain --sizes 1000,1
says "--sizes '1000,1'" "from 2 to 1e8"
refused bench_chain --work 10
says "--work '10'" ">= 1000"
refused bench_sleep --sizes 1000,
says "--sizes '1000,'" "separated by commas"
refused bench_sleep --steps 0
says "--steps '0'" "from 1 to 1e9"
run 0 bench_sleep --csv --sizes 1000 --steps 100
[ "$(head -n 1 "$out")" = "n,ns_per_step_dense,ns_per_step_sleeping" ] ||
    die "bench_sleep --csv header: $(head -n 1 "$out")"
[ "$(sed -n 2p "$out" | cut -d, -f1)" = 1000 ] || die "bench_sleep --csv: no row for 1000 grains"

# ---- bench/ ------------------------------------------------------------------------------
if [ -x "$bench/bench_ab" ]; then
    refused bench_ab
    says "needs two libraries to compare, LIB_A and LIB_B (0 given)"
    refused bench_ab a.so b.so c.so
    says "unexpected argument 'c.so'"
    refused bench_ab a.so b.so --passes 0
    says "--passes '0'" "from 1 to 1000"
    refused bench_ab a.so b.so --model cubic
    says "--model 'cubic'" "axial, planar or auto"
    refused bench_ab a.so b.so --dt 0
    says "--dt '0'" "seconds > 0"
    failed bench_ab "$work/no-such-library.so" "$work/no-such-library.so"
    says "no-such-library.so"
fi
refused bench_awake --csv extra
says "unexpected argument 'extra'"
refused bench_network --n 1
says "--n '1'" "from 2 to 1e6"
refused bench_network --junctions 1,x
says "--junctions '1,x'" "separated by commas"
refused bench_network --time 5
says "--time '5'" "from 1e-5"
refused bench_sweep --csv extra
says "unexpected argument 'extra'"
refused bench_modes --sizes 0
says "--sizes '0'" "from 1 to 1e6"
refused bench_modes --max-dense -1
says "--max-dense '-1'" "from 0 to 1e5"
refused bench_modes --max-cubic
says "--max-cubic needs a value"
refused lib_peer
says "needs a scene, chain or y"
refused lib_peer ring --t-end 1e-6
says "the scene 'ring'" "chain or y"
refused lib_peer chain --dt 1e-9
says "needs --t-end"
refused lib_peer y --t-end 1e-6 --alpha 20
says "--alpha '20'" "30 <= DEG < 90"
refused lib_peer chain --t-end 1e-6 --sleep 2
says "--sleep '2'" "0 or 1"
refused lib_peer y --t-end 1e-6 --model cubic
says "--model 'cubic'" "axial or planar"
failed lib_peer chain --t-end 1e-6 --dt 1e-5
says "unstable"

echo "check_cli.sh: the command lines of $(wc -w <<<"$programs") programs follow the convention"
