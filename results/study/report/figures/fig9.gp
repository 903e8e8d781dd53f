# fig9.gp: Fig. 9: learned weight rho1* against height
# Re-run in this directory: gnuplot fig9.gp  (writes fig9.svg, fig9.png, fig9.pdf)
# Data: fig9.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 700  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig9.".fmt
set title "Learned weight ρ_1^* (mean ± SD per pair; n = 1–5 runs per point)"
set xlabel "obstacle height h [cm]"
set ylabel "ρ_1^*"
set key inside top left vertical Left reverse
set xrange [0:*]
set yrange [0:*]
plot "fig9.csv" using ($2==0 ? $3 : NaN):6:(strcol(7) eq "NaN" ? 0 : $7) with yerrorlines lt 1 title "wave", \
     "fig9.csv" using ($2==1 ? $3 : NaN):6:(strcol(7) eq "NaN" ? 0 : $7) with yerrorlines lt 2 title "tetrapod", \
     "fig9.csv" using ($2==2 ? $3 : NaN):6:(strcol(7) eq "NaN" ? 0 : $7) with yerrorlines lt 3 title "caterpillar", \
     "fig9.csv" using ($2==3 ? $3 : NaN):6:(strcol(7) eq "NaN" ? 0 : $7) with yerrorlines lt 4 title "intermixed", \
     "fig9.csv" using ($2==4 ? $3 : NaN):6:(strcol(7) eq "NaN" ? 0 : $7) with yerrorlines lt 5 title "slow-tripod", \
     "fig9.csv" using ($2==5 ? $3 : NaN):6:(strcol(7) eq "NaN" ? 0 : $7) with yerrorlines lt 6 title "fast-tripod", \
     "" using ($8==1 ? $3 : NaN):6 with points pt 6 ps 3.2 lw 2 lc rgb "#000000" title "not converged (< 50 % of runs)"
unset output
}
