"""The module describes itself truly: every function and method has a named signature (inspect.signature) and a
docstring that names each parameter, and the type stubs shipped in the package (adhroll/__init__.pyi,
adhroll/si.pyi) list exactly the module's names, parameters, defaults, properties and base classes.

Nothing here lists the API: both sides are read (the stubs with ast, the module with inspect), so a function
added to the module without its stub, or a stub without its function, fails by name."""
import ast
import inspect
import pathlib
import re

import pytest

import adhroll
from adhroll import si

PACKAGE = pathlib.Path(adhroll.__file__).parent
MODULES = {"adhroll": (adhroll, PACKAGE / "__init__.pyi"), "adhroll.si": (si, PACKAGE / "si.pyi")}


# --- the module's side ------------------------------------------------------------------------------------

def public_names(module):
    return [n for n in module.__all__ if n != "__version__" and not inspect.ismodule(getattr(module, n))]


def members(cls):
    """{name: "property" | function} of a class's own public members, __init__ included when it has one."""
    out = {}
    for name, value in vars(cls).items():
        if isinstance(value, property):
            out[name] = "property"
        elif not name.startswith("_") and callable(getattr(cls, name)):
            out[name] = getattr(cls, name)
    if "__init__" in vars(cls) and not isinstance(vars(cls)["__init__"], type(object.__init__)):
        try:
            inspect.signature(cls)
            out["__init__"] = cls
        except ValueError:  # pybind11's "no constructor" placeholder: a class made by a factory (Asperity)
            pass
    return out


def every_function():
    """(qualified name, function) of every function and method of the module."""
    for mname, (module, _) in MODULES.items():
        for name in public_names(module):
            obj = getattr(module, name)
            if inspect.isclass(obj):
                if issubclass(obj, BaseException):
                    continue
                for m, f in members(obj).items():
                    if f != "property":
                        yield f"{mname}.{name}.{m}", (getattr(obj, "__init__") if m == "__init__" else f)
            elif callable(obj):
                yield f"{mname}.{name}", obj


def params(sig, drop_self=False):
    """[(name, kind, default)] of an inspect.Signature."""
    ps = list(sig.parameters.values())
    if drop_self and ps and ps[0].name == "self":
        ps = ps[1:]
    return [(p.name, p.kind, p.default) for p in ps]


# --- the stubs' side --------------------------------------------------------------------------------------

EMPTY = inspect.Parameter.empty


