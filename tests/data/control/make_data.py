#!/usr/bin/env python3
"""Regenerates the control test data from the study's reference vectors.

Run once by hand: python3 make_data.py /work/shared/study/vectors
The tests only read the small CSV files written here (rows/columns subsets, values
copied verbatim, so the doubles round-trip exactly)."""
import csv, sys, os

src = sys.argv[1] if len(sys.argv) > 1 else "/work/shared/study/vectors"
here = os.path.dirname(os.path.abspath(__file__))

def read(name):
    with open(os.path.join(src, name)) as f:
        r = list(csv.reader(f))
    return r[0], r[1:]

def write(name, header, rows):
    with open(os.path.join(here, name), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)

def subset(header, rows, cols, keep):
    idx = [header.index(c) for c in cols]
    return cols, [[r[i] for i in idx] for k, r in enumerate(rows) if keep(k)]

# 1) Locomotion: c = 0.03 with all columns; the other gaits with the NLC signals and
#    the final commands.
motors = "TR0 TR1 TR2 TL0 TL1 TL2 CR0 CR1 CR2 CL0 CL1 CL2 FR0 FR1 FR2 FL0 FL1 FL2 BJ".split()
nlc = "step cpg0 cpg1 pcpg0 pcpg1 psn10 psn11 vrnL vrnR".split()
for c in ["0.03", "0.06", "0.09", "0.12", "0.15", "0.18"]:
    h, rows = read(f"loco_c{c}.csv")
    if c == "0.03":
        cols, out = subset(h, rows, h, lambda k: k < 5 or 500 <= k < 505 or k % 25 == 0 or k == 999)
    else:
        cols, out = subset(h, rows, nlc + motors, lambda k: k % 50 == 0 or k == 999)
    write(f"loco_c{c}.csv", cols, out)

# 2) ICO: mu = 0.01 densely around the learning window of episode 1 (rows 470..610), and
#    every 40th row plus each episode's last row for both mu.
ico = "step episode us_in x1_predic_out x0_reflex_out d_reflex rho1 learner_out prolong_out bjc_in reflex_reset rho1_L bjc_in_L".split()
for mu in ["0.01", "0.1"]:
    h, rows = read(f"ico_mu{mu}.csv")
    dense = (lambda k: 470 <= k <= 610) if mu == "0.01" else (lambda k: False)
    cols, out = subset(h, rows, ico, lambda k: dense(k) or k % 40 == 0 or k % 800 == 799)
    write(f"ico_mu{mu}.csv", cols, out)

# 3) BJC: every 4th row plus the segment boundaries and the extremes quoted in the README.
h, rows = read("bjc.csv")
bjc = "step segment us_learner_in raw_R0_fs raw_L0_fs bjc_in0 bjc_in1 bjc_in2 bjc_in3 bj_out0 bj_out1 bj_out2 bj_out3 bj_out4 bj_out5 bj_out6 BJ".split()
marks = {0, 50, 51, 99, 100, 250, 251, 399, 400, 499, 500, 549, 550, 556, 600, 800, 999}
cols, out = subset(h, rows, bjc, lambda k: k % 4 == 0 or k in marks)
write("bjc.csv", cols, out)

# 4) Replay of the original simulation. The controller only thresholds the foot (0.05),
#    IR (0.4) and TC-angle (0.4) sensors, so those are stored as the thresholded 0/1
#    (foot: 1 = raw >= 0.05 = contact); BY_ori (s119) in full; US rounded (it only feeds
#    x1, which cannot reach the outputs with rho1 = 0). Commands every 10th row.
h, rows = read("replay_flat_c0.03.csv")
def g(r, name): return float(r[h.index(name)])
irs = [31, 29, 27, 32, 30, 28]  # R0 R1 R2 L0 L1 L2
hdr = ["step"] + [f"fc{l}" for l in range(6)] + [f"ir{l}" for l in range(6)] + \
      [f"tc{l}" for l in range(6)] + ["usR", "usL", "s119"]
inputs = []
for r in rows:
    inputs.append([r[0]] + ["1" if g(r, f"s{19+l}") >= 0.05 else "0" for l in range(6)] +
                  ["1" if g(r, f"s{i}") > 0.4 else "0" for i in irs] +
                  ["1" if g(r, f"s{l}") > 0.4 else "0" for l in range(6)] +
                  ["%.6g" % g(r, "s25"), "%.6g" % g(r, "s26"), r[h.index("s119")]])
write("replay_inputs.csv", hdr, inputs)
cols, out = subset(h, rows, ["step"] + motors, lambda k: k % 10 == 0 or k == 999)
write("replay_commands.csv", cols, out)

# 5) The CPG's rhythm (Fig. 6B): the two rows around every upward zero crossing of cpg0
#    after row 300 (the start-up transient), for each c; the test interpolates between them.
out = []
for c in ["0.03", "0.06", "0.09", "0.12", "0.15", "0.18"]:
    h, rows = read(f"loco_c{c}.csv")
    i = h.index("cpg0")
    for k in range(301, len(rows)):
        if float(rows[k - 1][i]) < 0 <= float(rows[k][i]):
            out += [[c, rows[k - 1][0], rows[k - 1][i]], [c, rows[k][0], rows[k][i]]]
write("cpg_crossings.csv", ["c", "step", "cpg0"], out)
