#!/usr/bin/env python3
"""Areas of a SUMO net's junction shapes (m², in the net's projected frame), as bench-simulation.sh
compares them with roadgen's Intersections: count, median, 95th percentile and largest, over every
junction that is not internal or a dead end (the junctions a road network has), and per type.
Needs shapely (the validators' venv has it).

    junction-areas.py NET.net.xml
"""
import sys
import xml.etree.ElementTree as ET
from collections import defaultdict

from shapely.geometry import Polygon

areas = defaultdict(list)
for _, el in ET.iterparse(sys.argv[1]):
    if el.tag == "junction":
        kind, shape = el.get("type"), el.get("shape")
        if kind != "internal" and shape:
            pts = [tuple(map(float, p.split(",")[:2])) for p in shape.split()]
            if len(pts) >= 3:
                # buffer(0): netconvert's shapes may touch themselves; the area is what is paved.
                areas[kind].append(Polygon(pts).buffer(0).area)
    if el.tag in ("junction", "edge"):
        el.clear()


def line(label, values):
    v = sorted(values)
    if v:
        print(f"{label}: {len(v)} junctions, median {v[len(v) // 2]:.1f} m², "
              f"p95 {v[int(len(v) * 0.95)]:.1f} m², largest {v[-1]:.1f} m²")


line("junction shapes (not dead ends)", [a for k, v in areas.items() if k != "dead_end" for a in v])
for kind in sorted(areas):
    line(f"  {kind}", areas[kind])
