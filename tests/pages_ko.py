#!/usr/bin/env python3
"""tests/pages_ko.py - the Korean pages say what the English ones say, part for part.

    pages_ko.py ROOT [--pending ENTRY,ENTRY] [--self-test]

The pages to translate are README.md, every docs/*.md and every steps/STEP/README.md;
the Korean page of each is README.ko.md, docs/ko/NAME.md and steps/STEP/README.ko.md
(docs/ko/glossary.md, the terms, is Korean only). For every English page that has a
Korean one, the two must have:

  - the same headings: as many of each level, in the same order of levels (a heading
    inside a fenced block is no heading); a teacher's page or a README of a step has
    the six `##` headings of tests/pages.py in Korean (KO_HEADINGS), in order;
  - the same pictures: the images, resolved to repository paths, in the same order;
  - the same fenced blocks, byte for byte, in the same order, each with the output
    marker before it (`<!-- output: ... -->`, tests/docs_snippets.py) if it has one;
  - the same quotes of program output inside lines (`TEXT` <!-- output-of: CMD -->);
  - the same links to code: every link that is not to a page (.md), an image or the
    web, resolved to a repository path, as many times each.

Program messages stay in English on the Korean pages; a Korean page that quotes output
(a marker) says so once, with the sentence NOTE.

The pages not translated yet are --pending, by default the list pages_ko_pending in
tests/CMakeLists.txt (read from that file):
an entry is a page's path (docs/conventions.md) or a step's name or the start of it
(asa21, asa3: both pages of each step it names). A page that is neither translated
nor pending fails, and so does a pending entry that names a page already translated,
or no page at all, so the list cannot go stale.

--self-test breaks copies of the pages in a temporary folder (a section removed, a
picture added, a command changed, ...) and fails unless each copy fails the check
and the good copy passes.
"""
import argparse
import glob
import os
import re
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pages import KO_HEADINGS, fence_of  # noqa: E402

NOTE = "프로그램이 출력하는 메시지는 영어 그대로 옮깁니다."
OUTPUT_MARK = re.compile(r"^\s*<!-- output(?::.*?)? -->\s*$")
INLINE_MARK = re.compile(r"`([^`]+)`\s*<!-- output-of: (.*?) -->")
LINK = re.compile(r"(!?)\[((?:[^\[\]]|\[[^\]]*\])*)\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
IMAGE_EXT = (".png", ".jpg", ".jpeg", ".gif", ".bmp", ".svg")


def english_pages(root):
    pages = ["README.md"] if os.path.isfile(os.path.join(root, "README.md")) else []
    pages += sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "docs", "*.md")))
    pages += sorted(os.path.relpath(p, root) for p in glob.glob(os.path.join(root, "steps", "*", "README.md")))
    return [p.replace(os.sep, "/") for p in pages]


def korean_of(page):
    if page == "README.md" or page.endswith("/README.md"):
        return page[:-len("README.md")] + "README.ko.md"
    return "docs/ko/" + page[len("docs/"):]


def step_of(page):
    m = re.match(r"^(?:docs/(asa\d\d\w*)\.md|steps/(asa\d\d\w*)/README\.md)$", page)
    return (m.group(1) or m.group(2)) if m else None


def resolve(page, href):
    """The repository path a relative link of PAGE points at (None for the web, an anchor)."""
    if re.match(r"^(?:[a-z]+:|#)", href):
        return None
    target = href.split("#")[0]
    if not target:
        return None
    joined = os.path.normpath(os.path.join(os.path.dirname(page), target)).replace(os.sep, "/")
    return joined + ("/" if target.endswith("/") else "")


