#!/usr/bin/env python3
"""The shape of the code, measured: which files import each other in a loop, and how long the
functions are. Reads the Rust sources as text (no build).

    python3 scripts/architecture.py            # report
    python3 scripts/architecture.py --check    # also fail on a loop, or a function in src/ over
                                               # MAX_FUNCTION_LINES lines

A file "imports" another when it names an item of it by path (`use super::io`, `crate::sim::Run`,
`plots_ui::PLOTS` from the module that declares `plots_ui`). Two files import each other in a
loop when each reaches the other along such arrows (a strongly connected component of more than
one file). Test modules inside a file count like the rest of it.
"""

import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# Each crate: its name, its source root, and its root file.
CRATES = [
    ("fuzzyarm", ROOT / "src", "lib.rs"),
    ("fuzzyarm-core", ROOT / "crates/fuzzyarm-core/src", "lib.rs"),
    ("fuzzyarm-tune", ROOT / "crates/fuzzyarm-tune/src", "lib.rs"),
    ("fuzzyarm-bench", ROOT / "crates/fuzzyarm-bench/src", "lib.rs"),
]
# The binary's own modules hang off main.rs, not lib.rs.
BINARY_ROOTS = {"fuzzyarm": "main.rs"}
MAX_FUNCTION_LINES = 100


def strip_comments_and_strings(text):
    """The text with comments and string/char literals blanked (lengths and newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "r" and re.match(r'r#*"', text[i:]) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            hashes = re.match(r"r(#*)\"", text[i:]).group(1)
            end = text.find('"' + hashes, i + 2 + len(hashes))
            end = n if end < 0 else end + 1 + len(hashes)
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append(re.sub(r"[^\n]", " ", text[i : j + 1]))
            i = j + 1
        elif c == "'" and re.match(r"'(\\.|[^\\'])'", text[i:]):
            m = re.match(r"'(\\[^']*|[^\\'])'", text[i:])
            out.append(" " * len(m.group(0)))
            i += len(m.group(0))
        else:
            out.append(c)
            i += 1
    return "".join(out)


class Module:
    def __init__(self, path, file):
        self.path = path  # ("app", "plots_ui")
        self.file = file  # Path
        self.children = {}  # name -> Module


def module_tree(name, src, root_file):
    """The crate's file modules: `mod x;` declarations followed to x.rs or x/mod.rs."""
    modules = {}

    def load(path, file, directory):
        module = Module(path, file)
        modules[path] = module
        text = strip_comments_and_strings(file.read_text())
        for m in re.finditer(r"^\s*(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*;", text, re.M):
            child = m.group(1)
            for candidate, child_dir in (
                (directory / f"{child}.rs", directory / child),
                (directory / child / "mod.rs", directory / child),
            ):
                if candidate.exists():
                    module.children[child] = load(path + (child,), candidate, child_dir)
                    break
        return module

    roots = [load((), src / root_file, src)]
    if name in BINARY_ROOTS and (src / BINARY_ROOTS[name]).exists():
        binary = load(("<bin>",), src / BINARY_ROOTS[name], src)
        roots.append(binary)
    return modules, roots


def use_paths(tree):
    """Expands a use tree `a::{b, c::{d, self}}` into paths."""
    tree = tree.strip()
    depth = 0
    for i, c in enumerate(tree):
        if c == "{":
            if depth == 0:
                prefix = tree[:i].rstrip(":").strip()
                inner = tree[i + 1 : tree.rindex("}")]
                parts, level, start = [], 0, 0
                for j, d in enumerate(inner):
                    if d == "{":
                        level += 1
                    elif d == "}":
                        level -= 1
                    elif d == "," and level == 0:
                        parts.append(inner[start:j])
                        start = j + 1
                parts.append(inner[start:])
                result = []
                for part in parts:
                    if not part.strip():
                        continue
                    for sub in use_paths(part):
                        if sub == "self":
                            result.append(prefix)
                        else:
                            result.append(f"{prefix}::{sub}" if prefix else sub)
                return result
            depth += 1
    return [re.sub(r"\s+as\s+\w+$", "", tree)]


