#!/usr/bin/env python3
"""Seeds for the expression-parser fuzzer: the expression strings of spec files.

Usage: python3 seed_expressions.py OUT_DIR SPEC...

Every scalar of every spec that is not a name or free text (name, title,
source, Phi, expect, keys) is written to OUT_DIR as one file named by its
SHA-1. Files that PyYAML cannot read (the syntax-error cases) contribute
their quoted strings.
"""

import hashlib
import os
import re
import sys

import yaml

TEXT_KEYS = {"name", "title", "source", "Phi", "expect"}


def scalars(node, key=None):
    if key in TEXT_KEYS:
        return
    if isinstance(node, dict):
        for k, v in node.items():
            yield from scalars(v, k)
    elif isinstance(node, list):
        for v in node:
            yield from scalars(v, key)
    elif isinstance(node, bool) or node is None:
        return
    else:
        yield str(node)


def expressions(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = f.read()
    try:
        return list(scalars(yaml.safe_load(text)))
    except yaml.YAMLError:
        return re.findall(r'"([^"\n]*)"', text)


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    seen = set()
    for path in sys.argv[2:]:
        try:
            exprs = expressions(path)
        except (OSError, RecursionError):
            continue
        for e in exprs:
            data = e.encode("utf-8")
            if not data or data in seen or len(data) > 4096:
                continue
            seen.add(data)
            with open(os.path.join(out, hashlib.sha1(data).hexdigest()), "wb") as f:
                f.write(data)
    print("%d expressions from %d files" % (len(seen), len(sys.argv) - 2))


if __name__ == "__main__":
    main()
