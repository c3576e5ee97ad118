#!/usr/bin/python3
"""Reads the native app's accessibility tree as a Linux screen reader (Orca) does, over AT-SPI
with pyatspi, and drives the app through it. Run by scripts/atspi-check.sh, which starts the
session bus, the AT-SPI bus and the app under Xvfb. Fails (exit 1) naming what it missed.

Checks: the app is on the AT-SPI desktop; Pause, Step and Reset are push buttons; the c slider
carries its value; the metrics and the claims are tables of rows with headers; the arm view is
an image whose description tells the pose; pressing Pause through AT-SPI's Action pauses the
app (the button becomes Play); setting the c slider through AT-SPI's Value sets c (its value
box shows it).
"""
import json
import sys
import time

import pyatspi

problems = []


def check(condition, what):
    if not condition:
        problems.append(what)
    return condition


def nodes(node):
    """Every node under `node`, depth first."""
    yield node
    for i in range(node.childCount):
        child = node.getChildAtIndex(i)
        if child is not None:
            yield from nodes(child)


def the_app(seconds):
    deadline = time.time() + seconds
    while time.time() < deadline:
        desktop = pyatspi.Registry.getDesktop(0)
        for i in range(desktop.childCount):
            app = desktop.getChildAtIndex(i)
            # The tree is there once its panels are: more than the window alone.
            if app is not None and app.name == "fuzzyarm" and sum(1 for _ in nodes(app)) > 50:
                return app
        time.sleep(0.5)
    return None


def find(app, role, name):
    for node in nodes(app):
        if node.getRoleName() == role and node.name == name:
            return node
    return None


def wait_for(what, condition, seconds=10):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if condition():
            return True
        time.sleep(0.3)
    problems.append(f"{what} within {seconds} s")
    return False


def main():
    app = the_app(60)
    if app is None:
        print("atspi: the app never appeared on the AT-SPI desktop", file=sys.stderr)
        return 1
    found = {"nodes": sum(1 for _ in nodes(app))}
    for name in ["Pause", "Step", "Reset"]:
        check(find(app, "push button", name) is not None, f"no push button {name!r}")
    slider = find(app, "slider", "c (sliding slope)")
    if check(slider is not None, "no slider 'c (sliding slope)'"):
        value = slider.queryValue()
        found["c"] = [value.minimumValue, value.currentValue, value.maximumValue]
        check(value.minimumValue < value.currentValue < value.maximumValue, f"c's value {found['c']}")
    for name, columns in [("the metrics of each run", 12), ("the paper's claims beside the measured figures", 4)]:
        table = find(app, "table", name)
        if not check(table is not None, f"no table {name!r}"):
            continue
        rows = [table.getChildAtIndex(i) for i in range(table.childCount)]
        rows = [r for r in rows if r is not None and r.getRoleName() == "table row"]
        header = [rows[0].getChildAtIndex(i).getRoleName() for i in range(rows[0].childCount)] if rows else []
        found[name] = {"rows": len(rows), "header": len(header)}
        check(len(rows) >= 2 and header == ["column header"] * columns, f"{name}: rows {len(rows)}, header {header}")
        check(all(r.getChildAtIndex(0).getRoleName() == "row header" for r in rows[1:]), f"{name}: a row without its header")
    arm = find(app, "image", "arm view")
    if check(arm is not None, "no image 'arm view'"):
        found["arm_view"] = arm.description
        check(arm.description.startswith("At t = "), f"the arm view's description: {arm.description!r}")
    # Driven through the tree: Pause pressed by its action, then c set by its value.
    pause = find(app, "push button", "Pause")
    if pause is not None:
        pause.queryAction().doAction(0)
        wait_for("Pause pressed through AT-SPI to become Play", lambda: find(app, "push button", "Play") is not None)
    if slider is not None:
        slider.queryValue().currentValue = 33.0
        box = find(app, "spin button", "c (sliding slope)")
        # Its value box is another widget on the same value: it shows what the app took.
        wait_for("c set through AT-SPI to show 33 in its value box",
                 lambda: box is not None and abs(box.queryValue().currentValue - 33.0) < 1e-9)
    print("atspi: " + json.dumps(found))
    for problem in problems:
        print(f"atspi: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
