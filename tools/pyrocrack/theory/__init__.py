"""The analytic models: Hashin's stress analysis, Nairn's energy release rates, the
MMD damage model. Imports io, runs and analysis, never plot or cli."""
