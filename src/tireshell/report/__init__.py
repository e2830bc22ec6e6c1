"""The report's own results: the patch-end criterion (Eq. 16), the calibration of K
(Section V), the running-band stresses and critical pressure (Eqs. 18-25) and the report's data.
"""

__all__: list[str] = []
