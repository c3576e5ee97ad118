#!/usr/bin/env python3
"""The shape of the code, measured in every crate of the workspace: no files that import each
other in a loop, no function over MAX_FUNCTION_LINES lines, no file over MAX_FILE_LINES lines,
no struct over MAX_STRUCT_FIELDS fields (but the data-only parameter structs of
WIDE_PARAMETER_STRUCTS). Reads the Rust sources as text (no build).

    python3 scripts/architecture.py            # report what it found, and every violation
    python3 scripts/architecture.py --check    # the same, and exit 1 on any violation

The crates are the workspace's members (the root Cargo.toml's `members`, globs expanded); each
crate's sources are every .rs file under its src/, and its roots are src/lib.rs, src/main.rs,
src/bin/*.rs, src/bin/*/main.rs and any `[lib]`/`[[bin]]` path its Cargo.toml names.

Import loops. A file "imports" another when it names an item of it by path (`use super::io`,
`crate::sim::Run`, `plots_ui::PLOTS` from the module that declares `plots_ui`). Two files import
each other in a loop when each reaches the other along such arrows (a strongly connected
component of more than one file). The files are the crate's module trees: `mod x;` followed to
x.rs or x/mod.rs from each root (a binary's tree is its own crate: `crate::` there is the
binary's root). Test modules inside a file count like the rest of it.

Function length: from the line of the `fn` keyword to the line of the body's closing brace, both
included; blank lines, comments and nested items inside count, the doc comment and attributes
above do not. Every fn with a body counts (methods, trait defaults, nested fns, tests); a method
is named `Type::name`, a nested fn `outer::name`.

File length: the file's lines, as `wc -l` counts them.

Struct fields: the named fields of `struct X { ... }` (generics and where clauses skipped; tuple
and unit structs have none), visibility (`pub`, `pub(crate)`) or not, attributes and comments
not counted.
"""

import bisect
import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MAX_FUNCTION_LINES = 100
MAX_FILE_LINES = 800
MAX_STRUCT_FIELDS = 12
# Data-only parameter structs (a plain serde configuration struct: fields and derives, like
# ControlParameters) may have more fields: splitting one would only nest the JSON's keys. By
# name, each with a one-line reason: "Name": "why". Anything else over the limit (app state, a
# view, a runner) is a finding, not an entry here. Empty while no parameter struct is over the
# limit (ControlParameters has 5 fields; the structs over 12 hold state or a view's inputs).
WIDE_PARAMETER_STRUCTS = {}


# ---------------------------------------------------------------------------------------------
# Sources as text

TOKEN = re.compile(r"//|/\*|(?<![\w])b?r(#*)\"|\"|'")
STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.S)
CHAR = re.compile(r"'(?:\\(?:x[0-9a-fA-F]{2}|u\{[0-9a-fA-F]*\}|.)|[^\\'\n])'")
NOT_NEWLINE = re.compile(r"[^\n]")


def strip_comments_and_strings(text):
    """The text with comments and string/char literals blanked (lengths and newlines kept)."""
    out, pos, i, n = [], 0, 0, len(text)
    while True:
        m = TOKEN.search(text, i)
        if m is None:
            break
        start, token = m.start(), m.group(0)
        if token == "//":
            end = text.find("\n", start)
            end = n if end < 0 else end
        elif token == "/*":
            depth, j = 1, start + 2
            while depth:
                close = text.find("*/", j)
                if close < 0:
                    j = n
                    break
                nested = text.find("/*", j, close)
                if nested >= 0:
                    depth, j = depth + 1, nested + 2
                else:
                    depth, j = depth - 1, close + 2
            end = j
        elif token.endswith('"') and "r" in token:
            hashes = m.group(1)
            end = text.find('"' + hashes, m.end())
            end = n if end < 0 else end + 1 + len(hashes)
        elif token == '"':
            s = STRING.match(text, start)
            end = s.end() if s else n
        else:  # a char literal, or a lifetime (left as it is)
            c = CHAR.match(text, start)
            if c is None:
                i = start + 1
                continue
            end = c.end()
        out.append(text[pos:start])
        out.append(NOT_NEWLINE.sub(" ", text[start:end]))
        pos = i = end
    out.append(text[pos:])
    return "".join(out)


