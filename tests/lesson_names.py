#!/usr/bin/env python3
"""tests/lesson_names.py [ROOT] [--self-test] - every lesson's code in its own step.

For each line "STEP NAME" of tests/lesson_names.txt: no file under common/ holds NAME
(as a whole word), no step folder before STEP holds it, and STEP's folder does. A step
folder's README.md, README.ko.md and tests.cmake are not code and are not read (as docs/step-diff.sh
leaves them out). --self-test runs the check on copies that break each rule once and
fails unless every copy is caught."""
import os
import re
import shutil
import sys
import tempfile


def files_of(folder):
    for base, _, names in os.walk(folder):
        for name in names:
            if name not in ("README.md", "README.ko.md", "tests.cmake"):
                yield os.path.join(base, name)


def words_in(folder):
    words = set()
    for path in files_of(folder):
        with open(path, encoding="utf-8", errors="replace") as f:
            words.update(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", f.read()))
    return words


def check(root):
    problems = []
    steps = sorted(d for d in os.listdir(os.path.join(root, "steps")) if d.startswith("asa"))
    words = {step: words_in(os.path.join(root, "steps", step)) for step in steps}
    common = words_in(os.path.join(root, "common"))
    count = 0
    with open(os.path.join(root, "tests", "lesson_names.txt"), encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            prefix, name = line.split()
            count += 1
            matches = [s for s in steps if s.startswith(prefix)]
            if len(matches) != 1:
                problems.append(f"lesson_names.txt:{number}: no step {prefix}")
                continue
            step = matches[0]
            if name in common:
                problems.append(f"{name} ({step}'s lesson) is in common/")
            earlier = [s for s in steps if s < step and name in words[s]]
            if earlier:
                problems.append(f"{name} ({step}'s lesson) is already in {earlier[0]}")
            if name not in words[step]:
                problems.append(f"{name} is not in {step}, the step that should introduce it")
    return count, problems


def self_test(root):
    """Each broken copy must be caught: a name put into common/, into an earlier step,
    and taken out of its own step."""
    cases = [("common/app.h", "\n// InstanceBuffer\n", "is in common/"),
             ("steps/asa04_viewer_basic/main.cpp", "\n// glVertexAttribDivisor\n", "is already in asa04"),
             ("steps/asa35_light/shaders/lit.frag", None, "uShininess is not in asa35")]
    failures = 0
    for path, text, expected in cases:
        with tempfile.TemporaryDirectory() as tmp:
            for part in ("common", "steps", "tests/lesson_names.txt"):
                source, target = os.path.join(root, part), os.path.join(tmp, part)
                if os.path.isdir(source):
                    shutil.copytree(source, target)
                else:
                    os.makedirs(os.path.dirname(target), exist_ok=True)
                    shutil.copy(source, target)
            target = os.path.join(tmp, path)
            if text is None:  # take the name out of every file of the step
                for other in files_of(os.path.dirname(os.path.dirname(target))):
                    with open(other, encoding="utf-8", errors="replace") as f:
                        body = f.read().replace("uShininess", "uGloss")
                    with open(other, "w", encoding="utf-8") as f:
                        f.write(body)
            else:
                with open(target, "a", encoding="utf-8") as f:
                    f.write(text)
            _, problems = check(tmp)
            caught = any(expected in p for p in problems)
            print(f"  {'caught' if caught else 'MISSED'}: {path} ({expected})")
            failures += not caught
    return failures


def main():
    args = [a for a in sys.argv[1:] if a != "--self-test"]
    root = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    if "--self-test" in sys.argv:
        sys.exit(1 if self_test(root) else 0)
    count, problems = check(root)
    for p in problems:
        print("  FAIL  " + p)
    print(f"{count} lesson names, {len(problems)} problems")
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
