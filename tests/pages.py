#!/usr/bin/env python3
"""tests/pages.py - every step's teacher's page and student README hold to the six-part shape.

    pages.py shape    ROOT [--pending STEP,STEP] [--only STEP,STEP] [--self-test]
    pages.py names    ROOT [--pending ...] [--only ...] [--original TEXT] [--lang en|ko] [--self-test]
    pages.py commands ROOT --build-dir DIR [--pending ...] [--only ...] [--timeout S] [--self-test]

A step's pages are docs/STEP.md and steps/STEP/README.md. A STEP in a list may be its
folder's name or its number (asa04).

shape: each page has exactly these `##` headings, in this order, and no other `##`
  heading (a heading inside a fenced block is no heading): What it is, Type this,
  You should see, The code, in order, The original, Try it; and the step has its
  exercise, docs/exercises/STEP.patch and STEP.check.sh. The steps of --pending are
  not rewritten yet: they are named on one line, and a pending step whose pages
  already pass fails the test, so the list cannot go stale.

names: every code name a page cites in backticks exists in the step's code, in the
  scope it names. The step's code is steps/STEP/ (READMEs and tests.cmake left out)
  and common/, the framework it is built on; definitions are read with Universal
  Ctags, the names a step uses (GL calls, GLSL names of its shaders) from its files
  with the comments taken out. Cited forms:
    `Type`, `camelName`, `member_`   a bare name, when the code of some step (or common/)
                                     has it and it has a capital or an underscore, or a
                                     single capitalised word (`Word`)
    `Type::Member`, `ns::Function()`  Member is a member of Type (or of a base of Type)
    `Function()`, `obj.Method(a, b)`  the function exists; arguments, when given, fit one
                                     of its signatures (`…` stands for more)
    `Type { a, b }`                  a, b are Type's data members; all of them unless `…`
    `Type : Base`, `class T : public B`   both exist and T derives from B
    `file.cpp`, `shaders/x.vert`     the file is in the step, or in the repository outside
                                     steps/ (common/, cmake/, docs/, ...)
  Not code names: ASE keys (`*MESH_VERTEX`), options (`--headless`), commands, numbers,
  test names, ALL_CAPS constants, plain lowercase words, formulas, data files (.ASE,
  .png, ...), paths under models/ and tests/, the node names of models/ (`Head`), std::
  and glm:: names only need to be used by the step, Direct3D's names (D3D..., IDirect3D...)
  are not checked. Where else a name may come from: a line that names another step
  (asaNN) may cite that step's code; "The code, in order" walks the diff, so it may cite
  the step before's code (the lines the lesson removes); "Try it" may cite the code of
  the exercise's solution (docs/exercises/STEP.patch).
  Names of the original are checked against the original's text (--original, the seed
  text of the course) instead: a table column headed "original" holds the original's
  names, one headed "port" the step's; in the sections "What it is" (the lesson in the
  original's words) and "The original", and on a line that mentions the original, a
  name may be either the step's or the original's; a name `marked` <!-- original --> or
  introduced as "the original's `name`" is the original's. Without the original's text
  that part is skipped (one line says so) and the rest is checked.
  A problem is printed as PAGE:LINE: `name` is not in STEP's code (and why).
  --list prints every name found and where it was looked for. --lang ko checks the
  Korean pages that exist (docs/ko/STEP.md, steps/STEP/README.ko.md) the same way: their
  headings (KO_HEADINGS) stand for the English ones, a table column headed 원본 for
  "original" and one headed 이 단계 or 포트 for "port", 원본 on a line for "original".

commands: every line of the ```sh blocks under "## Type this" of steps/STEP/README.md
  runs, and exits 0, in a copy of the repository alone: the working tree's versions of
  the tracked files and the untracked files that are not ignored, copied into a new
  temporary folder with nothing beside them (no ../shared), HOME that folder,
  ASE_CORPUS_DIR, DISPLAY and WAYLAND_DISPLAY unset (the viewers render headless). The
  copy's build/ is a link to --build-dir, so `cmake --preset default` and `cmake --build
  build ...` lines are not run. Each line runs with bash from the copy's root, alone,
  with a time limit (60 s). A failure prints the README, the line, the command and its
  stderr.

--only checks just those steps, pending or not (for a run by hand). --self-test runs the
check on broken copies of pages in a temporary folder and fails unless every copy is
caught and the good copy passes.
"""
import argparse
import glob
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

HEADINGS = ["What it is", "Type this", "You should see", "The code, in order", "The original", "Try it"]
# The Korean pages (docs/ko/STEP.md, steps/STEP/README.ko.md; tests/pages_ko.py) have the
# same six parts under these headings; `names --lang ko` reads them as the English ones.
KO_HEADINGS = ["무엇을 배우나", "입력해 보기", "결과 확인", "코드, 순서대로", "원본 강좌", "해 보기"]
KO_TO_EN = dict(zip(KO_HEADINGS, HEADINGS))
ORIGINAL_SECTION = "The original"
TYPE_THIS = "Type this"
WALK = "The code, in order"
TRY_IT = "Try it"
CODE_EXTENSIONS = ("cpp", "h", "hpp", "c", "cc", "vert", "frag", "glsl", "cmake", "sh", "py", "mjs", "js")
EXTERNAL_NAMESPACES = {"std", "glm"}
DATA_EXTENSIONS = ("ase", "asb", "png", "bmp", "jpg", "jpeg", "tga", "dds", "gif", "svg", "md", "txt", "json",
                   "html", "patch", "inl", "zip", "gz", "csv", "log", "obj", "fbx", "3ds")
DIRECT3D = re.compile(r"^(?:I?D3D|IDirect3D|Direct3D)")  # Direct3D's names: not the original's, not the port's
CPP_WORDS = {"static_cast", "reinterpret_cast", "const_cast", "dynamic_cast", "sizeof", "alignof", "decltype",
             "nullptr", "constexpr", "static_assert", "noexcept", "unsigned", "typedef", "struct", "class"}
MATH = re.compile("[·×⁻¹²³√θπ∈≤≥≠→←]")
IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
QUAL = IDENT + r"(?:::" + IDENT + r")*"


# ---------------------------------------------------------------------------- the steps

def all_steps(root):
    folder = os.path.join(root, "steps")
    return sorted(d for d in os.listdir(folder) if d.startswith("asa") and os.path.isdir(os.path.join(folder, d)))


def resolve(names, steps, what):
    """The step folders a comma-separated list names (a folder's name or its prefix)."""
    found, problems = [], []
    for name in [n.strip() for n in (names or "").split(",") if n.strip()]:
        matches = [s for s in steps if s == name] or [s for s in steps if s.startswith(name)]
        if len(matches) != 1:
            problems.append(f"{what} names {name!r}, which is {'no step' if not matches else 'several steps'} in steps/")
        else:
            found.append(matches[0])
    return found, problems


