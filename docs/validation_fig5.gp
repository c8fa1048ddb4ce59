# Fig 5 of the paper: displacements of the grains around the junction against
# time, (a) direction "+" and (b) direction "-", each with a strip that shows
# when the gaps between neighbours are open (from the gap events ydiode writes
# as comment lines). Run by docs/make_figures.sh; by hand:
#   ydiode --protocol paper --alpha 30 --direction plus  --junction-trace jplus.dat
#   ydiode --protocol paper --alpha 30 --direction minus --junction-trace jminus.dat
#   gnuplot -e "plus='jplus.dat'; minus='jminus.dat'; alpha=30; out='fig5.svg'" \
#           docs/validation_fig5.gp
# Displacements of chain grains are signed along the wave's travel in their
# chain (toward the junction in a struck chain, away from it in an output
# chain); the junction grain J0 is shown along the MC's axis in the direction
# the wave travels (-x in "+", +x in "-"). In these mirror-symmetric scenes the
# BBC grains move exactly like the TBC grains and J0 stays on the axis, so BBC 1
# and BBC 2 are not drawn; their gaps are.
if (!exists("plus"))  plus  = 'jplus.dat'
if (!exists("minus")) minus = 'jminus.dat'
if (!exists("alpha")) alpha = 30
if (!exists("out"))   out   = 'fig5.svg'
if (!exists("tmin"))  tmin  = 50
if (!exists("tmax"))  tmax  = 121

header_field(f, k) = system(sprintf("awk '/^# alpha_deg/ { print $%d; exit }' '%s'", k, f))
t0p = real(header_field(plus, 11))
t0m = real(header_field(minus, 11))
sp = header_field(plus, 5)  eq "plus" ? -1 : 1
sm = header_field(minus, 5) eq "plus" ? -1 : 1
us = 1e6

# Gap intervals "row t_open t_close" (µs after t0) from the "# gap opens/closes"
# lines; a gap still open at the end of the run is drawn to the last sample.
gaps(f, t0) = sprintf("< awk -v t0=%.9e '\
  BEGIN { split(\"TBC1-TBC2 J0-TBC1 BBC1-BBC2 J0-BBC1 J0-MC1 MC1-MC2\", p, \" \"); \
          for (k = 1; k <= 6; k++) row[p[k]] = k } \
  /^# gap opens/  { open[$4] = $6 } \
  /^# gap closes/ { print row[$4], (open[$4] - t0) * 1e6, ($6 - t0) * 1e6; delete open[$4] } \
  !/^#/ && NF == 9 { last = $1 } \
  END { for (g in open) print row[g], (open[g] - t0) * 1e6, (last - t0) * 1e6 }' '%s'", t0, f)

set terminal svg size 760,980 dynamic font "sans,12" background rgb "white"
set termoption noenhanced
set output out
set multiplot title sprintf("Grains around the junction at α = %d°", alpha)
set xrange [tmin:tmax]
set lmargin at screen 0.12
set rmargin at screen 0.97
set style line 1 lw 1.6 lc rgb "#000000"
set style line 2 lw 1.6 lc rgb "#2ca02c"
set style line 3 lw 1.6 lc rgb "#2ca02c" dt 2
set style line 4 lw 1.6 lc rgb "#d62728"
set style line 5 lw 1.6 lc rgb "#d62728" dt 2
set style line 6 lw 7 lc rgb "#555555"
gap_tics = 'set ytics ("TBC1-TBC2" 1, "J0-TBC1" 2, "BBC1-BBC2" 3, "J0-BBC1" 4, "J0-MC1" 5, "MC1-MC2" 6)'

do for [panel = 1:2] {
    f  = panel == 1 ? plus : minus
    t0 = panel == 1 ? t0p : t0m
    s  = panel == 1 ? sp : sm
    top = panel == 1 ? 0.94 : 0.47
    # displacements
    set tmargin at screen top
    set bmargin at screen top - 0.28
    set format x ""
    unset xlabel
    set ylabel "u (µm)"
    set yrange [*:*]
    set ytics auto
    set grid
    set key bottom right vertical box opaque \
        title (panel == 1 ? "(a) \"+\": both branches struck" : "(b) \"-\": MC struck")
    plot f every 2 using (($1 - t0)*us):(s*$2*us) with lines ls 1 title "J0 (along the MC axis)", \
         '' every 2 using (($1 - t0)*us):($4*us) with lines ls 2 title "MC 1", \
         '' every 2 using (($1 - t0)*us):($5*us) with lines ls 3 title "MC 2", \
         '' every 2 using (($1 - t0)*us):($6*us) with lines ls 4 title "TBC 1", \
         '' every 2 using (($1 - t0)*us):($7*us) with lines ls 5 title "TBC 2"
    # gap strip
    set tmargin at screen top - 0.29
    set bmargin at screen top - 0.40
    set format x "%g"
    set xlabel "t − t0 (µs)"
    set ylabel "open gaps"
    set yrange [6.6:0.4]
    eval gap_tics
    set grid xtics noytics
    unset key
    plot gaps(f, t0) using 2:1:($3 - $2):(0) with vectors nohead ls 6 notitle
}
unset multiplot
