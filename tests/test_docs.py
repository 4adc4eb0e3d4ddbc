"""Every relative link in the repository's Markdown points at something that exists.

A link `[text](path)`, `![alt](path)` or a reference definition `[id]: path` whose path is
relative must name an existing file or directory, relative to the Markdown file that holds it.
When the path names a Markdown file and carries a `#fragment`, the fragment must be the anchor of
one of that file's headings (GitHub's rule: lower case, punctuation dropped, spaces to hyphens,
`-1`, `-2` for repeats) or of an explicit `<a id=...>` / `<a name=...>`. A bare `#fragment` is
checked against the file itself. Links with a scheme (`https:`, `mailto:`) are not checked.
Links inside fenced code blocks and inline code are not links.

Standalone on purpose: it imports nothing from the harness, only the standard library and pytest.
"""

from __future__ import annotations

import re
import unicodedata
from pathlib import Path
from urllib.parse import unquote

import pytest

ROOT = Path(__file__).resolve().parent.parent

# Directories that are not part of the repository's documentation: build output, the virtual
# environment, installed tools, generated run output (all ignored by .gitignore) and git itself.
SKIP_DIRS = {".git", ".venv", "target", ".tools", "dist", "__pycache__", ".pytest_cache"}
SKIP_TOP = {"results"}  # generated per run; only its JSON under results/conditions is committed

FENCE = re.compile(r"^\s{0,3}(```+|~~~+)")
INLINE_CODE = re.compile(r"(`+)(?:(?!\1).)+?\1")
INLINE_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^()\s]*(?:\([^()\s]*\)[^()\s]*)*)(?:\s+(?:\"[^\"]*\"|'[^']*'|\([^)]*\)))?\s*\)")
REF_DEF = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")
ATX = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
HTML_ANCHOR = re.compile(r"<a\s+[^>]*?(?:id|name)\s*=\s*[\"']([^\"']+)[\"']", re.IGNORECASE)


def markdown_files(root: Path = ROOT) -> list[Path]:
    """The Markdown files of the repository under `root`, skipping build and run output."""
    found = []
    for path in sorted(root.rglob("*.md")):
        rel = path.relative_to(root).parts
        if rel and rel[0] in SKIP_TOP:
            continue
        if any(part in SKIP_DIRS for part in rel[:-1]):
            continue
        found.append(path)
    return found


def _prose_lines(text: str, strip_code: bool = True):
    """(line number, line) of the lines outside fenced code blocks, inline code removed unless
    `strip_code` is false."""
    fence = None
    for number, line in enumerate(text.splitlines(), start=1):
        match = FENCE.match(line)
        if match:
            marker = match.group(1)
            if fence is None:
                fence = marker[0] * 3
            elif marker.startswith(fence):
                fence = None
            continue
        if fence is None:
            yield number, INLINE_CODE.sub("", line) if strip_code else line


def links(text: str) -> list[tuple[int, str]]:
    """(line number, target) of every link and reference definition in Markdown `text`."""
    found = []
    for number, line in _prose_lines(text):
        for match in INLINE_LINK.finditer(line):
            found.append((number, match.group(1)))
        ref = REF_DEF.match(line)
        if ref:
            found.append((number, ref.group(1)))
    return [(n, t[1:-1] if t.startswith("<") and t.endswith(">") else t) for n, t in found]


def slug(heading: str) -> str:
    """GitHub's anchor for a heading's text."""
    text = re.sub(r"<[^>]+>", "", heading)  # inline HTML
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)  # links keep their text
    text = text.strip().lower()
    kept = []
    for char in text:
        if char in " -_" or char.isalnum() or unicodedata.category(char).startswith("M"):
            kept.append("-" if char == " " else char)
    return "".join(kept)


def anchors(text: str) -> set[str]:
    """Every anchor a Markdown `text` defines: its headings' slugs and explicit HTML anchors."""
    seen: dict[str, int] = {}
    result = set()
    lines = list(_prose_lines(text, strip_code=False))
    for index, (_, line) in enumerate(lines):
        heading = None
        match = ATX.match(line)
        if match:
            heading = match.group(2)
        elif (
            index + 1 < len(lines)
            and line.strip()
            and lines[index + 1][0] == lines[index][0] + 1
            and re.fullmatch(r"\s{0,3}(=+|-+)\s*", lines[index + 1][1])
            and not re.fullmatch(r"\s*[-*_|: ]+\s*", line)
        ):
            heading = line
        if heading is not None:
            base = slug(heading)
            count = seen.get(base, 0)
            seen[base] = count + 1
            result.add(base if count == 0 else f"{base}-{count}")
    result.update(HTML_ANCHOR.findall(text))
    return result


