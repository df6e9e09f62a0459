#!/usr/bin/env python3
"""Copies each example file into the README block that shows it (a block introduced by a line
`<!-- example: PATH -->`). ctest's readme_examples_match checks that they agree."""
import pathlib
import re

root = pathlib.Path(__file__).resolve().parent.parent
for readme in [root / "README.md"]:
    text = readme.read_text()
    pattern = re.compile(r"(<!-- example: (\S+) -->\n```[a-z]*\n)(.*?)(```\n)", re.S)
    text = pattern.sub(lambda m: m.group(1) + (root / m.group(2)).read_text() + m.group(4), text)
    readme.write_text(text)
