# fig14.gp: Fig. 14: specific resistance per omega
# Re-run in this directory: gnuplot fig14.gp  (writes fig14.svg, fig14.png, fig14.pdf)
# Data: fig14.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 525; H = 720  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig14.".fmt
set title "Specific resistance per ω\n{/*0.85 n = 10 trials per bar}"
set ylabel "specific resistance ε (P_t / m g d)"
set xlabel "ω (factor on the learned ρ_1)"
set xtics ("ω = 0.1" 0, "ω = 1" 1, "ω = 10" 2)
set xrange [-0.6:2.6]
set yrange [0:59.92]
set boxwidth 0.55
set key outside below center vertical Left reverse width -1
set rmargin 3
PAPER = 23.6  # the real robot's no-obstacle epsilon (the paper)
REF = 23.4197  # no-obstacle ε (table1.csv, omega = none)
plot "fig14.csv" using 2:4:(strcol(5) eq "NaN" ? 0 : $5) with boxerrorbars lt 1 fs solid 0.7 title "obstacle, mean ± SD", \
     "" using 2:($4 + (strcol(5) eq "NaN" ? 0 : $5)):(sprintf("n = %d", $3)) with labels offset 0,0.7 font ",13" notitle, \
     PAPER with lines lt 8 dt 3 lw 2 title "real robot, no obstacle: 23.6", \
     REF with lines lt 7 dt 2 lw 2 title sprintf("model, no obstacle: %.3g ± 0.051", REF)
unset output
}
