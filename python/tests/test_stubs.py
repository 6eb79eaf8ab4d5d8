"""The type stubs (facet/__init__.pyi) name what the module has, no more and no less, and every
public name has a docstring."""

import ast
import pathlib

import facet

STUBS = pathlib.Path(facet.__file__).with_name("__init__.pyi")


def stub_names():
    tree = ast.parse(STUBS.read_text())
    names = {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    members.add(item.target.id)
            names[node.name] = members - {"__init__"}
        elif isinstance(node, ast.FunctionDef):
            names[node.name] = None
        elif isinstance(node, ast.AnnAssign) and node.target.id == "__version__":
            names["__version__"] = None
    return names


def test_stubs_match_the_module():
    stubs = stub_names()
    assert set(stubs) == set(facet.__all__)
    for name, members in stubs.items():
        if members is None:
            continue
        cls = getattr(facet, name)
        actual = {m for m in vars(cls) if not m.startswith("_")}  # its own, not inherited
        assert members == actual, f"{name}: stubs {sorted(members ^ actual)} differ"


def test_docstrings():
    for name in facet.__all__:
        if name == "__version__":
            continue
        obj = getattr(facet, name)
        assert obj.__doc__ and len(obj.__doc__) > 20, name
    assert "keyword" in facet.render.__doc__ and "keyword" in facet.Renderer.render.__doc__
