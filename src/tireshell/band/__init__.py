"""The band model: parameters and dimensionless groups, flat-road geometry, the band operator,
the equations of motion.

Everything above this package (the report's results, contact, plots, the command line) takes the
band from here: a new term of the band equation belongs in :mod:`tireshell.band.operator`.
"""

__all__: list[str] = []
