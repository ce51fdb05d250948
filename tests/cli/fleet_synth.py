#!/usr/bin/env python3
"""fleet_synth.py: a synthetic plant for the condition-monitoring store.

Writes into OUT (a folder that must not exist or be empty):

  route.yaml                      3 machines, 6 points (vibra/io/route.h)
  {machine}/{point}/{taken}.csv   one acceleration record per point and week,
                                  columns time_s, acc_m_s2; taken as
                                  2026-01-05T09-00-00 ('-' for ':')
  truth.json                      the design: when the faults begin and the
                                  alarms the route's rules must raise

The plant (1 s records at 12.8 kHz by default, weekly, 20 weeks):

  pump-3   1480 rpm, ISO group 2, rigid; DE bearing of 6205 geometry
           (n 9, d 7.94 mm, D 39.04 mm, angle 0: BPFO = 3.5848 x 24.667 Hz
           = 88.42 Hz). DE-H carries outer-race impacts at BPFO ringing a
           3.2 kHz structural resonance, small and constant (an incipient
           defect, so the baseline of envelope_bpfo is a clean line) until
           the defect starts to grow; NDE-H is healthy.
  fan-1    990 rpm, ISO group 2, rigid; a step change in unbalance (1x)
           on the step date at both bearings: DE-H from 0.9 to 6.0 mm/s rms
           (ISO zone A -> D, 6.7x its baseline), NDE-H from 0.8 to 3.4 mm/s
           (zone A -> C, 4.2x its baseline).
  gearbox-1 1500 rpm, gear teeth 23/61 (GMF 575 Hz); healthy throughout.

Every point has 1x, 2x and 3x lines of fixed amplitude and a seeded white
noise floor well below them, so that the level quantities of a healthy point
stay within a few per cent of their baseline.

The alarm design (vibra/store/trend.h rules, route baseline: median of the
first 5 measurements, alert 2.5x, danger 5x, ISO group 2 rigid boundaries
B/C 2.8 and C/D 4.5 mm/s): the impact amplitude at pump-3 DE-H is the
baseline amplitude times RATIO[k] for week k after the defect begins, a
table chosen so that every crossing of 2.5 and 5 has at least 20 % margin
on both sides (1.3, 1.7 | 3.5, 3.7 | 8, 11, ...). The envelope line is
proportional to the impact amplitude (impacts dominate the envelope band),
so envelope_bpfo first holds alert on the week of ratio 3.5 and danger on
the week of ratio 8. The fan's velocity_rms crosses both its ISO limits and
its baseline factors on the step week itself. These dates are written in
truth.json from this design, not from any analysis of the records.

usage: fleet_synth.py OUT [--seed S] [--weeks W] [--seconds T] [--fs F]
"""
import argparse
import datetime as dt
import json
import math
import os
import sys

import numpy as np

START = dt.datetime(2026, 1, 5, 9, 0, 0)
BASELINE = {"count": 5, "alert": 2.5, "danger": 5.0}
DEFECT_WEEK = 9  # first week (0-based) whose impacts have grown
RATIO = [1.3, 1.7, 3.5, 3.7, 8.0, 11.0, 14.0, 18.0, 23.0, 28.0, 34.0, 40.0]
STEP_WEEK = 12  # first week of the fan's new unbalance

# 6205-like deep-groove bearing, mm
GEOM = {"n": 9, "d": 7.94, "D": 39.04, "angle": 0}

