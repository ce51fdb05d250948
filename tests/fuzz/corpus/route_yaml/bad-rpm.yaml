machines:
  - name: a
    rpm: -3
    points: [{name: p, units: Pa}]