class Source:
    """One file: its text, blanked of comments and strings, its braces matched, its lines."""

    def __init__(self, file):
        self.file = file
        self.name = str(file.relative_to(ROOT))
        raw = file.read_text()
        self.lines = len(raw.splitlines())
        self.text = strip_comments_and_strings(raw)
        self.newlines = [m.start() for m in re.finditer("\n", self.text)]
        self.close = {}  # offset of `{` -> offset just past its `}`
        stack = []
        for m in re.finditer(r"[{}]", self.text):
            if m.group(0) == "{":
                stack.append(m.start())
            elif stack:
                self.close[stack.pop()] = m.end()

    def line(self, offset):
        return bisect.bisect_right(self.newlines, offset - 1) + 1 if offset else 1

    def scan_to_brace(self, j):
        """The offset of the first `{` from j outside (), [] and <> (a `->` is no bracket); -1
        when a `;` comes first."""
        text, depth = self.text, 0
        while j < len(text):
            c = text[j]
            if c in "([<":
                depth += 1
            elif c in ")]" or (c == ">" and text[j - 1] != "-"):
                depth -= 1
            elif c == ";" and depth <= 0:
                return -1
            elif c == "{" and depth <= 0:
                return j
            j += 1
        return -1


SOURCES = {}


def source(file):
    if file not in SOURCES:
        SOURCES[file] = Source(file)
    return SOURCES[file]


# ---------------------------------------------------------------------------------------------
# The workspace's crates

def crates():
    """(name, src directory, [root files]) of each workspace member, in the members' order."""
    manifest = tomllib.loads((ROOT / "Cargo.toml").read_text())
    members = manifest.get("workspace", {}).get("members", ["."])
    found, seen = [], set()
    for member in members:
        for directory in sorted(ROOT.glob(member)) if any(c in member for c in "*?[") else [ROOT / member]:
            directory = directory.resolve()
            if directory in seen or not (directory / "Cargo.toml").exists():
                continue
            seen.add(directory)
            package = tomllib.loads((directory / "Cargo.toml").read_text())
            name = package.get("package", {}).get("name", directory.name)
            src = directory / "src"
            roots = []
            named = [package.get("lib", {}).get("path")] + [b.get("path") for b in package.get("bin", [])]
            for candidate in [directory / p for p in named if p] + [
                src / "lib.rs",
                src / "main.rs",
                *sorted((src / "bin").glob("*.rs")),
                *sorted((src / "bin").glob("*/main.rs")),
            ]:
                if candidate.exists() and candidate.resolve() not in roots:
                    roots.append(candidate.resolve())
            found.append((name, src, roots))
    return found


# ---------------------------------------------------------------------------------------------
# Import loops

class Module:
    def __init__(self, path, file, root):
        self.path = path  # ("app", "plots_ui"), under the root's own path
        self.file = file  # Path
        self.root = root  # the path of its tree's root: () for lib.rs, ("<bin:name>",) for a binary
        self.children = {}  # name -> Module


def module_trees(src, roots):
    """Every root's file modules: `mod x;` declarations followed to x.rs or x/mod.rs."""
    modules = {}

    def load(path, file, directory, root):
        module = Module(path, file, root)
        modules[path] = module
        text = source(file).text
        for m in re.finditer(r"^\s*(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*;", text, re.M):
            child = m.group(1)
            for candidate, child_dir in (
                (directory / f"{child}.rs", directory / child),
                (directory / child / "mod.rs", directory / child),
            ):
                if candidate.exists():
                    module.children[child] = load(path + (child,), candidate, child_dir, root)
                    break
        return module

    for file in roots:
        if file.name == "lib.rs" and () not in modules:
            root = ()
        else:
            label = file.parent.name if file.name == "main.rs" and file.parent.name not in ("src",) else file.stem
            root = (f"<bin:{label}>",)
        load(root, file, file.parent, root)
    return modules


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


def references(module, modules):
    """The files `module`'s file names by path: {target Module: line of the first mention}."""
    src = source(module.file)
    text = src.text
    # Inline modules (`mod tests { ... }`): a path inside is relative to them.
    inline = []  # (start offset, end offset, name)
    for m in re.finditer(r"\bmod\s+(\w+)\s*\{", text):
        inline.append((m.start(), src.close.get(m.end() - 1, len(text)), m.group(1)))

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
    targets = {}
    for offset, path in paths:
        segments = [s for s in path.split("::") if s]
        if not segments:
            continue
        base = base_at(offset)
        if segments[0] == "crate":
            current, segments = module.root, segments[1:]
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
        while current not in modules and len(current) > len(module.root):
            current = current[:-1]
        node = modules.get(current)
        if node is None:
            continue
        for segment in segments:
            child = node.children.get(segment)
            if child is None:
                break
            node = child
        if node is not module and node not in targets:
            targets[node] = src.line(offset)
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


