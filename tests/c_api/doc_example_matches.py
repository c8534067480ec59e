#!/usr/bin/python3
"""Passes when a ```c block of the page is exactly the example file, so the C example that
docs/blueprint.md shows is the one the tests compile and run.

  doc_example_matches.py PAGE.md EXAMPLE.c
"""
import pathlib, re, sys

page, example = (pathlib.Path(p) for p in sys.argv[1:3])
code = example.read_text()
blocks = re.findall(r"^```c\n(.*?)^```", page.read_text(), re.S | re.M)
if code in blocks:
    sys.exit(0)
print(f"{page.name} has no ```c block equal to {example.name} ({len(blocks)} c blocks); copy the file into the page")
sys.exit(1)
