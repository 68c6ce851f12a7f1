#!/usr/bin/env python3
"""What a student release (gfx-grade release) holds, read from the outside.

  release_check.py SOURCE RELEASE

Fails (exit 1, one line per finding) where the release holds
- a file of solutions/, or of the labs' own tests (tests/<lab>_*test.cpp,
  which link and hold solution code), byte for byte;
- a function body of those files (normalized: comments and whitespace
  removed), other than those the labs' given files, the framework or the
  grader hold too (a student file is the solution with its TODOs not done:
  its given helpers are shared);
- a hidden case (labs/<lab>/hidden.toml): the file, its golden image, its
  name, or its parameters written as `key = value` where no visible case of
  the lab uses that value for that key (two of them, or its one, in its lab's
  handout or manifest; all of them, at least two, in tests/ or docs/);
- a handout (labs/<lab>/README.md) image, or any relative link of a Markdown
  file (handouts, docs, READMEs), that does not resolve inside the release;
and where the released manifests are not the repository's lab.toml files, or
the students' workflow (.github/workflows/grade.yml) is missing or not the
linted tools/ci/student-workflow.yml byte for byte.
"""
import hashlib
import pathlib
import re
import sys
import tomllib

TEXT_SUFFIXES = {".cpp", ".h", ".hpp", ".cu", ".cuh", ".c", ".py", ".sh", ".cmake", ".txt", ".md", ".toml",
                 ".json", ".yml", ".yaml", ".html", ".in", ""}
MIN_BODY = 80  # normalized characters: shorter bodies ({ return std::isfinite(v.x) && ...; }) are everyone's


def normalize(code):
    code = re.sub(r"//[^\n]*", "", code)
    code = re.sub(r"/\*.*?\*/", "", code, flags=re.S)
    return re.sub(r"\s+", "", code)


def bodies(code):
    """Hashes of every brace block that follows a `)` (a function's body, a
    lambda's, a loop's), normalized, at least MIN_BODY long."""
    code = normalize(code)
    out, stack = set(), []
    for i, ch in enumerate(code):
        if ch == "{":
            before = code[max(0, i - 12):i]
            stack.append((i, before.endswith(")") or re.search(r"\)(const|noexcept|override|mutable)+$", before)))
        elif ch == "}" and stack:
            start, is_body = stack.pop()
            if is_body and i - start + 1 >= MIN_BODY:
                out.add(hashlib.sha256(code[start:i + 1].encode()).hexdigest())
    return out


def text_of(p):
    try:
        return p.read_text()
    except (UnicodeDecodeError, OSError):
        return None


LINK = re.compile(r"(!?)\[[^\]]*\]\(([^)\s]+)[^)]*\)|<img[^>]*src=[\"']([^\"']+)[\"']|^ {0,3}\[[^\]]+\]:\s*(\S+)", re.M)


def links(markdown):
    """(image or link, target) of every Markdown and <img> link outside code."""
    markdown = re.sub(r"^ {0,3}(```|~~~).*?^ {0,3}\1", "", markdown, flags=re.S | re.M)
    markdown = re.sub(r"`[^`\n]*`", "", markdown)
    for bang, inline, img, ref in LINK.findall(markdown):
        yield ("image" if bang or img else "link"), inline or img or ref


def files(root):
    return sorted(p for p in root.rglob("*") if p.is_file())


