# Default configuration: what `snakemake --cores 2` runs. Reduced units of the paper (Sec. II.D):
# lengths in d, masses in m, time in sqrt(d/g), forces in m g. Every key is checked against
# src/grains/config.schema.yaml; floats carry a dot (1.0e+4) so YAML reads them as numbers.
dem:
  contact: {k_n: 1.0e+4, e: 0.86, mu: 0.1, damping_t: 0.5}
  grains: {n: 7500, d_sd: 0.11, d_min: 0.8, d_max: 1.2}
  box: {L_x: 10.0, L_y: 20.0, L_z: 50.0}
  focus: {sigma_x: 1.0, sigma_y: 1.0, sigma_z: 2.5}
  numerics: {dt: 5.0e-4, skin: 0.2, max_dt_fraction: 0.05, max_overlap: 0.25, gravity: 1.0}
packing:
  seeds: [1]
  rain: {layer: 10.0, fraction: 0.2}
  rest: {max_speed: 1.0e-3, ke_per_grain: 1.0e-8, check_every: 0.25, hold: 2, max_time: 200.0}
