# The part of the sensitivity study run first (docs/paper.md, "What the paper leaves open, measured"), layered
# over config/config.yaml: the choices are replaced by the seven variants measured, the scans as shipped.
#   python -m grains sensitivity --config config/config.yaml --config benchmarks/sensitivity_first.yaml \
#       results/scan/threshold.nc results/sensitivity/{pile_height-n4000,pile_height-n5500,preparation-fill,\
#       focus_height-z1,focus_height-z2.5,force_scaling-k2,wall_friction-smooth}/threshold.nc results/sensitivity/first.nc
sensitivity:
  choices:
    pile_height:
      label: "grains in the pile (its height)"
      values: {n4000: {dem.grains.n: 4000}, n5500: {dem.grains.n: 5500}}
    preparation:
      label: "preparation of the packing"
      values: {fill: {packing.method: fill, packing.fill.fraction: 0.2}}
    focus_height:
      label: "focus height z0 [d]"
      values: {z1: {dem.focus.z0: 1.0}, z2.5: {dem.focus.z0: 2.5}}
    force_scaling:
      label: "force on a grain of diameter D, (D/d)^k"
      values: {k2: {dem.focus.size_exponent: 2.0}}
    wall_friction:
      label: "wall friction mu_wall"
      values: {smooth: {dem.contact.mu_wall: 0.0}}
