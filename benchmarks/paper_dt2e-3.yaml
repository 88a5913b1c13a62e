# Layered over config/paper.yaml by the pulse benchmarks (docs/pulses.md, docs/performance.md): the paper's
# scene at dt = 2e-3 (0.126 of the shortest collision, 0.0159; e = 0.86 admits up to 0.29) and two packings.
dem:
  numerics: {dt: 2.0e-3, max_dt_fraction: 0.13}
packing:
  seeds: [1, 2]
