"""Dynamics of the band: vibration modes with the axle fixed and the standing-wave speed.

Built on the one band operator (:class:`tireshell.band.operator.BandOperator`): the stiffness of
mode ``n`` is its symbol; this package adds the inertia of each model (:mod:`.modes`), the
convection of the rolling band through the contact (:mod:`.speed`), the spinning band
(:mod:`.rotating`), the mode shapes (:mod:`.shapes`) and the forced response by modal
superposition (:mod:`.response`).
"""

__all__: list[str] = []
