# The flagship deck's own checks of its variables (examples/pyrolysis/in.pyrolysis)
pyrocrack_mpi_test(deck_inputs mpi/test_deck_inputs.py)
