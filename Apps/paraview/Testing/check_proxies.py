#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Lints SelfSim's ParaView proxies (Filters/*/ParaView/*.xml) against the headers they expose:
every proxy's class is a public SelfSim class, every property's command is a method of it (a
Set/Add method declared in the header or by a vtkSet…/vtkBoolean macro), and every numeric
property's default lies in its range domain, array lists keep the filter's default, and every
public algorithm has a proxy.

With --objects (the release build, where SelfSim's Python modules are on PYTHONPATH) it also
creates every proxied class and checks, through its getters, that
- each property's default_values are the object's own defaults (the filter owns its defaults,
  the XML repeats them), and
- each parameter setter of the class (Set/Add methods beyond its VTK superclass, SetXToY
  shorthands and XOn/XOff aside) is a property, or is listed with the reason in its module's
  Filters/<Module>/ParaView/NotProperties.txt (lines "vtkClass SetMethod reason").

Usage: check_proxies.py SOURCE_DIR [--objects]
"""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

root = sys.argv[1]
check_objects = "--objects" in sys.argv[2:]
# Setters that are deliberately not properties: {class: {method: reason}}.
NOT_PROPERTIES = {}
for listing in glob.glob(os.path.join(root, "Filters", "*", "ParaView", "NotProperties.txt")):
    for number, line in enumerate(open(listing), 1):
        if line.strip() and not line.startswith("#"):
            fields = line.split(None, 2)
            if len(fields) < 3:
                sys.exit("%s:%d: expected \"vtkClass SetMethod reason\"" % (listing, number))
            NOT_PROPERTIES.setdefault(fields[0], {})[fields[1]] = fields[2].strip()
headers = {os.path.basename(h)[:-2]: h for h in glob.glob(os.path.join(root, "Filters", "*", "vtk*.h"))}
# Methods every algorithm has (vtkAlgorithm, vtkPolyDataAlgorithm).
inherited = {"SetInputConnection", "AddInputConnection", "RemoveAllInputs", "SetFileName"}
problems, proxied = [], set()


def methods(cls):
    """The Set/Add methods a class declares, its own and through SelfSim superclasses."""
    text = open(headers[cls]).read()
    found = set(re.findall(r"\b((?:Set|Add|Remove)\w+)\s*\(", text))
    for macro, name in re.findall(r"vtk(Set\w*Macro|BooleanMacro)\(\s*(\w+)", text):
        found.add("Set" + name)
    parent = re.search(r"class \w+ " + cls + r" : public (\w+)", text)
    if parent and parent.group(1) in headers:
        found |= methods(parent.group(1))
    return found


def check_object(where, cls, proxy):
    """Defaults against the getters; every parameter setter a property (see the module doc)."""
    import selfsim

    obj = getattr(selfsim, cls)()
    vtk_base = next(k for k in type(obj).__mro__[1:] if not k.__module__.startswith("selfsim"))
    base_methods = set(dir(vtk_base))
    setters = {m for m in dir(obj) if m.startswith(("Set", "Add", "Remove")) and m not in base_methods}
    shorthand = {m for m in setters
                 if (re.match(r"Set(\w+?)To[A-Z]", m)
                     and any(m.startswith(s + "To") for s in setters if s != m))
                 or (m.endswith(("On", "Off")) and "Set" + re.sub("(On|Off)$", "", m) in setters)}
    covered = {p.get(a) for p in proxy for a in ("command", "clean_command") if p.get(a)}
    exempt = NOT_PROPERTIES.get(cls, {})
    for setter in sorted(setters - shorthand - covered - set(exempt)):
        problems.append("%s: %s.%s is neither a property nor in NotProperties.txt"
                        % (where, cls, setter))
    for setter in sorted(set(exempt) & covered):
        problems.append("%s: %s is a property and also in NotProperties.txt" % (where, setter))
    for prop in proxy:
        command, default = prop.get("command", ""), prop.get("default_values")
        if (prop.tag not in ("IntVectorProperty", "DoubleVectorProperty", "StringVectorProperty")
                or default is None or not command.startswith("Set")
                or prop.get("repeat_command") or prop.get("information_only")):
            continue
        getter = getattr(obj, "Get" + command[3:], None)
        if getter is None:
            continue
        actual = getter()
        if prop.tag == "StringVectorProperty":
            ok = (actual or "") == default
        else:
            expected = [float(v) for v in default.split()]
            values = list(actual) if isinstance(actual, (tuple, list)) else [actual]
            ok = len(values) == len(expected) and all(
                abs(float(a) - e) <= 1e-6 * max(1.0, abs(e)) for a, e in zip(values, expected))
        if not ok:
            problems.append("%s: %s default_values \"%s\" but %s.Get%s() is %r"
                            % (where, prop.get("name"), default, cls, command[3:], actual))


for path in sorted(glob.glob(os.path.join(root, "Filters", "*", "ParaView", "*.xml"))):
    tree = ElementTree.parse(path)
    for proxy in [p for tag in ("SourceProxy", "WriterProxy") for p in tree.iter(tag)]:
        cls, name = proxy.get("class"), proxy.get("name")
        where = "%s: %s" % (os.path.relpath(path, root), name)
        if cls not in headers:
            problems.append("%s: class %s is not a public SelfSim class" % (where, cls))
            continue
        proxied.add(cls)
        if proxy.find("Documentation") is None or not proxy.find("Documentation").get("short_help"):
            problems.append("%s: no Documentation short_help" % where)
        known = methods(cls) | inherited
        for prop in proxy:
            command = prop.get("command")
            if command and command not in known:
                problems.append("%s: property %s calls %s, which %s does not have"
                                % (where, prop.get("name"), command, cls))
            if prop.tag in ("IntVectorProperty", "DoubleVectorProperty"):
                defaults = [float(v) for v in prop.get("default_values", "nan").split()]
                for domain in prop:
                    if domain.tag in ("IntRangeDomain", "DoubleRangeDomain"):
                        # One bound per element, or one for all; a missing bound is open.
                        lows = [float(v) for v in domain.get("min", "-inf").split()]
                        highs = [float(v) for v in domain.get("max", "inf").split()]
                        for k, value in enumerate(defaults):
                            low, high = lows[min(k, len(lows) - 1)], highs[min(k, len(highs) - 1)]
                            if not low <= value <= high:
                                problems.append("%s: %s default %s outside [%s, %s]"
                                                % (where, prop.get("name"), value, low, high))
            # ParaView replaces a default that is not an array of the input by its own first
            # pick; the filter owns its defaults, so array lists keep them (NoDefault).
            if (prop.tag == "StringVectorProperty" and prop.find("ArrayListDomain") is not None
                    and prop.find("Hints/NoDefault") is None):
                problems.append("%s: %s has an array list without <Hints><NoDefault/></Hints>"
                                % (where, prop.get("name")))
        if check_objects:
            check_object(where, cls, proxy)
algorithms = sorted(c for c, h in headers.items()
                    if re.search(r": public vtk\w*(Algorithm|Reader|Writer)\b", open(h).read())
                    and "vtkAbstractTypeMacro" not in open(h).read())
missing = [c for c in algorithms if c not in proxied]
print("%d proxies; %d public algorithms without one yet: %s"
      % (len(proxied), len(missing), ", ".join(missing)))
problems += ["%s is a public algorithm without a proxy" % c for c in missing]
for problem in problems:
    print("FAIL: " + problem)
sys.exit(1 if problems else 0)
