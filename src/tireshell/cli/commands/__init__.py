"""One module per command: ``configure`` adds its options, ``run`` returns its Output."""

__all__: list[str] = []
