# Layered last by benchmarks/pulse_ab.py: the rest test under the force on (pulses.rest_on, docs/pulses.md),
# with the thresholds of the config below it.
pulses:
  rest_on: {enabled: true}
