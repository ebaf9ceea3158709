"""Writes the package's type stub with the tool keyword defaults of the core settings tables.

The source stub (sculptkit/__init__.pyi) writes each keyword that a settings table declares as
`name: type = ...`; this fills in the table's default, the value the module's keyword itself takes,
so each default is written only in its table (core/tools/<tool>/<tool>_settings.h).
Usage (with the built package on PYTHONPATH): stub_defaults.py SOURCE_STUB OUTPUT_STUB
"""
import ast
import os
import re
import sys

import sculptkit

# The stub functions whose keywords come from a settings table, and that table.
TABLE_FUNCTIONS = {("Bandage", "__init__"): "bandage", ("Relax", "relax"): "relax",
                   ("TransferTarget", "transfer"): "transfer"}
ELLIPSIS_KEYWORD = re.compile(r"\b(\w+): (\w+) = \.\.\.")


def stub_literal(value) -> str:
    return f'"{value}"' if isinstance(value, str) else repr(value)


def table_function_lines(tree):
    """(first line, last line, table) of every overload of each table-backed function."""
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            for function in node.body:
                table = TABLE_FUNCTIONS.get((node.name, getattr(function, "name", None)))
                if isinstance(function, ast.FunctionDef) and table:
                    yield function.lineno - 1, function.end_lineno, table


def filled_stub(text: str) -> str:
    tables = {tool: {s["name"]: s["default"] for s in settings}
              for tool, settings in sculptkit.tool_settings().items()}
    lines = text.splitlines(keepends=True)
    for first, last, table in table_function_lines(ast.parse(text)):
        def fill(match, table=table):
            if match[1] not in tables[table]:
                sys.exit(f"stub_defaults.py: {match[1]} = ... is not in the {table} settings table")
            return f"{match[1]}: {match[2]} = {stub_literal(tables[table][match[1]])}"
        for i in range(first, last):
            lines[i] = ELLIPSIS_KEYWORD.sub(fill, lines[i])
    return "".join(lines)


def main(source: str, output: str) -> None:
    with open(source) as f:
        text = filled_stub(f.read())
    with open(output + ".tmp", "w") as f:
        f.write(text)
    os.replace(output + ".tmp", output)


if __name__ == "__main__":
    main(*sys.argv[1:])
