# Layered over config/paper.yaml by the pulse benchmarks (docs/pulses.md, docs/performance.md): the paper's
# scene at dt = 2e-3 (0.126 of the shortest collision, 0.0159; e = 0.86 admits up to 0.29) and two packings.
# max_overlap 0.4: at P_DEM = 13.5 a small grain driven at ~12 sqrt(g d) into its neighbour near the focus
# overlaps it by 0.114 d, past the default guard (0.25 x its radius 0.42); 0.4 r is still 5 x the
# largest static overlap of the pile at rest.
dem:
  numerics: {dt: 2.0e-3, max_dt_fraction: 0.13, max_overlap: 0.4}
packing:
  seeds: [1, 2]
