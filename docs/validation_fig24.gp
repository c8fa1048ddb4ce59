# Figs 2-4 of the paper: velocities of TBC 15, BBC 15 and MC 15 against time
# at one branch angle, (a) direction "+" and (b) direction "-". Run by
# docs/make_figures.sh; by hand:
#   ydiode --protocol paper --alpha 30 --direction plus  --trace plus.dat
#   ydiode --protocol paper --alpha 30 --direction minus --trace minus.dat
#   gnuplot -e "plus='plus.dat'; minus='minus.dat'; alpha=30; out='fig2_alpha30.svg'" \
#           docs/validation_fig24.gp
# Time is counted from t0 (grain 30 of the incident chain at its first velocity
# maximum, read from each file's header). Velocities are signed along the
# wave's travel in each chain, so incident and transmitted waves are positive
# and reflected ones negative; TBC 15 is shifted down by 0.2 m/s and BBC 15 by
# 0.4 m/s, as in the paper.
if (!exists("plus"))  plus  = 'plus.dat'
if (!exists("minus")) minus = 'minus.dat'
if (!exists("alpha")) alpha = 30
if (!exists("out"))   out   = sprintf('fig_alpha%d.svg', alpha)

t0_of(f) = real(system(sprintf("awk '/^# alpha_deg/ { print $NF; exit }' '%s'", f)))
model_of(f) = system(sprintf("awk '/^# alpha_deg/ { print $7; exit }' '%s'", f))
t0p = t0_of(plus)
t0m = t0_of(minus)
us = 1e6

set terminal svg size 760,720 dynamic font "sans,12" background rgb "white"
set output out
set termoption noenhanced
set multiplot layout 2,1 title sprintf("Velocities of TBC 15, BBC 15 and MC 15 at α = %d°", alpha)
set grid
set xrange [0:121]
set yrange [-0.75:1.0]
set ytics 0.2
set xlabel "t − t0 (µs)"
set ylabel "v (m/s)"
set key at graph 0.98, graph 0.97 right top vertical box opaque
set style line 1 lw 1.6 lc rgb "#d62728"
set style line 2 lw 1.6 lc rgb "#1f77b4"
set style line 3 lw 1.6 lc rgb "#2ca02c"

set label 1 sprintf("(a) \"+\": both branches struck (%s model)", model_of(plus)) at graph 0.02, graph 0.93 left
plot plus every 2 using (($1 - t0p)*us):($2 - 0.2) with lines ls 1 title "TBC 15 - 0.2", \
     ''   every 2 using (($1 - t0p)*us):($3 - 0.4) with lines ls 2 title "BBC 15 - 0.4", \
     ''   every 2 using (($1 - t0p)*us):4          with lines ls 3 title "MC 15"

set label 1 sprintf("(b) \"-\": MC struck (%s model)", model_of(minus)) at graph 0.02, graph 0.93 left
plot minus every 2 using (($1 - t0m)*us):($2 - 0.2) with lines ls 1 title "TBC 15 - 0.2", \
     ''    every 2 using (($1 - t0m)*us):($3 - 0.4) with lines ls 2 title "BBC 15 - 0.4", \
     ''    every 2 using (($1 - t0m)*us):4          with lines ls 3 title "MC 15"
unset multiplot
