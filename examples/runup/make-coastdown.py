#!/usr/bin/python3
"""make-coastdown.py: a synthetic coast-down with a tacho, for vibra runup.

20 s at 1024 Hz, speed falling linearly from 3000 to 600 rpm. Columns:
time_s, vel_mm_s (vibration: 1x = the unbalance response of a damped SDOF
with its resonance at 1800 rpm, zeta 0.04, 4 mm/s at high speed; a constant
2x of 0.5 mm/s lagging 30 deg; white noise 0.02 mm/s rms), tacho (a 0/5 V
once-per-rev pulse whose rising edge is at theta = 2 pi k, ramps 5 % of a
revolution wide). The expected critical speed is 1800 / sqrt(1 - 2 zeta^2)
= 1802.9 rpm with AF = 12.42 by the closed form's half-power points
(about 1 / (2 zeta) = 12.5).

Usage: python3 make-coastdown.py [OUT.csv]   (default coastdown.csv here)
"""
import os
import sys

import numpy as np

FS, T, RPM0, RPM1 = 1024.0, 20.0, 3000.0, 600.0
FN, ZETA, E = 1800.0 / 60, 0.04, 4.0

t = np.arange(int(FS * T)) / FS
f0, a = RPM0 / 60, (RPM1 - RPM0) / 60 / T
theta = 2 * np.pi * (f0 * t + 0.5 * a * t * t)
r = (f0 + a * t) / FN
amp = E * r * r / np.sqrt((1 - r * r) ** 2 + (2 * ZETA * r) ** 2)
phi = np.arctan2(2 * ZETA * r, 1 - r * r)
rng = np.random.default_rng(17)
x = amp * np.cos(theta - phi) + 0.5 * np.cos(2 * theta - np.radians(30)) + 0.02 * rng.standard_normal(t.size)
u = np.mod(theta / (2 * np.pi) + 0.5, 1.0) - 0.5  # revolution phase in [-0.5, 0.5)
w = 0.05
tacho = np.clip(0.5 + u / w, 0, 1)                 # rising ramp centred on u = 0
tacho = np.where(u > 0.25, np.clip(0.5 - (u - 0.5) / w, 0, 1), tacho)  # falling edge at half a rev
tacho = np.where(u < -0.25, np.clip(0.5 - (u + 0.5) / w, 0, 1), tacho)
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "coastdown.csv")
with open(out, "w") as f:
    f.write("# synthetic coast-down 3000 -> 600 rpm in 20 s, SDOF resonance 1800 rpm, zeta 0.04\n")
    f.write("time_s,vel_mm_s,tacho\n")
    for i in range(t.size):
        f.write(f"{t[i]:.6f},{x[i]:.6g},{5 * tacho[i]:.6g}\n")
