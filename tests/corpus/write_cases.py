#!/usr/bin/env python3
"""Writes the cases of a corpus file (tests/corpus/<format>/cases.yaml) into a folder, one file each,
named as in the corpus: `text` is the file's content, `bytes` (base64) a binary one. write_cases returns
each case's path and expected message.
    tests/corpus/write_cases.py CASES.yaml DIR"""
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
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    write_cases(sys.argv[1], sys.argv[2])
