# The paper's scene and statistics (Sec. II.D, III, IV.A), for a cluster node or a fast engine:
# 7,500 grains in the 10 x 20 x 50 box, T_on = 10 sqrt(d/g), P_DEM = 4.4 / 9.5 / 11 for Fig. 3,
# 200 pulses at constant amplitude (the 200 rest states of Fig. 6), N = 5 pulses per sweep step.
# Run with: snakemake --cores 16 --configfile config/paper.yaml (about 1.5e8 grain-steps per pulse), or on
# SLURM as docs/cluster.md says. Complete on its own: nothing of config/config.yaml is merged in; keys left
# out take the schema's defaults. A small file layered over it: config/README.md.
dem:
  contact: {k_n: 1.0e+4, e: 0.86, mu: 0.1, damping_t: 0.5}
  grains: {n: 7500, d_sd: 0.11, d_min: 0.8, d_max: 1.2}
  box: {L_x: 10.0, L_y: 20.0, L_z: 50.0}
  focus: {sigma_x: 1.0, sigma_y: 1.0, sigma_z: 2.5}
  numerics: {dt: 5.0e-4, skin: 0.2, max_dt_fraction: 0.05, max_overlap: 0.25, gravity: 1.0}
packing:
  seeds: [1]
  rain: {layer: 10.0, fraction: 0.2}
  rest: {max_speed: 1.0e-2, ke_per_grain: 1.0e-6, check_every: 0.25, hold: 2, max_time: 400.0}
execution:
  dem_threads: 8
pulses:
  seed: 1
  T_on: 10.0
  frame: 0.02
  motion: 0.01
  min_off: 2.0
  rest: {max_speed: 5.0e-2, ke_per_grain: 1.0e-6, hold: 10, max_time: 100.0}
  # skip the force-on phase once at rest under the force (docs/pulses.md); the 33 d pile rings at 1e-8 to
  # 1e-6 m g d per grain under the force, so the default 1e-7 is not held within T_on
  rest_on: {enabled: false, ke_per_grain: 1.0e-6}
  unjam: {distance: 1.0, count: 2}
  plane: {cell: 1.0, half_width: 0.5}
single:
  cases: {P44: 4.4, P95: 9.5, P110: 11.0}
series:
  n_pulses: 200
  cases: {P80: 8.0, P90: 9.0, P95: 9.5, P100: 10.0, P105: 10.5, P110: 11.0}
  intermittent: P100
sweep:
  n_per_step: 5
  seeds: [1]            # the one packing
  cycles: 1             # the paper's DEM: one cycle on the rainfall packing (Sec. III.C); at 1,000 grains that
                        # cycle compacts the pile and the loop appears from the second on (README "Scale")
  P_DEM: [6.0, 7.0, 8.0, 8.5, 9.0, 9.5, 10.0, 10.5, 11.0, 12.0]
model: {seed: 1, n_pulses: 1000, n_realizations: 20, cycle_realizations: 100}
acoustics: {P_min: 1.0e+4, P_max: 1.0e+7, n_P: 61}
stress:
  regimes: {jammed: P90, intermittent: P100, fluidized: P110}   # Fig. 7(c): P_DEM = 9, 10, 11
  maps: {spacing: 0.5, width: 1.0}
  statistics: {bins: 60, tail_quantile: 0.9, phi_min: 0.3, focal_k: 2.0}
  chains: {x0: 0.0, half_width: 0.5}
fit: {scale: 1.0, n_bins: 400, level: 0.95, profile: true, seed: 1, n_pulses: 1000, n_realizations: 20,
      n_P: 41, cycle_realizations: 200}
