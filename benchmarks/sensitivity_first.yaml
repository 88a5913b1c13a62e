# The part of the sensitivity study run first (docs/paper.md, "What the paper leaves open, measured"), layered
# over config/config.yaml: the choices are replaced by the four variants measured, the scans as shipped.
#   python -m grains sensitivity --config config/config.yaml --config benchmarks/sensitivity_first.yaml \
#       results/scan/threshold.nc results/sensitivity/{focus_height-z2.5,focus_height-z5,force_scaling-k2,pile_height-n4000}/threshold.nc \
#       results/sensitivity/first.nc
sensitivity:
  choices:
    focus_height:
      label: "focus height z0 [d]"
      values: {z2.5: {dem.focus.z0: 2.5}, z5: {dem.focus.z0: 5.0}}
    force_scaling:
      label: "force on a grain of diameter D, (D/d)^k"
      values: {k2: {dem.focus.size_exponent: 2.0}}
    pile_height:
      label: "grains in the pile (its height)"
      values: {n4000: {dem.grains.n: 4000}}
