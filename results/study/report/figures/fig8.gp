# fig8.gp: Fig. 8: learning run time series
# Re-run in this directory: gnuplot fig8.gp  (writes fig8.svg, fig8.png, fig8.pdf)
# Data: fig8.csv, fig8_phases.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 1150  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig8.".fmt
# Phases (fig8_phases.csv): I until rho1 first changes, II until its last change, III after.
set object 1 rect from 0.1, graph 0 to 55.4, graph 1 fc rgb "#e8e8e8" fs solid 1.0 noborder behind
set object 2 rect from 55.4, graph 0 to 2482.9, graph 1 fc rgb "#fde9c8" fs solid 1.0 noborder behind
set object 3 rect from 2482.9, graph 0 to 3383, graph 1 fc rgb "#d4ecdf" fs solid 1.0 noborder behind
set xrange [0.1:3383]
set key outside right top vertical
set lmargin at screen 0.12
set rmargin at screen 0.78
set multiplot layout 5,1 title "One learning run (n = 1)" noenhanced font ",16"
set format x ""
unset xlabel
set label 100 "I no leaning" at 33.929, graph 1 offset 0,1.9 left font ",13"
set label 101 "II ρ_1 growing" at 1269.15, graph 1 offset 0,0.7 center font ",13"
set label 102 "III converged" at 2932.95, graph 1 offset 0,0.7 center font ",13"
set tmargin 3.3
set ytics 0.02
set ylabel "ρ_1"
plot "fig8.csv" using 1:2 with lines lt 1 title "ρ_1 right", "" using 1:3 with lines lt 2 title "ρ_1 left"
unset label
set tmargin 0.6
set ytics 0.2
set ylabel "x_1 (predictive)"
plot "fig8.csv" using 1:4 with lines lt 1 lw 1.2 title "x_1 right", "" using 1:5 with lines lt 2 lw 1.2 title "x_1 left"
set ytics 0.2
set ylabel "x_0 (reflex)"
plot "fig8.csv" using 1:6 with lines lt 1 lw 1.2 title "x_0 right", "" using 1:7 with lines lt 2 lw 1.2 title "x_0 left"
set ytics 0.2
set ylabel "BJ output"
plot "fig8.csv" using 1:8 with lines lt 3 lw 1.2 title "BJ output"
set format x "%g"
set xlabel "time [s]"
set ytics 0.2
set ylabel "US (raw)"
plot "fig8.csv" using 1:9 with lines lt 1 lw 1 title "US right", "" using 1:10 with lines lt 2 lw 1 title "US left"
unset multiplot
unset output
}
