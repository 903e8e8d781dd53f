# fig12.gp: Fig. 12 A-C: success-rate heatmaps
# Re-run in this directory: gnuplot fig12.gp  (writes fig12.svg, fig12.png, fig12.pdf)
# Data: fig12.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 1404  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "fig12.".fmt
set cbrange [0:1]
set cblabel "success rate" offset -0.5,0
set cbtics 0.2
set colorbox user origin screen 0.85, screen 0.10 size screen 0.022, screen 0.74
set lmargin at screen 0.19
set rmargin at screen 0.82
unset key
unset grid
set border 15
set tics scale 0
set xlabel "obstacle height h [cm]"
set ylabel "gait"
set ytics ("wave" 0, "tetrapod" 1, "caterpillar" 2, "intermixed" 3, "slow-tripod" 4, "fast-tripod" 5)
set xtics ("1" 0, "2" 1, "3" 2, "4" 3, "5" 4, "6" 5, "7" 6, "8" 7, "9" 8, "10" 9, "11" 10, "12" 11, "13" 12, "14" 13, "15" 14)
set xrange [-0.5:14.5]
set yrange [-0.5:5.5]
set multiplot layout 3,1 title "Success rate (goal reached without the reflex in time; n = 20 trials per cell)" font ",16"
set title "A: BJC with the learned weights ρ_1^*"
plot "fig12.csv" using ($2==0 ? $4 : NaN):6:(0.5):(0.5):9 with boxxyerror fs solid 1.0 noborder fc palette, \
     "" using ($2==0 && $9<0.55 ? $4 : NaN):6:(sprintf("%.2f", $9)) with labels tc rgb "white" font ",13", \
     "" using ($2==0 && $9>=0.55 ? $4 : NaN):6:(sprintf("%.2f", $9)) with labels tc rgb "black" font ",13"
set title "B: BJC with 5 × the learned weights"
plot "fig12.csv" using ($2==1 ? $4 : NaN):6:(0.5):(0.5):9 with boxxyerror fs solid 1.0 noborder fc palette, \
     "" using ($2==1 && $9<0.55 ? $4 : NaN):6:(sprintf("%.2f", $9)) with labels tc rgb "white" font ",13", \
     "" using ($2==1 && $9>=0.55 ? $4 : NaN):6:(sprintf("%.2f", $9)) with labels tc rgb "black" font ",13"
set title "C: BJC off"
plot "fig12.csv" using ($2==2 ? $4 : NaN):6:(0.5):(0.5):9 with boxxyerror fs solid 1.0 noborder fc palette, \
     "" using ($2==2 && $9<0.55 ? $4 : NaN):6:(sprintf("%.2f", $9)) with labels tc rgb "white" font ",13", \
     "" using ($2==2 && $9>=0.55 ? $4 : NaN):6:(sprintf("%.2f", $9)) with labels tc rgb "black" font ",13"
unset multiplot
unset output
}
