# fig14.gp: Fig. 14: specific resistance per omega
# Re-run in this directory: gnuplot fig14.gp  (writes fig14.svg, fig14.png, fig14.pdf)
# Data: fig14.csv, fig14_reference.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 525; H = 720  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig14.".fmt
set title "Specific resistance per ω\n{/*0.85 n = 10 trials per bar}"
set ylabel "specific resistance ε (P_t / m g d)"
set xlabel "ω (factor on the learned ρ_1)\n{/*0.85 none: no obstacle}"
set xtics ("ω = 0.1" 0, "ω = 1" 1, "ω = 10" 2, "none" 3)
set xrange [-0.6:3.75]
set yrange [0:59.92]
set boxwidth 0.55
set key outside below center vertical Left reverse width -1
set rmargin 3
# fig14_reference.csv: the no-obstacle ε of the model (table1.csv, omega = none) and of the real robot (23.6, the paper)
plot "fig14.csv" using 2:4:(strcol(5) eq "NaN" ? 0 : $5) with boxerrorbars lt 1 fs solid 0.7 title "obstacle, mean ± SD", \
     "" using 2:($4 + (strcol(5) eq "NaN" ? 0 : $5)):(sprintf("n = %d", $3)) with labels offset 0,0.7 font ",13" notitle, \
     "fig14_reference.csv" using 2:3:($2 - 0.15):($2 + 0.15):(0):3 every ::0::0 with boxxyerror lt 7 fs solid 0.5 title "model: 23.4 ± 0.051", \
     "" using 2:3:($2 - 0.15):($2 + 0.15):(0):3 every ::1::1 with boxxyerror lt 8 fs pattern 4 title "real robot (the paper): 23.6"
unset output
}
