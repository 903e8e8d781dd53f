# energy_sweep.gp: Experiment 6 against the carpet's run L
# Re-run in this directory: gnuplot energy_sweep.gp  (writes energy_sweep.svg, energy_sweep.png, energy_sweep.pdf)
# Data: energy_sweep.csv; shared look: style.gp. Made by amos report.
load "style.gp"
W = 1050; H = 520  # layout px; printed at W/PX_PER_IN x H/PX_PER_IN in (style.gp)
do for [fmt in "svg png pdf"] {
eval term(fmt, W, H)
set output "energy_sweep.".fmt
set multiplot layout 1,3 title "Experiment 6 against the carpet's run L (11 cm obstacle; n = 2–10 trials per point)"
set xlabel "carpet run L [cm]"
set xtics 10
set logscale y
set key top right
set ylabel "P_t [W s]"
plot "energy_sweep.csv" using ($1==0.1 ? $2 : 1/0):4:5 with yerrorlines lt 1 pt 7 title "ω = 0.1", \
     "energy_sweep.csv" using ($1==1 ? $2 : 1/0):4:5 with yerrorlines lt 2 pt 7 title "ω = 1", \
     "energy_sweep.csv" using ($1==10 ? $2 : 1/0):4:5 with yerrorlines lt 3 pt 7 title "ω = 10"
unset key
set ylabel "specific resistance ε"
plot "energy_sweep.csv" using ($1==0.1 ? $2 : 1/0):6:7 with yerrorlines lt 1 pt 7 title "ω = 0.1", \
     "energy_sweep.csv" using ($1==1 ? $2 : 1/0):6:7 with yerrorlines lt 2 pt 7 title "ω = 1", \
     "energy_sweep.csv" using ($1==10 ? $2 : 1/0):6:7 with yerrorlines lt 3 pt 7 title "ω = 10"
unset key
set ylabel "time to 1 m [s]"
plot "energy_sweep.csv" using ($1==0.1 ? $2 : 1/0):8:9 with yerrorlines lt 1 pt 7 title "ω = 0.1", \
     "energy_sweep.csv" using ($1==1 ? $2 : 1/0):8:9 with yerrorlines lt 2 pt 7 title "ω = 1", \
     "energy_sweep.csv" using ($1==10 ? $2 : 1/0):8:9 with yerrorlines lt 3 pt 7 title "ω = 10"
unset multiplot
unset output
}
