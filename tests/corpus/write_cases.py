#!/usr/bin/env python3
"""Writes the cases of a corpus file (tests/corpus/<format>/cases.yaml) into a folder, one file each,
named as in the corpus: `text` is the file's content, `bytes` (base64) a binary one. Returns, and prints
with --list, each case's path and expected message.
    tests/corpus/write_cases.py CASES.yaml DIR [--list]"""
import base64
import os
import sys

import yaml


def write_cases(cases_yaml, folder):
    with open(cases_yaml, encoding="utf-8") as f:
        cases = yaml.safe_load(f)["cases"]
    written = []
    for case in cases:
        content = base64.b64decode(case["bytes"]) if "bytes" in case else case["text"].encode()
        path = os.path.join(folder, case["file"])
        with open(path, "wb") as out:
            out.write(content)
        written.append((path, case["expected"]))
    return written


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    for path, expected in write_cases(sys.argv[1], sys.argv[2]):
        if "--list" in sys.argv:
            print(f"{path}\t{expected}")
