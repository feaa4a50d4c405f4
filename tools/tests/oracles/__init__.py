"""The tests' independent references, which the package does not ship: crack_reference (every
output of compute crack/cluster and compute ply/load, whole-lattice and serial in Python) and
scenes (the flagship deck's scene built in Python, for the quasi-static solver's tests). The
tests import them as `oracles` (tools/tests is on their path)."""
