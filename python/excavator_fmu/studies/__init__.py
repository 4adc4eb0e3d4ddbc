"""Engineering studies on the scenarios in ``dist/``.

Modules:
    distributions  parameter distributions and the seeded draw table
    plans          the stated distributions per plant, checked against the model descriptions
    loop           one closed loop whose FMU instances are reused across runs (fmi2Reset)
    montecarlo     the Monte Carlo runs, serial or on a Dask cluster, and their summary
    robustness     command line: ``excavator-fmu study <family|scenario>``
    figures        box plots of the robustness distributions
"""
