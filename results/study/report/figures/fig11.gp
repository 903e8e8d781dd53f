# fig11.gp: Fig. 11: rho1* per complex obstacle
# Re-run in this directory: gnuplot fig11.gp  (writes fig11.svg, fig11.png, fig11.pdf)
# Data: fig11.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 620  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig11.".fmt
set title "Learned weight on complex obstacles (mean ± SD; n = 5 runs per bar)"
set ylabel "ρ_1^*"
unset xlabel
set yrange [0:0.2902]
set boxwidth 0.6
unset key
set bmargin 4  # the two-line obstacle names
set xtics ("1: box\n8 cm" 0, "2: hetero\n5/8 cm" 1, "3: slanted\n8 cm" 2, "4: valley\n8/5 cm" 3, "5: stairs\n6 cm" 4) noenhanced
set xrange [-0.6:4.6]
plot "fig11.csv" using 1:6:(strcol(7) eq "NaN" ? 0 : $7) with boxerrorbars lt 3, \
     "" using 1:($6 + (strcol(7) eq "NaN" ? 0 : $7)):(sprintf("n = %d", $4)) with labels offset 0,0.7 font ",13"
unset output
}
