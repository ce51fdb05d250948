machines:
  - name: a
    bearings:
      B: {geometry: {n: 13, d: 12.7, D: 71.5, angle: 15}}
    points: [{name: p, bearing: B, units: m/s2, direction: axial, channel: acc_m_s2}]