def references(module, root_module):
    """The files `module`'s file names by path."""
    text = strip_comments_and_strings(module.file.read_text())
    # Inline modules (`mod tests { ... }`): a path inside is relative to them.
    inline = []  # (start offset, end offset, name)
    for m in re.finditer(r"\bmod\s+(\w+)\s*\{", text):
        depth, j = 1, m.end()
        while j < len(text) and depth:
            depth += {"{": 1, "}": -1}.get(text[j], 0)
            j += 1
        inline.append((m.start(), j, m.group(1)))

    def base_at(offset):
        extra = tuple(name for start, end, name in inline if start <= offset < end)
        return module.path + extra

    paths = []
    for m in re.finditer(r"\buse\s+([^;]+);", text):
        for p in use_paths(m.group(1)):
            paths.append((m.start(), p.replace(" ", "")))
    for m in re.finditer(r"(?<![\w:])((?:crate|super|self)(?:::\w+)+)", text):
        paths.append((m.start(), m.group(1)))
    # Bare paths through a child module of this file (`plots_ui::PLOTS` in mod.rs).
    for child in module.children:
        for m in re.finditer(rf"(?<![\w:]){child}::\w+", text):
            paths.append((m.start(), m.group(0)))
    # A name a `use` brought in that is a module: `io::save` after `use super::io`.
    targets = set()
    for offset, path in paths:
        segments = [s for s in path.split("::") if s]
        if not segments:
            continue
        base = base_at(offset)
        if segments[0] == "crate":
            current, segments = (), segments[1:]
        elif segments[0] in ("super", "self"):
            current = base
            while segments and segments[0] in ("super", "self"):
                if segments[0] == "super":
                    current = current[:-1]
                segments = segments[1:]
        elif segments[0] in module.children:
            current = base
        else:
            continue  # another crate, or a name in scope
        # Inline modules are part of their file: resolve from the file's own module.
        while current not in MODULES_BY_PATH and current:
            current = current[:-1]
        node = MODULES_BY_PATH.get(current)
        if node is None:
            continue
        for segment in segments:
            child = node.children.get(segment)
            if child is None:
                break
            node = child
        if node is not module:
            targets.add(node)
    return targets


def strongly_connected(nodes, edges):
    index, low, stack, on_stack, result = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in edges.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            result.append(component)

    sys.setrecursionlimit(10000)
    for v in nodes:
        if v not in index:
            visit(v)
    return result


def functions(path):
    """(name, first line, line count) of every fn with a body in the file."""
    text = strip_comments_and_strings(path.read_text())
    found = []
    for m in re.finditer(r"\bfn\s+(\w+)", text):
        # The body's opening brace: the first `{` after the signature at paren depth 0, unless
        # a `;` ends a declaration first.
        j, parens = m.end(), 0
        while j < len(text):
            c = text[j]
            if c in "([<":
                parens += 1
            elif c in ")]>":
                parens -= 1 if c != ">" or text[j - 1] != "-" else 0
            elif c == ";" and parens <= 0:
                j = -1
                break
            elif c == "{" and parens <= 0:
                break
            j += 1
        if j < 0 or j >= len(text):
            continue
        depth, k = 1, j + 1
        while k < len(text) and depth:
            depth += {"{": 1, "}": -1}.get(text[k], 0)
            k += 1
        first = text.count("\n", 0, m.start()) + 1
        last = text.count("\n", 0, k) + 1
        found.append((m.group(1), first, last - first + 1))
    return found


MODULES_BY_PATH = {}


def main():
    check = "--check" in sys.argv
    failures = []
    for name, src, root_file in CRATES:
        if not (src / root_file).exists():
            continue
        modules, _ = module_tree(name, src, root_file)
        MODULES_BY_PATH.clear()
        MODULES_BY_PATH.update(modules)
        edges = {m: references(m, modules[()]) for m in modules.values()}
        arrows = sum(len(t) for t in edges.values())
        loops = [c for c in strongly_connected(list(modules.values()), edges) if len(c) > 1]
        in_loops = sorted(str(m.file.relative_to(ROOT)) for c in loops for m in c)
        print(f"{name}: {len(modules)} files, {arrows} arrows, {len(in_loops)} files in {len(loops)} import loops")
        for component in loops:
            files = sorted(str(m.file.relative_to(ROOT)) for m in component)
            print("  loop: " + ", ".join(files))
            failures.append(f"{name}: files import each other in a loop: {', '.join(files)}")
    longest = []
    for file in sorted((ROOT / "src").rglob("*.rs")):
        for fn, line, count in functions(file):
            longest.append((count, f"{file.relative_to(ROOT)}:{line}", fn))
    longest.sort(reverse=True)
    print("longest functions in src/:")
    for count, where, fn in longest[:8]:
        print(f"  {count:4d} lines  {fn}  ({where})")
    over = [x for x in longest if x[0] > MAX_FUNCTION_LINES]
    for count, where, fn in over:
        failures.append(f"{fn} ({where}) has {count} lines, more than {MAX_FUNCTION_LINES}")
    if check and failures:
        print("\n".join(["", "architecture check failed:"] + failures), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