def selected(root, args):
    """(steps to check, pending steps, problems with the lists)."""
    steps = all_steps(root)
    pending, problems = resolve(args.pending, steps, "--pending")
    if args.only:
        only, more = resolve(args.only, steps, "--only")
        return only, [], problems + more
    return [s for s in steps if s not in pending], pending, problems


def pages_of(step, lang="en"):
    if lang == "ko":
        return [f"docs/ko/{step}.md", f"steps/{step}/README.ko.md"]
    return [f"docs/{step}.md", f"steps/{step}/README.md"]


def read(root, rel):
    with open(os.path.join(root, rel), encoding="utf-8") as f:
        return f.read().split("\n")


def fence_of(line):
    m = re.match(r"^ {0,3}(```+|~~~+)\s*([^`\s]*)", line)
    return (m.group(1), m.group(2)) if m else None


def walk(lines):
    """Yields (number, line, section, in_fence, fence_info) for every line of a page."""
    section, fence, info = None, None, ""
    for number, line in enumerate(lines, 1):
        opened = fence_of(line)
        if fence is None and opened:
            fence, info = opened
            yield number, line, section, True, info
            continue
        if fence is not None:
            if opened and opened[0][0] == fence[0] and len(opened[0]) >= len(fence) and not opened[1]:
                fence = None
            yield number, line, section, True, info
            continue
        m = re.match(r"^##(?!#)\s*(.*?)\s*#*\s*$", line)
        if m:
            section = m.group(1)
        yield number, line, section, False, ""


# ---------------------------------------------------------------------------- shape

def headings_of(lines):
    return [(number, section) for number, line, section, in_fence, _ in walk(lines)
            if not in_fence and re.match(r"^##(?!#)", line)]


def shape_problems(root, step):
    problems = []
    for rel in pages_of(step):
        if not os.path.isfile(os.path.join(root, rel)):
            problems.append(f"{rel}: missing")
            continue
        found = headings_of(read(root, rel))
        names = [h for _, h in found]
        if names == HEADINGS:
            continue
        if not set(names) & set(HEADINGS):
            problems.append(f"{rel}: none of the six `##` headings (it has: " + ", ".join(names) + ")")
            continue
        for number, heading in found:
            if heading not in HEADINGS:
                problems.append(f"{rel}:{number}: `## {heading}` is not one of the six headings")
            elif names.count(heading) > 1:
                problems.append(f"{rel}:{number}: `## {heading}` is there {names.count(heading)} times")
        for heading in HEADINGS:
            if heading not in names:
                problems.append(f"{rel}: no `## {heading}`")
        known = [h for h in names if h in HEADINGS]
        if sorted(set(known), key=HEADINGS.index) != list(dict.fromkeys(known)):
            problems.append(f"{rel}: the headings are out of order: " + ", ".join(dict.fromkeys(known))
                            + " (the order is: " + ", ".join(HEADINGS) + ")")
    for rel in (f"docs/exercises/{step}.patch", f"docs/exercises/{step}.check.sh"):
        if not os.path.isfile(os.path.join(root, rel)):
            problems.append(f"{rel}: missing (the solution and the check of the step's exercise, \"Try it\")")
    return problems


def check_shape(root, args, out=print):
    steps, pending, failures = selected(root, args)
    for p in failures:
        out("  FAIL  " + p)
    failing = len(failures)
    for step in steps:
        problems = shape_problems(root, step)
        if problems:
            failing += 1
            for p in problems:
                out("  FAIL  " + p)
        else:
            out(f"  pass  {step}")
    if pending:
        out("pending (old shape): " + ", ".join(pending))
    for step in pending:
        if not shape_problems(root, step):
            failing += 1
            out(f"  FAIL  {step} is pending, but its pages have the six parts and its exercise is there: "
                "take it off the pending list (pages_pending in tests/CMakeLists.txt)")
    out(f"{len(steps)} steps checked, {len(pending)} pending, {failing} failing")
    return 1 if failing else 0


# ---------------------------------------------------------------------------- the code

def strip_comments(text):
    """C, C++ and GLSL text with its comments blanked out (strings kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            chunk = text[i:n if j < 0 else j + 2]
            out.append("\n" * chunk.count("\n"))
            i = n if j < 0 else j + 2
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def code_files(folder):
    for base, dirs, names in os.walk(folder):
        dirs[:] = [d for d in dirs if d != "web"] if os.path.basename(folder) == "common" else dirs
        for name in names:
            if name in ("README.md", "tests.cmake"):
                continue
            if name.rsplit(".", 1)[-1] in CODE_EXTENSIONS:
                yield os.path.join(base, name)


def ctags(folders):
    command = ["ctags", "-R", "--output-format=json", "--fields=+nSiZs", "--kinds-c++=+p",
               "--languages=C,C++", "--langmap=C++:+.h", "-f", "-"] + folders
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=True)
    except FileNotFoundError:
        sys.exit("error: ctags not found: install Universal Ctags (Debian: universal-ctags; .ci/install-deps)")
    for line in done.stdout.decode("utf-8", "replace").splitlines():
        if line.startswith("{"):
            tag = json.loads(line)
            if tag.get("_type") == "tag":
                yield tag


def scope_parts(scope):
    return [p for p in (scope or "").split("::") if p and not p.startswith("__anon")]


class Code:
    """What one step's code defines and uses (steps/STEP/ and common/)."""

    def __init__(self, root, step):
        self.step = step
        folders = [os.path.join(root, "steps", step), os.path.join(root, "common")]
        folders = [f for f in folders if os.path.isdir(f)]
        self.names, self.qualified = set(), set()
        self.signatures = {}   # a name or qualified name -> [signature]
        self.members = {}      # a type's name -> {data member}
        self.bases = {}        # a type's name -> {base's name}
        self.scopes = {}       # a name -> {qualified name}
        for tag in ctags(folders):
            name = tag["name"]
            if name.startswith("__anon") or "::" in name:
                continue
            parts = scope_parts(tag.get("scope")) + [name]
            full = "::".join(parts)
            self.names.add(name)
            self.scopes.setdefault(name, set()).add(full)
            suffixes = ["::".join(parts[k:]) for k in range(len(parts))]
            self.qualified.update(suffixes)
            if "signature" in tag and tag.get("kind") in ("function", "prototype", "macro"):
                for s in suffixes:
                    self.signatures.setdefault(s, []).append(tag["signature"])
            if tag.get("kind") == "member" and tag.get("scopeKind") in ("struct", "class", "union") and len(parts) > 1:
                self.members.setdefault(parts[-2], set()).add(name)
            for base in (tag.get("inherits") or "").split(","):
                base = base.split()[-1] if base.split() else ""
                if base:
                    self.bases.setdefault(name, set()).add(base.split("::")[-1].split("<")[0])
        self.words = set()
        for folder in folders:
            for path in code_files(folder):
                with open(path, encoding="utf-8", errors="replace") as f:
                    self.words.update(re.findall(IDENT, strip_comments(f.read())))

    def has(self, name):
        return name in self.names or name in self.words

    def has_qualified(self, parts):
        """Whether A::B (::C) is defined, directly or in a base of A."""
        if parts[0] in EXTERNAL_NAMESPACES:
            return self.has(parts[-1])
        key = "::".join(parts)
        if key in self.qualified:
            return True
        seen, todo = set(), [parts[-2]]
        while todo:
            owner = todo.pop()
            if owner in seen:
                continue
            seen.add(owner)
            if f"{owner}::{parts[-1]}" in self.qualified:
                return True
            todo.extend(self.bases.get(owner, ()))
        return False

    def derives(self, name, base):
        seen, todo = set(), [name]
        while todo:
            owner = todo.pop()
            if owner == base:
                return True
            if owner not in seen:
                seen.add(owner)
                todo.extend(self.bases.get(owner, ()))
        return False

    def signatures_of(self, parts):
        found = list(self.signatures.get("::".join(parts), []))
        if len(parts) > 1:
            for base in self.bases.get(parts[-2], ()):
                found += self.signatures.get(f"{base}::{parts[-1]}", [])
        return found