def parts(root, page):
    """What the parity compares, from one page: headings, images, blocks, quotes, code links."""
    with open(os.path.join(root, page), encoding="utf-8") as f:
        lines = f.read().split("\n")
    headings, images, blocks, quotes, links, marks = [], [], [], [], [], 0
    fence, block, i = None, None, 0
    for number, line in enumerate(lines, 1):
        opened = fence_of(line)
        if fence is not None:
            block.append(line)
            if opened and opened[0][0] == fence[0] and len(opened[0]) >= len(fence) and not opened[1]:
                blocks.append("\n".join(block))
                fence = None
            continue
        if opened:
            fence, block = opened[0], [line]
            if number > 1 and OUTPUT_MARK.match(lines[number - 2]):
                block.insert(0, lines[number - 2].strip())
                marks += 1
            continue
        m = re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m:
            headings.append((len(m.group(1)), m.group(2), number))
        shown = re.sub(r"``.*?``", lambda x: " " * len(x.group(0)), line)
        for q in INLINE_MARK.finditer(shown):
            quotes.append((q.group(1), q.group(2)))
            marks += 1
        for bang, _, href in LINK.findall(shown):
            target = resolve(page, href)
            if target is None:
                continue
            if bang:
                images.append(target)
            elif not target.rstrip("/").endswith(".md") and not target.lower().endswith(IMAGE_EXT):
                links.append(target)
    if fence is not None:
        blocks.append("\n".join(block))
    return {"headings": headings, "images": images, "blocks": blocks, "quotes": quotes,
            "links": sorted(links), "marks": marks, "text": "\n".join(lines)}


def compare(root, en, ko):
    """The problems of one pair of pages."""
    a, b = parts(root, en), parts(root, ko)
    problems = []
    for level in range(1, 7):
        na = [h for h in a["headings"] if h[0] == level]
        nb = [h for h in b["headings"] if h[0] == level]
        if len(na) != len(nb):
            problems.append(f"{ko}: {len(nb)} headings `{'#' * level}`, {en} has {len(na)}"
                            f" ({en}: {', '.join(h[1] for h in na) or 'none'})")
    if not problems and [h[0] for h in a["headings"]] != [h[0] for h in b["headings"]]:
        for (la, ta, _), (lb, tb, nb) in zip(a["headings"], b["headings"]):
            if la != lb:
                problems.append(f"{ko}:{nb}: the headings are in another order: `{'#' * lb} {tb}` "
                                f"stands where {en} has `{'#' * la} {ta}`")
                break
    if step_of(en):
        found = [h[1] for h in b["headings"] if h[0] == 2]
        if found != KO_HEADINGS:
            problems.append(f"{ko}: the `##` headings are {', '.join(found) or 'none'}; "
                            f"a step's page has these six, in order: {', '.join(KO_HEADINGS)}")
    if a["images"] != b["images"]:
        problems.append(f"{ko}: the pictures differ from {en}'s: {describe(a['images'], b['images'])}")
    for k in range(max(len(a["blocks"]), len(b["blocks"]))):
        x = a["blocks"][k] if k < len(a["blocks"]) else None
        y = b["blocks"][k] if k < len(b["blocks"]) else None
        if x != y:
            if x is None or y is None:
                problems.append(f"{ko}: {len(b['blocks'])} fenced blocks, {en} has {len(a['blocks'])}")
            else:
                problems.append(f"{ko}: fenced block {k + 1} differs from {en}'s: " + first_difference(x, y))
            break
    if sorted(a["quotes"]) != sorted(b["quotes"]):
        problems.append(f"{ko}: the quoted output (`…` <!-- output-of: … -->) differs from {en}'s: "
                        + describe(sorted(a["quotes"]), sorted(b["quotes"])))
    if a["links"] != b["links"]:
        problems.append(f"{ko}: the links to code differ from {en}'s: {describe(a['links'], b['links'])}")
    notes = b["text"].count(NOTE)
    if b["marks"] and notes != 1:
        problems.append(f"{ko}: quotes program output, so it says once that the messages stay English "
                        f"(\"{NOTE}\"); it says so {notes} times")
    elif notes > 1:
        problems.append(f"{ko}: says {notes} times that the messages stay English (once is enough)")
    return problems


def describe(a, b):
    only_a = [x for x in a if x not in b] or [x for x in a if a.count(x) > b.count(x)]
    only_b = [x for x in b if x not in a] or [x for x in b if b.count(x) > a.count(x)]
    said = []
    if only_a:
        said.append("only the English has " + ", ".join(map(str, dict.fromkeys(only_a))))
    if only_b:
        said.append("only the Korean has " + ", ".join(map(str, dict.fromkeys(only_b))))
    return "; ".join(said) or "the same ones in another order"


def first_difference(x, y):
    xs, ys = x.split("\n"), y.split("\n")
    for k in range(max(len(xs), len(ys))):
        p = xs[k] if k < len(xs) else "(no line)"
        q = ys[k] if k < len(ys) else "(no line)"
        if p != q:
            return f"line {k + 1} is {q!r}, the English has {p!r}"
    return "(they differ in a byte)"


