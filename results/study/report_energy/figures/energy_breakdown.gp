# energy_breakdown.gp: Energy per joint group and per leg
# Re-run in this directory: gnuplot energy_breakdown.gp  (writes energy_breakdown.svg, energy_breakdown.png, energy_breakdown.pdf)
# Data: energy_breakdown.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 600  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "energy_breakdown.".fmt
set multiplot layout 1,2 title "Where the energy goes (mean ± SD; n = 10 trials per bar)" font ",16"
set tmargin at screen 0.62
set key at screen 0.5, screen 0.795 center center horizontal maxcols 4 width -2
set ylabel "energy [W·s]"
set yrange [0:*]
set boxwidth 0.092
set title "per joint group"
set xlabel "joint group"
set xtics ("TC" 0, "CTr" 1, "FTi" 2, "BJ" 3)
set xrange [-0.6:3.6]
plot "energy_breakdown.csv" using (strcol(1) eq "group" && $5==0 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 1 title "carpet00, ω = 1" noenhanced, \
     "energy_breakdown.csv" using (strcol(1) eq "group" && $5==1 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 2 title "carpet02, ω = 1" noenhanced, \
     "energy_breakdown.csv" using (strcol(1) eq "group" && $5==2 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 3 title "carpet04, ω = 1" noenhanced, \
     "energy_breakdown.csv" using (strcol(1) eq "group" && $5==3 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 4 title "carpet06, ω = 1" noenhanced, \
     "energy_breakdown.csv" using (strcol(1) eq "group" && $5==4 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 5 title "carpet10, ω = 1" noenhanced, \
     "energy_breakdown.csv" using (strcol(1) eq "group" && $5==5 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 6 title "carpet20, ω = 1" noenhanced, \
     "energy_breakdown.csv" using (strcol(1) eq "group" && $5==6 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 7 title "carpet30, ω = 1" noenhanced, \
     "energy_breakdown.csv" using (strcol(1) eq "group" && $5==7 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 8 title "no obstacle" noenhanced
set title "per leg (BJ: the backbone joint)"
set xlabel "leg"
set xtics ("R0" 0, "R1" 1, "R2" 2, "L0" 3, "L1" 4, "L2" 5, "BJ" 6)
set xrange [-0.6:6.6]
unset key
plot "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==0 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 1 notitle, \
     "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==1 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 2 notitle, \
     "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==2 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 3 notitle, \
     "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==3 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 4 notitle, \
     "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==4 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 5 notitle, \
     "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==5 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 6 notitle, \
     "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==6 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 7 notitle, \
     "energy_breakdown.csv" using (strcol(1) eq "leg" && $5==7 ? $6 : NaN):8:(strcol(9) eq "NaN" ? 0 : $9) with boxerrorbars lt 8 notitle
unset multiplot
unset output
}
