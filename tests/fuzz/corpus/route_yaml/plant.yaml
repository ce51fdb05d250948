# A small plant's condition-monitoring route (docs/route.md):
#   vibra store init plant.db --route examples/route/route.yaml
# A pump with its bearings by geometry, a gearbox with teeth and bearing
# orders from the maker's table, a fan on a flexible foundation measured with
# a velocity sensor, and limits of the plant's own beside the ISO zones.
baseline: {count: 5, alert: 2.5, danger: 5}
machines:
  - name: pump-3
    type: centrifugal pump, 55 kW
    rpm: 1480
    iso_group: 2
    foundation: rigid
    bearings:
      DE: {geometry: {n: 9, d: 7.94, D: 39.04, angle: 0}}     # SKF 6205 (mm)
      NDE: {geometry: {n: 8, d: 6.75, D: 33.5, angle: 0}}     # SKF 6204
    limits:
      envelope_bpfo: {alert: 0.5, danger: 2.0}
    points:
      - {name: DE-H, bearing: DE, direction: horizontal, location: drive end,
         units: m/s2, sensitivity: 1.0}
      - {name: DE-V, bearing: DE, direction: vertical, location: drive end,
         units: m/s2, sensitivity: 1.0}
      - {name: NDE-H, bearing: NDE, direction: horizontal, location: non-drive end,
         units: g, sensitivity: 0.1}                          # 100 mV/g, file in V
  - name: gearbox-1
    type: single-stage helical gearbox
    rpm: 995
    iso_group: 1
    foundation: rigid
    gear: {teeth: [23, 61]}
    bearings:
      IN: {orders: {bpfo: 5.12, bpfi: 7.88, bsf: 2.35, ftf: 0.39}}
    limits:
      gmf: {alert: 8, danger: 16}
      velocity_rms: {alert: 3.5, danger: 6.0}
    points:
      - {name: IN-R, bearing: IN, direction: radial, location: input shaft,
         units: m/s2, sensitivity: 0.0102}                    # 10.2 mV/(m/s^2)
      - {name: IN-A, direction: axial, location: input shaft, units: m/s2}
  - name: fan-7
    type: induced-draught fan
    rpm: 740
    iso_group: 2
    foundation: flexible
    points:
      - {name: BRG-H, direction: horizontal, units: mm/s,
         limits: {velocity_rms: {alert: 4.0, danger: 7.1}}}
