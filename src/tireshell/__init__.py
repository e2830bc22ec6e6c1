"""tireshell: pneumatic tire mechanics from the cylindrical-shell analog."""
