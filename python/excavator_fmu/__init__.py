"""Python test harness for the project's FMI 2.0 Co-Simulation FMUs and SSP scenarios.

Modules:
    scenario  the scenario sidecar JSON (``dist/<scenario>.json``) as dataclasses
    ssp       reading an SSP 1.0 archive (SystemStructure.ssd, .ssv parameter sets)
    fmu       one fmpy FMU2Slave instance with a log collector and typed get/set by name
    master    this harness's own fixed-step Gauss-Seidel co-simulation master (fmpy)
    cosim     the same scenario in libcosim (libcosimpy)
    metrics   tracking-error metrics and band checks
    plots     PNG plots (matplotlib, Agg)
    report    Markdown/JSON result files
    run       command line: ``excavator-fmu run <scenario.json>``
"""
