#!/usr/bin/env python3
"""For each manual parameter name of `ludingcal params`, the files under src/ that spell it in a
string literal (a key or a message), as a C++ identifier (gamma_n is also the LawParams field),
and only in comments. Target: string literals in the table alone (docs/architecture.md).
    tools/count_parameter_names.py LUDINGCAL_BIN [SRC_DIR]"""
import pathlib, re, subprocess, sys

def names(exe):
    rows = [l for l in subprocess.run([exe, "params"], capture_output=True, text=True, check=True).stdout.splitlines()
            if l.startswith("| ") and not l.startswith("| contact key") and not l.startswith("|---")]
    return [r.split("|")[1].split(" or ")[0].strip() for r in rows]

def split(text):
    """(strings, identifiers, comments) of a C++ file."""
    code, strings, comments, i, n = [], [], [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i); j = n if j < 0 else j
            comments.append(text[i:j]); i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i); j = n if j < 0 else j + 2
            comments.append(text[i:j]); i = j
        elif text[i] == '"' or (text.startswith('R"(', i)):
            if text.startswith('R"(', i):
                j = text.find(')"', i); j = n if j < 0 else j + 2
            else:
                j = i + 1
                while j < n and text[j] != '"':
                    j += 2 if text[j] == "\\" else 1
                j += 1
            strings.append(text[i:j]); code.append(" "); i = j
        else:
            code.append(text[i]); i += 1
    return "\n".join(strings), "".join(code), "\n".join(comments)

exe = sys.argv[1]
src = pathlib.Path(sys.argv[2] if len(sys.argv) > 2 else "src")
files = sorted(p for p in src.rglob("*") if p.suffix in (".cpp", ".hpp"))
parts = {p: split(p.read_text()) for p in files}
print("| manual name | files with it in a string | which | as an identifier | in comments only |")
print("|---|---|---|---|---|")
for name in names(exe):
    word = re.compile(r"(?<![A-Za-z0-9_])" + re.escape(name) + r"(?![A-Za-z0-9_])")
    has = lambda p, k: bool(word.search(parts[p][k]))
    in_strings = [str(p.relative_to(src)) for p in files if has(p, 0)]
    as_identifier = [p for p in files if has(p, 1)]
    in_comments = [p for p in files if has(p, 2) and not has(p, 0) and not has(p, 1)]
    print(f"| {name} | {len(in_strings)} | {', '.join(in_strings)} | {len(as_identifier)} | {len(in_comments)} |")
