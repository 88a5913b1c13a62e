"""The two kinds of failure the project reports: bad input, and a run that went wrong."""


class ConfigError(ValueError):
    """A parameter is outside what is allowed; the message names the field, the value and the limit."""


class SimulationError(RuntimeError):
    """A run stopped: NaN, a grain outside the box, or an overlap beyond the guard; says where and why."""
