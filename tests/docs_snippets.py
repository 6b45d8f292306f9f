#!/usr/bin/env python3
"""tests/docs_snippets.py - every program output the docs quote is what the program prints.

    docs_snippets.py SOURCE_DIR BIN_DIR CORPUS_DIR

The pages mark what they quote, with HTML comments that Markdown does not show:

1. A fenced block that is output. The line before the opening fence is

       <!-- output: COMMAND -->

   and the whole block is what COMMAND prints. Or the line is `<!-- output -->`
   and the block's first line is `$ COMMAND`, shown to the reader, and the rest
   is what it prints.

2. A quote inside a line (a table cell, a sentence): a backticked text followed
   by the comment

       `TEXT` <!-- output-of: COMMAND -->

   and TEXT must be found inside one line of what COMMAND prints.

COMMAND is run by bash in SOURCE_DIR, stdout and stderr together; `build/bin/`
stands for BIN_DIR and `../shared/corpus/` for CORPUS_DIR. In the quoted text,
`…` stands for any text within a line (a path left out, a long line shortened),
and a line that is only `...` or `…` for any number of lines (a block that shows
only part of the output). Otherwise the quote must be exact.
A marker inside a double-backtick code span (``...``) is shown, not checked.

The test fails when a quote differs from the output, when a marker is not
followed by what it marks, or when no marker is found at all. At the end it
changes one character of one quote and requires that quote to fail (the check
checks something).
"""
import glob
import os
import re
import subprocess
import sys

FILES = ["README.md", "docs/*.md", "steps/*/README.md", "models/README.md", "tests/README.md",
         "README.ko.md", "docs/ko/*.md", "steps/*/README.ko.md"]  # the Korean pages quote the same output
BLOCK_MARK = re.compile(r"^\s*<!-- output(?:: (?P<cmd>.*?))? -->\s*$")
INLINE_MARK = re.compile(r"`(?P<text>[^`]+)`\s*<!-- output-of: (?P<cmd>.*?) -->")


def run(source, bin_dir, corpus, command, cache={}):
    if command not in cache:
        real = command.replace("build/bin/", bin_dir.rstrip("/") + "/")
        real = real.replace("../shared/corpus/", corpus.rstrip("/") + "/")
        done = subprocess.run(["bash", "-c", real], cwd=source, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, timeout=120)
        cache[command] = done.stdout.decode("utf-8", "replace")
    return cache[command]


def line_pattern(text):
    return "".join("[^\n]*" if part == "…" else re.escape(part) for part in re.split("(…)", text))


def block_matches(expected_lines, output):
    parts = []
    for line in expected_lines:
        if line.strip() in ("...", "…"):
            parts.append("(?:[^\n]*\n)*?")
        else:
            parts.append(line_pattern(line) + "\n")
    return re.fullmatch("".join(parts), output.rstrip("\n") + "\n") is not None


def inline_matches(text, output):
    pattern = re.compile(line_pattern(text))
    return any(pattern.search(line) for line in output.split("\n"))


def collect(source):
    """[(file, line, kind, command, expected)] for every marker."""
    found = []
    errors = []
    paths = sorted({p for f in FILES for p in glob.glob(os.path.join(source, f))})
    for path in paths:
        rel = os.path.relpath(path, source)
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        i = 0
        while i < len(lines):
            m = BLOCK_MARK.match(lines[i])
            if m:
                if i + 1 >= len(lines) or not lines[i + 1].startswith("```"):
                    errors.append("%s:%d: an output marker must be followed by a fenced block" % (rel, i + 1))
                    i += 1
                    continue
                end = i + 2
                while end < len(lines) and not lines[end].startswith("```"):
                    end += 1
                body = lines[i + 2:end]
                command = m.group("cmd")
                if command is None:
                    if not body or not body[0].startswith("$ "):
                        errors.append("%s:%d: `<!-- output -->` needs a block starting with '$ COMMAND'" % (rel, i + 1))
                        i = end + 1
                        continue
                    command, body = body[0][2:], body[1:]
                found.append((rel, i + 1, "block", command, body))
                i = end + 1
                continue
            # A marker shown as code (``...``, as where this convention is explained) is no marker.
            line = re.sub(r"``.*?``", lambda m: " " * len(m.group(0)), lines[i])
            for m in INLINE_MARK.finditer(line):
                found.append((rel, i + 1, "inline", m.group("cmd"), m.group("text")))
            if "<!-- output-of:" in line and not INLINE_MARK.search(line):
                errors.append("%s:%d: an output-of marker must follow a `backticked` quote" % (rel, i + 1))
            i += 1
    return found, errors


def check(item, source, bin_dir, corpus):
    rel, line, kind, command, expected = item
    output = run(source, bin_dir, corpus, command)
    ok = block_matches(expected, output) if kind == "block" else inline_matches(expected, output)
    return ok, output


def main():
    source, bin_dir, corpus = sys.argv[1:4]
    found, errors = collect(source)
    for e in errors:
        print("FAIL  " + e)
    if not found:
        print("FAIL  no output markers found in " + ", ".join(FILES))
        return 1
    failures = len(errors)
    for item in found:
        rel, line, kind, command, expected = item
        ok, output = check(item, source, bin_dir, corpus)
        if ok:
            print("pass  %s:%d  %s" % (rel, line, command))
            continue
        failures += 1
        print("FAIL  %s:%d  %s" % (rel, line, command))
        print("      the page quotes:")
        for text in (expected if kind == "block" else [expected]):
            print("        | " + text)
        print("      the command prints:")
        for text in output.rstrip("\n").split("\n")[:40]:
            print("        | " + text)

    # The check must be able to fail: one character changed in the first inline
    # quote (or block) must make it differ.
    rel, line, kind, command, expected = found[0]
    if kind == "inline":
        changed = expected[:-1] + ("X" if expected[-1] != "X" else "Y")
    else:
        first = next((k for k, t in enumerate(expected) if t.strip() not in ("", "...", "…")), 0)
        changed = list(expected)
        changed[first] = changed[first] + "X"
    if check((rel, line, kind, command, changed), source, bin_dir, corpus)[0]:
        print("FAIL  a quote with one character changed still matches (%s:%d)" % (rel, line))
        failures += 1
    else:
        print("pass  a quote with one character changed fails (%s:%d)" % (rel, line))

    blocks = sum(1 for f in found if f[2] == "block")
    print("%d quoted outputs (%d blocks, %d inline), %d failing" % (len(found), blocks, len(found) - blocks, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
