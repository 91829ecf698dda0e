#!/usr/bin/env python3
"""Checks the include direction between app/'s folders (docs/developer.md, issue 20).

Each folder of app/ may include only the app folders listed for it below (and itself), so the
folders form no cycle: workbench -> docks -> dialogs -> jobs, study beside them. Usage:
  check_app_layers.py ROOT         exit 0 when every include keeps the direction, else 1 and one
                                   line per offending include (file:line: folder -> folder)
  check_app_layers.py --self-test  checks the checker on a made-up tree
"""
import os
import re
import sys
import tempfile

ALLOWED = {
    "study": set(),
    "jobs": set(),
    "dialogs": {"jobs"},
    "docks": {"dialogs", "jobs", "study"},
    "workbench": {"docks", "dialogs", "jobs", "study"},
    "cli": {"study"},
    "rig": set(),
}
INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]+"([a-z_]+)/', re.M)


def offences(root):
    found = []
    app = os.path.join(root, "app")
    for folder in sorted(os.listdir(app)):
        base = os.path.join(app, folder)
        if not os.path.isdir(base):
            continue
        if folder not in ALLOWED:
            found.append(f"app/{folder}: a folder with no rule in check_app_layers.py")
            continue
        for dirpath, _, files in os.walk(base):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.join(dirpath, name)
                text = open(path, encoding="utf-8").read()
                for m in INCLUDE.finditer(text):
                    target = m.group(1)
                    if target in ALLOWED and target != folder and target not in ALLOWED[folder]:
                        line = text.count("\n", 0, m.start()) + 1
                        rel = os.path.relpath(path, root)
                        found.append(f"{rel}:{line}: {folder} -> {target}")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as root:
        for folder, text in {"docks": '#include "jobs/job.h"\n#include "docks/a.h"\n',
                             "jobs": '\n#include "docks/x.h"\n'}.items():
            os.makedirs(os.path.join(root, "app", folder))
            open(os.path.join(root, "app", folder, "a.cpp"), "w").write(text)
        got = offences(root)
        want = ["app/jobs/a.cpp:2: jobs -> docks"]
        if got != want:
            print("self-test failed:", got, "!=", want)
            return 1
    return 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2:
        print(__doc__)
        return 2
    found = offences(argv[1])
    for line in found:
        print(line)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
