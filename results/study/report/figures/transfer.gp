# transfer.gp: Experiment 5: success rate on the emulated robot
# Re-run in this directory: gnuplot transfer.gp  (writes transfer.svg, transfer.png, transfer.pdf)
# Data: transfer.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 560  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "transfer.".fmt
set title "Transfer to the emulated robot at 27 Hz (n = 5 runs per height)"
set xlabel "obstacle height h [cm]"
set ylabel "success rate"
set yrange [0:1.12]
set ytics 0.2
set bmargin at screen 0.24
set key at screen 0.5, screen 0.06 center center horizontal
set xtics 1
set xrange [5.5:14.5]
plot "transfer.csv" using 1:4 with linespoints lt 1 pt 7 title "amos robot ↔ amos emulate", \
     "" using 1:4:(sprintf("%d/%d", $3, $2)) with labels offset 0,0.8 font ",12" notitle, \
     "" using 1:9 with linespoints lt 3 pt 5 dt 2 title "Fig. 12 A, wave (10 Hz model)"
unset output
}