def shortest_cycle(start, component, edges):
    """The files of a shortest loop from `start` back to it inside `component`."""
    inside = set(component)
    previous, frontier = {start: None}, [start]
    while frontier:
        following = []
        for v in frontier:
            for w in edges.get(v, ()):
                if w is start:
                    cycle = [v]
                    while previous[cycle[-1]] is not None:
                        cycle.append(previous[cycle[-1]])
                    return cycle[::-1]
                if w in inside and w not in previous:
                    previous[w] = v
                    following.append(w)
        frontier = following
    return [start]


# ---------------------------------------------------------------------------------------------
# Functions and structs

def functions(file):
    """(qualified name, first line, line count) of every fn with a body in the file."""
    src = source(file)
    text = src.text
    blocks = []  # (start, end, kind, name): impl and trait bodies, fn bodies
    for m in re.finditer(r"\bimpl\b|\btrait\s+(\w+)", text):
        brace = src.scan_to_brace(m.end())
        if brace < 0:
            continue
        if m.group(1):
            name = m.group(1)
        else:
            header = text[m.end() : brace].strip()
            if header.startswith("<"):  # the impl's own generics
                depth, k = 0, 0
                for k, c in enumerate(header):
                    if c == "<":
                        depth += 1
                    elif c == ">" and header[k - 1] != "-":
                        depth -= 1
                        if depth == 0:
                            break
                header = header[k + 1 :]
            header = re.split(r"\bwhere\b", header)[0]
            header = re.split(r"\bfor\b(?!\s*<)", header)[-1]
            header = re.sub(r"^[\s&!]*(?:mut\s+|dyn\s+)*", "", header)
            name = re.split(r"[<\s]", header.strip())[0].split("::")[-1] or "impl"
        blocks.append((brace, src.close.get(brace, len(text)), "impl", name))
    found = []
    for m in re.finditer(r"\bfn\s+(\w+)", text):
        brace = src.scan_to_brace(m.end())
        if brace < 0:
            continue
        end = src.close.get(brace, len(text))
        first, last = src.line(m.start()), src.line(end - 1)
        found.append((m.start(), end, m.group(1), first, last - first + 1))
        blocks.append((brace, end, "fn", m.group(1)))
    blocks.sort(key=lambda b: b[0])
    qualified = {}  # block start -> qualified name

    def qualify(start, end, name):
        """`name` after the qualified name of the innermost block before `start` enclosing `end`."""
        container = None
        for other in blocks:
            if other[0] >= start:
                break
            if other[1] >= end:
                container = other
        prefix = qualified.get(container[0]) if container else None
        return f"{prefix}::{name}" if prefix else name

    for start, end, kind, name in blocks:
        qualified[start] = qualify(start, end, name)
    return [(qualify(offset, end, name), first, count) for offset, end, name, first, count in found]


def split_top_level(body):
    """`body` cut at its commas outside (), [], {} and <> (a `->` is no bracket)."""
    parts, depth, start = [], 0, 0
    for j, c in enumerate(body):
        if c in "([{<":
            depth += 1
        elif c in ")]}" or (c == ">" and body[j - 1] != "-"):
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(body[start:j])
            start = j + 1
    parts.append(body[start:])
    return parts


def without_attributes(body):
    """`body` with its `#[...]` and `#![...]` attributes blanked."""
    out, i = [], 0
    for m in re.finditer(r"#!?\s*\[", body):
        if m.start() < i:
            continue
        depth, j = 1, m.end()
        while j < len(body) and depth:
            depth += {"[": 1, "]": -1}.get(body[j], 0)
            j += 1
        out.append(body[i : m.start()])
        out.append(" ")
        i = j
    out.append(body[i:])
    return "".join(out)


FIELD = re.compile(r"^\s*(?:pub\s*(?:\([^)]*\))?\s*)?(?:r#)?\w+\s*:(?!:)")


def structs(file):
    """(name, line, named fields) of every `struct X { ... }` in the file."""
    src = source(file)
    text = src.text
    found = []
    for m in re.finditer(r"\bstruct\s+(\w+)", text):
        j = m.end()
        while j < len(text) and text[j].isspace():
            j += 1
        if j < len(text) and text[j] == "<":  # generics
            depth = 0
            while j < len(text):
                c = text[j]
                if c == "<":
                    depth += 1
                elif c == ">" and text[j - 1] != "-":
                    depth -= 1
                    if depth == 0:
                        j += 1
                        break
                j += 1
        rest = text[j : j + 1].strip() or text[j:].lstrip()[:1]
        if rest in ("(", ";"):
            continue  # a tuple or unit struct
        brace = src.scan_to_brace(j)  # past a where clause
        if brace < 0:
            continue
        body = without_attributes(text[brace + 1 : src.close.get(brace, len(text)) - 1])
        fields = sum(1 for part in split_top_level(body) if FIELD.match(part))
        found.append((m.group(1), src.line(m.start()), fields))
    return found


