#!/usr/bin/env python3
"""Holds the documentation to its links and the code to its citations of it.

Usage: doc_links_test.py REPOSITORY_ROOT

Over the tracked files (`git ls-files` where the root is a git checkout, else a walk of the
tree), it checks that
  1. every relative Markdown link in README.md and docs/**/*.md names an existing file or
     folder, and its #anchor an existing heading of the file it names (GitHub's slug rules);
  2. every citation of a doc heading in any tracked text file (a doc path or README, an
     optional comma, then the heading in double quotes, and further quoted headings after a
     comma) names an existing heading of that doc: the heading itself, or its first words
     (the cited text followed in the heading by a space or a bracket);
  3. no tracked path lies under notes/;
  4. no tracked text (docs, code, scripts, CMake, scenes) says anything of how the work was
     organised (the patterns of ORGANISATIONAL below).
     A bare "#N" counts in README.md and docs/ only: code has colours and counts spelled so.
Every problem is printed with its file and line; the exit status is 1 if there is any.
"""

import os
import re
import subprocess
import sys

SKIP_DIRS = {".git", "build", "out", "bundle", ".carry", ".gl", ".xpack", "__pycache__"}

BARE_NUMBER = r"(?<![\w/&#])#\d+\b"
ORGANISATIONAL = [
    (re.compile(r"\bissues? #?\d+", re.I), "an issue number"),
    (re.compile(BARE_NUMBER), "an issue number"),
    (re.compile(r"\bsessions?\b", re.I), "sessions"),
    (re.compile(r"\bleases?\b", re.I), "leases"),
    (re.compile(r"\bdevice[ -]time\b", re.I), "device time"),
    (re.compile(r"\bclosing[ -]notes?\b", re.I), "closing notes"),
    (re.compile(r"\blent\b", re.I), "machines lent"),
]

DOC_CITATION = re.compile(
    r"(?<![\w/.-])(docs/[A-Za-z0-9_./-]+\.md|README(?:\.md)?),?[ \t]+\"([^\"\n]+)\"")