def broken_links(md: Path) -> list[str]:
    """One message per relative link in `md` whose file or heading anchor does not exist."""
    text = md.read_text(encoding="utf-8")
    problems = []
    for number, target in links(text):
        if not target or SCHEME.match(target) or target.startswith("//"):
            continue
        path_part, _, fragment = target.partition("#")
        path_part = unquote(path_part.split("?", 1)[0])
        if path_part:
            if path_part.startswith("/"):
                problems.append(f"{md}:{number}: absolute path {target!r}")
                continue
            dest = (md.parent / path_part).resolve()
            if not dest.exists():
                problems.append(f"{md}:{number}: {target!r}: no such file {dest}")
                continue
        else:
            dest = md
        if fragment and dest.is_file() and dest.suffix.lower() == ".md":
            if unquote(fragment).lower() not in {a.lower() for a in anchors(dest.read_text(encoding="utf-8"))}:
                problems.append(f"{md}:{number}: {target!r}: no heading #{fragment} in {dest.name}")
    return problems


# ----- the repository ----------------------------------------------------------------------------


def test_the_repository_has_markdown_to_check():
    names = {p.relative_to(ROOT).as_posix() for p in markdown_files()}
    assert "README.md" in names
    assert any(n.startswith("docs/") for n in names)


@pytest.mark.parametrize(
    "md", markdown_files(), ids=lambda p: p.relative_to(ROOT).as_posix()
)
def test_every_relative_link_resolves(md):
    assert broken_links(md) == []


# ----- the checker itself ------------------------------------------------------------------------


def test_a_missing_file_is_reported(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "real.md").write_text("# Real\n")
    md = tmp_path / "README.md"
    md.write_text("See [real](docs/real.md) and [gone](docs/missing.md).\n")
    problems = broken_links(md)
    assert len(problems) == 1
    assert "docs/missing.md" in problems[0] and ":1:" in problems[0]


def test_a_missing_heading_anchor_is_reported(tmp_path):
    (tmp_path / "a.md").write_text("# Title\n\n## Seed 004: line losses\n\n## Seed 004: line losses\n")
    md = tmp_path / "b.md"
    md.write_text(
        "[ok](a.md#seed-004-line-losses) [repeat](a.md#seed-004-line-losses-1)\n"
        "[bad](a.md#seed-005)\n"
        "[self](#here)\n\n## Here\n"
    )
    problems = broken_links(md)
    assert problems == [f"{md}:2: 'a.md#seed-005': no heading #seed-005 in a.md"]


def test_links_in_code_and_external_links_are_not_checked(tmp_path):
    md = tmp_path / "c.md"
    md.write_text(
        "```\n[x](nowhere.md)\n```\n"
        "`[y](nowhere.md)` [web](https://example.org/x.md) [mail](mailto:a@b.c)\n"
        "![img](pic.png)\n"
    )
    assert broken_links(md) == [f"{md}:5: 'pic.png': no such file {(tmp_path / 'pic.png').resolve()}"]


def test_reference_definitions_and_anchors_into_other_files(tmp_path):
    (tmp_path / "code.rs").write_text("fn main() {}\n")
    (tmp_path / "t.md").write_text('<a id="custom"></a>\n\nThe export layer (`fmu-core`)\n---\n')
    md = tmp_path / "d.md"
    md.write_text(
        "[a]: code.rs#L1\n[b]: t.md#the-export-layer-fmu-core\n[c]: t.md#custom\n[d]: gone.rs\n"
    )
    problems = broken_links(md)
    assert len(problems) == 1 and "gone.rs" in problems[0]


def test_slug_follows_github():
    assert slug("Seed 004: line losses") == "seed-004-line-losses"
    assert slug("The export layer (`fmu-core`)") == "the-export-layer-fmu-core"
    assert slug("Engineering studies: swap matrix, Monte Carlo") == "engineering-studies-swap-matrix-monte-carlo"
    assert slug("Add a model / a controller") == "add-a-model--a-controller"
