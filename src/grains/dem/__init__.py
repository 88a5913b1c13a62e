"""Soft-sphere DEM of the paper's scene (Sec. II.D): linear damped normal spring, Cundall tangential
spring with history, six frictional planar walls, gravity and the focused force."""
