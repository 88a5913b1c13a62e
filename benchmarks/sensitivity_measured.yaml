# The part of the sensitivity study that has run (docs/paper.md, "What the paper leaves open, measured"),
# layered over config/config.yaml: the choices are replaced by the variants measured so far, the scans and the
# statistics at each moving variant's own threshold as shipped. The whole of it, table, statistics and figure:
#   snakemake --cores 2 sensitivity --configfile config/config.yaml benchmarks/sensitivity_measured.yaml
#   python benchmarks/sensitivity_table.py      # the tables of docs/paper.md
sensitivity:
  choices:
    pile_height:
      label: "grains in the pile (its height)"
      values: {n4000: {dem.grains.n: 4000}, n5500: {dem.grains.n: 5500}}
    preparation:
      label: "preparation of the packing"
      values: {fill: {packing.method: fill, packing.fill.fraction: 0.2}, frictionless: {packing.mu: 0.0}}
    focus_height:
      label: "focus height z0 [d]"
      values: {z1: {dem.focus.z0: 1.0}, z2.5: {dem.focus.z0: 2.5}}
    force_scaling:
      label: "force on a grain of diameter D, (D/d)^k"
      values: {k2: {dem.focus.size_exponent: 2.0}, k3: {dem.focus.size_exponent: 3.0}}
    wall_friction:
      label: "wall friction mu_wall"
      values: {rough: {dem.contact.mu_wall: 0.5}}   # smooth (0): not at rest after a pulse (docs/paper.md)
    tangential_stiffness:
      label: "k_t / k_n"
      values: {half: {dem.contact.k_t: 5.0e+3}, one: {dem.contact.k_t: 1.0e+4}}
    pairs:
      label: "two choices at once"
      values: {frictionless_z2.5: {packing.mu: 0.0, dem.focus.z0: 2.5}}
