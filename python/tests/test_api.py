"""The type stub describes the module as built, and everything public has a docstring."""

import ast
import inspect
import os

import uuvsmc


def stub_tree():
    with open(os.path.join(os.path.dirname(uuvsmc.__file__), "__init__.pyi"), encoding="utf-8") as f:
        return ast.parse(f.read())


def test_stub_names_are_the_public_names():
    tree = stub_tree()
    names = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    names |= {t.id for n in tree.body if isinstance(n, ast.AnnAssign) for t in [n.target] if isinstance(t, ast.Name)}
    public = set(uuvsmc.__all__) | {"__version__"}
    assert public <= names | {"__version__"}, public - names
    for n in names - {"ControlLaw"}:
        assert hasattr(uuvsmc, n), n
    # The members each stub class declares exist on the class.
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and node.name not in ("Check", "TheoremVerdict", "TuneResult",
                                                                "CampaignResult", "VerifyResult"):
            cls = getattr(uuvsmc, node.name)
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and item.name != "__init__":
                    assert hasattr(cls, item.name), (node.name, item.name)


def test_everything_public_has_a_docstring():
    for name in uuvsmc.__all__:
        obj = getattr(uuvsmc, name)
        assert (obj.__doc__ or "").strip(), name
        if inspect.isclass(obj):
            for member_name, member in vars(obj).items():
                if member_name.startswith("_") or not (callable(member) or isinstance(member, property)):
                    continue
                assert (getattr(member, "__doc__", "") or "").strip(), (name, member_name)
