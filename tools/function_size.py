#!/usr/bin/env python3
"""Fails when a C++ function in the given folders is longer than the limit.

    tools/function_size.py [--max-lines N] PATH...

A function is a brace block at namespace or class scope whose header ends
with a parameter list (and qualifiers, a trailing return type or a
constructor's initializers); its length is the lines from its opening brace
to its closing one. Lambdas and local classes count towards the function
that holds them. Comments, string and character literals (raw strings too)
and preprocessor lines are blanked first, so that their braces do not count.
A tiny parser, not a compiler: it knows C++ well enough for this tree, and
tests/function_size_test.sh shows that it finds a long function.
Exit 0: none too long; 1: some (listed as file:line: name N lines); 2: usage.
"""
import pathlib
import re
import sys

SOURCE_SUFFIXES = {".cpp", ".h", ".hpp", ".cc", ".cu", ".cuh"}


def blank_non_code(text):
    """The text with comments, literals and preprocessor lines as spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            # A preprocessor line, with its continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        if c == "\n":
            out.append(c)
            i += 1
            line_start = True
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        raw = re.match(r'(?:u8|u|U|L)?R"([^()\\\s]{0,16})\(', text[i:i + 24])
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            end = text.find(")" + raw.group(1) + '"', i + raw.end())
            j = n if end < 0 else end + len(raw.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        if c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
            continue
        out.append(c)
        i += 1
    return "".join(out)


FUNCTION_HEADER = re.compile(
    r"\)\s*(?:const|volatile|noexcept\s*(?:\([^()]*\))?|override|final|mutable|&&?|"
    r"->\s*[\w:<>,\s*&\[\]]+?|\s)*$|\)\s*:\s*[\w:]+\s*[({].*[)}]\s*$",
    re.S)
SCOPE_HEADER = re.compile(r"^(?:(?:template\s*<.*>\s*)?(?:class|struct|union)\b[^=]*|namespace\b.*|extern\s*$)$", re.S)
CONTROL = re.compile(r"^(?:if|for|while|switch|catch|do|else)\b")


def function_name(header):
    m = re.search(r"([~\w:]+(?:operator\s*[^\s(]+)?)\s*\((?:[^()]|\([^()]*\))*\)[^()]*$", header)
    return m.group(1) if m else header.strip().split("\n")[-1][:40]


def long_functions(text, max_lines):
    """(line, name, lines) of each function longer than max_lines."""
    code = blank_non_code(text)
    found = []
    # Each open brace: (kind, start line, name); kind "scope" (namespace,
    # class, file), "function" or "other" (initializers, enums, and
    # everything inside a function).
    stack = []
    header_start = 0
    line = 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c in ";{}":
            if c == "{":
                header = " ".join(code[header_start:i].split())
                in_scope = not stack or stack[-1][0] == "scope"
                if not in_scope:
                    kind = "other"
                elif SCOPE_HEADER.match(header) or header.startswith('extern'):
                    kind = "scope"
                elif FUNCTION_HEADER.search(header) and not CONTROL.match(header):
                    kind = "function"
                else:
                    kind = "other"
                stack.append((kind, line, function_name(header)))
            elif c == "}" and stack:
                kind, start, name = stack.pop()
                if kind == "function" and line - start + 1 > max_lines:
                    found.append((start, name, line - start + 1))
            header_start = i + 1
        elif c == ":" and stack and stack[-1][0] == "scope":
            # "public:" and friends end a header too.
            if re.search(r"\b(?:public|private|protected)\s*$", code[header_start:i]):
                header_start = i + 1
    return found


def main(argv):
    max_lines = 80
    paths = []
    args = iter(argv[1:])
    for a in args:
        if a == "--max-lines":
            max_lines = int(next(args, "0"))
        else:
            paths.append(pathlib.Path(a))
    if not paths or max_lines < 1:
        print(__doc__.strip().split("\n\n")[1], file=sys.stderr)
        return 2
    files = []
    for p in paths:
        if p.is_dir():
            files += sorted(f for f in p.rglob("*") if f.suffix in SOURCE_SUFFIXES)
        elif p.is_file():
            files.append(p)
        else:
            print(f"function_size.py: {p}: no such file or folder", file=sys.stderr)
            return 2
    too_long = 0
    for f in files:
        for start, name, lines in long_functions(f.read_text(errors="replace"), max_lines):
            print(f"{f}:{start}: {name} is {lines} lines (at most {max_lines})")
            too_long += 1
    return 1 if too_long else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
