# docs/python.md's examples run, in order, in one namespace from the repository root.
import os
import re

import pytest


def test_python_md_examples(root, tmp_path):
    text = (root / "docs/python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 6
    namespace = {"__name__": "docs_python_md"}
    cwd = os.getcwd()
    os.chdir(root)
    try:
        for i, code in enumerate(blocks):
            try:
                exec(compile(code, f"docs/python.md block {i + 1}", "exec"), namespace)
            except Exception as e:  # name the block that failed
                pytest.fail(f"docs/python.md block {i + 1} failed: {e!r}\n{code}")
    finally:
        os.chdir(cwd)