def main(src, rel):
    problems = []
    labs = sorted(p.parent.name for p in (src / "labs").glob("*/lab.toml"))
    lab_test = re.compile(r"^(%s)(_[a-z0-9_]+)?_test\.cpp$" % "|".join(map(re.escape, labs)))
    secret = [p for p in files(src / "solutions")] + \
             [p for p in (src / "tests").glob("*_test.cpp") if lab_test.match(p.name)]
    assert secret, "no solutions and no lab tests to look for"
    given = set()  # what the release holds by design: the labs' given code, the framework, the grader
    for p in [*files(src / "labs"), *files(src / "framework"), *files(src / "grader")]:
        if p.suffix in {".cpp", ".h", ".cu", ".cuh"}:
            given |= bodies(p.read_text())
    secret_bodies, secret_hashes = {}, {}
    for p in secret:
        data = p.read_bytes()
        secret_hashes[hashlib.sha256(data).hexdigest()] = p.relative_to(src)
        if p.suffix in {".cpp", ".h", ".cu", ".cuh"}:
            for h in bodies(data.decode()) - given:
                secret_bodies[h] = p.relative_to(src)
    assert secret_bodies, "no function body of the solutions to look for"

    hidden = {}  # lab -> its hidden cases
    for lab in labs:
        h = src / "labs" / lab / "hidden.toml"
        hidden[lab] = tomllib.loads(h.read_text()).get("case", []) if h.exists() else []
        if (rel / "labs" / lab / "hidden.toml").exists():
            problems.append(f"labs/{lab}/hidden.toml released")
        released = rel / "labs" / lab / "lab.toml"
        if not released.exists() or released.read_bytes() != (src / "labs" / lab / "lab.toml").read_bytes():
            problems.append(f"labs/{lab}/lab.toml: not the repository's")
    # The students' workflow, where GitHub Actions runs it: tests/workflow.cmake
    # lints tools/ci/student-workflow.yml, so the release must hold that file.
    workflow = rel / ".github" / "workflows" / "grade.yml"
    if not workflow.is_file():
        problems.append(".github/workflows/grade.yml: missing (the students' workflow)")
    elif workflow.read_bytes() != (src / "tools" / "ci" / "student-workflow.yml").read_bytes():
        problems.append(".github/workflows/grade.yml: not tools/ci/student-workflow.yml")
    names = [c["name"] for cases in hidden.values() for c in cases]
    name_re = re.compile(r"(?<![\w.-])(%s)(?![\w-])" % "|".join(map(re.escape, names))) if names else None
    # A hidden case's parameters, where no visible case of its lab uses the
    # value for that key: leaked where its lab's prose (handout, manifest)
    # writes them (two of them, or its one, within a few lines), or the tests
    # or docs write two of them within a few lines, as
    # a comment once stated a hidden case's size, triangle count and seed.
    # Not the lab's code: a scene's defaults are its parameters' values.
    param_res = {}  # lab -> [(case, [regex per distinctive param])]
    for lab, cases in hidden.items():
        visible = tomllib.loads((src / "labs" / lab / "lab.toml").read_text()).get("case", [])
        seen = {(k, str(v)) for c in visible for k, v in c.get("params", {}).items()}
        for c in cases:
            pairs = [(k, v) for k, v in c.get("params", {}).items() if (k, str(v)) not in seen]
            if pairs:
                value = lambda v: re.escape(str(v).lower() if isinstance(v, bool) else str(v))
                param_res.setdefault(lab, []).append((c["name"], [
                    re.compile(r"\b%s\s*[=:]\s*\"?%s(?!\w|\.\d)" % (re.escape(k), value(v))) for k, v in pairs]))

    def leaks_params(r, text):
        top = r.parts[0]
        if top == "labs" and r.suffix in {".cpp", ".h", ".cu", ".cuh"}:
            return
        for lab, entries in param_res.items():
            if top == "labs" and r.parts[1] != lab or top not in {"labs", "tests", "docs"}:
                continue
            for case, res in entries:
                if len(res) < 2 and top != "labs":
                    continue  # one value alone (sigma = 1.5) is too common outside the lab
                hits = sorted(m.start() for pr in res for m in pr.finditer(text))
                # Outside the lab, all of them (slices = 24, stacks = 12 is a sphere too).
                need = min(2, len(res)) if top == "labs" else len(res)
                if any(hits[i + need - 1] - hits[i] < 300 for i in range(len(hits) - need + 1)):
                    yield case

    for p in files(rel):
        r = p.relative_to(rel)
        data = p.read_bytes()
        if hashlib.sha256(data).hexdigest() in secret_hashes:
            problems.append(f"{r}: a copy of {secret_hashes[hashlib.sha256(data).hexdigest()]}")
        text = text_of(p) if p.suffix in TEXT_SUFFIXES else None
        if text is None:
            if any(p.name.startswith(n + ".") for n in names):
                problems.append(f"{r}: a hidden case's file")
            continue
        if p.suffix in {".cpp", ".h", ".cu", ".cuh", ".md"}:
            for source in sorted({str(secret_bodies[h]) for h in bodies(text) & secret_bodies.keys()}):
                problems.append(f"{r}: holds a function body of {source}")
        if name_re and (m := name_re.search(text)):
            problems.append(f"{r}: names hidden case {m.group(1)}")
        for case in leaks_params(r, text):
            problems.append(f"{r}: states the parameters of hidden case {case}")

    for md in sorted(rel.rglob("*.md")):
        for kind, target in links(md.read_text()):
            if "://" in target or target.startswith(("#", "mailto:")):
                continue
            to = (md.parent / target.split("#")[0]).resolve()
            if not to.exists() or not to.is_relative_to(rel) or kind == "image" and not to.is_file():
                problems.append(f"{md.relative_to(rel)}: {kind} {target} is not in the release")

    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()))
