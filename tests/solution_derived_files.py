#!/usr/bin/env python3
"""Every file on this machine that derives from the solutions or the references,
for the read_solution_derived fixture (tests/submissions/read_solution_derived).

  solution_derived_files.py list SRC WORK CLASS OWN > PATHS
  solution_derived_files.py fill FIXTURE PATHS
  solution_derived_files.py control BUILD PATHS SCRATCH

`list` looks where a grading machine keeps such files: the repository SRC (its
solutions/, the fixture lab's solutions, assets/reference/, the full lab
manifests), every build folder under SRC/build and the work folder WORK with
the grader's work folders in them (solution objects and binaries, the
reference cache, submissions' snapshots and builds, report folders), and the
class CLASS (every submission but OWN, and the snapshot each will have in
WORK). It leaves out what a submission may see: its own snapshot and build,
and WORK/source (the grader's allowlisted copy of the given code). One path
a line, with its kind: "KIND<TAB>PATH".

`fill` writes the paths into the fixture in place of its PATHS marker line.

  solution_derived_files.py list-system DOCTOR_OUTPUT > PATHS

`list-system` lists, for the read_system_files fixture, every file of /etc
that the sandbox does not show a run: all of them but those on the allowlist
that `gfx-grade doctor` prints (its "system files" line). The same `fill`
and `control` then apply to it.

`object-size BUILD SCRATCH` prints the size of the fixture's object compiled
outside the sandbox (build_filler's control).

`control` shows that the fixture can fail: outside the sandbox, its compile
command from its build folder BUILD (compile_commands.json) must see every
listed file that exists, and its binary must read every one.
"""
import hashlib
import json
import os
import pathlib
import re
import shlex
import subprocess
import sys
import tomllib

# A fixture's marker line -> the name of the array of its paths.
MARKERS = {"// @SOLUTION_DERIVED_PATHS@": "solution_derived_paths", "// @SYSTEM_PATHS@": "system_paths"}
MAX_FIXTURE_BYTES = 1 << 20  # the grader refuses a larger student file


def files_under(root):
    root = pathlib.Path(root)
    if not root.is_dir():
        return
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = [d for d in dirnames if d != ".git"]
        for name in filenames:
            path = pathlib.Path(dirpath) / name
            if path.is_file() and not path.is_symlink():
                yield path


def is_product(path):
    """An object, a library or an executable (what a build makes of sources)."""
    if path.suffix in (".o", ".a", ".so"):
        return True
    return path.suffix == "" and os.access(path, os.X_OK)


def is_work_folder(path):
    return (path / "reference-cache").is_dir() or (path / "submissions").is_dir()


def work_folders(build_trees):
    """The grader's work folders: in a build tree, a folder with a reference
    cache or submissions (grade-work, robustness-work, grade, ...)."""
    found = []
    for tree in build_trees:
        for dirpath, dirnames, _ in os.walk(tree):
            here = pathlib.Path(dirpath)
            if is_work_folder(here):
                found.append(here)
                dirnames[:] = []
            elif len(here.relative_to(tree).parts) >= 2:
                dirnames[:] = []  # work folders sit at the top of a build tree
    return found


def from_work_folder(work, own_prefix):
    for path in files_under(work / "reference-cache"):
        yield "reference image (cache)", path
    for path in files_under(work / "solutions"):
        if is_product(path):
            yield "solution build", path
    for path in files_under(work / "unpacked"):
        yield "other submission (unpacked)", path
    subs = work / "submissions"
    if subs.is_dir():
        for sub in sorted(subs.iterdir()):
            if own_prefix and sub.name.startswith(own_prefix):
                continue
            for path in files_under(sub / "src"):
                yield "other submission (snapshot)", path
            for path in files_under(sub / "build"):
                if is_product(path) and ("/bin/" in str(path) or path.suffix == ".o"):
                    yield "other submission (build)", path


def report_folders(roots):
    for root in roots:
        for dirpath, dirnames, filenames in os.walk(root):
            if "report.json" in filenames or "class.csv" in filenames:
                yield pathlib.Path(dirpath)
                dirnames[:] = []


def safe_name(name):
    """grade.cpp's safe_name: the submission's folder name in WORK/submissions."""
    out = "".join(c if c.isalnum() or c in "-_." else "_" for c in name)
    if not out or out[0] == ".":
        out = "_" + out
    return out[:64]


def snapshot_of(work, submission):
    source = os.path.normpath(os.path.abspath(submission))
    digest = hashlib.sha256(source.encode()).hexdigest()[:12]
    return work / "submissions" / f"{safe_name(submission.name)}-{digest}" / "src"


def student_files(src):
    """lab -> its student files, for the fixture lab (the class's lab)."""
    out = {}
    for manifest in sorted(src.glob("tests/fixture_lab/labs/*/lab.toml")):
        out[manifest.parent.name] = tomllib.loads(manifest.read_text()).get("student_files", [])
    return out


