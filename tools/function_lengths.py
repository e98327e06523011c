#!/usr/bin/env python3
"""Lists the functions of C++ files in the repository's GNU/deal.II layout
(clang-format) that are longer than a limit, longest first:
    tools/function_lengths.py [--limit N] FILE...
A function is a line '{' alone whose signature starts at the same
indentation just above it (a control block's brace is indented deeper than
its keyword); its length counts the lines from the signature to the
closing '}'. Rough, for the size targets of doc/architecture.md."""
import re
import sys

args = sys.argv[1:]
limit = 80
if args[:1] == ["--limit"]:
    limit = int(args[1])
    args = args[2:]
rows = []
for path in args:
    lines = open(path, encoding="utf-8", errors="replace").read().split("\n")
    for i, line in enumerate(lines):
        m = re.match(r"^( *)\{$", line)
        if not m:
            continue
        ind = len(m.group(1))
        j = i - 1
        while j >= 0 and (not lines[j].strip() or
                          len(lines[j]) - len(lines[j].lstrip()) > ind):
            j -= 1
        if j < 0 or len(lines[j]) - len(lines[j].lstrip()) != ind:
            continue
        # The signature may start a line or two above (return type).
        k = j
        while k > 0 and lines[k - 1].strip() and \
                len(lines[k - 1]) - len(lines[k - 1].lstrip()) == ind and \
                not lines[k - 1].rstrip().endswith((";", "}", "{")) and \
                not lines[k - 1].strip().startswith(("//", "#", "template")):
            k -= 1
        sig = " ".join(l.strip() for l in lines[k:i])
        if re.match(r"(class|struct|namespace|enum|union|extern)\b", sig) or \
                "(" not in sig or "=" in sig.split("(")[0]:
            continue
        end = i + 1
        while end < len(lines) and lines[end] != " " * ind + "}":
            end += 1
        n = end - k + 1
        if n > limit:
            name = re.search(r"([\w:~]+)\s*\(", sig)
            rows.append((n, f"{path}:{k + 1}", name.group(1) if name else sig))
for n, where, name in sorted(rows, reverse=True):
    print(f"{n:5d}  {where}  {name}")
