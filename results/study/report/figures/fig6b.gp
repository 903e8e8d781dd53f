# fig6b.gp: Fig. 6B: CPG frequency against c
# Re-run in this directory: gnuplot fig6b.gp  (writes fig6b.svg, fig6b.png, fig6b.pdf)
# Data: fig6b.csv, fig6b_gaits.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 620  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig6b.".fmt
set title "CPG frequency against c, from the controller alone\nn = 38 values of c, each the mean of 20 periods (deterministic, no noise)" noenhanced
set xlabel "c"
set ylabel "CPG frequency [Hz]"
set xrange [0:0.2]
set yrange [0:*]
set key top left
plot "fig6b.csv" using 1:3 with lines lt 2 lw 2 title "27 Hz loop (real robot)", \
     "" using 1:2 with lines lt 1 lw 2 title "10 Hz loop (original simulation)", \
     "fig6b_gaits.csv" using 1:3 with points pt 7 ps 1.2 lt 2 notitle, \
     "" using 1:2 with points pt 7 ps 1.2 lt 1 notitle, \
     "" using 1:3:4 with labels left offset 0.6,-0.4 font ",12" notitle
unset output
}
