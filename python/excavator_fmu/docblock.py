"""Generated blocks in the docs: the text between a begin and an end marker line."""

from __future__ import annotations


def replace(doc: str, begin: str, end: str, block: str) -> str:
    """``doc`` with the text from ``begin`` to ``end`` (both included) replaced by ``block``,
    which carries the markers itself; ValueError when ``doc`` has no such block."""
    start, stop = doc.find(begin), doc.find(end)
    if start < 0 or stop < start:
        raise ValueError(f"the doc has no {begin!r} ... {end!r} block")
    return doc[:start] + block + doc[stop + len(end):]
