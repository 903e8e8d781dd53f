# fig10.gp: Fig. 10: convergence time
# Re-run in this directory: gnuplot fig10.gp  (writes fig10.svg, fig10.png, fig10.pdf)
# Data: fig10.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 650  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig10.".fmt
set title "Time until convergence was declared (mean ± SD)\n{/*0.85 n = 1–5 converged runs per bar; each bar's n above it, 0: none converged}"
set xlabel "obstacle height h [cm]"
set ylabel "convergence time [s]"
set yrange [0:*]
set key outside top center horizontal maxrows 2
set boxwidth 0.122667
set xtics ("2" 0, "5" 1, "8" 2, "11" 3, "14" 4)
set xrange [-0.6:4.6]
plot "fig10.csv" using ($4==0 ? $5 : NaN):7:(strcol(8) eq "NaN" ? 0 : $8) with boxerrorbars lt 1 title "wave", \
     "fig10.csv" using ($4==1 ? $5 : NaN):7:(strcol(8) eq "NaN" ? 0 : $8) with boxerrorbars lt 2 title "tetrapod", \
     "fig10.csv" using ($4==2 ? $5 : NaN):7:(strcol(8) eq "NaN" ? 0 : $8) with boxerrorbars lt 3 title "caterpillar", \
     "fig10.csv" using ($4==3 ? $5 : NaN):7:(strcol(8) eq "NaN" ? 0 : $8) with boxerrorbars lt 4 title "intermixed", \
     "fig10.csv" using ($4==4 ? $5 : NaN):7:(strcol(8) eq "NaN" ? 0 : $8) with boxerrorbars lt 5 title "slow-tripod", \
     "fig10.csv" using ($4==5 ? $5 : NaN):7:(strcol(8) eq "NaN" ? 0 : $8) with boxerrorbars lt 6 title "fast-tripod", \
     "fig10.csv" using 5:(strcol(7) eq "NaN" ? 0 : $7 + (strcol(8) eq "NaN" ? 0 : $8)):(sprintf("%d", $6)) with labels offset 0,0.6 font ",10" notitle
unset output
}
