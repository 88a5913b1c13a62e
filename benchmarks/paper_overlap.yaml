# Layered over config/paper.yaml for the cost benchmark's "today" side (dt = 5e-4): the same overlap guard
# as benchmarks/paper_dt2e-3.yaml, so that both sides run the same pulses.
dem:
  numerics: {max_overlap: 0.4}
