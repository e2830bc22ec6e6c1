"""Contact of the band with rigid surfaces: the surfaces, the problem and its solution, the
semi-analytic, discretised and criterion solvers, load-deflection curves and the calibrations
that use the exact solution.
"""

__all__: list[str] = []
