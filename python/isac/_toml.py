"""A job given as a dict, written as job-file (TOML) text for the engine's
own job-file reader, so that a dict is checked exactly like a file."""
import json
import math
import os
import re

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(key):
    if not isinstance(key, str):
        raise TypeError(f"job keys must be strings, got {key!r}")
    return key if _BARE_KEY.match(key) else _string(key)


def _string(text):
    # JSON's escapes are TOML's, but for DEL, which TOML wants escaped too.
    return json.dumps(text, ensure_ascii=False).replace("\x7f", "\\u007F")


def _value(v):
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # numpy scalars and arrays
        v = v.tolist()
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, (str, os.PathLike)):
        return _string(os.fspath(v))
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(f"a job value must be a number, string, boolean or list, got {v!r}")


def _table(lines, prefix, table):
    subtables = []
    for k, v in table.items():
        if isinstance(v, dict):
            subtables.append((k, v))
        else:
            lines.append(f"{_key(k)} = {_value(v)}")
    for k, v in subtables:
        name = f"{prefix}.{_key(k)}" if prefix else _key(k)
        lines.append(f"[{name}]")
        _table(lines, name, v)


def job_toml(job):
    """The job-file text of a dict of job-file keys (docs/job-files.md).

    Top-level keys come first in the dict's order; dict values become
    tables (``{"zip": {"uavs": [2, 3], "p_max_dbm": [20, 25]}}`` is a
    ``[zip]`` table). numpy scalars and arrays are taken as numbers and
    lists."""
    if not isinstance(job, dict):
        raise TypeError(f"a job must be a dict of job-file keys, got {type(job).__name__}")
    lines = []
    _table(lines, "", job)
    return "\n".join(lines) + "\n"
