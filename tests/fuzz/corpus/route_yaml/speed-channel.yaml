machines:
  - name: m
    speed_channel: tacho
    points: [{name: p, units: g}]
