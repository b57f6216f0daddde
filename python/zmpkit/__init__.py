"""zmpkit from Python: robot models, walking trials and their ZMP analysis, as numpy arrays.

    import zmpkit
    trial = zmpkit.import_trial("samples/trials/walk4-stabilized")
    analysis = zmpkit.analyze(trial, lowpass_hz=10)
    analysis.series["zmp_full"]        # (n, 2) float64 [m], NaN where undefined

Everything is computed by zmpkit's C++ library (the extension ``zmpkit._zmpkit``); this package
only re-exports it. docs/python.md has a worked example.
"""

from ._zmpkit import (
    Analysis,
    Channel,
    Diagnostic,
    Figure,
    Model,
    Trial,
    ZmpkitError,
    ZmpkitWarning,
    analyze,
    figures,
    import_trial,
    load_model,
    report,
)

__all__ = [
    "Analysis",
    "Channel",
    "Diagnostic",
    "Figure",
    "Model",
    "Trial",
    "ZmpkitError",
    "ZmpkitWarning",
    "analyze",
    "figures",
    "import_trial",
    "load_model",
    "report",
]
