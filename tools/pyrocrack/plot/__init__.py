"""The figures: matplotlib Figures without pyplot (no backend is chosen here: the command
line chooses it). The only subpackage that imports matplotlib; nothing but cli imports it."""
