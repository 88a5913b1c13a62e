# Layered over config/paper.yaml by the paired time-step study (docs/speed-accuracy.md): the paper's
# dt = 5e-4 (0.031 of the shortest collision, 0.0159), 40 steps per V_f frame.
dem:
  numerics: {dt: 5.0e-4}
