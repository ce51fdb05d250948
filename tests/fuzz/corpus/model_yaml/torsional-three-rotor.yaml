# Three discs on a free-free steel shaft (engine - flywheel - generator).
# Shaft stiffness from geometry: kt = G*pi*d^4/(32*L); the second span is stepped.
# Free-free, so mode 1 is the rigid-body rotation (0 Hz).
name: three-rotor torsional system
masses:
  - {dof: engine, J: 0.8}        # kg·m²
  - {dof: flywheel, J: 2.5}
  - {dof: generator, J: 1.2}
springs:
  - between: [engine, flywheel]
    shaft: {G: 79.3e9, d: 0.05, L: 0.4}      # Pa, m, m
  - between: [flywheel, generator]
    shaft:                                   # stepped: segments in series
      - {G: 79.3e9, d: 0.06, L: 0.3}
      - {G: 79.3e9, d: 0.045, L: 0.25}
