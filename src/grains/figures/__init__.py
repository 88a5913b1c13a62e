"""Figure builders: one module per figure, panels as functions of an Axes, one shared style."""
