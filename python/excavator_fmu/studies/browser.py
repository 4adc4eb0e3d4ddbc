"""Renders a page in real headless Chromium (Debian's ``chromium``) and returns the load
status of its images, from the ``<pre id="image-status">`` that the page's own script fills
once the load event fired (see html.py). ``--virtual-time-budget`` lets the page finish loading
before ``--dump-dom`` prints the DOM."""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
from pathlib import Path
from typing import Any

CANDIDATES = ("chromium", "chromium-browser", "google-chrome")


def find_chromium() -> str | None:
    return next((p for p in map(shutil.which, CANDIDATES) if p), None)


def image_status(page: Path, timeout: float = 60.0) -> list[dict[str, Any]]:
    """[{src, complete, naturalWidth}] for every <img> of ``page``, as Chromium loaded it."""
    exe = find_chromium()
    if exe is None:
        raise FileNotFoundError("no chromium on PATH (scripts/setup installs Debian's)")
    cmd = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
           "--virtual-time-budget=10000", "--dump-dom", page.resolve().as_uri()]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=True)
    m = re.search(r'<pre id="image-status">(.*?)</pre>', out.stdout, re.S)
    if m is None or not m.group(1).strip():
        raise RuntimeError(f"the page's image status was not written; stderr: "
                           f"{out.stderr[-500:]}")
    return list(json.loads(html.unescape(m.group(1))))
