# The part of the sensitivity study that has run (docs/paper.md, "What the paper leaves open, measured"),
# layered over config/config.yaml: the choices are replaced by the variants measured so far (the config's
# order, then the pair), the scans and the statistics at each moving variant's own threshold as shipped.
#   snakemake --cores 2 sensitivity --configfile config/config.yaml benchmarks/sensitivity_measured.yaml
#   python benchmarks/sensitivity_table.py      # the tables of docs/paper.md
# The committed record (benchmarks/records/sensitivity/) was measured in five sessions; its table and figure
# are rebuilt from its per-variant thresholds by benchmarks/sensitivity_record.py.
sensitivity:
  choices:
    pile_height:
      label: "grains in the pile (its height)"
      values: {n4000: {dem.grains.n: 4000}, n5500: {dem.grains.n: 5500},
               n10000: {dem.grains.n: 10000, dem.box.L_z: 62.0}}
    preparation:
      label: "preparation of the packing"
      values: {slow_rain: {packing.rain.fraction: 0.05}, fast_rain: {packing.rain.fraction: 0.3},
               fill: {packing.method: fill, packing.fill.fraction: 0.2}, frictionless: {packing.mu: 0.0}}
    focus_height:
      label: "focus height z0 [d]"
      values: {z1: {dem.focus.z0: 1.0}, z2.5: {dem.focus.z0: 2.5}, z5: {dem.focus.z0: 5.0, scan.P_DEM: [4.0, 14.0]}}
    force_scaling:
      label: "force on a grain of diameter D, (D/d)^k"
      values: {k2: {dem.focus.size_exponent: 2.0}, k3: {dem.focus.size_exponent: 3.0}}
    tangential_stiffness:
      label: "k_t / k_n"
      values: {half: {dem.contact.k_t: 5.0e+3}, one: {dem.contact.k_t: 1.0e+4}}
    tangential_dashpot:
      label: "tangential dashpot / normal"
      values: {none: {dem.contact.damping_t: 0.0}, one: {dem.contact.damping_t: 1.0}}
    wall_friction:
      label: "wall friction mu_wall"
      values: {rough: {dem.contact.mu_wall: 0.5},
               smooth: {dem.contact.mu_wall: 0.0, dem.contact.mu_floor: 0.1, pulses.rest.max_time: 400.0}}
    T_on:
      label: "T_on [sqrt(d/g)]"
      values: {T5: {pulses.T_on: 5.0}, T20: {pulses.T_on: 20.0}}
    rest_test:
      label: "rest test between pulses"
      values: {strict_energy: {pulses.rest.ke_per_grain: 1.0e-7}}
    pairs:
      label: "two choices at once"
      values: {frictionless_z2.5: {packing.mu: 0.0, dem.focus.z0: 2.5}}
