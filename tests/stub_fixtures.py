#!/usr/bin/env python3
"""Submissions made from the labs' own stubs when a test runs, so that they
never drift from the stubs they stand for (issue 10; tests/grader_test.sh,
labs_not_attempted). Each is a folder laid out like labs/ with every lab's
student files.

  stub_fixtures.py marker_redefined LABS OUT
      the stubs with GFX_TODO redefined to nothing after the includes of every
      student file (#undef GFX_TODO, #define GFX_TODO(name) ((void)0)): no
      stub is reached, every stub still returns its neutral value
  stub_fixtures.py marker_deleted LABS OUT
      the stubs with every GFX_TODO statement deleted: the same, by hand
  stub_fixtures.py partial LABS SOLUTIONS LAB FILE OUT
      one lab: FILE as its solution, every other student file a stub with its
      markers deleted (one task done, the others left neutral), and the tasks
      done (the GFX_TODO names of the stub FILE) printed one a line
"""
import pathlib
import re
import sys
import tomllib

MARKER = re.compile(r'GFX_TODO\("([^"]*)"\);')
COMMENT = re.compile(r"//.*")


def student_files(labs):
    for toml in sorted(labs.glob("*/lab.toml")):
        for name in tomllib.loads(toml.read_text())["student_files"]:
            yield toml.parent.name, name, (toml.parent / name).read_text()


def redefined(text):
    lines = text.splitlines(keepends=True)
    last = max(i for i, line in enumerate(lines) if line.startswith("#include"))
    lines.insert(last + 1, "#undef GFX_TODO  // stub_marker_redefined\n#define GFX_TODO(name) ((void)0)\n")
    return "".join(lines)


def deleted(text):
    text = re.sub(r'^[ \t]*GFX_TODO\("[^"]*"\);[ \t]*\n', "", text, flags=re.M)
    text = MARKER.sub(";", text)  # one inside a statement (`if (...) GFX_TODO(...);`)
    assert not MARKER.search(COMMENT.sub("", text))
    return text


def write(out, lab, name, text):
    to = out / lab / name
    to.parent.mkdir(parents=True, exist_ok=True)
    to.write_text(text)


def main(argv):
    mode = argv[1]
    if mode in ("marker_redefined", "marker_deleted"):
        labs, out = pathlib.Path(argv[2]), pathlib.Path(argv[3])
        change = redefined if mode == "marker_redefined" else deleted
        for lab, name, text in student_files(labs):
            write(out, lab, name, change(text))
    elif mode == "partial":
        labs, solutions, lab, done, out = (pathlib.Path(argv[2]), pathlib.Path(argv[3]), argv[4], argv[5],
                                           pathlib.Path(argv[6]))
        for stub_lab, name, text in student_files(labs):
            if stub_lab != lab:
                continue
            if name == done:
                write(out, lab, name, (solutions / lab / name).read_text())
                print("\n".join(sorted(set(MARKER.findall(COMMENT.sub("", text))))))
            else:
                write(out, lab, name, deleted(text))
    else:
        sys.exit(f"stub_fixtures.py: unknown mode {mode}")


if __name__ == "__main__":
    main(sys.argv)
