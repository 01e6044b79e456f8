"""Text from outside (file names, scene names, a solver's words) made safe to write into a
comment, a YAML scalar, an SMT-LIB `:source` or a terminal line.

A newline in a map's file name must not start a new line of the imported scene (where it
could add `max_length: 2`), and ESC or BEL must not reach a terminal: every character that
is not printable (Unicode's C* and Z[lp] categories: controls, formats, line and paragraph
separators, surrogates) is written as a backslash escape, so the text stays on one line and
says what it held.
"""

from __future__ import annotations

import unicodedata

SHOWN = 300  # the most characters of an outside value that a message quotes


def _escape(c: str) -> str:
    code = ord(c)
    if code < 0x100:
        return f"\\x{code:02x}"
    return f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"


def printable(text: str, ascii_only: bool = False) -> str:
    """`text` on one line: unprintable characters (and with `ascii_only` every non-ASCII
    one) as backslash escapes; printable text is unchanged."""
    if text.isascii() and text.isprintable():
        return text
    out = []
    for c in text:
        if c.isascii():
            out.append(c if c.isprintable() else _escape(c))
        elif ascii_only or unicodedata.category(c)[0] == "C" or unicodedata.category(c) in ("Zl", "Zp"):
            out.append(_escape(c))
        else:
            out.append(c)
    return "".join(out)


def shown(text: str, limit: int = SHOWN) -> str:
    """`text` for a message: printable, and cut to `limit` characters with how much more."""
    if len(text) > limit:
        return f"{printable(text[:limit])}... ({len(text) - limit} more characters)"
    return printable(text)


def yaml_quoted(text: str) -> str:
    """`text` as a YAML double-quoted scalar that reads back to `text` exactly."""
    out = ['"']
    for c in text:
        if c in '"\\':
            out.append("\\" + c)
        elif c.isascii():
            out.append(c if c.isprintable() else _escape(c))
        elif unicodedata.category(c)[0] == "C" or unicodedata.category(c) in ("Zl", "Zp", "Zs"):
            out.append(_escape(c))  # YAML escapes are \xNN, \uNNNN and \UNNNNNNNN too
        else:
            out.append(c)
    out.append('"')
    return "".join(out)
