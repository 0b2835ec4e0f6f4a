#!/usr/bin/env python3
"""docs/equations.md stays true: each row's file exists and defines its function, and every
equation number cited as "Eq N.M" (or a range) in a comment under components/ (tests excluded) is
covered by a row.   check_equations.py SOURCE_DIR [--self-test]"""
import os
import re
import sys

ROW = re.compile(r"^\|\s*([^|]+?)\s*\|\s*[^|]+\|\s*([^|\s]+)\s*\|\s*([^|\s]+)\s*\|\s*$")
CITE = re.compile(r"Eqs? ?(\d\.\d+(?:\s*(?:[-–,/]|and)\s*\d\.\d+)*)")


def expand(text):
    """'4.34-4.37, 4.3' -> {(4,34),(4,35),(4,36),(4,37),(4,3)}"""
    out = set()
    for part in re.split(r"\s*(?:,|/|and)\s*", text.strip()):
        m = re.fullmatch(r"(\d)\.(\d+)(?:\s*[-–]\s*(\d)\.(\d+))?", part.strip())
        if not m:
            continue
        c, a = int(m.group(1)), int(m.group(2))
        if m.group(3):
            for k in range(a, int(m.group(4)) + 1):
                out.add((c, k))
        else:
            out.add((c, a))
    return out


def defines(path, function):
    text = open(path, encoding="utf-8").read()
    name = re.escape(function)
    return re.search(rf"(^|[\s:*&]){name}\s*\(", text, re.M) is not None and \
        re.search(rf"^[^\n;]*\b{name}\s*\([^;]*\)\s*(const\s*)?\{{", text, re.M | re.S) is not None


def check(root, doc_text):
    problems, covered = [], set()
    rows = 0
    for line in doc_text.splitlines():
        m = ROW.match(line)
        if not m or m.group(2) in ("File", "---"):
            continue
        eqs, path, func = m.groups()
        rows += 1
        covered |= expand(eqs)
        full = os.path.join(root, path)
        if not os.path.isfile(full):
            problems.append(f"docs/equations.md: {path}: no such file (row {eqs})")
        elif not defines(full, func.split("::")[-1]):
            problems.append(f"docs/equations.md: {path}: defines no {func} (row {eqs})")
    cited = {}
    for base, dirs, files in os.walk(os.path.join(root, "components")):
        if os.sep + "tests" in base:
            continue
        for f in files:
            if f.endswith((".cpp", ".hpp")):
                p = os.path.join(base, f)
                for n, text in enumerate(open(p, encoding="utf-8").read().splitlines(), 1):
                    for m in CITE.finditer(text):
                        for eq in expand(m.group(1)):
                            if 3 <= eq[0] <= 6:
                                cited.setdefault(eq, f"{os.path.relpath(p, root)}:{n}")
    for eq in sorted(set(cited) - covered):
        problems.append(f"Eq {eq[0]}.{eq[1]} cited at {cited[eq]} is not in docs/equations.md")
    return rows, len(cited), problems


def main(argv):
    root = argv[0]
    doc = open(os.path.join(root, "docs", "equations.md"), encoding="utf-8").read()
    if "--self-test" in argv:
        bad = 0
        for what, text in {
            "a missing file": doc.replace("components/base_control/src/ds_repulsion.cpp", "components/base_control/src/nowhere.cpp"),
            "a wrong function": doc.replace("| decouplingTwist |", "| decoupleTwist |"),
            "a missing row": "\n".join(l for l in doc.splitlines() if not l.startswith("| 4.34-4.37")),
        }.items():
            if not check(root, text)[2]:
                print(f"self-test {what}: not reported")
                bad += 1
        print(f"{3 - bad} passed, {bad} failed")
        return 1 if bad else 0
    rows, cited, problems = check(root, doc)
    for p in problems:
        print(p)
    print(f"check_equations: {rows} rows, {cited} cited equations, {len(problems)} problem(s)")
    return 1 if problems or rows == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