class Project:
    """Every step's Code (made when first asked for), the files of the repository, and the
    names defined anywhere in the project's code (which make a bare word a code name)."""

    def __init__(self, root):
        self.root = root
        self.steps = all_steps(root)
        self.codes = {}
        self.files = set(list_files(root))
        self.nodes = set()  # the words of the quoted names in models/ (nodes, materials): no code names
        for path in glob.glob(os.path.join(root, "models", "*.ASE")) + glob.glob(os.path.join(root, "tests", "data", "*.ASE")):
            with open(path, encoding="utf-8", errors="replace") as f:
                for quoted in re.findall(r'"([^"\n]*)"', f.read()):
                    self.nodes.update(re.findall(IDENT, quoted))
        self.defined = set()
        self.known = set()  # every name defined or used in the code of any step or of common/
        folders = [os.path.join(root, d) for d in ("steps", "common") if os.path.isdir(os.path.join(root, d))]
        for tag in ctags(folders):
            if not tag["name"].startswith("__anon") and "::" not in tag["name"]:
                self.defined.add(tag["name"])
        self.known.update(self.defined)
        for folder in folders:
            for path in code_files(folder):
                with open(path, encoding="utf-8", errors="replace") as f:
                    self.known.update(re.findall(IDENT, strip_comments(f.read())))

    def code(self, step):
        if step not in self.codes:
            self.codes[step] = Code(self.root, step)
        return self.codes[step]


def list_files(root):
    """The repository's files as a clone would have them: tracked ones present in the
    working tree and untracked ones that are not ignored (every file when ROOT is no
    Git work tree)."""
    try:
        done = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                              stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, check=True)
        names = [n for n in done.stdout.decode("utf-8", "replace").split("\0") if n]
        return sorted({n for n in names if os.path.isfile(os.path.join(root, n))})
    except (subprocess.CalledProcessError, FileNotFoundError):
        found = []
        for base, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if d != ".git" and not d.startswith("build")]
            found += [os.path.relpath(os.path.join(base, n), root) for n in names]
        return sorted(found)


# ---------------------------------------------------------------------------- citations

COMMANDS = {"bash", "sh", "cmake", "ctest", "python3", "python", "git", "grep", "cd", "ls", "diff", "assimp",
            "nice", "perf", "apt-get", "sudo", "env", "emcmake", "emrun", "node", "npm", "npx", "make", "ninja",
            "cat", "echo", "sed", "awk", "find", "time", "patch", "ccache", "xvfb-run", "valgrind", "gdb", "export",
            "mkdir", "rm", "cp", "mv", "test", "wc", "head", "tail", "sort", "cmp", "open", "xdg-open"}
NOT_NAME_START = tuple("*-$#%/\\~|'\"<!.…0123456789([{=+>,;:?@&^")
STEP_COMMAND = re.compile(r"^asa\d\d\w*\s")  # asa38_binary_read MODEL.ASE --write ...
TEST_NAME = re.compile(r"^(?:asa\d\d\w*|unit|harness|malformed|corpus|exercise)\.")


def split_args(text):
    """The top-level, comma-separated parts of TEXT."""
    parts, depth, current = [], 0, ""
    for c in text:
        if c in "([{<":
            depth += 1
        elif c in ")]}>":
            depth -= 1
        if c == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += c
    if current.strip():
        parts.append(current.strip())
    return parts


def parameter_range(signature):
    """(least, most) arguments a signature takes (most None: variadic)."""
    start = signature.find("(")
    depth, end = 0, len(signature)
    for k in range(start, len(signature)):
        depth += {"(": 1, ")": -1}.get(signature[k], 0)
        if depth == 0:
            end = k
            break
    params = split_args(signature[start + 1:end])
    if params in ([], ["void"]):
        return 0, 0
    if params[-1] == "..." or params[-1].endswith("..."):
        return len(params) - 1, None
    return sum(1 for p in params if "=" not in p), len(params)


def arguments_fit(args, signatures):
    """Whether a cited argument list ("a, …") fits one of the signatures."""
    cited = split_args(args)
    more = any(a in ("…", "...") for a in cited)
    count = sum(1 for a in cited if a not in ("…", "..."))
    for signature in signatures:
        least, most = parameter_range(signature)
        if (most is None or count <= most) and (more or count >= least):
            return True
    return False


def looks_like_code(name):
    """A bare identifier that is a code name by its shape: a capital after a small letter
    (GpuMesh, uWorld), a trailing underscore (model_), gl_Position, or IModel."""
    return bool(re.search(r"[a-z0-9][A-Z]", name) or name.endswith("_") or name.startswith("gl_")
                or re.match(r"^[A-Z]{1,2}[A-Z][a-z]", name))


def skipped(span):
    """Spans that are no code name whatever the context."""
    first = span.split()[0] if span.split() else ""
    return (not span or span.startswith(NOT_NAME_START) or first in COMMANDS or span.startswith(("build/", "./"))
            or TEST_NAME.match(span) or STEP_COMMAND.match(span) or re.match(r"^asa\d\d\w*$", span) or re.match(r"^[A-Z0-9_]+=", span)
            or re.match(r"^(?:models|tests|build[^/]*|web/node_modules)/", span) or MATH.search(span)
            or re.match(r"^[^\s(]+\.(?:" + "|".join(DATA_EXTENSIONS) + r")$", span, re.I)
            or DIRECT3D.match(span))


