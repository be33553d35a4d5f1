#!/usr/bin/env python3
"""build.layering: every #include of a donut header runs down the layers, never up or sideways.

usage: layering_check.py SOURCE_DIR LAYER=DEP,DEP ... (the layers and what each links, as
src/CMakeLists.txt declares them; written by CMake, so the check and the link cannot drift)

A file's layer is its folder: src/<layer>/ and include/donut/<layer>/. It may include its own
layer's headers and those of every layer it links, directly or through another. main.cpp and
src/tools/ sit on top and may include anything. The compiler already refuses a wrong-way include
(a layer's include path holds only the layers it links); this check also catches what a compiler
would let through: a relative include (#include "../frame/x.hpp"), a header no build compiles
yet, a file in no layer.
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')


def reachable(deps):
    closure = {}

    def visit(layer, trail):
        if layer in trail:
            sys.exit(f"layering: the layers link in a cycle: {' -> '.join(trail + [layer])}")
        if layer not in closure:
            below = set()
            for dep in deps.get(layer, ()):
                if dep not in deps:
                    sys.exit(f"layering: {layer} links {dep}, which is not a layer")
                below |= {dep} | visit(dep, trail + [layer])
            closure[layer] = below
        return closure[layer]

    for layer in deps:
        visit(layer, [])
    return closure


def layer_of(root, path):
    rel = path.relative_to(root).parts
    if rel[0] == "include" and len(rel) >= 4 and rel[1] == "donut":
        return rel[2]
    if rel[0] == "src" and len(rel) >= 3:
        return None if rel[1] == "tools" else rel[1]
    return None  # src/main.cpp, src/tools/: the top, which may include anything


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    deps = {}
    for spec in sys.argv[2:]:
        layer, _, below = spec.partition("=")
        deps[layer] = [d for d in below.split(",") if d]
    allowed = reachable(deps)
    problems = []
    files = [p for p in (root / "src").rglob("*") if p.suffix in (".cpp", ".hpp")]
    files += [p for p in (root / "include" / "donut").rglob("*") if p.is_file()]
    for path in sorted(files):
        rel = path.relative_to(root)
        layer = layer_of(root, path)
        if layer is None:
            if rel.parts[0] == "include":
                problems.append(f"{rel}: a header outside include/donut/<layer>/")
            continue
        if layer not in deps:
            problems.append(f"{rel}: {layer}/ is not a layer (src/CMakeLists.txt declares "
                            f"{', '.join(deps)})")
            continue
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            target = match.group(1)
            if ".." in pathlib.PurePosixPath(target).parts:
                problems.append(f"{rel}:{number}: #include \"{target}\": a relative path past "
                                f"its folder; include \"donut/<layer>/...\"")
                continue
            parts = target.split("/")
            if parts[0] != "donut" or len(parts) < 2:
                continue  # the standard library, CLI11, curses, a sibling by its own name
            if len(parts) == 2:
                if parts[1] in ("version.hpp", "install_paths.hpp"):
                    continue  # configured headers, given to the layers that use them
                problems.append(f"{rel}:{number}: #include \"{target}\": a donut header "
                                f"without its layer (donut/<layer>/{parts[1]})")
                continue
            to = parts[1]
            if to != layer and to not in allowed[layer]:
                problems.append(f"{rel}:{number}: {layer} includes \"{target}\" from {to}, "
                                f"which {layer} does not link (it links "
                                f"{', '.join(sorted(allowed[layer])) or 'nothing'})")
    if problems:
        print("\n".join(problems))
        print(f"layering: {len(problems)} include(s) run the wrong way; move the code down, or "
              f"split the header, or link the layer in src/<layer>/CMakeLists.txt")
        return 1
    print(f"layering: {len(files)} files, every donut include runs down the layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
