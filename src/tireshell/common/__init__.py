"""Input checks, the error they raise and plain-data helpers shared by every layer."""

__all__: list[str] = []
