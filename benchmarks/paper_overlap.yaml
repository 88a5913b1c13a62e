# Layered over config/paper.yaml for the cost benchmark's "today" side (dt = 5e-4): the same overlap guard
# as benchmarks/paper_dt2e-3.yaml, so that both sides run the same pulses. config/paper.yaml has run at
# dt = 2e-3 since this file was written, so the paper's 5e-4 is set here explicitly (as in
# benchmarks/dt5e-4.yaml, the paired study's arm).
dem:
  numerics: {dt: 5.0e-4, max_overlap: 0.4}
