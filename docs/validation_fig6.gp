# Fig 6 of the paper: transmission coefficients gamma_T+ and gamma_T- against
# the branch angle (simulation: solid symbols, quasi-particle theory: open
# symbols; squares "+", circles "-"), and the rectification measures
# gamma_T-/gamma_T+ and eta = (gamma_T- - gamma_T+)/(gamma_T- + gamma_T+)
# (simulation: solid lines, theory: dashed lines), with the difference
# simulation - theory of gamma_T in a panel of its own. Run by docs/make_figures.sh;
# by hand:
#   ydiode --protocol paper --csv > gamma.csv
#   ydiode --protocol paper > gamma_table.txt   (optional: its '*' marks unsettled runs)
#   gnuplot -e "data='gamma.csv'; table='gamma_table.txt'; out='fig6.svg'" docs/validation_fig6.gp
if (!exists("data"))  data  = 'gamma.csv'
if (!exists("table")) table = ''
if (!exists("out"))   out   = 'fig6_gamma.svg'

# One line per angle: alpha gT+ gT- theory+ theory- (from the CSV's rows per direction).
pairs = sprintf("< awk -F, 'NR > 1 { g[$1 \",\" $2] = $6; th[$1 \",\" $2] = $9; a[$1] = 1 } \
  END { for (x in a) print x, g[x \",plus\"], g[x \",minus\"], th[x \",plus\"], th[x \",minus\"] }' \
  '%s' | sort -n", data)
# Unsettled runs, "alpha column gamma" (column 2 "+", 3 "-"), from the table's '*'.
unsettled = sprintf("< awk -F'|' '$1 ~ /^ *[0-9.]+ *$/ { \
  for (k = 2; k <= 3; k++) { split($k, w, \" \"); if (w[1] ~ /[*]/) { sub(/[*]/, \"\", w[1]); print $1 + 0, k, w[1] } } }' \
  '%s'", table)
have_table = table ne '' && system(sprintf("test -r '%s' && echo 1 || echo 0", table)) eq "1"

set terminal svg size 760,1180 dynamic font "sans,12" background rgb "white"
set termoption noenhanced
set output out
set multiplot title "Transmission and rectification against the branch angle"
set lmargin at screen 0.12
set rmargin at screen 0.97
set xrange [27.5:87.5]
set xtics 30, 5, 85
set grid
set style line 1 lc rgb "#1f77b4" lw 1.6 pt 5 ps 1.3
set style line 2 lc rgb "#1f77b4" lw 1.6 pt 4 ps 1.8
set style line 3 lc rgb "#d62728" lw 1.6 pt 7 ps 1.3
set style line 4 lc rgb "#d62728" lw 1.6 pt 6 ps 1.8
set style line 5 lc rgb "#555555" lw 1.2 pt 12 ps 2.8
set style line 6 lc rgb "#000000" lw 2 dt 1
set style line 7 lc rgb "#000000" lw 2 dt 2
set format x ""

# (a) transmission coefficients
set tmargin at screen 0.95
set bmargin at screen 0.64
set ylabel "γT"
set yrange [0:1.05]
set ytics 0.1
set key bottom left box opaque spacing 1.6 height 1
set label 1 "(a) transmitted energy fraction" at graph 0.03, graph 0.72 left
if (have_table) {
    plot pairs using 1:2 with points ls 1 title "γT+ simulation", \
         ''    using 1:4 with points ls 2 title "γT+ theory", \
         ''    using 1:3 with points ls 3 title "γT− simulation", \
         ''    using 1:5 with points ls 4 title "γT− theory", \
         unsettled using 1:3 with points ls 5 title "not settled (ydiode '*')"
} else {
    plot pairs using 1:2 with points ls 1 title "γT+ simulation", \
         ''    using 1:4 with points ls 2 title "γT+ theory", \
         ''    using 1:3 with points ls 3 title "γT− simulation", \
         ''    using 1:5 with points ls 4 title "γT− theory"
}
unset label 1

# (b) simulation minus theory
set tmargin at screen 0.625
set bmargin at screen 0.455
set ylabel "γT simulation − theory"
set yrange [-0.06:0.02]
set ytics 0.01
set key bottom left box opaque spacing 1
set label 1 "(b) simulation − theory" at graph 0.5, graph 0.88 center
dlow = -0.06
plot pairs using 1:($2 - $4) with linespoints ls 1 ps 1.0 title "+", \
     ''    using 1:($3 - $5) with linespoints ls 3 ps 1.0 title "−", \
     ''    using 1:($3 - $5 < dlow ? dlow + 0.003 : NaN) with points lc rgb "#d62728" pt 11 ps 1.6 title "− below the scale", \
     0 with lines lc rgb "#888888" lw 1 notitle
unset label 1

# (c) ratio, logarithmic
set tmargin at screen 0.44
set bmargin at screen 0.27
set ylabel "γT− / γT+"
set logscale y
set yrange [0.8:25]
set ytics (1, 1.5, 2, 3, 5, 10, 20)
set key top left box opaque spacing 1 height 0
set label 1 "(c) ratio γT− / γT+" at graph 0.5, graph 0.88 center
plot pairs using 1:($3/$2) with linespoints ls 6 pt 7 ps 0.8 title "simulation", \
     ''    using 1:($5/$4) with linespoints ls 7 pt 6 ps 0.8 title "theory"
unset label 1
unset logscale y

# (d) eta
set tmargin at screen 0.255
set bmargin at screen 0.06
set format x "%g"
set xlabel "branch angle α (degrees)"
set ylabel "η"
set yrange [-0.1:1]
set ytics 0.1
set label 1 "(d) η = (γT− − γT+) / (γT− + γT+)" at graph 0.5, graph 0.88 center
plot pairs using 1:(($3 - $2)/($3 + $2)) with linespoints ls 6 pt 7 ps 0.8 title "simulation", \
     ''    using 1:(($5 - $4)/($5 + $4)) with linespoints ls 7 pt 6 ps 0.8 title "theory", \
     0 with lines lc rgb "#888888" lw 1 notitle
unset multiplot
