"""The type stub beside the module lists exactly the module's public API, and help() shows the
docstrings."""
import ast
import inspect
import os
import pydoc

import sculptkit


def stub_tree():
    path = os.path.join(os.path.dirname(sculptkit.__file__), "__init__.pyi")
    with open(path) as f:
        return ast.parse(f.read())


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_stub_names_match_the_module():
    tree = stub_tree()
    aliases = {"Positions", "Weights", "Indices"}
    top = {node.name for node in tree.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    module_names = public(n for n, v in vars(sculptkit).items() if not inspect.ismodule(v))
    assert top == module_names
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
            members |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
            actual = public(dir(getattr(sculptkit, node.name))) - public(dir(Exception))
            assert public(members) == actual, node.name
    assert aliases.isdisjoint(module_names)


def test_help_shows_docstrings():
    text = pydoc.render_doc(sculptkit.Bandage)
    assert "Sculpt Processing for Character Rigging" in text
    assert "solve(shape, weights)" in text and "Releases the GIL" in text
    assert "section 2" in pydoc.render_doc(sculptkit.TransferTarget)
    assert sculptkit.load.__doc__ and sculptkit.Relax.relax.__doc__
