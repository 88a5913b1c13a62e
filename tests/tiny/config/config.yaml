# Tiny configuration for CI: a few hundred grains in a narrow box, run end to end in minutes.
dem:
  grains: {n: 250}
  box: {L_x: 6.0, L_y: 6.0, L_z: 16.0}
packing:
  seeds: [1]
  rain: {layer: 5.0}