def check(root, pending_arg, out=print):
    english = english_pages(root)
    steps = sorted({step_of(p) for p in english if step_of(p)})
    pending, failing = set(), 0
    for entry in [e.strip() for e in (pending_arg or "").split(",") if e.strip()]:
        named = [entry] if entry in english else [p for p in english if step_of(p) and step_of(p).startswith(entry)]
        if not named:
            failing += 1
            out(f"  FAIL  the pending list names {entry!r}, which is no English page and starts no step's name")
        stale = [p for p in named if os.path.isfile(os.path.join(root, korean_of(p)))]
        if stale:
            failing += 1
            out(f"  FAIL  {entry} is pending, but {', '.join(korean_of(p) for p in stale)} is there: "
                "take it off the pending list (pages_ko_pending in tests/CMakeLists.txt)")
        pending.update(named)
    pairs = 0
    for en in english:
        ko = korean_of(en)
        if not os.path.isfile(os.path.join(root, ko)):
            if en not in pending:
                failing += 1
                out(f"  FAIL  {en} has no Korean page {ko}, and it is not pending "
                    "(translate it, or add it to pages_ko_pending in tests/CMakeLists.txt)")
            continue
        pairs += 1
        problems = compare(root, en, ko)
        failing += bool(problems)
        for p in problems:
            out("  FAIL  " + p)
        if not problems:
            out(f"  pass  {ko}")
    glossary = os.path.join(root, "docs", "ko", "glossary.md")
    if pairs and not os.path.isfile(glossary):
        failing += 1
        out("  FAIL  docs/ko/glossary.md is missing (the Korean terms, the English ones, the names in the code)")
    left = sorted(p for p in english if p in pending and not os.path.isfile(os.path.join(root, korean_of(p))))
    out(f"{pairs} pages translated, {len(left)} pending, {failing} failing ({len(steps)} steps)")
    return 1 if failing else 0


# ---------------------------------------------------------------------------- self-test

def self_test(root, pending_arg):
    english = english_pages(root)
    translated = [p for p in english if os.path.isfile(os.path.join(root, korean_of(p)))]
    steps_done = [p for p in translated if step_of(p) and p.startswith("docs/")]
    if not steps_done:
        print("FAIL  the self-test needs a translated teacher's page (docs/ko/STEP.md)")
        return 1
    en = steps_done[0]
    ko = korean_of(en)
    step = step_of(en)
    untranslated = next((p for p in english if p not in translated), None)

    def edit_ko(f):
        return ("ko", f)

    def edit_en(f):
        return ("en", f)

    def drop_section(text):  # the last `###` (or `##`) heading and its text, up to the next heading
        lines = text.split("\n")
        heads = [k for k, l in enumerate(lines) if re.match(r"^#{2,3}\s", l) and not in_block(lines, k)]
        k = heads[-1]
        end = next((j for j in heads if j > k), len(lines))
        return "\n".join(lines[:k] + lines[end:])

    def change_command(text):  # one character of the first line of the first fenced block's body
        lines = text.split("\n")
        k = next(k for k, l in enumerate(lines) if fence_of(l)) + 1
        lines[k] = lines[k] + "x"
        return "\n".join(lines)

    picture = "\n![a picture](../../tests/golden/asa05_viewer_pyramid/default.png)\n"
    cases = [  # (label, [(side, edit)], pending, expect a failure, text to expect)
        ("the good copy passes", [], pending_arg, False, [f"pass  {ko}"]),
        ("a section removed from the Korean page", [edit_ko(drop_section)], pending_arg, True, ["headings `#"]),
        ("a section added to the English page", [edit_en(lambda t: t + "\n### A new part\n\nMore.\n")],
         pending_arg, True, ["headings `###`"]),
        ("a picture added to the Korean page", [edit_ko(lambda t: t + picture)], pending_arg, True,
         ["the pictures differ", "only the Korean has tests/golden/asa05_viewer_pyramid/default.png"]),
        ("a command changed on the Korean page", [edit_ko(change_command)], pending_arg, True, ["fenced block 1 differs"]),
        ("a fenced block added to the English page", [edit_en(lambda t: t + "\n```sh\nls\n```\n")],
         pending_arg, True, ["fenced blocks"]),
        ("a link to code dropped from the Korean page",
         [edit_ko(lambda t: re.sub(r"\]\((?:\.\./)+steps/[^)]*?/\)", "](#gone)", t, count=1))], pending_arg, True,
         ["the links to code differ"]),
        ("the six headings renamed on the Korean page",
         [edit_ko(lambda t: t.replace("## " + KO_HEADINGS[2] + "\n", "## 다른 제목\n", 1))], pending_arg, True,
         ["a step's page has these six"]),
        ("the note on English messages left out",
         [edit_ko(lambda t: t.replace(NOTE, "", 1))], pending_arg, True, ["messages stay English"]),
        ("a translated page on the pending list", [], ",".join(filter(None, [pending_arg, step])), True,
         [f"{step} is pending, but"]),
        ("a pending entry that names nothing", [], ",".join(filter(None, [pending_arg, "asa99"])), True,
         ["names 'asa99'"]),
    ]
    if untranslated:
        rest = ",".join(e for e in pending_arg.split(",") if e.strip() and not untranslated.startswith("docs/" + e)
                        and not untranslated.startswith("steps/" + e) and e != untranslated)
        cases.append(("an untranslated page not on the pending list", [], rest, True, [f"{untranslated} has no Korean page"]))
    failures = 0
    for label, edits, pending, expect_fail, expect_text in cases:
        with tempfile.TemporaryDirectory() as tmp:
            copy_pages(root, tmp)
            for side, f in edits:
                path = os.path.join(tmp, ko if side == "ko" else en)
                with open(path, encoding="utf-8") as fh:
                    text = fh.read()
                changed = f(text)
                if changed == text:
                    print(f"FAIL  self-test case {label!r}: the edit changed nothing")
                    failures += 1
                with open(path, "w", encoding="utf-8") as fh:
                    fh.write(changed)
            said = []
            status = check(tmp, pending, out=said.append)
            text = "\n".join(said)
            ok = (status != 0) == expect_fail and all(t in text for t in expect_text)
            print(f"{'pass' if ok else 'FAIL'}  {label}")
            if not ok:
                failures += 1
                print("      expected " + ("a failure" if expect_fail else "a pass") + " with: " + "; ".join(expect_text))
                print("      the check said:\n        " + "\n        ".join(said))
    return failures


