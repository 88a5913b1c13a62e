# Layered last by the pulse cost benchmark (docs/performance.md, "The cost of a pulse"): dt = 2.5e-3, 8 steps
# per V_f frame, 0.157 of the shortest collision (0.0159).
dem:
  numerics: {dt: 2.5e-3, max_dt_fraction: 0.16}
