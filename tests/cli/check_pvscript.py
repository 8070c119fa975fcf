#!/usr/bin/env python3
"""Checks a pvpython script written by `tfstudio export-paraview` against one written for a
plain name: Python's own parser reads it, it holds exactly the statements of the plain one
(the same tree once constants are blanked), and its SOURCE literal is the file name's
bytes (os.fsdecode). Usage: check_pvscript.py SCRIPT PLAIN_SCRIPT VOLUME_PATH_HEX"""
import ast
import os
import sys


def shape(tree):
    # Constants blanked and lists of constants emptied: what stays is the code itself.
    class Blank(ast.NodeTransformer):
        def visit_Constant(self, node):
            return ast.copy_location(ast.Constant(value=type(node.value).__name__), node)

        def visit_List(self, node):
            if all(isinstance(e, (ast.Constant, ast.UnaryOp)) for e in node.elts):
                return ast.copy_location(ast.List(elts=[], ctx=node.ctx), node)
            return self.generic_visit(node)
    return ast.dump(Blank().visit(tree), include_attributes=False)


def main():
    script, plain, path_hex = sys.argv[1], sys.argv[2], sys.argv[3]
    text = open(script, "rb").read()
    try:
        text.decode("ascii")
    except UnicodeDecodeError:
        print(f"{script}: not pure ASCII")
        return 1
    tree = ast.parse(text, script)
    base = ast.parse(open(plain, "rb").read(), plain)
    if shape(ast.parse(text, script)) != shape(base):
        print(f"{script}: its statements differ from the plain script's")
        return 1
    want = os.fsdecode(bytes.fromhex(path_hex))
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") == "SOURCE":
            if not isinstance(node.value, ast.Constant) or node.value.value != want:
                print(f"{script}: SOURCE is {ast.dump(node.value)}, expected {want!r}")
                return 1
            return 0
    print(f"{script}: no SOURCE")
    return 1


sys.exit(main())
