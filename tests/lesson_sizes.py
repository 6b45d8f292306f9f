#!/usr/bin/env python3
"""tests/lesson_sizes.py - how big the lesson files and their functions are.

    python3 tests/lesson_sizes.py SOURCE_DIR [--max-file-lines N] [--max-function-lines N] [--list]

Looks at every lesson file, steps/*/*.cpp and steps/*/*.h, and prints the largest
file and the longest function, then every file and function over its limit.
Exit 0 when nothing is over a limit, 1 otherwise (2: a bad command line).
--list prints every file and every function found, with its size.

How it counts (docs: tests/README.md, "Lesson sizes"):
  - a file's size is its number of lines, as `wc -l` counts them;
  - a function is a brace block opened at namespace or class level (never inside
    another function) whose header, the text since the previous `;`, `{` or `}`
    of that level, has a parameter list and is not a class, struct, union, enum,
    namespace or `extern "C"` block or an initialiser (`= {`);
  - its size is the number of lines from the line of its opening brace to the
    line of its closing brace, both included: a one-line function is 1.
Comments, string and character literals (raw strings too) and preprocessor lines
are blanked out first, so a brace inside them counts for nothing.
"""
import argparse
import glob
import os
import re
import sys


def blank_code(text):
    """The text with comments, literals and preprocessor lines replaced by spaces
    (newlines kept, so offsets and line numbers stay those of the file)."""
    out = list(text)
    i, n = 0, len(text)

    def blank(start, end):
        for k in range(start, end):
            if out[k] != "\n":
                out[k] = " "

    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c == "#":
            # A preprocessor line, with its continuation lines.
            j = i
            while j < n and text[j] != "\n":
                if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n":
                    j += 2
                    continue
                j += 1
            blank(i, j)
            i = j
            continue
        if c == "\n":
            at_line_start = True
            i += 1
            continue
        if c in " \t\r":
            i += 1
            continue
        at_line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            blank(i, j)
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^()\\\s]{0,16})\(', text[i:])
            if not m:
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i + m.end())
            j = n if end < 0 else end + len(m.group(1)) + 2
            blank(i, j)
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():
                i += 1  # a digit separator (1'000)
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            blank(i, min(j + 1, n))
            i = j + 1
        else:
            i += 1
    return "".join(out)


SCOPE_HEADER = re.compile(r"^(template\s*<.*>\s*)?(class|struct|union|enum|namespace)\b|^extern\s*$|^namespace$", re.S)


def classify(header):
    """What a brace opened at namespace or class level starts: 'scope' (its
    contents are at that level again), 'function', or 'other' (an initialiser)."""
    h = " ".join(header.split())
    # Access labels (public:) belong to the class, not to the next header.
    h = re.sub(r"^((public|private|protected)\s*:\s*)+", "", h)
    if h == "" or SCOPE_HEADER.match(h) or h.startswith('extern "C"') or h == "extern":
        return "scope"
    if re.search(r"\b(class|struct|union|enum)\b[^()]*$", h) and "(" not in h:
        return "scope"
    if "(" in h and not re.search(r"=\s*$", h):
        # `Type name = Type(...) {` would be odd; `auto f = [](...) {` is a lambda
        # at namespace level: a function all the same.
        bare = re.sub(r"\boperator\s*[^\s(]+", "operator", h)
        while True:  # take out the parameter lists, and the default values in them
            shorter = re.sub(r"\([^()]*\)", "", bare)
            if shorter == bare:
                break
            bare = shorter
        if "=" in bare and "[" not in h:
            return "other"
        return "function"
    return "other"


def functions_of(code):
    """(name, first line, last line) of every function body at namespace or class level."""
    found = []
    stack = []  # one entry per open brace: (kind, line, header)
    header_start = 0
    line = 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            at_scope_level = all(kind == "scope" for kind, _, _ in stack)
            if at_scope_level:
                header = code[header_start:i]
                kind = classify(header)
                # A brace-initialised member in a constructor's initialiser list
                # (`Foo() : a_{1} {`): part of the header, not its body.
                h = " ".join(header.split())
                if kind == "function" and re.search(r"\)\s*:[^:]", h) and re.search(r"[\w>]\s*$", h):
                    kind = "member-init"
                stack.append((kind, line, header))
            else:
                stack.append(("inner", line, ""))
            if stack[-1][0] != "member-init":
                header_start = i + 1
        elif c == "}":
            if not stack:
                continue
            kind, first, header = stack.pop()
            if kind == "function":
                name = re.sub(r"\s+", " ", header.split("(")[0]).strip().split(" ")[-1]
                if name.startswith("["):  # a lambda: the name it is given
                    name = (re.findall(r"(\w+)\s*=", header) or ["(lambda)"])[-1]
                found.append((name or "(lambda)", first, line))
            if all(k == "scope" for k, _, _ in stack) and kind != "member-init":
                header_start = i + 1
        elif c == ";" and all(kind == "scope" for kind, _, _ in stack):
            header_start = i + 1
    return found


def main():
    parser = argparse.ArgumentParser(description="the sizes of the lesson files and their functions")
    parser.add_argument("source_dir")
    parser.add_argument("--max-file-lines", type=int, default=300)
    parser.add_argument("--max-function-lines", type=int, default=60)
    parser.add_argument("--list", action="store_true", help="print every file and function with its size")
    args = parser.parse_args()

    files = sorted(glob.glob(os.path.join(args.source_dir, "steps", "*", "*.cpp")) +
                   glob.glob(os.path.join(args.source_dir, "steps", "*", "*.h")))
    if not files:
        print(f"no lesson files under {args.source_dir}/steps/")
        return 1
    sizes, funcs = [], []
    for path in files:
        rel = os.path.relpath(path, args.source_dir)
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        sizes.append((text.count("\n") + (0 if text.endswith("\n") or not text else 1), rel))
        for name, first, last in functions_of(blank_code(text)):
            funcs.append((last - first + 1, rel, first, name))

    if args.list:
        for count, rel in sizes:
            print(f"{count:6d}  {rel}")
        for count, rel, first, name in funcs:
            print(f"{count:6d}  {rel}:{first}: {name}")
    big_file = max(sizes)
    print(f"largest lesson file: {big_file[1]}, {big_file[0]} lines (limit {args.max_file_lines})")
    if funcs:
        long_fn = max(funcs, key=lambda f: (f[0], f[1]))
        print(f"longest function: {long_fn[3]} in {long_fn[1]}:{long_fn[2]}, {long_fn[0]} lines "
              f"(limit {args.max_function_lines})")
    print(f"{len(files)} lesson files, {len(funcs)} functions")

    over_files = sorted((s for s in sizes if s[0] > args.max_file_lines), key=lambda s: (-s[0], s[1]))
    over_funcs = sorted((f for f in funcs if f[0] > args.max_function_lines), key=lambda f: (-f[0], f[1], f[2]))
    for count, rel in over_files:
        print(f"  FAIL  {rel}: {count} lines, over {args.max_file_lines}")
    for count, rel, first, name in over_funcs:
        print(f"  FAIL  {rel}:{first}: {name} is {count} lines, over {args.max_function_lines}")
    if over_files or over_funcs:
        print(f"{len(over_files)} files and {len(over_funcs)} functions over the limits")
        return 1
    print("PASS: every lesson file and function is within the limits")
    return 0


if __name__ == "__main__":
    sys.exit(main())
