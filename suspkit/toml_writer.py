"""Hardpoint tables written as TOML text the way a person would lay them out:
top-level keys first, then one table each for [wheel], [points] and [attach]
with aligned names, numbers to 6 decimals, optional header comments."""

from __future__ import annotations

import json


def _toml_number(value: float) -> str:
    text = f"{value:.6f}".rstrip("0")
    return text + "0" if text.endswith(".") else text


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return _toml_number(float(value))
    if isinstance(value, str):     # JSON escapes U+0000..U+001F; TOML also wants U+007F
        return json.dumps(value, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):    # an inline table (an axle file's [bushings] entries)
        return "{ " + ", ".join(f"{k} = {_toml_value(v)}" for k, v in value.items()) + " }"
    raise TypeError(f"cannot write {type(value).__name__} to TOML")


def format_hardpoint_toml(data: dict, header: list[str] = ()) -> str:
    """Hardpoint table -> TOML text: top-level keys, then [wheel], [points] and
    [attach] with aligned names; ``header`` lines become leading comments."""
    lines = [f"# {line}" for entry in header for line in _wrap(entry)]
    tables = {k: v for k, v in data.items() if isinstance(v, dict)}
    lines += [f"{k} = {_toml_value(v)}" for k, v in data.items() if k not in tables]
    for table_name, table in tables.items():
        width = max((len(k) for k in table), default=0)
        lines += ["", f"[{table_name}]"]
        lines += [f"{k.ljust(width)} = {_toml_value(v)}" for k, v in table.items()]
    return "\n".join(lines) + "\n"


def _wrap(text: str, width: int = 96) -> list[str]:
    """Comment lines of ``text``; control characters (not allowed in a TOML comment)
    shown as escapes."""
    text = "".join(c if c.isprintable() or c == " " else repr(c)[1:-1] for c in text)
    words, lines, line = text.split(), [], ""
    for word in words:
        if line and len(line) + 1 + len(word) > width:
            lines.append(line)
            line = word
        else:
            line = f"{line} {word}" if line else word
    return [*lines, line] if line else lines
