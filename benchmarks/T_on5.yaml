# Layered last by benchmarks/pulse_ab.py: the force on for 5 sqrt(d/g) instead of the paper scene's 10.
pulses:
  T_on: 5.0

