#!/usr/bin/env bash
# The tool API's boundary (docs/ARCHITECTURE.md, "What a tool may include"):
# a tool (game/tools/<tool>/, examples/<plugin>/) includes the engine, the
# tool API of game/ and its own folder, never the application (game/app/, the
# Session), the document's editor or store, or another tool.
# Usage: tool_boundary_test.sh SOURCE_DIR
set -u
src="$1"
python3 - "$src" <<'PY'
import os, re, sys
src = sys.argv[1]
allowed = [r"engine/", r"game/core/", r"game/workbench/(?!session\.h|workbench_state\.h)", r"game/document/document\.h", r"game/document/drawing_commands\.h", r"game/document/command_params\.h",
           r"game/document/ribbon_cage\.h", r"game/switching/", r"game/gesture/", r"game/view/floor_grid\.h",
           r"game/plugins/plugin_abi\.h", r"tests/game/tools/tool_world\.h", r"tests/"]
bad = []
for root in ("game/tools", "examples"):
    for folder in sorted(os.listdir(os.path.join(src, root))):
        base = os.path.join(src, root, folder)
        if not os.path.isdir(base):
            continue
        own = f"{root}/{folder}/"
        for dirpath, _, files in os.walk(base):
            for name in files:
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.join(dirpath, name)
                for n, line in enumerate(open(path, encoding="utf-8"), 1):
                    m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                    if not m:
                        continue
                    inc = m.group(1)
                    if inc.startswith(own) or any(re.match(a, inc) for a in allowed):
                        continue
                    bad.append(f"{os.path.relpath(path, src)}:{n}: includes {inc}")
if bad:
    print("FAIL: tools include what is not the tool API:")
    print("\n".join(bad))
    sys.exit(1)
print("tool boundary: ok")
PY