def balanced(text):
    depth = 0
    for c in text:
        depth += {"(": 1, ")": -1}.get(c, 0)
        if depth < 0:
            return False
    return depth == 0


class Citation:
    def __init__(self, page, line, text, context, others, section):
        self.page, self.line, self.text, self.context, self.others = page, line, text, context, others
        self.section = section


def cells(line):
    """A table row's cells: (column, text), split at | outside backticks."""
    found, current, quoted, k = [], "", False, 0
    body = line.strip()
    if body.startswith("|"):
        body = body[1:]
    while k < len(body):
        c = body[k]
        if c == "\\" and k + 1 < len(body) and body[k + 1] == "|":
            current += "|"
            k += 2
            continue
        if c == "`":
            quoted = not quoted
        if c == "|" and not quoted:
            found.append(current)
            current = ""
        else:
            current += c
        k += 1
    if current.strip():
        found.append(current)
    return list(enumerate(found))


def spans(text):
    """(span, text before it in the same text, text after it) for each `code span`; a
    ``double`` span is shown, not cited."""
    text = re.sub(r"``.*?``", lambda m: " " * len(m.group(0)), text)
    for m in re.finditer(r"`([^`]+)`", text):
        yield m.group(1).strip(), text[:m.start()], text[m.end():]


def citations(root, rel, steps, step):
    """Every backticked span of a page, with its context: "port" (the step's code),
    "original" (the original's text) or "either"."""
    found = []
    header = None
    for number, line, section, in_fence, _ in walk(read(root, rel)):
        section = KO_TO_EN.get(section, section)
        if in_fence:
            header = None
            continue
        is_row = line.strip().startswith("|")
        row = cells(line) if is_row else [(None, line)]
        if not is_row:
            header = None
        elif header is None:
            header = {k: t.strip().lower() for k, t in row}
            continue
        elif re.match(r"^\|?[\s|:-]+$", line):
            continue
        others = sorted({s for n in re.findall(r"\basa(\d\d)", line) for s in steps if s.startswith("asa" + n)})
        if section == WALK and step in steps and steps.index(step) > 0:
            others.append(steps[steps.index(step) - 1])  # the diff's removed lines are the step before's
        for column, text in row:
            heading = (header or {}).get(column, "") if column is not None else ""
            if "original" in heading or "원본" in heading:
                base = "original"
            elif "port" in heading or "this step" in heading or "이 단계" in heading or "포트" in heading:
                base = "port"
            elif section in (ORIGINAL_SECTION, HEADINGS[0]) or re.search(r"\boriginal|원본", text, re.I):
                base = "either"  # the original's section, the lesson in its words, a line on the original
            else:
                base = "port"
            for span, before, after in spans(text):
                if re.match(r"\s*<!--\s*output-of:", after):
                    continue
                context = base
                if re.match(r"\s*<!--\s*original\s*-->", after) or re.search(
                        r"(?:\boriginal(?:'s|’s)?(?:\s+[A-Za-z]+)?|원본의(?:\s+\S+)?)\s*$", before, re.I):
                    context = "original"
                found.append(Citation(rel, number, span, context, others, section))
    return found


def check_port(span, code, project, page_step):
    """(is a code name, problem or None) for a span cited as the step's code."""
    if skipped(span):
        return False, None
    name = code.step
    # a file
    m = re.match(r"^([\w./*-]+\.(?:" + "|".join(CODE_EXTENSIONS) + r")|(?:[\w./-]+/)?CMakeLists\.txt)$", span)
    if m:
        if re.search(r"\bSTEP\b|NN", span):
            return False, None
        in_step = f"steps/{name}/"
        candidates = [f for f in project.files
                      if glob_match(f, in_step + span) or glob_match(f, span)
                      or (glob_match(os.path.basename(f), span) and "/" not in span
                          and (f.startswith(in_step) or not f.startswith("steps/")))
                      or ("/" in span and glob_match(f, "*/" + span)
                          and (f.startswith(in_step) or not f.startswith("steps/")))]
        if candidates:
            return True, None
        if "/" not in span and span.count(".") == 1:  # f.c, mesh.h: a member of an object, maybe
            stem, member = span.split(".")
            if code.has(stem) and code.has(member):
                return True, None
        return True, f"is not in {name}'s code (no such file in steps/{name}/, nor outside steps/)"
    # Type { a, b }
    m = re.match(r"^(?:(?:struct|class)\s+)?(" + IDENT + r")\s*\{(.*)\}$", span)
    if m:
        owner, body = m.group(1), m.group(2)
        if not code.has(owner):
            return True, f"is not in {name}'s code"
        members = code.members.get(owner, set())
        listed = [re.findall(IDENT, re.sub(r"\[.*?\]|=.*", "", part))[-1:]
                  for decl in body.split(";") for part in split_args(decl)]
        listed = [x[0] for x in listed if x]
        missing = [x for x in listed if x not in members]
        if missing:
            return True, f"is not in {name}'s code: {owner} has no member " + ", ".join(missing)
        if "…" not in body and "..." not in body and members and set(listed) != members:
            return True, (f"is not in {name}'s code: {owner} has the members " + ", ".join(sorted(members))
                          + " (write … for the ones left out)")
        return True, None
    # Type : Base, class Type : public Base
    m = re.match(r"^(?:(?:struct|class)\s+)?(" + IDENT + r")\s*:\s*(?:public\s+|protected\s+|private\s+)?("
                 + QUAL + r")$", span)
    if m:
        owner, base = m.group(1), m.group(2).split("::")[-1]
        for x in (owner, base):
            if not code.has(x):
                return True, f"is not in {name}'s code ({x} is not)"
        if not code.derives(owner, base):
            return True, f"is not in {name}'s code: {owner} does not derive from {base}"
        return True, None
    # a declaration: TYPE Name(PARAMS)
    m = re.match(r"^(?:" + QUAL + r"(?:<[^<>]*>)?[*&]*\s+)+[*&]*(" + QUAL + r")\s*\((.*)\)\s*(?:const)?\s*;?$", span)
    if m and balanced(m.group(2)) and not re.match(r"^(?:new|return|delete|class|struct)\b", span) \
            and not re.match(r"^[A-Z0-9_]+$", m.group(1)):
        return check_call([], m.group(1).split("::"), None, code, name)
    # obj.Method(args), A::B, Function(args), name
    m = re.match(r"^((?:" + IDENT + r"(?:\([^()]*\))?(?:\.|->))*)(" + QUAL + r")(?:\((.*)\))?$", span)
    if not m or (m.group(3) is not None and not balanced(m.group(3))):
        return False, None
    if m.group(1) and not re.match(r"^(?:[a-z_]|this\b)", m.group(1)):
        return False, None  # Camera01.Target, Suite.TestName: a node's or a test's name
    objects = re.findall(IDENT, re.sub(r"\([^()]*\)", "", m.group(1)))
    parts = m.group(2).split("::")
    args = m.group(3)
    bare = not objects and len(parts) == 1 and args is None
    if bare:
        word = parts[0]
        if re.match(r"^[A-Z0-9_]+$", word):
            return False, None
        if not (word in project.known and (looks_like_code(word) or "_" in word or word[0].isupper())
                or re.match(r"^[A-Z][a-z]+$", word)):
            return False, None  # a plain word, or a node's or a model's name (RotatingCube)
        if word in project.nodes and word not in project.defined:
            return False, None  # a node of a model (Head, Base)
    elif len(parts) == 1 and re.match(r"^[A-Z0-9_]+$", parts[0]):
        return False, None
    return check_call(objects, parts, args, code, name)


