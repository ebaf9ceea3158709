"""The type stub beside the module lists exactly the module's public API, and help() shows the
docstrings."""
import ast
import inspect
import os
import pydoc

import sculptkit


SOURCE_STUB = os.path.join(os.environ.get("SK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")),
                           "app", "python", "sculptkit", "__init__.pyi")


def stub_tree(path=None):
    """The stub the build wrote beside the module, or the one at `path`."""
    with open(path or os.path.join(os.path.dirname(sculptkit.__file__), "__init__.pyi")) as f:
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


def keyword_defaults(function):
    """{keyword: default} of a stub function."""
    args = function.args.args + function.args.kwonlyargs
    defaults = [None] * (len(function.args.args) - len(function.args.defaults)) + function.args.defaults
    defaults += function.args.kw_defaults
    return {a.arg: ast.literal_eval(d) for a, d in zip(args, defaults) if d is not None}


TABLES = {tool: {s["name"]: s["default"] for s in settings}
          for tool, settings in sculptkit.tool_settings().items()}
NOT_KEYWORDS = {"mask", "sculpts_per_solve"}  # mask=None is the array; no per-pass keyword


def table_keyword_defaults(tree):
    """{tool: {keyword: [default in each overload]}} of the stub functions built from a table."""
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    found = {}
    for class_name, method, tool in (("Bandage", "__init__", "bandage"), ("Relax", "relax", "relax"),
                                     ("TransferTarget", "transfer", "transfer")):
        functions = [n for n in classes[class_name].body
                     if isinstance(n, ast.FunctionDef) and n.name == method]
        assert functions, (class_name, method)
        for function in functions:  # every overload
            for name, value in keyword_defaults(function).items():
                if name in TABLES[tool] and name not in NOT_KEYWORDS:
                    found.setdefault(tool, {}).setdefault(name, []).append(value)
    return found


def test_stub_defaults_are_the_core_settings_tables():
    """Each tool keyword of the built stub has the default (and type) of the core's settings
    table, which the module's keywords are built from; every table setting the module takes is there."""
    found = table_keyword_defaults(stub_tree())
    for tool, keywords in found.items():
        for name, values in keywords.items():
            expected = TABLES[tool][name]
            assert all((v, type(v)) == (expected, type(expected)) for v in values), (tool, name, values)
    assert set(found["bandage"]) == set(TABLES["bandage"])
    assert set(found["relax"]) == set(TABLES["relax"])
    assert set(found["transfer"]) == set(TABLES["transfer"]) - NOT_KEYWORDS


def test_source_stub_leaves_the_table_defaults_to_the_build():
    """The stub in the source tree writes no table default (`= ...`), so each is written once."""
    found = table_keyword_defaults(stub_tree(SOURCE_STUB))
    assert {tool: set(k) for tool, k in found.items()} == {
        "bandage": set(TABLES["bandage"]), "relax": set(TABLES["relax"]),
        "transfer": set(TABLES["transfer"]) - NOT_KEYWORDS}
    assert all(v is Ellipsis for keywords in found.values() for values in keywords.values() for v in values)


def test_module_docstrings_show_the_table_defaults():
    def keywords(tool):
        return ", ".join(f"{s['name']}={s['default']!r}" for s in sculptkit.tool_settings()[tool])
    assert f"Bandage(topology, rest, {keywords('bandage')})" in sculptkit.Bandage.__init__.__doc__
    assert f"relax(shape, weights, {keywords('relax')})" in sculptkit.Relax.relax.__doc__


def test_help_shows_docstrings():
    text = pydoc.render_doc(sculptkit.Bandage)
    assert "Sculpt Processing for Character Rigging" in text
    assert "solve(shape, weights)" in text and "Releases the GIL" in text
    assert "section 2" in pydoc.render_doc(sculptkit.TransferTarget)
    assert sculptkit.load.__doc__ and sculptkit.Relax.relax.__doc__
