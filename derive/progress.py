"""Progress bars on stderr for long work (generate/check per model and stage, interval
scans, charts, sweeps): tqdm, shown only when stderr is a terminal (or when asked),
so that pipes, logs and tests see nothing."""
from __future__ import annotations

import sys


def shown(show: bool | None = None) -> bool:
    """Whether to show a bar: ``show``, or by default whether stderr is a terminal."""
    if show is not None:
        return show
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


def bar(total: int | None, label: str, show: bool | None = None, unit: str = ""):
    """A callable advancing a tqdm bar by its argument (a number of units; a string
    sets the bar's description, e.g. the current stage; None closes it); a no-op when
    not shown."""
    if not shown(show):
        return lambda step: None
    from tqdm import tqdm
    progress = tqdm(total=total, desc=label, unit=f" {unit}" if unit else "it", file=sys.stderr, leave=False,
                    dynamic_ncols=True)

    def advance(step):
        if step is None:
            progress.close()
        elif isinstance(step, str):
            progress.set_description_str(f"{label} {step}")
        else:
            progress.update(step)
    return advance
