"""What a structural model shares with the Magic Formula (MF-Tyre / MF-Swift) property files.

Pure functions on plain floats and NumPy arrays in SI: the vertical force against deflection and
its tangent stiffness (:mod:`.vertical`), the contact patch length and width (:mod:`.patch`) and
the rigid-ring belt stiffnesses behind the structural frequencies (:mod:`.ring`).  Reading and
writing the ``.tir`` files themselves is :mod:`tireshell.io.tir`.
"""

__all__: list[str] = []