# A further heading of the same citation: `, "Heading"`, possibly on the next line after a
# comment leader.
MORE_HEADINGS = re.compile(r",[ \t]*(?:\n[ \t]*(?://+|#+|\*)?[ \t]*)?\"([^\"\n]+)\"")

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^()\s]+(?:\([^()\s]*\))?)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*(```|~~~)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def tracked_files(root):
    if os.path.exists(os.path.join(root, ".git")):
        try:
            out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True,
                                 capture_output=True).stdout
            return sorted(p for p in out.decode("utf-8", "surrogateescape").split("\0") if p)
        except (OSError, subprocess.CalledProcessError):
            pass
    files = []
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if d not in SKIP_DIRS]
        for name in filenames:
            files.append(os.path.relpath(os.path.join(dirpath, name), root).replace(os.sep, "/"))
    return sorted(files)


def read_text(root, path):
    full = os.path.join(root, path)
    try:
        if os.path.getsize(full) > 4 * 1024 * 1024:
            return None
        with open(full, "rb") as f:
            data = f.read()
    except OSError:
        return None
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def prose_lines(text):
    """(line number, line) of the Markdown outside fenced code blocks."""
    inside = False
    for number, line in enumerate(text.split("\n"), 1):
        if FENCE.match(line):
            inside = not inside
            continue
        if not inside:
            yield number, line


def strip_inline_code(line):
    return re.sub(r"`[^`]*`", "", line)


def heading_text(raw):
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", raw)  # a link's text stays
    return text.replace("`", "").replace("**", "").strip()


def headings(text):
    return [heading_text(m.group(2)) for _, line in prose_lines(text)
            for m in [HEADING.match(line)] if m]


def slug(text):
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(text):
    seen = {}
    result = set()
    for h in headings(text):
        base = slug(h)
        n = seen.get(base, 0)
        result.add(base if n == 0 else f"{base}-{n}")
        seen[base] = n + 1
    return result


def names_heading(cited, heads):
    cited = cited.replace("`", "").strip()
    for h in heads:
        if h == cited:
            return True
        if h.startswith(cited) and h[len(cited)] in " (":
            return True
    return False


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().split("\n")[2], file=sys.stderr)
        return 2
    root = os.path.abspath(sys.argv[1])
    files = tracked_files(root)
    tracked = set(files)
    folders = {p.rsplit("/", i)[0] for p in files for i in range(1, p.count("/") + 1)}
    problems = []
    texts = {}

    def text_of(path):
        if path not in texts:
            texts[path] = read_text(root, path) if path in tracked else None
        return texts[path]

    docs = [p for p in files if p == "README.md" or (p.startswith("docs/") and p.endswith(".md"))]

    # 1. links
    for doc in docs:
        text = text_of(doc) or ""
        base = os.path.dirname(doc)
        for number, line in prose_lines(text):
            for m in LINK.finditer(strip_inline_code(line)):
                target = m.group(1)
                if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I):
                    continue  # http:, https:, mailto:
                path, _, anchor = target.partition("#")
                if path:
                    resolved = os.path.normpath(os.path.join(base, path)).replace(os.sep, "/")
                    if resolved.startswith("../") or resolved == "..":
                        problems.append(f"{doc}:{number}: link {target} leaves the repository")
                        continue
                    resolved = resolved.rstrip("/")
                    if resolved not in tracked and resolved not in folders:
                        problems.append(f"{doc}:{number}: link {target}: no such file")
                        continue
                else:
                    resolved = doc
                if anchor:
                    if not resolved.endswith(".md") or resolved not in tracked:
                        problems.append(f"{doc}:{number}: link {target}: an anchor into a file "
                                        "that is not Markdown")
                    elif anchor not in anchors(text_of(resolved) or ""):
                        problems.append(f"{doc}:{number}: link {target}: no heading "
                                        f"'#{anchor}' in {resolved}")

    # 2. citations of headings
    for path in files:
        text = text_of(path)
        if text is None:
            continue
        for m in DOC_CITATION.finditer(text):
            cited_file = m.group(1)
            if cited_file.startswith("README"):
                cited_file = "README.md"
            cited = [m.group(2)]
            rest = text[m.end():]
            while True:
                more = MORE_HEADINGS.match(rest)
                if not more:
                    break
                cited.append(more.group(1))
                rest = rest[more.end():]
            number = text.count("\n", 0, m.start()) + 1
            doc_text = text_of(cited_file)
            if doc_text is None:
                problems.append(f"{path}:{number}: cites {cited_file}, which is not a tracked file")
                continue
            heads = headings(doc_text)
            for c in cited:
                if not names_heading(c, heads):
                    problems.append(f"{path}:{number}: cites {cited_file}, \"{c}\": no such heading")

    # 3. notes/
    for path in files:
        if path.startswith("notes/"):
            problems.append(f"{path}: notes/ is not part of the tree")

    # 4. words about how the work was organised, in every tracked text but this test's own
    this = os.path.relpath(os.path.abspath(__file__), root).replace(os.sep, "/")
    for path in files:
        text = text_of(path)
        if text is None or path == this:
            continue
        patterns = ORGANISATIONAL if path in docs else [
            (pattern, what) for pattern, what in ORGANISATIONAL if pattern.pattern != BARE_NUMBER]
        for number, line in enumerate(text.split("\n"), 1):
            for pattern, what in patterns:
                hit = pattern.search(line)
                if hit:
                    problems.append(f"{path}:{number}: speaks of {what}: '{hit.group(0)}'")

    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} problem(s) in the docs' links and citations", file=sys.stderr)
        return 1
    print(f"{len(docs)} docs, {len(files)} tracked files: links, citations and words hold")
    return 0


if __name__ == "__main__":
    sys.exit(main())
