#!/usr/bin/env python3
"""Student files build in place, and lab.toml is read as TOML.

  student_files_check.py in_place SOURCE_DIR BUILD_DIR SOLUTIONS_ROOT LAB...
      compile_commands.json compiles every student .c/.cc/.cpp file of each LAB
      from labs/LAB/FILE (and SOLUTIONS_ROOT/LAB/FILE where the solution
      variant is built), never from a copy in the build tree.
  student_files_check.py manifest_reader SOURCE_DIR
      cmake/gfx_manifest.py reads a multi-line student_files list, and names
      the file and the problem (exit 2) for bad TOML, a missing list and a
      path out of the lab's folder.
"""
import json
import pathlib
import subprocess
import sys
import tempfile
import tomllib


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def in_place(source, build, solutions, labs):
    commands = json.loads((build / "compile_commands.json").read_text())
    compiled = {pathlib.Path(c["directory"], c["file"]).resolve() for c in commands}
    copies = [f for f in compiled if build.resolve() in f.parents and "student" in str(f)]
    if copies:
        fail(f"student files compiled from copies in the build tree: {sorted(map(str, copies))}")
    checked = 0
    for lab in labs:
        manifest = tomllib.loads((source / "labs" / lab / "lab.toml").read_text())
        for name in manifest["student_files"]:
            if pathlib.Path(name).suffix not in (".c", ".cc", ".cpp"):
                continue
            wanted = [source / "labs" / lab / name]
            if (solutions / lab / name).exists():
                wanted.append(solutions / lab / name)
            for path in wanted:
                if path.resolve() not in compiled:
                    fail(f"{path} is not compiled in place (compile_commands.json has no entry for it)")
                checked += 1
    if checked == 0:
        fail(f"no student file checked for labs {labs}")
    print(f"{checked} student files compiled in place")


def manifest_reader(source):
    reader = source / "cmake" / "gfx_manifest.py"

    def read(text):
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp, "lab.toml")
            path.write_text(text)
            r = subprocess.run([sys.executable, reader, path], capture_output=True, text=True)
            return r.returncode, r.stdout, r.stderr.replace(str(path), "LAB_TOML")

    rc, out, err = read('lab = "x"\nstudent_files = [\n  "a.cpp",  # the task\n  "b.h",\n]\n[[case]]\nname = "x.a"\n')
    if rc != 0 or out != "a.cpp;b.h":
        fail(f"multi-line student_files read as {out!r} (exit {rc}, {err!r})")
    for text, problem in [('lab = "x"\nstudent_files = ["a.cpp"\n', "not valid TOML"),
                          ('lab = "x"\n', "student_files"),
                          ('student_files = []\n', "student_files"),
                          ('student_files = ["../other/a.cpp"]\n', "inside the lab's folder"),
                          ('student_files = ["a.cpp;b.cpp"]\n', "inside the lab's folder")]:
        rc, out, err = read(text)
        if rc != 2 or not err.startswith("LAB_TOML: ") or problem not in err or out:
            fail(f"{text!r}: exit {rc}, stdout {out!r}, stderr {err!r}; expected exit 2 naming the file and {problem!r}")
    print("gfx_manifest.py reads lab.toml as TOML")


def main():
    check, source = sys.argv[1], pathlib.Path(sys.argv[2])
    if check == "in_place":
        in_place(source, pathlib.Path(sys.argv[3]), pathlib.Path(sys.argv[4]), sys.argv[5:])
    elif check == "manifest_reader":
        manifest_reader(source)
    else:
        fail(f"unknown check {check}")


if __name__ == "__main__":
    main()