def check_call(objects, parts, args, code, name):
    for obj in objects:
        if obj != "this" and not code.has(obj):
            return True, f"is not in {name}'s code ({obj} is not)"
    if len(parts) > 1:
        if not code.has_qualified(parts):
            where = sorted(code.scopes.get(parts[-1], ()))
            hint = f" ({parts[-1]} is " + ", ".join(where[:3]) + ")" if where else ""
            return True, f"is not in {name}'s code{hint}"
        signatures = code.signatures_of(parts) if parts[0] not in EXTERNAL_NAMESPACES else []
    else:
        if not code.has(parts[0]):
            return True, f"is not in {name}'s code"
        signatures = code.signatures.get(parts[0], [])
    if args is not None and args.strip() and signatures and not arguments_fit(args, signatures):
        shown = "; ".join(sorted(set(signatures))[:3])
        return True, f"is not in {name}'s code: {'::'.join(parts)} takes {shown}"
    return True, None


def glob_match(path, pattern):
    import fnmatch
    return fnmatch.fnmatchcase(path, pattern) if any(c in pattern for c in "*?[") else path == pattern


def check_original(span, words, constants=True):
    """(is a code name, problem or None) for a span cited as the original's code."""
    if skipped(span) and not span.startswith(("'", '"')):
        return False, None
    body = re.sub(r'"(?:[^"\\]|\\.)*"|\'(?:[^\'\\]|\\.)*\'', " ", span)
    checked = []
    for m in re.finditer(IDENT, body):
        word, before, after = m.group(0), body[:m.start()], body[m.end():]
        if len(word) < 2 or word in CPP_WORDS or DIRECT3D.match(word):
            continue
        if re.match(r"^[A-Z][A-Z0-9_]*$", word) and (not constants or after.startswith(":")):
            continue  # a constant or a key of the format (AB:), unless cited as the original's
        if (looks_like_code(word) or "_" in word or re.search(r"\d", word) or re.match(r"^[A-Z]{2,}$", word)
                or re.match(r"\s*(\(|::)", after) or re.search(r"(::|\.|->)\s*$", before)):
            checked.append(word)
    if not checked:
        return False, None
    missing = [w for w in dict.fromkeys(checked) if w not in words]
    if missing:
        return True, "is not in the original's text (" + ", ".join(missing) + " is not)"
    return True, None


def solution_words(root, step, cache={}):
    """The names of the lines the exercise's solution adds (docs/exercises/STEP.patch)."""
    if (root, step) not in cache:
        words = set()
        path = os.path.join(root, "docs", "exercises", step + ".patch")
        if os.path.isfile(path):
            with open(path, encoding="utf-8", errors="replace") as f:
                for line in f:
                    if line.startswith("+"):
                        words.update(re.findall(IDENT, line[1:]))
        cache[(root, step)] = words
    return cache[(root, step)]


def check_names(root, args, out=print):
    steps, pending, failures = selected(root, args)
    for p in failures:
        out("  FAIL  " + p)
    original = args.original
    words = None
    if original and os.path.isfile(original):
        with open(original, encoding="utf-8", errors="replace") as f:
            words = set(re.findall(IDENT, f.read()))
    else:
        out(f"skipped: no original text at {original}: the original's names are not checked")
    project = Project(root)
    count, problems, skipped_original = 0, list(failures), 0
    for step in steps:
        code = project.code(step)
        for rel in pages_of(step, args.lang):
            if not os.path.isfile(os.path.join(root, rel)):
                continue
            for c in citations(root, rel, project.steps, step):
                port_name, port_problem = (False, None)
                if c.context in ("port", "either"):
                    port_name, port_problem = check_port(c.text, code, project, step)
                    if port_name and port_problem and c.section == TRY_IT:
                        solution = solution_words(root, step)  # the exercise's own code, in its patch
                        if all(w in solution or w in code.words for w in re.findall(IDENT, c.text) if len(w) > 1):
                            port_problem = None
                    if port_name and port_problem:
                        for other in c.others:
                            if other != step and not check_port(c.text, project.code(other), project, step)[1]:
                                port_problem = None
                orig_name, orig_problem = (False, None)
                if c.context in ("original", "either"):
                    if words is None:
                        orig_name = check_original(c.text, set())[0]
                    else:
                        orig_name, orig_problem = check_original(c.text, words)
                if not (port_name or orig_name):
                    continue
                count += 1
                if c.context == "port" or (c.context == "either" and port_name and not port_problem):
                    problem = port_problem
                elif c.context == "original":
                    if words is None:
                        skipped_original += 1
                        continue
                    problem = orig_problem
                else:  # the step's or the original's
                    if port_name and not port_problem:
                        continue
                    if words is None:
                        skipped_original += 1
                        continue
                    if re.match(r"^[A-Z][A-Z0-9_]*$", c.text):
                        continue  # a constant or a key word (ASEB): no code name unless the original's
                    if port_name:  # a name of the port's form, not in the step: the original's, all of it
                        bad = not orig_name or orig_problem
                    else:  # code text: each of its names the step's or the original's
                        known = set(words) | code.words
                        for other in c.others:
                            known |= project.code(other).words
                        bad = check_original(c.text, known, constants=False)[1]
                    if not bad:
                        continue
                    mine = f"is not in {step}'s code"
                    problem = (port_problem.replace(mine, mine + " nor in the original's text", 1)
                               if port_name and port_problem else f"is neither in {step}'s code nor in the original's text")
                if problem:
                    line = f"{c.page}:{c.line}: `{c.text}` {problem}"
                    problems.append(line)
                    out(line)
                elif args.list:
                    out(f"  ok ({c.context})  {c.page}:{c.line}: `{c.text}`")
    if pending:
        out("pending (old shape, not checked): " + ", ".join(pending))
    note = f", {skipped_original} of the original's not checked" if skipped_original else ""
    out(f"{count} code names in the pages of {len(steps)} steps{note}, {len(problems)} problems")
    return 1 if problems else 0


