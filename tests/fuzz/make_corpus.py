#!/usr/bin/env python3
"""Writes the seed corpus tests/fuzz/corpus/<target>/ (small, valid or nearly valid inputs
the fuzzers mutate). Re-run after a format change; the files are committed."""
import json, os, shutil, sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
corpus = os.path.join(here, "corpus")
serial = json.load(open(os.path.join(root, "data", "amos2_serial.json")))
MOTORS = ["TR0", "TR1", "TR2", "TL0", "TL1", "TL2", "CR0", "CR1", "CR2", "CL0", "CL1", "CL2",
          "FR0", "FR1", "FR2", "FL0", "FL1", "FL2", "BJ"]


def put(target, name, data):
    d = os.path.join(corpus, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def motor_frame(cmd=0.0):
    f = [serial["protocol"]["unused_slot_byte"]] * 34
    f[0], f[33] = serial["protocol"]["motor_command_byte"], 0
    for m in MOTORS:
        s = serial["motors"][m]
        c = max(-1.0, min(1.0, cmd + s["trim"]))
        b = round((c + 1) / 2 * (s["max"] - s["min"]) + s["min"])
        if b == 1:
            b = 2
        f[s["slot"]] = b
    return bytes(f)


def answer(current=150):
    a = [0] * 33
    for p in serial["plausibility"]:
        a[p["channel"] - 1] = (p["min"] + p["max"]) // 2
    a[serial["sensors"]["current"]["channel"] - 1] = current
    for i in range(0, 8):
        a[i] = 40 + 20 * i
    return bytes(a)


def main():
    for target in ["answer_framer", "command_parser", "codec", "serial_config", "description",
                   "electrical_params", "obstacle", "rho1", "trajectory_csv"]:
        shutil.rmtree(os.path.join(corpus, target), ignore_errors=True)
    # answer framer: [cycle length][read size] + bytes, repeated
    put("answer_framer", "one_answer", bytes([33, 33]) + answer())
    put("answer_framer", "split_reads", bytes([33, 5]) + answer() + bytes([33, 1]) + answer(120))
    put("answer_framer", "short_and_long", bytes([20, 7]) + answer()[:20] + bytes([36, 34]) + answer() + b"\x00\x01\x02")
    # command parser: [mode byte] + stream
    req = bytes([serial["protocol"]["sensor_request"][0], 0])
    put("command_parser", "request_and_frame", bytes([0x01 | (33 << 1)]) + req + motor_frame(0.2) + req)
    put("command_parser", "garbage_between", bytes([0x00 | (3 << 1)]) + b"\x07\x00" + motor_frame(-0.5) + b"\x01\x05\x00" + req)
    put("command_parser", "silence", bytes([0x01 | (1 << 1)]) + motor_frame(0.9)[:17] + b"\xff\xfe" + motor_frame(0.0))
    # codec: [mode byte] + frame / answer
    put("codec", "motor_strict", bytes([1]) + motor_frame(0.3))
    put("codec", "motor_trim", bytes([2]) + motor_frame(-1.0))
    put("codec", "answer", bytes([0]) + answer())
    # JSON data files as shipped
    for target, name in [("serial_config", "amos2_serial.json"), ("description", "amos2.json"),
                         ("electrical_params", "servo_electrical.json")]:
        os.makedirs(os.path.join(corpus, target), exist_ok=True)
        shutil.copy(os.path.join(root, "data", name), os.path.join(corpus, target, name))
    # obstacle specs: one per kind plus edge cases
    for i, s in enumerate(["none", "step:h=0.08", "step:h=0.12,d=0.3,length=2", "pen:h=0.1,d=0.75,thickness=0.6",
                           "hetero:left=0.05,right=0.08", "slanted:h=0.08,angle=60", "valley:h=0.1,centre=0.05",
                           "stairs:h=0.06,lengths=0.4/0.2/0.1", "ramp:h=0.11,length=0.3,d=0.5", "step:h=1e-3,d=10",
                           "arena:h=0.08,d=0.75,width=1,levels=3"]):
        put("obstacle", "spec%02d" % i, s)
    put("rho1", "rho1.json", json.dumps({"rho1_right": 0.25, "rho1_left": 0.5}))
    put("rho1", "int.json", '{"rho1_right": 1, "rho1_left": -2e-3}')
    # report_inputs: [mode byte: bit 0 = text columns outcome/key] + a CSV or JSON result
    # file; its seeds (a trimmed trial time series and summary, a learning curve) are kept
    # as they are and not rewritten here.
    # controller state: checkpoints written by control::saveState after 0 and 40 steps,
    # made by fuzz_controller_state itself (AMOS_FUZZ_WRITE_STATE_SEEDS=DIR, see its source)
    # trajectory CSVs
    hdr = ["t_s"] + ["duty_" + m for m in MOTORS] + ["omega_" + m for m in MOTORS] + ["current_a"]
    rows = [[0.0] + [0.1] * 19 + [0.5] * 19 + [0.8], [0.037] + [-0.2] * 19 + [-1.0] * 19 + [0.9]]
    put("trajectory_csv", "duty_omega.csv", "\n".join(",".join(map(str, r)) for r in [hdr] + rows) + "\n")
    hdr = ["t_s"] + ["cmd_" + m for m in MOTORS] + ["q_" + m for m in MOTORS] + ["current_adc"]
    rows = [[0.0] + [0.0] * 19 + [0.1] * 19 + [130], [0.1] + [0.5] * 19 + [0.2] * 19 + [140],
            [0.2] + [1.0] * 19 + [0.3] * 19 + [128]]
    put("trajectory_csv", "cmd_q_adc.csv", "\n".join(", ".join(map(str, r)) for r in [hdr] + rows) + "\r\n")
    hdr = ["t_s"] + ["torque_" + m for m in MOTORS] + ["omega_" + m for m in MOTORS]
    rows = [[0.0] + [0.3] * 19 + [0.5] * 19, [0.05] + [1.5] * 19 + [0.0] * 19]
    put("trajectory_csv", "torque_omega.csv", "\n".join(",".join(map(str, r)) for r in [hdr] + rows))


if __name__ == "__main__":
    sys.exit(main())
