"""The shape of the contact package: no MuJoCo or msk behind ``import contact``, a kernel that knows nothing of
the bearings, and an acyclic import graph (imports inside functions included)."""

from __future__ import annotations

import ast
import json
import subprocess
import sys
from pathlib import Path

import contact

ROOT = Path(contact.__file__).resolve().parent


def _loaded_after(statement: str) -> dict[str, str | None]:
    """{module name: its file} of sys.modules after running ``statement`` in a fresh interpreter."""
    code = (f"import json, sys; {statement}; "
            "print(json.dumps({k: getattr(m, '__file__', None) for k, m in sorted(sys.modules.items())}))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=ROOT.parent).stdout
    return json.loads(out.strip().splitlines()[-1])


def _module_name(path: Path) -> str:
    parts = path.relative_to(ROOT.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _contact_imports(source: str, name: str, is_package: bool, modules: set[str]) -> set[str]:
    """Modules of contact that module ``name`` imports anywhere in its source (module level or inside functions),
    relative imports resolved."""
    package = name if is_package else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            targets = [mod] + [f"{mod}.{a.name}" for a in node.names]  # "from . import x" may name a submodule
        elif isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "import_module" and node.args:
            arg = node.args[0]  # importlib.import_module(".bearings", __name__)
            rel = arg.value if isinstance(arg, ast.Constant) and isinstance(arg.value, str) else ""
            targets = [package + rel if rel.startswith(".") else rel]
        else:
            continue
        for t in targets:
            # importing contact.a.b runs contact.a's __init__ too, but that edge belongs to the package, not here
            if t in modules and t != name:
                found.add(t)
    return found


def _graph() -> dict[str, set[str]]:
    files = sorted(ROOT.rglob("*.py"))
    modules = {_module_name(p) for p in files}
    return {_module_name(p): _contact_imports(p.read_text(), _module_name(p), p.name == "__init__.py", modules)
            for p in files}


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle as a path [a, b, ..., a], or None (depth-first search with colours)."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(graph[u]):
            if state.get(v) == 1:
                return stack[stack.index(v):] + [v]
            if v not in state:
                found = visit(v)
                if found:
                    return found
        stack.pop()
        state[u] = 2
        return None

    for u in sorted(graph):
        if u not in state:
            found = visit(u)
            if found:
                return found
    return None


def test_import_contact_loads_no_msk_or_mujoco():
    # the bearing names load on first use: resolve every public name too, so the bearings are checked as well
    for statement in ("import contact", "import contact; [getattr(contact, n) for n in contact.__all__]"):
        loaded = _loaded_after(statement)
        bad = [m for m in loaded if m.split(".")[0].startswith(("msk", "mujoco"))]
        assert "contact" in loaded and not bad, (statement, bad)
    assert "contact.bearings.cartilage" in loaded
    # every contact module comes from this checkout (an editable install elsewhere must not fill in a stale path)
    foreign = {k: f for k, f in loaded.items() if k.split(".")[0] == "contact" and not Path(f).is_relative_to(ROOT)}
    assert foreign == {}


def test_kernel_loads_no_bearing():
    loaded = _loaded_after("import contact.kernel, contact.kernel.mesh")
    assert "contact.kernel.solver" in loaded and "contact.kernel.mesh" in loaded
    assert [m for m in loaded if m.startswith("contact.bearings")] == []
    # and the bearings do load the kernel, on first use of a bearing name
    assert "contact.bearings.liner" in _loaded_after("import contact; contact.build_liner")


def test_kernel_source_imports_no_bearing():
    graph = _graph()
    kernel = {m: deps for m, deps in graph.items() if m.startswith("contact.kernel")}
    assert len(kernel) >= 9
    assert {m: sorted(d) for m, d in kernel.items() if any(x.startswith("contact.bearings") for x in d)} == {}


def test_walker_sees_relative_and_function_level_imports():
    """The graph walker must see what the cycle test relies on (else an empty graph would pass)."""
    graph = _graph()
    assert "contact.kernel.frames" in graph["contact.kernel.solver"]  # from .frames import ...
    assert "contact.errors" in graph["contact.bearings.liner"]  # from ..errors import ...
    assert "contact.bearings" in graph["contact"]  # importlib.import_module(".bearings", __name__)
    src = "def f():\n    if True:\n        from ..kernel import solver\n"
    assert _contact_imports(src, "contact.bearings.probe", False, set(graph)) == {"contact.kernel",
                                                                                 "contact.kernel.solver"}
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


def test_contact_import_graph_is_acyclic():
    graph = _graph()
    cycle = _cycle(graph)
    assert cycle is None, "import cycle in contact: " + " -> ".join(cycle)