MACHINES = [
    {"name": "pump-3", "type": "centrifugal pump", "rpm": 1480, "iso_group": 2,
     "foundation": "rigid", "bearing": "DE", "offset_min": 0,
     "points": [
         {"name": "DE-H", "bearing": "DE", "direction": "horizontal",
          "location": "drive end", "orders_mm_s": [0.8, 0.3, 0.15]},
         {"name": "NDE-H", "bearing": None, "direction": "horizontal",
          "location": "non-drive end", "orders_mm_s": [0.6, 0.25, 0.12]},
     ]},
    {"name": "fan-1", "type": "induced-draught fan", "rpm": 990, "iso_group": 2,
     "foundation": "rigid", "bearing": None, "offset_min": 30,
     "points": [
         {"name": "DE-H", "bearing": None, "direction": "horizontal",
          "location": "drive end", "orders_mm_s": [0.9, 0.3, 0.12], "step_1x": 6.0},
         {"name": "NDE-H", "bearing": None, "direction": "horizontal",
          "location": "non-drive end", "orders_mm_s": [0.8, 0.3, 0.12], "step_1x": 3.4},
     ]},
    {"name": "gearbox-1", "type": "single-stage gearbox", "rpm": 1500, "iso_group": 2,
     "foundation": "rigid", "bearing": None, "teeth": [23, 61], "offset_min": 60,
     "points": [
         {"name": "IN-H", "bearing": None, "direction": "horizontal",
          "location": "input shaft", "orders_mm_s": [0.7, 0.25, 0.1], "gmf": 1.5},
         {"name": "OUT-V", "bearing": None, "direction": "vertical",
          "location": "output shaft", "orders_mm_s": [0.5, 0.2, 0.1], "gmf": 1.0},
     ]},
]

IMPACT0 = 4.0       # m/s^2: impact amplitude of the incipient defect
RESONANCE_HZ = 3200.0
BURST_S = 4e-4      # s: Gaussian width of each band-limited impact burst
NOISE = 0.1         # m/s^2 rms white noise


def bpfo_order(g):
    return g["n"] / 2.0 * (1.0 - g["d"] / g["D"] * math.cos(math.radians(g["angle"])))


def stamp(t, sep=":"):
    return t.strftime("%Y-%m-%dT%H" + sep + "%M" + sep + "%S")


def taken(machine, ip, week):
    return START + dt.timedelta(days=7 * week, minutes=machine["offset_min"] + 5 * ip)


def route_yaml():
    out = ["# synthetic plant of tests/cli/fleet_synth.py",
           "baseline: {count: %d, alert: %g, danger: %g}" %
           (BASELINE["count"], BASELINE["alert"], BASELINE["danger"]),
           "machines:"]
    for m in MACHINES:
        out += ["  - name: %s" % m["name"], "    type: %s" % m["type"],
                "    rpm: %g" % m["rpm"], "    iso_group: %d" % m["iso_group"],
                "    foundation: %s" % m["foundation"]]
        if "teeth" in m:
            out.append("    gear: {teeth: [%d, %d]}" % tuple(m["teeth"]))
        if m["bearing"]:
            out += ["    bearings:",
                    "      %s: {geometry: {n: %d, d: %g, D: %g, angle: %g}}" %
                    (m["bearing"], GEOM["n"], GEOM["d"], GEOM["D"], GEOM["angle"])]
        out.append("    points:")
        for p in m["points"]:
            b = ", bearing: %s" % p["bearing"] if p["bearing"] else ""
            out.append("      - {name: %s%s, direction: %s, location: %s, units: m/s2, "
                       "sensitivity: 1.0}" % (p["name"], b, p["direction"], p["location"]))
    return "\n".join(out) + "\n"


def impact_scale(machine, point, week):
    """Impact amplitude / IMPACT0 at a point and week (0: no impacts)."""
    if machine["bearing"] is None or point["bearing"] is None or point["name"] != "DE-H":
        return 0.0
    k = week - DEFECT_WEEK
    if k < 0:
        return 1.0
    return RATIO[min(k, len(RATIO) - 1)]


def record(rng, machine, point, week, fs, seconds):
    n = int(round(fs * seconds))
    t = np.arange(n) / fs
    fr = machine["rpm"] / 60.0
    amps = list(point["orders_mm_s"])
    if "step_1x" in point and week >= STEP_WEEK:
        amps[0] = point["step_1x"]
    a = np.zeros(n)
    for h, v in enumerate(amps, start=1):
        w = 2 * math.pi * h * fr
        a += v * 1e-3 * math.sqrt(2) * w * np.cos(w * t + 0.7 * h)
    if "gmf" in point:  # gear mesh: m/s^2 rms
        w = 2 * math.pi * machine["teeth"][0] * fr
        a += point["gmf"] * math.sqrt(2) * np.cos(w * t + 0.3)
    s = impact_scale(machine, point, week)
    if s > 0:
        period = 1.0 / (bpfo_order(GEOM) * fr)
        since = np.mod(t - 0.002, period)
        burst = np.exp(-0.5 * ((since - 4 * BURST_S) / BURST_S) ** 2)
        a += s * IMPACT0 * burst * np.sin(2 * math.pi * RESONANCE_HZ * since)
    a += rng.normal(0.0, NOISE, n)
    return t, a


