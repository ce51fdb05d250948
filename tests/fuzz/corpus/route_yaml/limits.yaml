baseline: {count: 3, alert: 1.5, danger: 3}
machines:
  - name: a
    rpm: 3000
    limits: {kurtosis: {alert: 4, danger: 6}, crest: {alert: 5, danger: 8}}
    points:
      - {name: p, units: m/s^2, limits: {accel_band_1000_5000: {alert: 1, danger: 3}}}
