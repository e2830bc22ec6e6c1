"""Identification of the band from measurements: footprints, load curves, modal frequencies.

Built on the contact solvers (:mod:`tireshell.contact`) and the modes (:mod:`tireshell.dynamics`):
:mod:`.identify` fits the parameters of a model of the band to every kind of data at once and
says how well they are determined.
"""

__all__: list[str] = []