def expected(weeks):
    """The alarms the design raises, with the date each first holds."""
    pump, fan = MACHINES[0], MACHINES[1]
    k_alert = DEFECT_WEEK + next(i for i, r in enumerate(RATIO) if r >= BASELINE["alert"])
    k_danger = DEFECT_WEEK + next(i for i, r in enumerate(RATIO) if r >= BASELINE["danger"])
    alarms = []
    if weeks > k_alert:
        alarms.append({"machine": "pump-3", "point": "DE-H", "quantity": "envelope_bpfo",
                       "state": "danger" if weeks > k_danger else "alert",
                       "since": stamp(taken(pump, 0, k_alert)),
                       "alert_on": stamp(taken(pump, 0, k_alert)),
                       "danger_on": stamp(taken(pump, 0, k_danger)) if weeks > k_danger else None})
    if weeks > STEP_WEEK:
        for ip, state in ((0, "danger"), (1, "alert")):
            p = fan["points"][ip]
            for q in ("velocity_rms", "order_1x"):
                alarms.append({"machine": "fan-1", "point": p["name"], "quantity": q,
                               "state": state, "since": stamp(taken(fan, ip, STEP_WEEK))})
    return alarms


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--weeks", type=int, default=20)
    ap.add_argument("--seconds", type=float, default=1.0)
    ap.add_argument("--fs", type=float, default=12800.0)
    a = ap.parse_args()
    if a.weeks < DEFECT_WEEK + 5 or a.weeks <= STEP_WEEK:
        sys.exit("fleet_synth: --weeks must be at least %d" % (DEFECT_WEEK + 5))
    if os.path.isdir(a.out) and os.listdir(a.out):
        sys.exit("fleet_synth: '%s' is not empty" % a.out)
    os.makedirs(a.out, exist_ok=True)
    rng = np.random.default_rng(a.seed)
    with open(os.path.join(a.out, "route.yaml"), "w") as f:
        f.write(route_yaml())
    n = 0
    for m in MACHINES:
        for ip, p in enumerate(m["points"]):
            d = os.path.join(a.out, m["name"], p["name"])
            os.makedirs(d, exist_ok=True)
            for w in range(a.weeks):
                t, acc = record(rng, m, p, w, a.fs, a.seconds)
                path = os.path.join(d, stamp(taken(m, ip, w), "-") + ".csv")
                np.savetxt(path, np.column_stack((t, acc)), fmt=("%.7f", "%.6g"),
                           delimiter=",", header="time_s,acc_m_s2", comments="")
                n += 1
    pump, fan = MACHINES[0], MACHINES[1]
    truth = {
        "seed": a.seed, "weeks": a.weeks, "fs_hz": a.fs, "seconds": a.seconds,
        "records": n, "first": stamp(START),
        "baseline": BASELINE,
        "bpfo_hz": bpfo_order(GEOM) * pump["rpm"] / 60.0,
        "defect": {"machine": "pump-3", "point": "DE-H",
                   "begins": stamp(taken(pump, 0, DEFECT_WEEK)),
                   "ratio_by_week": [impact_scale(pump, pump["points"][0], w)
                                     for w in range(a.weeks)]},
        "unbalance_step": {"machine": "fan-1", "begins": stamp(taken(fan, 0, STEP_WEEK))},
        "alarms": expected(a.weeks),
    }
    with open(os.path.join(a.out, "truth.json"), "w") as f:
        json.dump(truth, f, indent=1)
        f.write("\n")
    print("fleet_synth: %d records in %s; defect begins %s, unbalance step %s" %
          (n, a.out, truth["defect"]["begins"], truth["unbalance_step"]["begins"]))


if __name__ == "__main__":
    main()
