"""The README's Python example runs as written."""

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_python_example_runs(tmp_path, monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks, "README has no python example"
    monkeypatch.chdir(tmp_path)
    exec(compile(blocks[0], "README.md", "exec"), {})
    assert (tmp_path / "cup.ply").stat().st_size > 0
    out = capsys.readouterr().out.split()
    got, want = float(out[0]), float(out[1])
    assert abs(got - want) / want < 0.01


def test_readme_documents_every_option_of_every_command():
    """Each subcommand's options appear in the README next to the command's name (in its usage or its text)."""
    import argparse

    from vesselcgal.cli import COMMANDS, build_parser

    text = README.read_text()
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    missing = []
    for name in COMMANDS:
        # The README's lines that mention the command, and the paragraph or block each starts.
        blocks = [b for b in re.split(r"\n\s*\n", text) if f"vesselcgal {name}" in b or f"`{name}" in b]
        near = "\n".join(blocks)
        for action in sub.choices[name]._actions:
            for opt in action.option_strings:
                if opt.startswith("--") and opt != "--help" and opt not in near:
                    missing.append(f"{name} {opt}")
    assert not missing, f"options the README does not document: {', '.join(missing)}"


def test_readme_signatures_match_the_code():
    import dataclasses
    import inspect

    import vesselcgal
    from vesselcgal.prepare import ScanSplit

    text = " ".join(README.read_text().split())
    for name, p in inspect.signature(vesselcgal.reconstruct).parameters.items():
        written = name if p.default is inspect.Parameter.empty else f"{name}="
        assert written in text, f"reconstruct's {name} is not in the README's signature"
        if isinstance(p.default, (str, bool, int)) or p.default is None:
            shown = f'"{p.default}"' if isinstance(p.default, str) else repr(p.default)
            assert f"{name}={shown}" in text, f"README: reconstruct's {name} defaults to {shown}"
    for field in dataclasses.fields(ScanSplit):  # cut_interior's result
        assert f"`.{field.name}`" in text, f"README does not name cut_interior's .{field.name}"
