# fig8_times.gp: Fig. 8: convergence times of experiment 1
# Re-run in this directory: gnuplot fig8_times.gp  (writes fig8_times.svg, fig8_times.png, fig8_times.pdf)
# Data: fig8_times.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 525; H = 620  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig8_times.".fmt
set title "Convergence times, experiment 1\n{/*0.85 mean ± SD; n = 5 converged of 5 runs}"
set xlabel "run"
set ylabel "convergence time [s]"
set yrange [0:*]
set xrange [-0.6:4.6]
set xtics 1
set bmargin at screen 0.32
set key at screen 0.5, screen 0.1 center center vertical Left reverse
MEAN = 3303.46
SD = 507.53
plot "fig8_times.csv" using 1:3 with points pt 7 ps 1.6 lt 1 title "one run", \
     MEAN with lines lt 2 lw 2 title sprintf("mean %.0f s", MEAN), \
     MEAN + SD with lines lt 2 dt 2 title sprintf("± SD %.0f s", SD), \
     MEAN - SD with lines lt 2 dt 2 notitle
unset output
}