def in_block(lines, k):
    fence = None
    for j, line in enumerate(lines[:k]):
        opened = fence_of(line)
        if fence is None and opened:
            fence = opened[0]
        elif fence is not None and opened and opened[0][0] == fence[0] and not opened[1]:
            fence = None
    return fence is not None


def copy_pages(root, tmp):
    for en in english_pages(root):
        for rel in (en, korean_of(en)):
            if os.path.isfile(os.path.join(root, rel)):
                os.makedirs(os.path.dirname(os.path.join(tmp, rel)) or tmp, exist_ok=True)
                shutil.copy(os.path.join(root, rel), os.path.join(tmp, rel))
    glossary = os.path.join(root, "docs", "ko", "glossary.md")
    if os.path.isfile(glossary):
        os.makedirs(os.path.join(tmp, "docs", "ko"), exist_ok=True)
        shutil.copy(glossary, os.path.join(tmp, "docs", "ko", "glossary.md"))


def pending_in_cmake(root):
    """The list pages_ko_pending of tests/CMakeLists.txt: set(pages_ko_pending ENTRY ...)."""
    path = os.path.join(root, "tests", "CMakeLists.txt")
    if not os.path.isfile(path):
        return ""
    with open(path, encoding="utf-8") as f:
        m = re.search(r"set\(pages_ko_pending\b([^)]*)\)", f.read())
    if not m:
        return ""
    words = re.sub(r"#[^\n]*", "", m.group(1)).split()
    return ",".join(words)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("root", nargs="?", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    parser.add_argument("--pending", default=None, help="the pages not translated yet: PAGE or STEP, comma-separated "
                        "(default: pages_ko_pending in tests/CMakeLists.txt)")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    if args.pending is None:
        args.pending = pending_in_cmake(root)
    if args.self_test:
        failures = self_test(root, args.pending)
        print(f"self-test of the Korean pages' check: {'all caught' if not failures else f'{failures} cases wrong'}")
        return 1 if failures else 0
    return check(root, args.pending)


if __name__ == "__main__":
    sys.exit(main())
