"""Input and output: LAMMPS logs, dumps and data files, plain text tables, the deck's
type tables. Imports nothing else of pyrocrack."""
