"""The Python snippets of docs/using.md and of the package docstring run as written (from
a scratch folder holding the samples)."""
import os
import pathlib
import re

import somod

ROOT = pathlib.Path(__file__).resolve().parents[2]


def run_snippet(code, tmp_path, samples):
    (tmp_path / "samples").symlink_to(samples)
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        exec(compile(code, "snippet", "exec"), {})
    finally:
        os.chdir(cwd)


def test_using_md_python_snippet(tmp_path, samples, capsys):
    text = (ROOT / "docs" / "using.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) == 1
    run_snippet(blocks[0], tmp_path, samples)
    assert "behaviour open" in capsys.readouterr().out
    assert somod.load_object(tmp_path / "drawer.smobj").position("beside").capacity == 2


def test_package_docstring_snippets(tmp_path, samples, capsys):
    blocks = re.findall(r"::\n\n((?:    .*\n|\n)+)", somod.__doc__)
    assert len(blocks) == 2
    code = "\n".join(line[4:] for block in blocks for line in block.splitlines())
    run_snippet(code, tmp_path, samples)
    assert "completed" in capsys.readouterr().out