# ---------------------------------------------------------------------------- commands

def commands_of(root, rel):
    """(line number, command) for each line of the ```sh blocks under "## Type this";
    a line ending in \\ goes on on the next."""
    found, pending_line, pending = [], None, ""
    for number, line, section, in_fence, info in walk(read(root, rel)):
        if section != TYPE_THIS or not in_fence or info not in ("sh", "bash", "shell", "console") or fence_of(line):
            continue
        if pending_line is None:
            pending_line = number
        pending += line
        if line.endswith("\\"):
            pending = pending[:-1] + " "
            continue
        if pending.strip() and not pending.strip().startswith("#"):
            found.append((pending_line, pending.strip()))
        pending_line, pending = None, ""
    return found


def is_build_line(command):
    return bool(re.match(r"^cmake\s+--preset\s+default(\s|$)", command) or re.match(r"^cmake\s+--build\s+build(\s|/|$)", command))


def copy_repository(source, target):
    """The working tree's tracked and untracked-but-not-ignored files of SOURCE, copied to TARGET."""
    for rel in list_files(source):
        if rel == "build" or rel.startswith("build/"):
            continue
        src, dst = os.path.join(source, rel), os.path.join(target, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(src, dst, follow_symlinks=False)


def run_line(command, cwd, env, timeout):
    """(exit status or None on timeout, stderr)."""
    process = subprocess.Popen(["bash", "-c", command], cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        _, err = process.communicate(timeout=timeout)
        return process.returncode, err.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        _, err = process.communicate()
        return None, err.decode("utf-8", "replace")


def check_commands(root, args, out=print):
    steps, pending, failures = selected(root, args)
    for p in failures:
        out("  FAIL  " + p)
    failing, count = len(failures), 0
    build = os.path.abspath(args.build_dir)
    for step in steps:
        rel = f"steps/{step}/README.md"
        if not os.path.isfile(os.path.join(root, rel)):
            out(f"  FAIL  {rel}: missing")
            failing += 1
            continue
        lines = commands_of(root, rel)
        if not lines:
            out(f"  FAIL  {rel}: no ```sh block under \"## {TYPE_THIS}\"")
            failing += 1
            continue
        with tempfile.TemporaryDirectory(prefix="readme-") as home:
            clone = os.path.join(home, os.path.basename(os.path.abspath(root)))
            copy_repository(root, clone)
            os.symlink(build, os.path.join(clone, "build"))
            env = {k: v for k, v in os.environ.items()
                   if k not in ("ASE_CORPUS_DIR", "DISPLAY", "WAYLAND_DISPLAY", "ASE_MODELS_DIR")}
            env["HOME"] = home
            for number, command in lines:
                if is_build_line(command):
                    out(f"  not run  {rel}:{number}: {command} (the test uses {build})")
                    continue
                count += 1
                status, err = run_line(command, clone, env, args.timeout)
                if status == 0:
                    out(f"  pass  {rel}:{number}: {command}")
                    continue
                failing += 1
                why = f"timed out after {args.timeout:g} s" if status is None else f"exit status {status}"
                out(f"  FAIL  {rel}:{number}: {command}  ({why}, in a copy of the repository alone)")
                for text in err.rstrip("\n").split("\n")[-15:]:
                    if text:
                        out("        | " + text)
    if pending:
        out("pending (old shape, not run): " + ", ".join(pending))
    out(f"{count} commands of the READMEs of {len(steps)} steps run, {failing} failing")
    return 1 if failing else 0


# ---------------------------------------------------------------------------- self-tests

GOOD_PAGE = """# asa04_viewer_basic — section 1.4, the viewer and the pyramid (first part)

## What it is

The test driver (시험 프로그램). The original's `CMain::Init()` loads the model.

## Type this

```sh
cmake --preset default
cmake --build build --target asa04_viewer_basic
build/bin/asa04_viewer_basic --headless --screenshot asa04.png
```

## You should see

![the pyramid on its side](../tests/golden/asa04_viewer_basic/default.png)

## The code, in order

### `gpu_mesh.h` and `gpu_mesh.cpp`

`RenderVertex` goes into a `GpuMesh`: `GpuMesh::Upload()` keeps the arrays and
`GpuMesh::Realize` sends them with `glBufferData`; `GpuMesh::Draw()` calls `glDrawElements`.
`Renderer::DrawMesh(mesh, world, color)` sets `uWorld` in `shaders/mesh.vert`, and
`mesh.frag` shades with `dFdx` and `dFdy` of `vWorld`. `MeshViewer : Lesson` overrides
`Lesson::Init`; `MeshViewer::Init(Context&)` calls `LoadAseMesh()` and
`renderer_.DrawMesh(gpuMesh_, glm::mat4(1.0f), kModelColor)`. `ase::RunViewer()` in
`common/app.cpp` runs it. asa06 names it `ModelViewer`. The key `*MESH_VERTEX`, the option
`--headless`, the model `models/asa00_pyramid.ASE` and the test `asa04_viewer_basic.egl`
are no code names, and `glm::lookAtLH` is GLM's.

## The original

| the original | this port |
| --- | --- |
| `class CMain : public CD3DApplication` | `MeshViewer : Lesson` |
| `pLstVtx[nIdx].x = x` | `ReadVertexList()` in `ase_mesh.cpp` |

The original's `m_pd3dDevice` is the port's `Renderer`.

## Try it

Make the pyramid spin. The solution is `docs/exercises/asa04_viewer_basic.patch`.
"""


def make_tree(root, tmp, parts):
    for part in parts:
        source, target = os.path.join(root, part), os.path.join(tmp, part)
        if os.path.isdir(source):
            shutil.copytree(source, target, ignore=shutil.ignore_patterns("build*", "web"))
        elif os.path.isfile(source):
            os.makedirs(os.path.dirname(target), exist_ok=True)
            shutil.copy(source, target)


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def run_case(label, check, tmp, args, expect_fail, expect_text):
    lines = []
    status = check(tmp, args, out=lines.append)
    caught = (status != 0) == expect_fail and all(any(t in line for line in lines) for t in expect_text)
    verdict = ("caught" if expect_fail else "passes") if caught else ("MISSED" if expect_fail else "FALSE ALARM")
    print(f"  {verdict}: {label}")
    if not caught:
        for line in lines:
            print("        | " + line)
    return 0 if caught else 1


def self_test_shape(root):
    step, other = "asa04_viewer_basic", "asa05_viewer_pyramid"
    new_readme = GOOD_PAGE.replace("../tests/", "../../tests/")
    cases = [  # (label, edit of the tree, arguments, expect a failure, text to expect)
        ("the good pages pass, the pending step is named", None, f"--pending={other}", False, ["pending (old shape): " + other]),
        ("two headings swapped", ("README", "## Type this", "## You should see", "## You should see", "## Type this"),
         f"--pending={other}", True, ["out of order"]),
        ("an extra ## heading", ("DOC", "## Try it", "## Notes\n\nMore.\n\n## Try it"), f"--pending={other}", True,
         ["`## Notes` is not one of the six headings"]),
        ("a heading missing", ("DOC", "## Try it\n", "### Try it\n"), f"--pending={other}", True, ["no `## Try it`"]),
        ("a heading only inside a fenced block", ("README", "## The original\n", "```\n## The original\n```\n"),
         f"--pending={other}", True, ["no `## The original`"]),
        ("the exercise's check missing", ("RM", f"docs/exercises/{step}.check.sh"), f"--pending={other}", True,
         [f"{step}.check.sh: missing"]),
        ("an old page not pending", None, "--pending=", True, [f"docs/{other}.md"]),
        ("a pending step that has the new shape", None, f"--pending={other}", True,
         [f"{other} is pending, but"]),
        ("a pending name that is no step", None, f"--pending={other},asa99", True, ["'asa99', which is no step"]),
    ]
    failures = 0
    for label, edit, pending, expect_fail, expect_text in cases:
        with tempfile.TemporaryDirectory() as tmp:
            make_tree(root, tmp, [f"docs/exercises/{step}.patch", f"docs/exercises/{step}.check.sh"])
            for rel in (f"docs/{other}.md", f"steps/{other}/README.md"):  # pages of the old shape
                write(os.path.join(tmp, rel), f"# {other}\n\n## The idea\n\nText.\n\n## Exercise\n\nText.\n")
            os.makedirs(os.path.join(tmp, "steps", step), exist_ok=True)
            write(os.path.join(tmp, "docs", step + ".md"), GOOD_PAGE)
            write(os.path.join(tmp, "steps", step, "README.md"), new_readme)
            for rel in (f"docs/exercises/{step}.patch", f"docs/exercises/{step}.check.sh"):
                if not os.path.isfile(os.path.join(tmp, rel)):
                    write(os.path.join(tmp, rel), "# a stand-in\n")
            if edit and edit[0] == "RM":
                os.remove(os.path.join(tmp, edit[1]))
            elif edit:
                rel = f"docs/{step}.md" if edit[0] == "DOC" else f"steps/{step}/README.md"
                with open(os.path.join(tmp, rel), encoding="utf-8") as f:
                    text = f.read()
                if len(edit) == 5:  # swap two headings
                    text = text.replace(edit[1], "\0").replace(edit[3], edit[4]).replace("\0", edit[2])
                else:
                    text = text.replace(edit[1], edit[2])
                write(os.path.join(tmp, rel), text)
            args = parse([pending] if pending else [], "shape")
            if label == "a pending step that has the new shape":  # give asa05 the new shape too
                write(os.path.join(tmp, "docs", other + ".md"), GOOD_PAGE)
                write(os.path.join(tmp, "steps", other, "README.md"), new_readme)
                for ext in ("patch", "check.sh"):
                    write(os.path.join(tmp, "docs", "exercises", f"{other}.{ext}"), "# a stand-in\n")
                args = parse(["--pending=" + other], "shape")
            failures += run_case(label, check_shape, tmp, args, expect_fail, expect_text)
    # The real pages of asa04, when they have the six parts: a copy with a heading renamed.
    with tempfile.TemporaryDirectory() as tmp:
        make_tree(root, tmp, [f"docs/{step}.md", f"steps/{step}/README.md",
                              f"docs/exercises/{step}.patch", f"docs/exercises/{step}.check.sh"])
        if os.path.isdir(os.path.join(tmp, "steps", step)) and not shape_problems(tmp, step):
            rel = os.path.join(tmp, "docs", step + ".md")
            with open(rel, encoding="utf-8") as f:
                text = f.read()
            write(rel, text.replace("\n## Try it\n", "\n## Exercise\n"))
            failures += run_case(f"a copy of the real docs/{step}.md with `## Try it` renamed", check_shape, tmp,
                                 parse(["--only", step], "shape"), True, ["`## Exercise` is not one of the six headings"])
    return failures


def line_of(text):
    return next(k for k, line in enumerate(GOOD_PAGE.split("\n"), 1) if text in line)


def self_test_names(root, original):
    step = "asa04_viewer_basic"
    page = f"docs/{step}.md"
    has_original = bool(original and os.path.isfile(original))
    cases = [  # (label, text replaced, by, expect a failure, text to expect)
        ("the good page passes (GpuMesh::Upload() and the rest exist)", None, None, False, []),
        ("a member its type does not have", "`GpuMesh::Draw()`", "`ValueScanner::Word`", True,
         [f"{page}:{line_of('`GpuMesh::Draw()`')}: `ValueScanner::Word` is not in {step}'s code"]),
        ("a member cited in the wrong type", "`GpuMesh::Upload()`", "`Renderer::Upload()`", True,
         ["`Renderer::Upload()` is not in", "Upload is ase::GpuMesh::Upload"]),
        ("a function that does not exist", "`LoadAseMesh()`", "`LoadAseModel()`", True, ["`LoadAseModel()` is not in"]),
        ("too many arguments", "`Renderer::DrawMesh(mesh, world, color)`", "`Renderer::DrawMesh(file, mesh, world, color)`",
         True, ["DrawMesh takes (const GpuMesh & mesh"]),
        ("a type of a later step", "asa06 names it `ModelViewer`", "It is `ModelViewer`", True, ["`ModelViewer` is not in"]),
        ("a file the step does not have", "`gpu_mesh.cpp`", "`ase_node.cpp`", True, ["`ase_node.cpp` is not in"]),
        ("a GLSL name its shaders do not have", "`uWorld`", "`uShininess`", True, ["`uShininess` is not in"]),
        ("a base it does not derive from", "`MeshViewer : Lesson` overrides", "`MeshViewer : Renderer` overrides", True,
         ["does not derive from Renderer"]),
        ("a member the struct does not have", "`RenderVertex` goes", "`RenderVertex { position, uv }` goes", True,
         ["RenderVertex has no member uv"]),
    ]
    if has_original:
        cases.append(("a port name in the original's section that is in neither", "is the port's `Renderer`",
                      "is the port's `NoSuchRenderer()`", True, ["`NoSuchRenderer()` is not in asa04_viewer_basic's code nor in the original's text"]))
        cases.append(("an original name not in the original's text", "`class CMain : public CD3DApplication`",
                      "`class CMain : public CD3DFrobnicator`", True, ["is not in the original's text (CD3DFrobnicator"]))
    else:
        cases.append(("without the original's text, its names are skipped", "`class CMain : public CD3DApplication`",
                      "`class CMain : public CD3DFrobnicator`", False, ["skipped: no original text at"]))
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        make_tree(root, tmp, ["common", f"steps/{step}", "steps/asa06_object", "steps/asa35_light", "models"])
        base = os.path.join(tmp, page)
        for label, old, new, expect_fail, expect_text in cases:
            text = GOOD_PAGE if old is None else GOOD_PAGE.replace(old, new, 1)
            if old is not None and text == GOOD_PAGE:
                print(f"  BROKEN SELF-TEST: {old!r} is not in the page")
                failures += 1
                continue
            write(base, text)
            write(os.path.join(tmp, "steps", step, "README.md"), GOOD_PAGE.replace("../tests/", "../../tests/"))
            args = parse(["--only", step, "--original", original or ""], "names")
            failures += run_case(label, check_names, tmp, args, expect_fail, expect_text)
        # The real page, with one false line added, is caught on that line.
        real = os.path.join(root, page)
        if os.path.isfile(real):
            with open(real, encoding="utf-8") as f:
                lines = f.read().rstrip("\n").split("\n")
            write(base, "\n".join(lines + ["", "A false claim: `ValueScanner::Word` reads a word."]) + "\n")
            args = parse(["--only", step, "--original", original or ""], "names")
            want = f"{page}:{len(lines) + 2}: `ValueScanner::Word` is not in {step}'s code"
            failures += run_case(f"a copy of the real {page} with a false name added", check_names, tmp, args, True, [want])
    return failures


def self_test_commands(root, build_dir):
    readme = """# asa99_check — a stand-in

## What it is

A page for the self-test.

## Type this

```sh
cmake --preset default
cmake --build build --target asa99_check
test -f untracked.txt                 # untracked files are copied
grep -q "working tree" tracked.txt    # the working tree's version of a tracked file
test ! -e ignored.txt                 # ignored files are not
test -L build && test -f build/marker # build/ is the project's build
test ! -e ../shared && [ "$(ls -A ..)" = "$(basename "$PWD")" ]   # nothing beside the copy
test -z "${ASE_CORPUS_DIR-}${DISPLAY-}${WAYLAND_DISPLAY-}" && [ "$HOME" = "$(cd .. && pwd)" ]
echo \\
  two lines
```

## You should see

```sh
false   # not under "Type this": not run
```
"""
    cases = [  # (label, text added to the block, expect a failure, text to expect)
        ("the good README passes", None, False, ["not run  steps/asa99_check/README.md:10: cmake --preset default"]),
        ("a command that fails, with its stderr", "echo 'it went wrong' >&2; exit 3", True,
         ["(exit status 3", "| it went wrong"]),
        ("a command on the corpus beside the project", "ls ../shared/corpus", True, ["ls ../shared/corpus"]),
        ("a command that needs a display", 'test -n "${DISPLAY-}"', True, ["DISPLAY"]),
        ("a command that does not end", "sleep 30", True, ["timed out after 2 s"]),
    ]
    failures = 0
    for label, added, expect_fail, expect_text in cases:
        with tempfile.TemporaryDirectory() as tmp:
            source, build = os.path.join(tmp, "project"), os.path.join(tmp, "build-dir")
            write(os.path.join(build, "marker"), "")
            text = readme if added is None else readme.replace("echo \\\n", added + "\necho \\\n")
            write(os.path.join(source, "steps", "asa99_check", "README.md"), text)
            write(os.path.join(source, "tracked.txt"), "the index's version\n")
            write(os.path.join(source, ".gitignore"), "ignored.txt\n")
            git = ["git", "-C", source]
            subprocess.run(git + ["init", "-q"], check=True)
            subprocess.run(git + ["add", "tracked.txt", ".gitignore", "steps"], check=True)
            write(os.path.join(source, "tracked.txt"), "the working tree's version\n")
            write(os.path.join(source, "untracked.txt"), "")
            write(os.path.join(source, "ignored.txt"), "")
            os.environ["DISPLAY"] = os.environ.get("DISPLAY", ":99")  # must not reach the commands
            args = parse(["--build-dir", build, "--timeout", "2"], "commands")
            failures += run_case(label, check_commands, source, args, expect_fail, expect_text)
    # A copy of the real README of asa04, when it has its commands, with one that reads the corpus.
    step, build = "asa04_viewer_basic", os.path.abspath(build_dir)
    rel = f"steps/{step}/README.md"
    if os.path.isfile(os.path.join(root, rel)) and commands_of(root, rel) and os.path.isdir(os.path.join(build, "bin")):
        with tempfile.TemporaryDirectory() as tmp:
            copy_repository(root, tmp)
            number, last = commands_of(tmp, rel)[-1]
            lines = read(tmp, rel)
            lines.insert(number, "ls ../shared/corpus/MANIFEST.md")
            write(os.path.join(tmp, rel), "\n".join(lines))
            args = parse(["--only", step, "--build-dir", build], "commands")
            failures += run_case(f"a copy of the real {rel} with a command on ../shared/corpus", check_commands, tmp,
                                 args, True, [f"FAIL  {rel}:{number + 1}: ls ../shared/corpus/MANIFEST.md"])
    return failures


# ---------------------------------------------------------------------------- main

def parse(argv, check):
    parser = argparse.ArgumentParser(description="the pages' six-part shape, their code names, the READMEs' commands")
    parser.add_argument("--pending", default="", help="steps whose pages are not rewritten yet (STEP,STEP)")
    parser.add_argument("--only", default="", help="check only these steps (STEP,STEP), pending or not")
    parser.add_argument("--original", default="", help="the original's text (names): the course's seed text")
    parser.add_argument("--build-dir", default="build", help="the project's build folder (commands)")
    parser.add_argument("--timeout", type=float, default=60, help="seconds a command may take (commands)")
    parser.add_argument("--list", action="store_true", help="names: print every name found, too")
    parser.add_argument("--lang", default="en", choices=("en", "ko"),
                        help="names: the English pages, or the Korean ones that exist (docs/ko/STEP.md, README.ko.md)")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args(argv)
    args.check = check
    return args


def main():
    if len(sys.argv) < 3 or sys.argv[1] not in ("shape", "names", "commands"):
        sys.exit(__doc__)
    check, root = sys.argv[1], os.path.abspath(sys.argv[2])
    args = parse(sys.argv[3:], check)
    if args.self_test:
        failures = {"shape": lambda: self_test_shape(root), "names": lambda: self_test_names(root, args.original),
                    "commands": lambda: self_test_commands(root, args.build_dir)}[check]()
        print(f"self-test of the {check} check: {'all caught' if not failures else f'{failures} cases wrong'}")
        sys.exit(1 if failures else 0)
    sys.exit({"shape": check_shape, "names": check_names, "commands": check_commands}[check](root, args))


if __name__ == "__main__":
    main()
