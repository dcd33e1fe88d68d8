#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks that every limit, default, range and tuned constant the docs state is the code's.

Usage: check_docs.py SOURCE_DIR CLI

Reads the tables of README.md and docs/*.md:
- a row with a cell `path:name` states, in the cell before it, the value that `name = VALUE`
  (or `name{VALUE}`) has in that source file;
- a row of a table with a "default" column that names an option (`--opt`) of the command its
  section's heading names (`smoothsketch mesh ...`, or `smoothsketch mesh` in the header) states
  that option's default (as `CLI COMMAND --help` shows it, or as SOURCES below assign it) and, in
  a "range" column, the range --help shows.
Exit 0 when everything matches, 1 with one line per mismatch.
"""
import pathlib
import re
import subprocess
import sys

# Defaults --help does not show, and where the code sets them.
SOURCES = {
    ("serve", "--port"): "apps/server/server.hpp:port",
    ("serve", "--host"): "apps/server/server.hpp:host",
    ("serve", "--max-body-mb"): "apps/server/main.cpp:max_body_mb",
    ("serve", "--max-concurrent"): "apps/server/server.hpp:max_concurrent",
    ("serve", "--time-limit"): "apps/server/api.hpp:time_limit_seconds",
    ("serve", "--max-resolution"): "apps/server/api.hpp:max_resolution",
}
COMMANDS = ("mesh", "complete", "eval", "render", "serve")
NUMBER = r"[-+]?(?:\d[\d']*\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"

root = pathlib.Path(sys.argv[1])
cli = sys.argv[2]
errors = []
checked = 0


def as_number(text):
    text = text.replace("\u202f", "").replace("\u2009", "").strip().strip("`")
    m = re.fullmatch(r"(" + NUMBER + r")(?:\s*(?:s|MiB|%|°))?", text.replace(" ", "")) or \
        re.fullmatch(r"(" + NUMBER + r")", text)
    return float(m.group(1).replace("'", "")) if m else None


def same(doc, code):
    a, b = as_number(doc), as_number(code)
    if a is not None and b is not None:
        return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))
    return doc.strip().strip("`") == code.strip().strip("`")


def code_value(ref):
    path, name = ref.split(":")
    text = (root / path).read_text()
    for m in re.finditer(r"\b" + re.escape(name) + r"\s*(?:=|\{)\s*(\"[^\"]*\"|" + NUMBER + ")", text):
        return m.group(1).strip('"')
    return None


help_cache = {}


def help_line(command, option):
    if command not in help_cache:
        run = subprocess.run([cli, command, "--help"], capture_output=True, text=True)
        help_cache[command] = run.stdout + run.stderr
    for line in help_cache[command].splitlines():
        if re.match(r"\s*(?:-\w,\s*)?" + re.escape(option) + r"\b", line):
            return line
    return None


def cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def check_file(path):
    global checked
    command = None
    header = None
    for number, line in enumerate(path.read_text().splitlines(), 1):
        where = f"{path.relative_to(root)}:{number}"
        if line.startswith("#"):
            m = re.search(r"smoothsketch (" + "|".join(COMMANDS) + r")\b", line)
            command = m.group(1) if m else None
            header = None
            continue
        if not line.startswith("|"):
            header = None
            continue
        row = cells(line)
        if header is None:
            header = [c.lower() for c in row]
            for c in row:
                m = re.search(r"smoothsketch (" + "|".join(COMMANDS) + r")\b", c)
                if m:
                    command = m.group(1)
            continue
        if set(line) <= set("|-: "):
            continue
        for i, cell in enumerate(row):
            m = re.fullmatch(r"`([\w./-]+\.(?:hpp|cpp)):(\w+)`", cell)
            if m and i > 0:
                checked += 1
                value = code_value(m.group(1) + ":" + m.group(2))
                if value is None:
                    errors.append(f"{where}: {m.group(2)} not assigned in {m.group(1)}")
                elif not same(row[i - 1], value):
                    errors.append(f"{where}: the docs say {row[i - 1]}, {m.group(1)} has {m.group(2)} = {value}")
        if "default" not in header or command is None:
            continue
        option = next((re.search(r"`(--[\w-]+)", c).group(1) for c in row if re.search(r"`(--[\w-]+)", c)), None)
        if option is None:
            continue
        default = row[header.index("default")]
        line_help = help_line(command, option)
        if line_help is None:
            errors.append(f"{where}: `smoothsketch {command} --help` has no {option}")
            continue
        if re.search(r"`[\w./-]+\.(?:hpp|cpp):\w+`", line):
            pass  # a library constant, checked above
        elif " " in default.strip().strip("`") and as_number(default) is None:
            pass  # prose ("next to the executable")
        else:
            checked += 1
            shown = re.search(r"\[([^\]\s]+)\]\s*(?:$|\s{2})", line_help) or re.search(r"=(\S+)", line_help)
            value = shown.group(1) if shown else None
            if value is None and (command, option) in SOURCES:
                value = code_value(SOURCES[(command, option)])
            if value is None:
                errors.append(f"{where}: cannot find the default of {command} {option} (add it to SOURCES)")
            elif not same(default, value):
                errors.append(f"{where}: {command} {option}: the docs say {default}, the code {value}")
        if "range" in header:
            stated = row[header.index("range")]
            shown = re.search(r"in \[(" + NUMBER + r") - (" + NUMBER + r")\]", line_help)
            if stated:
                checked += 1
                lo_hi = re.split(r"\s*[–-]\s*", stated)
                if not shown or len(lo_hi) != 2 or not (same(lo_hi[0], shown.group(1)) and same(lo_hi[1], shown.group(2))):
                    errors.append(f"{where}: {command} {option}: the docs say range {stated}, --help: {line_help.strip()}")
            elif shown:
                errors.append(f"{where}: {command} {option}: --help has range {shown.group(1)}–{shown.group(2)}, the docs none")


for doc in [root / "README.md", *sorted((root / "docs").glob("*.md"))]:
    check_file(doc)
for e in errors:
    print(e)
print(f"{checked} statements checked, {len(errors)} wrong")
sys.exit(1 if errors or checked == 0 else 0)
