"""Stochastic model of intermittency and hysteresis (Sec. IV.B) and its fit to 0/1 pulse sequences."""
