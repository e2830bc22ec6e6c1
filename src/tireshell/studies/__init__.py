"""Studies that combine the models: the report's results recomputed (``tireshell reproduce``)."""

__all__: list[str] = []
