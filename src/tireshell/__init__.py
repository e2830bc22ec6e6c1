"""tireshell (being restructured)."""
