machines:
  - name: a
    points:
      - {name: p, units: g, bearing: X}
