# Linear precompressed chains (docs/precompressed.md): the fixed-free
# chain's modes against the dispersion closed forms (monatomic, diatomic
# R = 3), from spectrum --csv, and the steady response of the 60-grain chain
# driven at grain 0 below and above the cutoff, linear solve against the
# driven Hertz run, from transmission --csv. Run by docs/make_figures.sh.
#   spectrum --n 100 --csv > modes_1.csv; spectrum --n 200 --mass-ratio 3 --csv > modes_3.csv
#   transmission --csv --omega-ratio 0.5 > lin_0.5.csv (and --method time, and 1.5)
#   gnuplot -e "dir='.'; out='dispersion.svg'; out2='response.svg'" docs/precompressed_linear.gp
if (!exists("dir")) dir = '.'
if (!exists("out")) out = 'dispersion.svg'
if (!exists("out2")) out2 = 'response.svg'
set terminal svg size 760,520 dynamic font "sans,12" background rgb "white"
set termoption noenhanced
set datafile separator ","
# K2 / m of the paper's steel at 10 N: omega_c = 2 sqrt(K2 / m)
wc = 2.70369e5
set output out
set title "Modes of fixed-free chains against the Bloch dispersion"
set xlabel "wavenumber q (rad per grain; per cell of two for R = 3)"
set ylabel "omega / omega_c"
set xrange [0:pi]
set key bottom right
set grid
s = 1.0 + 1.0 / 3.0
mono(q) = sin(q / 2.0)
# diatomic, masses m and 3m, equal springs: omega^2 = K s -+ K sqrt(s^2 - 4 sin^2(q/2) / (m M)), in omega_c^2 = 4K/m units
ac(q) = sqrt((s - sqrt(s * s - 4.0 * sin(q / 2.0)**2 / 3.0)) / 4.0)
op(q) = sqrt((s + sqrt(s * s - 4.0 * sin(q / 2.0)**2 / 3.0)) / 4.0)
plot mono(x) with lines lc rgb "black" title "monatomic closed form", \
     dir.'/modes_1.csv' using ((2 * $1 - 1) * pi / 201):($2 / wc) every ::1 with points pt 7 ps 0.4 lc rgb "#1f77b4" title "spectrum --n 100", \
     ac(x) with lines lc rgb "#2ca02c" title "diatomic R = 3, acoustic", \
     op(x) with lines lc rgb "#d62728" title "diatomic R = 3, optical", \
     dir.'/modes_3.csv' using (($1 <= 100 ? 2 * $1 - 1 : 2 * (201 - $1) - 1) * pi / 201):($2 / wc) every ::1 with points pt 6 ps 0.4 lc rgb "#9467bd" title "spectrum --n 200 --mass-ratio 3"
set output out2
set title "Steady response to a drive a sin(omega t) at grain 0, a = 1e-3 delta0"
set xlabel "grain"
set ylabel "amplitude / a"
set xrange [0:60]
set logscale y
set format y "1e%T"
set yrange [1e-16:10]
set key below
a = 1.587621e-09 * 1.0
plot dir.'/lin_0.5.csv' using 1:($2 / a) every ::1 with linespoints pt 1 ps 0.5 lc rgb "#1f77b4" title "omega = 0.5 omega_c, linear", \
     dir.'/time_0.5.csv' using 1:($2 / a) every ::1 with points pt 7 ps 0.5 lc rgb "#1f77b4" title "omega = 0.5 omega_c, driven Hertz run", \
     dir.'/lin_1.5.csv' using 1:($2 / a) every ::1 with lines lc rgb "#d62728" title "omega = 1.5 omega_c, linear", \
     dir.'/time_1.5.csv' using 1:($2 / a) every ::1 with points pt 5 ps 0.5 lc rgb "#d62728" title "omega = 1.5 omega_c, driven Hertz run", \
     exp(-2.0 * log(1.5 + sqrt(1.25)) * x) with lines dt 2 lc rgb "black" title "e^(-kappa i), kappa = 2 arccosh 1.5"
