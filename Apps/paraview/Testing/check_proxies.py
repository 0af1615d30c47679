#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Lints SelfSim's ParaView proxies (Filters/*/ParaView/*.xml) against the headers they expose:
every proxy's class is a public SelfSim class, every property's command is a method of it (a
Set/Add method declared in the header or by a vtkSet…/vtkBoolean macro), and every numeric
property's default lies in its range domain. Prints the classes that have no proxy yet.

Usage: check_proxies.py SOURCE_DIR
"""
import glob
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

root = sys.argv[1]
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


for path in sorted(glob.glob(os.path.join(root, "Filters", "*", "ParaView", "*.xml"))):
    tree = ElementTree.parse(path)
    for proxy in tree.iter("SourceProxy"):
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
                default = float(prop.get("default_values", "nan"))
                for domain in prop:
                    if domain.tag in ("IntRangeDomain", "DoubleRangeDomain"):
                        low, high = float(domain.get("min")), float(domain.get("max"))
                        if not low <= default <= high:
                            problems.append("%s: %s default %s outside [%s, %s]"
                                            % (where, prop.get("name"), default, low, high))
algorithms = sorted(c for c, h in headers.items()
                    if re.search(r": public vtk\w*(Algorithm|Reader|Writer)\b", open(h).read())
                    and "vtkAbstractTypeMacro" not in open(h).read())
missing = [c for c in algorithms if c not in proxied]
print("%d proxies; %d public algorithms without one yet: %s"
      % (len(proxied), len(missing), ", ".join(missing)))
for problem in problems:
    print("FAIL: " + problem)
sys.exit(1 if problems else 0)
