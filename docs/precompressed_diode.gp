# The driven granular diode (docs/precompressed.md): the RMS dynamic force on
# the far sphere over F0 against the drive amplitude, forward (defect near
# the drive) and reverse, from driven_diode --csv; and the forward far-force
# spectra below and above the threshold from driven_diode --spectrum. Run by
# docs/make_figures.sh; by hand:
#   driven_diode --csv > diode.csv
#   driven_diode --amplitudes 0.26,0.3 --spectrum diode_spectrum.dat > /dev/null
#   gnuplot -e "data='diode.csv'; spectrum='diode_spectrum.dat'; out='diode_sweep.svg'; out2='diode_spectrum.svg'" docs/precompressed_diode.gp
if (!exists("data")) data = 'diode.csv'
if (!exists("spectrum")) spectrum = 'diode_spectrum.dat'
if (!exists("out")) out = 'diode_sweep.svg'
if (!exists("out2")) out2 = 'diode_spectrum.svg'
set terminal svg size 760,520 dynamic font "sans,12" background rgb "white"
set termoption noenhanced
set datafile separator ","
set output out
set title "Driven granular diode: force transmitted to the far sphere"
set xlabel "drive amplitude a / static overlap delta0"
set ylabel "RMS dynamic force / F0"
set logscale xy
set format y "1e%T"
set key top left
set grid
plot data using 1:2 every ::1 with linespoints pt 7 lc rgb "#d62728" title "forward (defect near the drive)", \
     data using 1:3 every ::1 with linespoints pt 5 lc rgb "#1f77b4" title "reverse (defect near the far end)"
set output out2
set datafile separator whitespace
set title "Forward far-sphere force spectrum below and above the threshold"
set xlabel "omega / omega_c"
set ylabel "|F(omega)| / F0"
unset logscale x
set logscale y
set xrange [0:2]
set key top right
plot spectrum index 0 using 1:2 with lines lc rgb "#1f77b4" title "a = 0.26 delta0 (below)", \
     spectrum index 1 using 1:2 with lines lc rgb "#d62728" title "a = 0.3 delta0 (above)"