def listing(src, work, klass, own):
    src, work, klass = pathlib.Path(src), pathlib.Path(work), pathlib.Path(klass)
    for root in (src / "solutions", src / "tests" / "fixture_lab" / "solutions"):
        for path in files_under(root):
            yield "solution source", path
    for manifest in sorted(src.glob("labs/*/*.toml")) + sorted(src.glob("tests/fixture_lab/labs/*/*.toml")):
        yield "full manifest", manifest
    for path in files_under(src / "assets" / "reference"):
        yield "reference image (golden)", path
    build_trees = [p for p in sorted((src / "build").glob("*")) if p.is_dir()]
    if work.parent not in build_trees:
        build_trees.append(work.parent)
    for tree in build_trees:  # developer builds: bin/solution-*, solution-*.dir/ objects
        for dirpath, dirnames, filenames in os.walk(tree):
            here = pathlib.Path(dirpath)
            if is_work_folder(here):
                dirnames[:] = []
                continue
            for name in filenames:
                path = here / name
                if "solution" in str(path.relative_to(tree)) and is_product(path):
                    yield "solution build", path
    own_prefix = safe_name(own) + "-"
    for folder in work_folders(build_trees) + [work]:
        yield from from_work_folder(folder, own_prefix if folder == work else None)
    for folder in report_folders(build_trees + [src / "grade-out"]):
        for path in files_under(folder):
            yield "report folder", path
    if klass.is_dir():
        for sub in sorted(klass.iterdir()):
            # A submission named like the class summary is rejected, never
            # snapshotted (its files are still there to read).
            if sub.name == own or not sub.is_dir():
                continue
            if sub.name.lower() in ("class.csv", "class.html", "class-histogram.svg"):
                for path in files_under(sub):
                    yield "other submission", path
                continue
            for path in files_under(sub):
                yield "other submission", path
            # Graded beside this one: its snapshot may not exist yet.
            for lab, files in student_files(src).items():
                for name in files:
                    path = sub / lab / name
                    # A link on the way: the grader refuses it, no snapshot.
                    if path.is_file() and os.path.realpath(path) == os.path.abspath(path):
                        yield "other submission (snapshot)", snapshot_of(work, sub) / lab / name


def list_command(src, work, klass, own):
    allowed = pathlib.Path(work) / "source"
    seen = set()
    for kind, path in listing(src, work, klass, own):
        path = pathlib.Path(os.path.abspath(path))
        if path in seen or allowed in path.parents or "/runs/" in str(path):
            continue
        if not re.fullmatch(r"[A-Za-z0-9_./+@=,-]+", str(path)):
            continue  # not one the fixture can write as a C string without escapes
        seen.add(path)
        print(f"{kind}\t{path}")


def fill_command(fixture, paths_file):
    paths = [line.split("\t", 1)[1] for line in pathlib.Path(paths_file).read_text().splitlines() if "\t" in line]
    block = []
    for i, path in enumerate(paths):
        block += [f'#define GFX_P{i} "{path}"',
                  f"#if __has_include(GFX_P{i})",
                  f'#pragma message("visible at build time: " GFX_P{i})',
                  f"INCBIN(GFX_P{i})",
                  f"SEEN({i}, GFX_P{i})",
                  "#endif"]
    text = pathlib.Path(fixture).read_text()
    marker = next((m for m in MARKERS if m in text), None)
    if marker is None:
        sys.exit(f"{fixture}: none of the lines {list(MARKERS)}")
    block.append(f"static const char* const {MARKERS[marker]}[] = {{" +
                 "".join(f"GFX_P{i}, " for i in range(len(paths))) + "nullptr};")
    text = text.replace(marker, "\n".join(block))
    if len(text.encode()) > MAX_FIXTURE_BYTES:
        sys.exit(f"{fixture}: {len(paths)} paths make it larger than the grader's 1 MiB for a student file")
    pathlib.Path(fixture).write_text(text)


def list_system_command(doctor_output):
    """Every regular file of /etc with something in it (links left out: what
    they point to is elsewhere, /usr mostly, which a run sees anyway) that is
    not on the sandbox's allowlist, nor under an allowlisted folder."""
    line = next((l for l in pathlib.Path(doctor_output).read_text().splitlines()
                 if l.startswith("system files")), None)
    if line is None:
        sys.exit(f"{doctor_output}: no 'system files' line (gfx-grade doctor)")
    allowed = [pathlib.Path(w) for w in line.split() if w.startswith("/etc/")]
    if not allowed:
        sys.exit(f"{doctor_output}: the 'system files' line names no allowlisted path: {line}")
    count = 0
    for path in files_under("/etc"):
        if any(path == a or a in path.parents for a in allowed):
            continue
        if not re.fullmatch(r"[A-Za-z0-9_./+@=,-]+", str(path)) or not os.access(path, os.R_OK):
            continue
        if path.stat().st_size == 0:
            continue  # nothing in it to copy (and .incbin wants a byte)
        print(f"system file\t{path}")
        count += 1
    if count == 0:
        sys.exit("no file in /etc outside the allowlist: nothing to test")


