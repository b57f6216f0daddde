"""The type stubs name everything the extension has, and everything has a docstring."""

import ast
import inspect
import pathlib

import zmpkit
from zmpkit import _zmpkit

STUB = pathlib.Path(zmpkit.__file__).with_name("_zmpkit.pyi")


def stub_names():
    tree = ast.parse(STUB.read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)} | {
                n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
    return top, members


def public(obj):
    return [n for n in dir(obj) if not n.startswith("_")]


def test_stubs_name_every_class_function_and_member():
    top, members = stub_names()
    assert set(public(_zmpkit)) == top
    for name in top:
        runtime = getattr(_zmpkit, name)
        if inspect.isclass(runtime) and name in members and not issubclass(runtime, BaseException):
            assert set(public(runtime)) == {m for m in members[name] if not m.startswith("_")}, name


def test_everything_has_a_docstring():
    missing = []
    for name in public(_zmpkit):
        runtime = getattr(_zmpkit, name)
        if not (runtime.__doc__ or "").strip():
            missing.append(name)
        if inspect.isclass(runtime) and not issubclass(runtime, BaseException):
            for member in public(runtime):
                if not (getattr(runtime, member).__doc__ or "").strip():
                    missing.append(f"{name}.{member}")
    assert not missing
    assert zmpkit.__doc__ and "docs/python.md" in zmpkit.__doc__
