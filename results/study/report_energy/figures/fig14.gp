# fig14.gp: Fig. 14: specific resistance per omega
# Re-run in this directory: gnuplot fig14.gp  (writes fig14.svg, fig14.png, fig14.pdf)
# Data: fig14.csv, fig14_reference.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 820  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig14.".fmt
set title "Specific resistance per ω\n{/*0.85 n = 2–10 trials per bar}"
set ylabel "specific resistance ε (P_t / m g d)"
set xlabel "ω (factor on the learned ρ_1)\n{/*0.85 none: no obstacle}"
set xtics ("carpet00, ω = 0.1" 0, "carpet00, ω = 1" 1, "carpet00, ω = 10" 2, "carpet02, ω = 0.1" 3, "carpet02, ω = 1" 4, "carpet02, ω = 10" 5, "carpet04, ω = 0.1" 6, "carpet04, ω = 1" 7, "carpet04, ω = 10" 8, "carpet06, ω = 0.1" 9, "carpet06, ω = 1" 10, "carpet06, ω = 10" 11, "carpet10, ω = 0.1" 12, "carpet10, ω = 1" 13, "carpet10, ω = 10" 14, "carpet20, ω = 0.1" 15, "carpet20, ω = 1" 16, "carpet20, ω = 10" 17, "carpet30, ω = 0.1" 18, "carpet30, ω = 1" 19, "carpet30, ω = 10" 20, "none" 21) rotate by -45 noenhanced
set xrange [-0.6:21.75]
set yrange [0:313.3]
set boxwidth 0.55
set key outside below center vertical Left reverse width -1
set rmargin 12
# fig14_reference.csv: the no-obstacle ε of the model (table1.csv, omega = none) and of the real robot (23.6, the paper)
plot "fig14.csv" using 2:4:(strcol(5) eq "NaN" ? 0 : $5) with boxerrorbars lt 1 fs solid 0.7 title "obstacle, mean ± SD", \
     "" using 2:($4 + (strcol(5) eq "NaN" ? 0 : $5)):($3 < 10 ? sprintf("n = %d", $3) : "") with labels offset 0,0.7 font ",13" notitle, \
     "fig14_reference.csv" using 2:3:($2 - 0.15):($2 + 0.15):(0):3 every ::0::0 with boxxyerror lt 7 fs solid 0.5 title "model: 23.4 ± 0.051", \
     "" using 2:3:($2 - 0.15):($2 + 0.15):(0):3 every ::1::1 with boxxyerror lt 8 fs pattern 4 title "real robot (the paper): 23.6"
unset output
}
