#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Banned-constructs check over the core (TFLite Micro's check_contents, in our house rules).

Comments and string literals are blanked first, so prose may say "new" or "malloc"; placement
new (`new (ptr) T`) is allowed because it does not allocate. Usage:
    banned_constructs.py PATH...     files or folders; exit 1 and one line per finding
"""
import os
import re
import sys

SOURCE_EXT = (".cpp", ".hpp", ".h", ".cc")

RULES = [
    (re.compile(r"(?<!<)\bnew\b(?!\s*[(>])"), "heap allocation with new"),
    (re.compile(r"\b(malloc|calloc|realloc|aligned_alloc|posix_memalign|strdup)\s*\("), "C heap call"),
    (re.compile(r"(?<![\w.>])free\s*\("), "C heap call free()"),
    (re.compile(r"\bstd::(vector|string|function|shared_ptr|unique_ptr|make_shared|make_unique|map|"
                r"unordered_map|set|unordered_set|list|deque|basic_string|ostringstream|stringstream)\b"),
     "allocating standard container or wrapper"),
    (re.compile(r"\b(throw|try|catch)\b"), "exceptions are off in the core"),
    (re.compile(r"\b(dynamic_cast|typeid)\b"), "RTTI is off in the core"),
    (re.compile(r"#\s*include\s*[<\"](opencv2?|openvino|inference_engine|ngraph)[/.>]"), "OpenCV/OpenVINO header"),
    (re.compile(r"#\s*include\s*<(termios\.h|unistd\.h|pthread\.h|fcntl\.h|poll\.h|dlfcn\.h|sched\.h|"
                r"signal\.h|csignal|sys/[^>]+|linux/[^>]+|netinet/[^>]+|arpa/[^>]+)>"), "POSIX header"),
    (re.compile(r"#\s*include\s*<(vector|string|map|unordered_map|set|list|deque|functional|memory|"
                r"iostream|sstream|fstream|thread|mutex|regex)>"), "allocating standard header"),
]

_TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)


def blank(match):
    return re.sub(r"[^\n]", " ", match.group(0))


def strip(text):
    # Keep #include "..." intact: the header name is what the include rules look at.
    def repl(m):
        start = m.start()
        line_start = text.rfind("\n", 0, start) + 1
        if re.match(r"\s*#\s*include\s*$", text[line_start:start]):
            return m.group(0)
        return blank(m)
    return _TOKEN.sub(repl, text)


def scan_file(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip(f.read())
    findings = []
    for lineno, line in enumerate(text.splitlines(), 1):
        for rule, why in RULES:
            if rule.search(line):
                findings.append(f"{path}:{lineno}: {why}: {line.strip()}")
    return findings


def files_under(paths):
    for p in paths:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                for n in sorted(names):
                    if n.endswith(SOURCE_EXT):
                        yield os.path.join(root, n)
        elif p.endswith(SOURCE_EXT):
            yield p


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    findings = []
    count = 0
    for path in files_under(argv[1:]):
        count += 1
        findings.extend(scan_file(path))
    for line in findings:
        print(line)
    print(f"banned-constructs: {count} files, {len(findings)} findings")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
