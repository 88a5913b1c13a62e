"""Speed against accuracy: one numerical knob at a time around the reference scene, its cost and its
error on what the figures show (README "Speed against accuracy")."""
