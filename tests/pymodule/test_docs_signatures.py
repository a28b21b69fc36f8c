"""docs/python.md says what help() says: every signature in its "Functions" table (each code span
`pmvs.NAME(...)` there) has the parameters, defaults and keyword-only marker of the function's
own signature (pybind11's docstring line, or inspect.signature for pmvs.gym); and the Training
section's example runs."""
import inspect
import os
import re
import subprocess
import sys

import pytest

import pmvs
import pmvs.gym

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DOC = os.path.join(ROOT, "docs", "python.md")


def doc_text():
    with open(DOC) as f:
        return f.read()


def table_signatures():
    """Code spans `pmvs....(...)` in the Functions table's rows."""
    text = doc_text()
    table = text[text.index("## Functions"):]
    table = table[:table.index("\n\n", table.index("| call |"))]
    spans = []
    for line in table.splitlines():
        if line.startswith("| `pmvs."):
            spans += re.findall(r"`(pmvs\.[\w.]+\([^`]*\))`", line)
    return spans


def split_params(text):
    """'a, b=1, *, c=[]' -> ['a', 'b=1', '*', 'c=[]'] (no nesting in these signatures)."""
    return [p.strip() for p in text.split(",") if p.strip()] if text.strip() else []


def normal(param):
    return param.replace("'", '"').replace(" = ", "=")


def help_params(obj):
    """The parameters of obj as help() shows them, 'name' or 'name=default', without self."""
    written_in_python = inspect.isfunction(obj) or (
        isinstance(obj, type) and obj.__module__ == "pmvs.gym")
    if not written_in_python:  # pybind11's: the first line of the docstring
        doc = (obj.__init__ if isinstance(obj, type) else obj).__doc__.strip()
        first = doc.splitlines()[0]
        inner = first[first.index("(") + 1:first.rindex(")")]
        out = []
        for p in split_params(inner):
            if p.startswith("self"):
                continue
            name, _, rest = p.partition(":")
            default = rest.partition("=")[2].strip() if "=" in rest else None
            out.append(name.strip() if default is None else f"{name.strip()}={default}")
        return out
    sig = inspect.signature(obj)
    out, star = [], False
    for p in sig.parameters.values():
        if p.name == "self":
            continue
        if p.kind == p.KEYWORD_ONLY and not star:
            out.append("*")
            star = True
        out.append(p.name if p.default is p.empty else f"{p.name}={p.default!r}")
    return [normal(x) for x in out]


def resolve(dotted):
    obj = pmvs
    for part in dotted.split(".")[1:]:
        obj = getattr(obj, part)
    return obj


SPANS = table_signatures()


def test_the_table_has_the_signatures():
    names = {s[:s.index("(")] for s in SPANS}
    for want in ("pmvs.run", "pmvs.Session", "pmvs.Session.reset", "pmvs.Session.step",
                 "pmvs.gym.ServoEnv", "pmvs.gym.ServoEnv.reset", "pmvs.register_law", "pmvs.Command"):
        assert want in names


@pytest.mark.parametrize("span", SPANS)
def test_a_documented_signature_is_help(span):
    name = span[:span.index("(")]
    documented = [normal(p) for p in split_params(span[span.index("(") + 1:span.rindex(")")])]
    assert documented == [normal(p) for p in help_params(resolve(name))], name


def test_the_training_example_runs(tmp_path):
    text = doc_text()
    training = text[text.index("## Training"):]
    code = training[training.index("```python\n") + 10:]
    code = code[:code.index("```")]
    assert 25 <= len(code.splitlines()) <= 45
    (tmp_path / "example.py").write_text(code)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    p = subprocess.run([sys.executable, str(tmp_path / "example.py")], capture_output=True,
                       text=True, cwd=tmp_path, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert lines[1].startswith("random: ") and lines[2].startswith("proportional: ")
    # The proportional law gets nearer the goal than the random agent (the returns).
    assert float(lines[2].split()[3]) > float(lines[1].split()[3])
