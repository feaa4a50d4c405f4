"""What the runs' files say: ensemble averages, crack bands, the ply's load, the
Python reference of compute crack/cluster, the quasi-static limit. Imports io and runs."""
