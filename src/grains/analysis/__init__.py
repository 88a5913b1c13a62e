"""Analyses of packings at rest (Sec. IV.A): stresses, maps, correlations, increments."""
