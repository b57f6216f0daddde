from ._zmpkit import (
    Analysis as Analysis,
    Channel as Channel,
    Diagnostic as Diagnostic,
    Figure as Figure,
    Model as Model,
    Trial as Trial,
    ZmpkitError as ZmpkitError,
    ZmpkitWarning as ZmpkitWarning,
    analyze as analyze,
    figures as figures,
    import_trial as import_trial,
    load_model as load_model,
    report as report,
)

__all__: list[str]
