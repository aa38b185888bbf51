"""The type stubs (_native.pyi) match the compiled module: every public function and method
is stubbed with the same parameter names, order and defaults (so a keyword added to a
method, e.g. a new CLI option, fails here until the stub has it too)."""

import ast
import inspect
import pathlib

import pytest

import tirevib
from tirevib import _native

STUB = pathlib.Path(tirevib.__file__).with_name("_native.pyi")
CLASSES = ["Tyre", "Ring", "Shell", "Belt", "Rolling"]


def stub_tree():
    assert STUB.exists(), f"{STUB} is not installed with the package"
    return ast.parse(STUB.read_text())


def stub_params(fn: ast.FunctionDef):
    """(name, default) of each parameter after self/cls; default None when absent."""
    args = fn.args.args
    if args and args[0].arg in ("self", "cls"):
        args = args[1:]
    defaults = [None] * (len(args) - len(fn.args.defaults)) + [ast.literal_eval(d) for d in fn.args.defaults]
    return [(a.arg, d) for a, d in zip(args, defaults)]


def runtime_params(obj):
    sig = inspect.signature(obj)
    out = []
    for p in sig.parameters.values():
        if p.name in ("self", "cls"):
            continue
        out.append((p.name, None if p.default is inspect.Parameter.empty else p.default))
    return out


def stubbed_members():
    tree = stub_tree()
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    return classes, functions


def test_py_typed_is_installed():
    assert STUB.with_name("py.typed").exists()


@pytest.mark.parametrize("cls", CLASSES)
def test_class_methods_match_stub(cls):
    classes, _ = stubbed_members()
    assert cls in classes, f"class {cls} missing from {STUB.name}"
    stub = {n.name: n for n in classes[cls].body if isinstance(n, ast.FunctionDef)}
    runtime = getattr(_native, cls)
    public = [k for k in vars(runtime) if not k.startswith("_")]
    missing = sorted(set(public) - set(stub))
    assert not missing, f"{cls}: not in the stub: {missing}"
    for name in public:
        member = inspect.getattr_static(runtime, name)
        fn = stub[name]
        is_property = any(isinstance(d, ast.Name) and d.id == "property" for d in fn.decorator_list)
        if inspect.isdatadescriptor(member):
            assert is_property, f"{cls}.{name} is a property at run time"
            continue
        assert not is_property, f"{cls}.{name} is a method at run time"
        assert stub_params(fn) == runtime_params(getattr(runtime, name)), f"{cls}.{name}"


def test_module_functions_match_stub():
    _, functions = stubbed_members()
    for name in ["presets", "preset_toml", "report", "version"]:
        assert name in functions, name
        assert stub_params(functions[name]) == runtime_params(getattr(_native, name)), name


# Methods that are no model computation of their own (a tyre-file view; a file writer of `mobility`).
NO_EQUATION = {"Belt.params", "Belt.mobility_uff58"}


@pytest.mark.parametrize("cls", ["Ring", "Shell", "Belt", "Rolling"])
def test_docstrings_name_the_command_and_paper_equations(cls):
    import re

    runtime = getattr(_native, cls)
    for name in [k for k in vars(runtime) if not k.startswith("_")]:
        doc = " ".join((getattr(runtime, name).__doc__ or "").split())
        if f"{cls}.{name}" in NO_EQUATION:
            assert doc.strip(), f"{cls}.{name} has no docstring"
            continue
        assert f"`tirevib {cls.lower()} " in doc, f"{cls}.{name}: the docstring does not name its command"
        assert re.search(r"Eqs? ?\(?\d|Section \d|Remark \d", doc), f"{cls}.{name}: no paper equation named"
