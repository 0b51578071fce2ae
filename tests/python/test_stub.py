"""The typing stub (python/apfstar/__init__.pyi, installed beside the module) names every public
function, class and attribute of the module, and every public one has a docstring."""
import ast
import inspect

import apfstar
from conftest import SOURCE_DIR


def stub_names():
    tree = ast.parse((SOURCE_DIR / "python" / "apfstar" / "__init__.pyi").read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {
                n.name if isinstance(n, ast.FunctionDef) else n.target.id
                for n in node.body
                if isinstance(n, (ast.FunctionDef, ast.AnnAssign))
            }
    return top, members


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_the_stub_covers_the_module():
    top, members = stub_names()
    assert set(apfstar.__all__) <= top | {"__version__"}
    for name in apfstar.__all__:
        obj = getattr(apfstar, name)
        if inspect.isclass(obj):
            missing = public(obj) - members[name]
            assert not missing, f"{name}: {missing} not in the stub"
            for attr in public(obj):
                assert getattr(obj, attr).__doc__, f"{name}.{attr} has no docstring"
        elif callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 40, f"{name} has no docstring"


def test_docstrings_say_units():
    for f, unit in [(apfstar.plan, "time_limit_s"), (apfstar.Robot.fk, "metres"), (apfstar.Scenario.clearance, "(m)"),
                    (apfstar.Robot.jacobian, "m/s"), (apfstar.Result.planning_time_s, "(s)")]:
        assert unit in f.__doc__, (f, f.__doc__)
