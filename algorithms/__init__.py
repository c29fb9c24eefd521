"""Processing provider and algorithms: thin wrappers over :mod:`tcsatmvs.engine`."""