# ---------------------------------------------------------------------------------------------

def main():
    check = "--check" in sys.argv
    violations = []  # (file, line, what)
    longest_overall = []
    wide_seen = {}
    for name, src, roots in crates():
        crate_violations = []  # this crate's violations: (file, line, what)
        modules = module_trees(src, roots)
        by_file = {m.file: m for m in modules.values()}
        files = sorted(set(by_file) | {f.resolve() for f in src.rglob("*.rs")}, key=lambda f: str(f))
        edges, lines = {}, {}
        for m in modules.values():
            targets = references(m, modules)
            edges[m] = list(targets)
            lines.update({(m, t): line for t, line in targets.items()})
        arrows = sum(len(t) for t in edges.values())
        loops = [c for c in strongly_connected(list(modules.values()), edges) if len(c) > 1]
        in_loops = sum(len(c) for c in loops)
        print(f"{name}: {len(files)} files, {arrows} arrows, {in_loops} files in {len(loops)} import loops")
        for component in loops:
            component.sort(key=lambda m: str(m.file))
            names = [source(m.file).name for m in component]
            print("  loop: " + ", ".join(names))
            cycle = shortest_cycle(component[0], component, edges)
            route = " -> ".join(source(m.file).name for m in cycle + cycle[:1])
            crate_violations.append((names[0], lines[(cycle[0], cycle[1 % len(cycle)])],
                               f"import loop {route} ({len(component)} files > 1)"))
        unreached = [source(f).name for f in files if f not in by_file]
        if unreached:
            print("  not reached by `mod` from a root (measured, no arrows): " + ", ".join(unreached))

        longest_fn, longest_file, widest = None, None, None
        for file in files:
            s = source(file)
            if longest_file is None or s.lines > longest_file[0]:
                longest_file = (s.lines, s.name)
            if s.lines > MAX_FILE_LINES:
                crate_violations.append((s.name, 1, f"file ({s.lines} lines > {MAX_FILE_LINES})"))
            for fn, line, count in functions(file):
                longest_overall.append((count, f"{s.name}:{line}", fn))
                if longest_fn is None or count > longest_fn[0]:
                    longest_fn = (count, f"{s.name}:{line}", fn)
                if count > MAX_FUNCTION_LINES:
                    crate_violations.append((s.name, line, f"fn {fn} ({count} lines > {MAX_FUNCTION_LINES})"))
            for struct, line, fields in structs(file):
                if widest is None or fields > widest[0]:
                    widest = (fields, f"{s.name}:{line}", struct)
                if fields > MAX_STRUCT_FIELDS:
                    if struct in WIDE_PARAMETER_STRUCTS:
                        wide_seen[struct] = (fields, f"{s.name}:{line}")
                    else:
                        crate_violations.append((s.name, line, f"struct {struct} ({fields} fields > {MAX_STRUCT_FIELDS})"))
        if longest_fn:
            print(f"  longest function: {longest_fn[2]} ({longest_fn[1]}), {longest_fn[0]} lines")
        if longest_file:
            print(f"  longest file: {longest_file[1]}, {longest_file[0]} lines")
        if widest:
            print(f"  most fields: struct {widest[2]} ({widest[1]}), {widest[0]} fields")
        else:
            print("  most fields: no struct with named fields")
        violations.extend(sorted(crate_violations, key=lambda v: (v[0], v[1])))

    longest_overall.sort(reverse=True)
    print("longest functions, every crate:")
    for count, where, fn in longest_overall[:8]:
        print(f"  {count:4d} lines  {fn}  ({where})")
    print(f"parameter structs allowed over {MAX_STRUCT_FIELDS} fields: {len(WIDE_PARAMETER_STRUCTS) or 'none'}")
    for struct, reason in WIDE_PARAMETER_STRUCTS.items():
        if struct in wide_seen:
            fields, where = wide_seen[struct]
            print(f"  {struct} ({where}, {fields} fields): {reason}")
        else:
            print(f"  {struct}: no longer over {MAX_STRUCT_FIELDS} fields (or gone): drop it from the list")

    print(f"violations: {len(violations)}")
    for file, line, what in violations:
        print(f"{file}:{line}: {what}")
    if check and violations:
        print(f"architecture check failed: {len(violations)} violations", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
