"""Figures (matplotlib, imported only when a figure is drawn): the report's Figs. 5, 7 and 8 and
the plots of the contact solution, on one shared base.
"""

__all__: list[str] = []
