"""Modes, an FRF and a response spectrum from Python (docs/python.md).

Run after `make build`:  PYTHONPATH=python python3 examples/python_modes.py
"""
import os

import numpy as np

import vibra

here = os.path.dirname(os.path.abspath(__file__))
model = vibra.Model.from_yaml(os.path.join(here, "three-storey.yaml"))
modes = model.modes()
print("%s: %d DOFs (%s)" % (model.name, len(model.dof_names), ", ".join(model.dof_names)))
print("mode   freq_hz   period_s   zeta    eff. mass %")
for j, f in enumerate(modes.freq_hz):
    print("%4d %9.4f %10.4f %6.3f %10.1f" % (j + 1, f, modes.period_s[j], modes.zeta[j],
                                            100 * modes.effective_mass_kg[j] /
                                            modes.total_mass_kg))
print("mode shapes (columns, mass-normalised):")
print(np.array2string(modes.shape, precision=5))

# Receptance floor1 -> floor3 around the first mode.
f = np.linspace(1.5, 3.0, 7)
H = model.frf(f, excitation="floor1", response="floor3")
print("|H(floor1 -> floor3)| in m/N:", " ".join("%.3e" % h for h in np.abs(H)))

# The 5 %-damped pseudo-acceleration spectrum of a synthetic record, read at
# the building's natural periods.
dt = 0.01
t = np.arange(2000) * dt
acc = 2.0 * np.exp(-((t - 6) / 3) ** 2) * np.sin(2 * np.pi * 2.2 * t)  # m/s²
rs = vibra.rspec(acc, dt, damping=[0.05], periods_s=modes.period_s)
for T, psa in zip(rs.period_s, rs.psa_m_s2[0]):
    print("PSA(T = %.3f s) = %.3f m/s^2" % (T, psa))

# Errors carry the file, line and key the library reports.
try:
    vibra.Model.from_yaml_string("masses:\n  - {dof: a, m: -2}\n", "inline.yaml")
except vibra.VibraError as e:
    print("VibraError: file=%s line=%d key=%s: %s" % (e.file, e.line, e.key, e.message))
