"""Sample folders and ensembles of LAMMPS runs. Imports only pyrocrack.io."""