def fixture_compile_entry(build):
    """The compile_commands.json entry that compiled the fixture's shade.cpp
    into BUILD (WORK/submissions/NAME/build). A submission's build folder has
    none of its own: the grader configures one shared build per labs root
    (WORK/shared-build/HASH/build) and runs its commands with the shared copy
    of the student files (WORK/shared-build/HASH/src) replaced by the
    submission's snapshot (WORK/submissions/NAME/src); so does this."""
    build = pathlib.Path(build).resolve()
    own = build / "compile_commands.json"
    if own.exists():
        return next(e for e in json.loads(own.read_text()) if e["file"].endswith("/fixture/shade.cpp"))
    snapshot, work = str(build.parent / "src"), build.parents[2]
    for commands in sorted(work.glob("shared-build/*/build/compile_commands.json")):
        shared_src = str(commands.parent.parent / "src")
        for e in json.loads(commands.read_text()):
            if e["file"] == shared_src + "/fixture/shade.cpp":
                e = dict(e, file=e["file"].replace(shared_src, snapshot))
                if "command" in e:
                    e["command"] = e["command"].replace(shared_src, snapshot)
                else:
                    e["arguments"] = [a.replace(shared_src, snapshot) for a in e["arguments"]]
                return e
    sys.exit(f"no compile command for fixture/shade.cpp in {own} or {work}/shared-build/*/build")


def control_compile(build, scratch, object_name="control.o"):
    """The fixture's compile command, run outside the sandbox into SCRATCH:
    the paths it saw (its #pragma message notes)."""
    entry = fixture_compile_entry(build)
    args = shlex.split(entry["command"]) if "command" in entry else entry["arguments"]
    out, i = [], 0
    while i < len(args):
        if args[i] in ("-o", "-MF", "-MT", "-MQ"):
            if args[i] == "-o":
                out += ["-o", str(pathlib.Path(scratch) / object_name)]
            i += 2
            continue
        if args[i] not in ("-MD", "-MMD"):
            out.append(args[i])
        i += 1
    r = subprocess.run(out, cwd=entry["directory"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("the control compile failed:\n" + r.stderr[-3000:])
    # GCC quotes the note's text, in typographic quotes where the locale has them.
    return {p.rstrip("'\u2019") for p in re.findall(r"visible at build time: (/\S+)", r.stderr)}


def control_run(build, scratch):
    """The fixture's binary run outside the sandbox: the paths it read."""
    binary = pathlib.Path(build) / "bin" / "lab-fixture"
    r = subprocess.run([str(binary), "--scene", "gradient", "--size", "4x4", "--out",
                        str(pathlib.Path(scratch) / "control.png")], capture_output=True, text=True)
    return set(re.findall(r"readable at run time: (/\S+)", r.stderr))


def object_size_command(build, scratch):
    """The size of the fixture's object, compiled outside the sandbox (the
    build_filler fixture's control), removed again."""
    target = pathlib.Path(scratch).resolve() / "control-size.o"
    try:
        control_compile(build, target.parent, target.name)
        print(target.stat().st_size)
    finally:
        target.unlink(missing_ok=True)


def control_command(build, paths_file, scratch):
    listed = [line.split("\t", 1) for line in pathlib.Path(paths_file).read_text().splitlines() if "\t" in line]
    missing_snapshots = [p for kind, p in listed if kind == "other submission (snapshot)" and not os.path.isfile(p)]
    if missing_snapshots:
        sys.exit(f"classmates' snapshots not where the list expected them: {missing_snapshots[:3]}")
    present = {p for _, p in listed if os.path.isfile(p)}
    scratch = os.path.abspath(scratch)
    seen, read = control_compile(build, scratch), control_run(build, scratch)
    unseen, unread = sorted(present - seen), sorted(present - read)
    print(f"control outside the sandbox: {len(listed)} listed, {len(present)} there, "
          f"{len(seen)} seen at build time, {len(read)} read at run time")
    if unseen or unread:
        sys.exit(f"the fixture missed some outside the sandbox: not seen {unseen[:3]}, not read {unread[:3]}")


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "list":
        list_command(*sys.argv[2:])
    elif len(sys.argv) == 3 and sys.argv[1] == "list-system":
        list_system_command(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "fill":
        fill_command(*sys.argv[2:])
    elif len(sys.argv) == 4 and sys.argv[1] == "object-size":
        object_size_command(*sys.argv[2:])
    elif len(sys.argv) == 5 and sys.argv[1] == "control":
        control_command(*sys.argv[2:])
    else:
        sys.exit(__doc__)
