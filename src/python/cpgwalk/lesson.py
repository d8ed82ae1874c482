"""The student's version of a lesson notebook from its solutions (``python3 -m cpgwalk.lesson``).

    python3 -m cpgwalk.lesson SOLUTIONS.ipynb STUDENT.ipynb

In a solutions notebook the code a student writes stands between the lines ``### BEGIN
SOLUTION`` and ``### END SOLUTION``; the student's version has, in their place, one line
``raise NotImplementedError("...")`` at the same indentation, and no outputs. The notebooks of
src/python/notebooks are made so, and the tests check that each student version is its
solutions' (python.notebooks).
"""

import copy
import json
import sys

BEGIN, END = "### BEGIN SOLUTION", "### END SOLUTION"
STUB = 'raise NotImplementedError("your code here")'


def strip_source(source):
    out, inside = [], False
    for line in source.splitlines(keepends=True):
        if line.strip() == BEGIN:
            if inside:
                raise ValueError("a BEGIN SOLUTION inside another")
            inside = True
            out.append(line[: len(line) - len(line.lstrip())] + STUB + "\n")
        elif line.strip() == END:
            if not inside:
                raise ValueError("an END SOLUTION without its BEGIN")
            inside = False
        elif not inside:
            out.append(line)
    if inside:
        raise ValueError("a BEGIN SOLUTION without its END")
    return "".join(out)


def make_student(nb):
    """the notebook (a dict as nbformat writes it) with every solution replaced, no outputs"""
    nb = copy.deepcopy(nb)
    for cell in nb["cells"]:
        if cell["cell_type"] != "code":
            continue
        src = "".join(cell["source"])
        cell["source"] = strip_source(src)
        cell["outputs"] = []
        cell["execution_count"] = None
    return nb


def main(argv):
    if len(argv) != 2:
        print("usage: python3 -m cpgwalk.lesson SOLUTIONS.ipynb STUDENT.ipynb", file=sys.stderr)
        return 2
    with open(argv[0]) as f:
        nb = json.load(f)
    with open(argv[1], "w") as f:
        json.dump(make_student(nb), f, sort_keys=True, indent=1, ensure_ascii=False)
        f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