def stub_params(fn):
    """[(name, kind, default)] of a stub's def; a default written ... counts as unknown (None here)."""
    a = fn.args
    literal = lambda d: None if isinstance(d, ast.Constant) and d.value is Ellipsis else ast.literal_eval(d)
    positional = a.posonlyargs + a.args
    defaults = [EMPTY] * (len(positional) - len(a.defaults)) + [literal(d) for d in a.defaults]
    kinds = [inspect.Parameter.POSITIONAL_ONLY] * len(a.posonlyargs) + [inspect.Parameter.POSITIONAL_OR_KEYWORD] * len(a.args)
    out = [(p.arg, k, d) for p, k, d in zip(positional, kinds, defaults)]
    if a.vararg:
        out.append((a.vararg.arg, inspect.Parameter.VAR_POSITIONAL, EMPTY))
    out += [(p.arg, inspect.Parameter.KEYWORD_ONLY, EMPTY if d is None else literal(d))
            for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        out.append((a.kwarg.arg, inspect.Parameter.VAR_KEYWORD, EMPTY))
    return out


def is_property(fn):
    return any(isinstance(d, ast.Name) and d.id == "property" for d in fn.decorator_list)


def stub_members(body):
    """{name: "property" | [defs]} of a module's or class's body (overloads collected)."""
    out = {}
    for node in body:
        if isinstance(node, ast.FunctionDef):
            if is_property(node):
                out[node.name] = "property"
            else:
                out.setdefault(node.name, []).append(node)
        elif isinstance(node, ast.ClassDef):
            out[node.name] = node
        elif isinstance(node, (ast.AnnAssign, ast.Assign)):
            target = node.target if isinstance(node, ast.AnnAssign) else node.targets[0]
            out[target.id] = node
    return {k: v for k, v in out.items() if not k.startswith("_")}


def stub(mname):
    return stub_members(ast.parse(MODULES[mname][1].read_text()).body)


# --- the checks -------------------------------------------------------------------------------------------

FUNCTIONS = list(every_function())


def test_the_package_ships_its_stubs_and_py_typed():
    for _, path in MODULES.values():
        assert path.is_file(), path
    assert (PACKAGE / "py.typed").is_file()


@pytest.mark.parametrize("qualname, fn", FUNCTIONS, ids=[q for q, _ in FUNCTIONS])
def test_every_function_has_a_named_signature_and_a_docstring_naming_its_parameters(qualname, fn):
    sig = inspect.signature(fn)  # raises ValueError when there is none
    names = [n for n, _, _ in params(sig, drop_self=True)]
    assert not [n for n in names if re.fullmatch(r"arg\d+", n)], f"{qualname}: unnamed parameters {names}"
    doc = inspect.getdoc(fn) if not inspect.isclass(fn) else inspect.getdoc(fn.__init__)
    assert doc, f"{qualname} has no docstring"
    for n in names:
        assert re.search(rf"\b{n}\b", doc), f"{qualname}: the docstring does not name the parameter {n!r}"


def test_every_property_has_a_docstring():
    for mname, (module, _) in MODULES.items():
        for name in public_names(module):
            cls = getattr(module, name)
            if inspect.isclass(cls):
                for m, kind in members(cls).items():
                    if kind == "property":
                        assert inspect.getdoc(vars(cls)[m]), f"{mname}.{name}.{m} has no docstring"


@pytest.mark.parametrize("mname", MODULES)
def test_the_stub_has_exactly_the_modules_public_names(mname):
    module, _ = MODULES[mname]
    names = set(public_names(module))
    in_stub = {n for n, v in stub(mname).items() if not isinstance(v, ast.AnnAssign)}
    assert names - in_stub == set(), "in the module, not in the stub"
    assert in_stub - names == set(), "in the stub, not in the module (or not in its __all__)"


def class_pairs():
    for mname, (module, _) in MODULES.items():
        for name, node in stub(mname).items():
            if isinstance(node, ast.ClassDef):
                yield f"{mname}.{name}", getattr(module, name), node


CLASSES = list(class_pairs())


@pytest.mark.parametrize("qualname, cls, node", CLASSES, ids=[q for q, _, _ in CLASSES])
def test_each_stub_class_has_the_classes_bases_members_and_signatures(qualname, cls, node):
    assert [b.id for b in node.bases] == [b.__name__ for b in cls.__bases__ if b.__name__ != "pybind11_object"]
    if issubclass(cls, BaseException):
        return
    runtime, stubbed = members(cls), stub_members(node.body)
    stubbed.update({n: v for n, v in ((x.name, x) for x in node.body if isinstance(x, ast.FunctionDef))
                    if n == "__init__"})
    assert set(runtime) - set(stubbed) == set(), "in the class, not in its stub"
    assert set(stubbed) - set(runtime) == set(), "in the stub, not in the class"
    for name, kind in runtime.items():
        if kind == "property":
            assert stubbed[name] == "property", f"{name} is a property"
            continue
        assert stubbed[name] != "property", f"{name} is a method"
        sig = params(inspect.signature(cls), drop_self=False) if name == "__init__" else params(inspect.signature(kind))
        for fn in stubbed[name] if isinstance(stubbed[name], list) else [stubbed[name]]:
            want = stub_params(fn)[1:] if name == "__init__" else stub_params(fn)
            assert [(n, k) for n, k, _ in want] == [(n, k) for n, k, _ in sig], f"{name}: parameters"
            assert [d for _, _, d in want] == [d for _, _, d in sig], f"{name}: defaults"


@pytest.mark.parametrize("mname", MODULES)
def test_each_stub_function_has_the_functions_signature(mname):
    module, _ = MODULES[mname]
    for name, defs in stub(mname).items():
        if isinstance(defs, list):
            sig = params(inspect.signature(getattr(module, name)))
            for fn in defs:
                assert stub_params(fn) == sig, f"{mname}.{name}"
