"""The README fits on a screen and its example runs; the docs' guides document every option and the API."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
#: The pages where the command line and the Python API are explained in prose (the reference pages are
#: generated from the parser and the docstrings, so they hold every option by construction).
GUIDES = sorted((ROOT / "docs" / "guide").glob("*.md")) + sorted((ROOT / "docs" / "how-to").glob("*.md"))


def test_readme_starts_with_the_two_commands_and_fits_on_a_screen():
    text = README.read_text()
    lines = text.splitlines()
    assert len(lines) <= 150, f"README is {len(lines)} lines; keep it short, the rest belongs in docs/"
    first_block = re.search(r"```bash\n(.*?)```", text, flags=re.S).group(1)
    assert first_block.splitlines()[0].startswith("./run demo") and first_block.splitlines()[1].startswith("./run test")
    assert "./run docs" in text
    for link in re.findall(r"\]\((docs/[^)#]+)", text):  # every page and picture it points to exists
        assert (ROOT / link).exists(), link


def test_readme_python_example_runs(tmp_path, monkeypatch, capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)
    assert blocks, "README has no python example"
    monkeypatch.chdir(tmp_path)
    exec(compile(blocks[0], "README.md", "exec"), {})
    assert (tmp_path / "cup.ply").stat().st_size > 0
    out = capsys.readouterr().out.split()
    got, want = float(out[0]), float(out[1])
    assert abs(got - want) / want < 0.01


def _guides_text() -> str:
    return "\n\n".join(p.read_text() for p in GUIDES)


def test_the_guides_document_every_option_of_every_command():
    """Each subcommand's options appear in the guides next to the command's name (in its usage or its text)."""
    import argparse

    from vesselcgal.cli import COMMANDS, build_parser

    text = _guides_text()
    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    missing = []
    for name in COMMANDS:
        # The guides' lines that mention the command, and the paragraph or block each starts.
        blocks = [b for b in re.split(r"\n\s*\n", text) if f"vesselcgal {name}" in b or f"`{name}" in b]
        near = "\n".join(blocks)
        for action in sub.choices[name]._actions:
            for opt in action.option_strings:
                if opt.startswith("--") and opt != "--help" and opt not in near:
                    missing.append(f"{name} {opt}")
    assert not missing, f"options the guides do not document: {', '.join(missing)}"


def test_the_python_guide_signatures_match_the_code():
    import dataclasses
    import inspect

    import vesselcgal
    from vesselcgal.prepare import ScanSplit

    text = " ".join((ROOT / "docs" / "guide" / "python.md").read_text().split())
    for name, p in inspect.signature(vesselcgal.reconstruct).parameters.items():
        written = name if p.default is inspect.Parameter.empty else f"{name}="
        assert written in text, f"reconstruct's {name} is not in the guide's signature"
        if isinstance(p.default, (str, bool, int)) or p.default is None:
            shown = f'"{p.default}"' if isinstance(p.default, str) else repr(p.default)
            assert f"{name}={shown}" in text, f"docs/guide/python.md: reconstruct's {name} defaults to {shown}"
    for field in dataclasses.fields(ScanSplit):  # cut_interior's result
        assert f"`.{field.name}`" in text, f"docs/guide/python.md does not name cut_interior's .{field.name}"
