#!/usr/bin/env python3
"""module-cycles.py [CRATE_SRC_DIR ...]

The `use` graph between the modules (files) of each crate, and its cycles. A module A depends on
a module B when A names an item of B: in a `use` (followed through re-exports and imports, so
`use crate::BuildError` leads to the module that defines it) or in a path in its code
(`crate::x::f`, `super::f`, `child::f`). Test modules (`#[cfg(test)] mod tests { ... }`) are left
out. Prints every strongly connected component of more than one module, and exits 1 if there is
one. Default: every crate of the workspace (src/ and formats/*/src/).

Written by hand: cargo-modules needs a nightly rust-analyzer build, which this machine's one
toolchain is not.
"""

import os
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def strip_noise(text):
    """The text without comments, strings and test modules."""
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r'r#*"(?:[^"\\]|\\.)*"#*', '""', text)
    text = re.sub(r'"(?:[^"\\]|\\.)*"', '""', text)
    text = re.sub(r"'(?:[^'\\]|\\.)'", "' '", text)
    while True:
        m = re.search(r"#\[cfg\(test\)\]\s*(pub(\([^)]*\))?\s+)?mod\s+\w+\s*\{", text)
        if not m:
            break
        depth, i = 0, m.end() - 1
        while i < len(text):
            if text[i] == "{":
                depth += 1
            elif text[i] == "}":
                depth -= 1
                if depth == 0:
                    break
            i += 1
        text = text[: m.start()] + text[i + 1 :]
    return text


def modules_of(src):
    """Module path (tuple) -> file, from lib.rs down."""
    mods = {}

    def walk(path, file):
        mods[path] = file
        text = strip_noise(file.read_text())
        for m in re.finditer(r"(?m)^\s*(?:#\[[^\]]*\]\s*)*(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*;", text):
            name = m.group(1)
            here = file.parent if file.name in ("lib.rs", "mod.rs", "main.rs") else file.with_suffix("")
            for cand in (here / f"{name}.rs", here / name / "mod.rs"):
                if cand.exists():
                    walk(path + (name,), cand)
                    break

    walk((), src / "lib.rs")
    return mods


def parse_use_tree(tree, prefix):
    """`a::{b, c::d as e}` -> [(local name, [segments])]."""
    tree = tree.strip()
    out = []
    m = re.match(r"^([\w:]*?)(?:::)?\{(.*)\}$", tree, flags=re.S)
    if m:
        base = [s for s in m.group(1).split("::") if s]
        inner, depth, cur = m.group(2), 0, ""
        parts = []
        for c in inner:
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
            if c == "," and depth == 0:
                parts.append(cur)
                cur = ""
            else:
                cur += c
        parts.append(cur)
        for p in parts:
            if p.strip():
                out += parse_use_tree(p, prefix + base)
        return out
    alias = None
    if " as " in tree:
        tree, alias = [x.strip() for x in tree.split(" as ")]
    segs = [s for s in tree.split("::") if s]
    if not segs:
        return out
    if segs[-1] == "self":
        segs = segs[:-1]
        if not segs:
            if prefix:
                out.append((alias or prefix[-1], list(prefix)))
            return out
    if segs[-1] == "*":
        out.append(("*", prefix + segs[:-1]))
        return out
    out.append((alias or segs[-1], prefix + segs))
    return out


def absolute(segs, here, mods, crate_names):
    """A path as written in module `here`, made absolute (a tuple), or None if external."""
    if not segs:
        return None
    if segs[0] == "crate":
        return tuple(segs[1:])
    if segs[0] in ("super", "self"):
        path = list(here)
        while segs and segs[0] in ("super", "self"):
            if segs[0] == "super":
                path = path[:-1]
            segs = segs[1:]
        return tuple(path + segs)
    if here + (segs[0],) in mods:
        return here + tuple(segs)
    return None


def main():
    dirs = [Path(a) for a in sys.argv[1:]] or [ROOT / "src"] + sorted(ROOT.glob("formats/*/src"))
    found = False
    for src in dirs:
        mods = modules_of(src)
        texts = {p: strip_noise(f.read_text()) for p, f in mods.items()}
        imports = {}  # module -> {name: absolute path}
        globs = {}
        for p, text in texts.items():
            imports[p], globs[p] = {}, []
            for m in re.finditer(r"\buse\s+([^;]+);", text):
                for name, segs in parse_use_tree(m.group(1), []):
                    a = absolute(segs, p, mods, None)
                    if a is None:
                        continue
                    if name == "*":
                        globs[p].append(a)
                    else:
                        imports[p][name] = a

        def defining_module(path, seen=()):
            """The module that defines the item `path` names (or the module it is)."""
            for k in range(len(path), -1, -1):
                if path[:k] in mods:
                    mod, rest = path[:k], path[k:]
                    break
            if not rest:
                return mod
            name = rest[0]
            if name in imports.get(mod, {}) and (mod, name) not in seen:
                target = imports[mod][name] + rest[1:]
                return defining_module(target, seen + ((mod, name),))
            return mod

        edges = {p: set() for p in mods}
        for p, text in texts.items():
            targets = list(imports[p].values()) + globs[p]
            for m in re.finditer(r"\b((?:crate|super|self)(?:::\w+)+)", text):
                targets.append(absolute(m.group(1).split("::"), p, mods, None))
            for m in re.finditer(r"(?<![\w:])(\w+)::(\w+)", text):
                if p + (m.group(1),) in mods:
                    targets.append(p + (m.group(1), m.group(2)))
                elif m.group(1) in imports[p] and imports[p][m.group(1)] in mods:
                    targets.append(imports[p][m.group(1)] + (m.group(2),))
            for t in targets:
                if t is None:
                    continue
                d = defining_module(t)
                if d != p:
                    edges[p].add(d)

        # Tarjan's strongly connected components.
        index, low, on, stack, sccs, counter = {}, {}, set(), [], [], [0]

        def connect(v):
            index[v] = low[v] = counter[0]
            counter[0] += 1
            stack.append(v)
            on.add(v)
            for w in sorted(edges[v]):
                if w not in index:
                    connect(w)
                    low[v] = min(low[v], low[w])
                elif w in on:
                    low[v] = min(low[v], index[w])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    sccs.append(sorted(comp))

        sys.setrecursionlimit(10000)
        for v in sorted(mods):
            if v not in index:
                connect(v)
        crate = os.path.relpath(src, ROOT)
        name = lambda p: "::".join(p) or "(crate root)"
        n_edges = sum(len(e) for e in edges.values())
        print(f"{crate}: {len(mods)} modules, {n_edges} edges, {len(sccs)} cycles")
        for comp in sccs:
            found = True
            print("  cycle: " + ", ".join(name(p) for p in comp))
            for p in comp:
                inside = sorted(name(d) for d in edges[p] if d in comp)
                print(f"    {name(p)} -> {', '.join(inside)}")
    sys.exit(1 if found else 0)


if __name__ == "__main__":
    main()
