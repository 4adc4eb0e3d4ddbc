"""The Markdown that the harness writes, as HTML: headings, paragraphs, bullet lists, pipe
tables, `code`, **bold**, and images ``![caption](file.png)`` as figures with their caption.
Only that subset: the report is generated, never hand-written.

The page carries a small script that, once every image has loaded or failed, writes each
image's ``naturalWidth`` into ``<pre id="image-status">`` as JSON, so a headless browser's DOM
dump tells whether every figure rendered.
"""

from __future__ import annotations

import html
import re

STATUS_SCRIPT = """<script>
window.addEventListener('load', function () {
  var s = Array.prototype.map.call(document.images, function (im) {
    return {src: im.getAttribute('src'), complete: im.complete, naturalWidth: im.naturalWidth};
  });
  document.getElementById('image-status').textContent = JSON.stringify(s);
});
</script>"""

STYLE = """<style>
body { font-family: sans-serif; max-width: 72em; margin: 1em auto; padding: 0 1em; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0; }
td, th { border: 1px solid #bbb; padding: 2px 6px; vertical-align: top; }
figure { display: inline-block; margin: 0.5em; } img { max-width: 100%; }
figcaption { font-size: 0.85em; color: #333; } code { background: #f3f3f3; }
#image-status { display: none; }
</style>"""

_IMG = re.compile(r"^!\[(?P<alt>[^\]]*)\]\((?P<src>[^)]+)\)$")


def inline(text: str) -> str:
    out = html.escape(text, quote=False)
    out = re.sub(r"`([^`]+)`", r"<code>\1</code>", out)
    return re.sub(r"\*\*([^*]+)\*\*", r"<strong>\1</strong>", out)


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def to_html(markdown: str, title: str) -> str:
    body: list[str] = []
    lines = markdown.splitlines()
    i = 0
    para: list[str] = []

    def flush() -> None:
        if para:
            body.append(f"<p>{inline(' '.join(para))}</p>")
            para.clear()

    while i < len(lines):
        ln = lines[i].rstrip()
        if not ln.strip():
            flush()
        elif m := re.match(r"^(#{1,4}) (.*)$", ln):
            flush()
            n = len(m.group(1))
            body.append(f"<h{n}>{inline(m.group(2))}</h{n}>")
        elif m := _IMG.match(ln.strip()):
            flush()
            src = html.escape(m.group("src"))
            alt = inline(m.group("alt"))
            body.append(f'<figure><img src="{src}" alt="{html.escape(m.group("alt"))}">'
                        f"<figcaption>{alt}</figcaption></figure>")
        elif ln.startswith("|") and i + 1 < len(lines) and re.match(r"^\|[-| :]+\|$",
                                                                     lines[i + 1].strip()):
            flush()
            head = "".join(f"<th>{inline(c)}</th>" for c in _cells(ln))
            rows = []
            i += 2
            while i < len(lines) and lines[i].startswith("|"):
                rows.append("<tr>" + "".join(f"<td>{inline(c)}</td>"
                                             for c in _cells(lines[i])) + "</tr>")
                i += 1
            body.append(f"<table><tr>{head}</tr>{''.join(rows)}</table>")
            continue
        elif ln.startswith("- "):
            flush()
            items = []
            while i < len(lines) and lines[i].startswith("- "):
                items.append(f"<li>{inline(lines[i][2:])}</li>")
                i += 1
            body.append(f"<ul>{''.join(items)}</ul>")
            continue
        else:
            para.append(ln.strip())
        i += 1
    flush()
    return ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">"
            f"<title>{html.escape(title)}</title>{STYLE}</head><body>\n"
            + "\n".join(body)
            + '\n<pre id="image-status"></pre>\n' + STATUS_SCRIPT + "\n</body></html>\n")
