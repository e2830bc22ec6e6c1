"""Input and output at the edge: quantities with units, CSV tables with units in their header,
measured road profiles, atomic file writing.
"""

__all__: list[str] = []
