#!/usr/bin/env python3
"""Prints the student files of a lab manifest (lab.toml) as a CMake list.

cmake/gfx_lab.cmake calls it at configure time: `gfx_manifest.py LAB_TOML`
prints `a.cpp;b.h` and exits 0, or prints one message naming the file and what
is wrong to stderr and exits 2. The manifest is read by tomllib (Python 3.11),
the same TOML that the framework's toml++ reads (framework/src/manifest.cpp).
"""
import sys
import tomllib


def fail(message):
    print(message, file=sys.stderr)
    sys.exit(2)


def main():
    if len(sys.argv) != 2:
        fail("usage: gfx_manifest.py LAB_TOML")
    path = sys.argv[1]
    try:
        with open(path, "rb") as f:
            manifest = tomllib.load(f)
    except OSError as e:
        fail(f"{path}: cannot be read ({e.strerror})")
    except tomllib.TOMLDecodeError as e:
        fail(f"{path}: not valid TOML ({e})")
    files = manifest.get("student_files")
    if not isinstance(files, list) or not files:
        fail(f"{path}: student_files must be a non-empty list of file names")
    for name in files:
        # A name is a path inside the lab's folder: it becomes a source path
        # and a CMake list item.
        if (not isinstance(name, str) or not name or name.startswith("/")
                or ".." in name.split("/") or any(c in name for c in ';\n"\\')):
            fail(f"{path}: student_files: {name!r} is not a file name inside the lab's folder")
    print(";".join(files), end="")


if __name__ == "__main__":
    main()
