#!/usr/bin/env python3
"""The module layering of VertiSim++, checked on every #include (a CTest test: `layering`).

Each folder of core/ is one module (one static library, core/CMakeLists.txt); all of them share
the include root core/, so the compiler alone would let any module include any other. This script
reads every `#include "..."` under core/ and plugins/ and fails on one that goes against the
order below (docs/architecture.md §2.1 states it in prose):

    kernel                       the event kernel: standard library only (not even the SDK)
    storage                      the host's SQLite wrapper: standard library only
    geo                          SDK
    config, flight               geo, SDK
    plugin                       SDK (the plugin host: only the app wires it in)
    network                      kernel, geo, flight, SDK   (not the plugin host, not config)
    planning                     config, SDK
    study                        config, geo, storage, SDK
    sweep                        config, storage, SDK
    app                          every module
    plugins/                     the SDK and their own family's headers, no core/ header

`sdk` stands for sdk/include/vertisim/sdk/ (`#include "vertisim/sdk/..."`). An include of the
module's own headers is always allowed; core/app/templates/ (scaffold sources, built outside
the tree) is skipped.

    scripts/check_layering.py [--root DIR]   check the tree at DIR (default: the repository)
    scripts/check_layering.py --self-test    plant bad includes in a scratch tree: each caught

Exit status 0 when every include is allowed, 1 otherwise (each offence printed as
`file:line: module 'a' may not include "b/..." (a may include: ...)`).
"""

import argparse
import pathlib
import re
import sys
import tempfile

# Which modules each module may include, besides itself. "sdk" is the plugin SDK.
ALLOWED = {
    "kernel": set(),
    "storage": set(),
    "geo": {"sdk"},
    "config": {"geo", "sdk"},
    "flight": {"geo", "sdk"},
    "plugin": {"sdk"},
    "network": {"kernel", "geo", "flight", "sdk"},
    "planning": {"config", "sdk"},
    "study": {"config", "geo", "storage", "sdk"},
    "sweep": {"config", "storage", "sdk"},
    "app": {"kernel", "storage", "geo", "config", "flight", "plugin", "network", "planning",
            "study", "sweep", "sdk"},
}
SOURCES = (".hpp", ".cpp", ".h", ".cc", ".ipp")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SKIP = ("core/app/templates/",)


def include_module(path):
    """The module an include path names: 'network/day_state.hpp' -> 'network',
    'vertisim/sdk/units.hpp' -> 'sdk', a same-folder 'foo.hpp' -> None."""
    if path.startswith("vertisim/sdk/"):
        return "sdk"
    head = path.split("/", 1)[0]
    if "/" in path and head in ALLOWED:
        return head
    return None


def sources(folder):
    for f in sorted(folder.rglob("*")):
        if f.is_file() and f.suffix in SOURCES:
            yield f


def check(root):
    root = pathlib.Path(root)
    offences = []
    core = root / "core"
    for module_dir in sorted(p for p in core.iterdir() if p.is_dir()):
        module = module_dir.name
        if module not in ALLOWED:
            offences.append(f"{module_dir.relative_to(root)}: module '{module}' is not in "
                            "scripts/check_layering.py's order; add it there (and to "
                            "docs/architecture.md §2.1)")
            continue
        for f in sources(module_dir):
            rel = f.relative_to(root).as_posix()
            if rel.startswith(SKIP):
                continue
            for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = include_module(m.group(1))
                if target is None or target == module or target in ALLOWED[module]:
                    continue
                may = ", ".join(sorted(ALLOWED[module])) or "nothing but itself"
                offences.append(f'{rel}:{n}: module \'{module}\' may not include '
                                f'"{m.group(1)}" ({module} may include: {may})')
    plugins = root / "plugins"
    if plugins.is_dir():
        for f in sources(plugins):
            rel = f.relative_to(root).as_posix()
            for n, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = include_module(m.group(1))
                if target is not None and target != "sdk":
                    offences.append(f'{rel}:{n}: a plugin may not include "{m.group(1)}" '
                                    "(plugins compile against the SDK only)")
    return offences


def self_test():
    """Plants one bad include per rule in a scratch tree next to good ones: each is caught, and
    the good ones pass."""
    cases = [
        ("core/network/x.cpp", '#include "plugin/catalog.hpp"', True),
        ("core/network/x.cpp", '#include "config/scenario.hpp"', True),
        ("core/kernel/x.hpp", '#include "vertisim/sdk/units.hpp"', True),
        ("core/flight/x.cpp", '#include "network/day_state.hpp"', True),
        ("core/geo/x.cpp", '  #  include "app/commands.hpp"', True),
        ("core/newmodule/x.cpp", '#include "kernel/time.hpp"', True),
        ("plugins/wind/x/x.cpp", '#include "kernel/time.hpp"', True),
        ("core/network/x.cpp", '#include "kernel/process.hpp"', False),
        ("core/network/x.cpp", '#include "vertisim/sdk/trip_formation.hpp"', False),
        ("core/app/x.cpp", '#include "plugin/guarded_models.hpp"', False),
        ("core/app/templates/dispatch/x.cpp", '#include "kernel/time.hpp"', False),
        ("plugins/wind/x/x.cpp", '#include "wind_field.hpp"', False),
        ("core/network/x.cpp", '// #include "plugin/catalog.hpp" in a comment line', False),
    ]
    failures = 0
    for path, line, bad in cases:
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            (root / "core" / "kernel").mkdir(parents=True)
            f = root / path
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_text("// planted\n" + line + "\n")
            offences = check(root)
            caught = bool(offences)
            if caught != bad:
                failures += 1
                print(f"self-test FAILED: {path}: {line!r}: "
                      f"{'not caught' if bad else 'wrongly refused: ' + '; '.join(offences)}")
            elif bad and not any(o.startswith((path, path.rsplit("/", 1)[0] + ":"))
                                 for o in offences):
                failures += 1
                print(f"self-test FAILED: {path}: {line!r}: caught but not located: {offences}")
    print(f"self-test: {len(cases)} planted includes, {failures} misjudged")
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--root", default=pathlib.Path(__file__).resolve().parent.parent)
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    offences = check(args.root)
    for o in offences:
        print(o)
    if offences:
        print(f"{len(offences)} include(s) against the module layering (scripts/check_layering.py)")
        return 1
    print("layering: every include under core/ and plugins/ follows the module order")
    return 0


if __name__ == "__main__":
    sys.exit(main())
