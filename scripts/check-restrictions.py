#!/usr/bin/env python3
"""check-restrictions.py NET ROUTES OSM -- does any route make a turn an OSM restriction forbids?

Reads the turn restrictions for cars from OSM (a .osm or .osm.pbf, through `osmium cat -f opl`),
the network with sumolib, and the routes SUMO drives (check-sumo-net --keep DIR leaves them in
DIR/routes.xml; vehicles do not reroute there). Edge ids name their OSM way (`123#0`, `-123#1`,
as roadgen and netconvert write them) and junction ids their nodes (`123`, `cluster_1_2`).
A route breaks a restriction when it passes from its from way onto its to way at a junction
holding its via node (no_*), onto another way there (only_*), or from way, via way, to way in a
row (via ways). Restrictions whose from or to way has no edge (inside a joined junction, or
not in the net) are not judged. Prints the counts and the first violations; exits 1 if any.
"""
import subprocess
import sys
from collections import defaultdict

import sumolib

CARS = {"motorcar", "motor_vehicle", "vehicle"}
KEYS = ["restriction:motorcar", "restriction:motor_vehicle", "restriction:vehicle", "restriction"]


def restrictions(osm):
    opl = subprocess.run(["osmium", "cat", "-t", "relation", "-f", "opl", osm],
                         capture_output=True, text=True, check=True).stdout
    out = []
    for line in opl.splitlines():
        fields = {f[0]: f[1:] for f in line.split(" ") if f}
        tags = dict(t.split("=", 1) for t in fields.get("T", "").split(",") if "=" in t)
        typ = tags.get("type", "")
        if not typ.startswith("restriction"):
            continue
        if ":" in typ and typ.split(":", 1)[1] not in CARS:
            continue
        value = next((tags[k] for k in KEYS if k in tags), None)
        if value is None or not value.startswith(("no_", "only_")):
            continue
        if any(v.strip() in CARS for v in tags.get("except", "").split(";")):
            continue
        members = [m for m in fields.get("M", "").split(",") if "@" in m]
        role = lambda r, k: [int(m.split("@")[0][1:]) for m in members
                             if m.split("@")[1] == r and m[0] == k]
        frm, to = role("from", "w"), role("to", "w")
        vn, vw = role("via", "n"), role("via", "w")
        if len(frm) != 1 or len(to) != 1 or (not vn and not vw):
            continue
        out.append((int(fields["r"]), value.startswith("only_"), frm[0],
                    vn[0] if vn else None, vw, to[0]))
    return out


def way_of(edge):
    return int(edge.lstrip("-").split("#")[0]) if edge.lstrip("-").split("#")[0].isdigit() else None


def nodes_of(junction):
    j = junction[len("cluster_"):] if junction.startswith("cluster_") else junction
    return {int(n) for n in j.split("_") if n.isdigit()}


def main():
    net_file, routes_file, osm = sys.argv[1:4]
    net = sumolib.net.readNet(net_file)
    rs = restrictions(osm)
    # A from or to way with no edge lies inside a joined junction (its movement is the leg that
    # meets it), or is not in the net: such a restriction cannot be judged by way ids.
    ways_in_net = {way_of(e.getID()) for e in net.getEdges()}
    checkable = [r for r in rs if r[2] in ways_in_net and r[5] in ways_in_net]
    by_from = defaultdict(list)
    for r in checkable:
        by_from[r[2]].append(r)
    routes = [v.route[0].edges.split() for v in sumolib.xml.parse(routes_file, "vehicle")]
    broken = []
    moves = 0
    for edges in routes:
        ways = [way_of(e) for e in edges]
        for k in range(len(edges) - 1):
            moves += 1
            for (rid, only, frm, via_node, via_ways, to) in by_from.get(ways[k], []):
                junction = net.getEdge(edges[k]).getToNode().getID()
                if via_node is not None and via_node in nodes_of(junction):
                    if ways[k + 1] == ways[k] and not only:
                        continue
                    if (ways[k + 1] == to) != only:
                        broken.append((rid, edges[k], edges[k + 1]))
                elif via_ways and not only and k + 2 < len(edges):
                    if ways[k + 1] in via_ways and ways[k + 2] == to:
                        broken.append((rid, edges[k], edges[k + 1], edges[k + 2]))
    print(f"restrictions: {len(rs)}, checkable: {len(checkable)}")
    print(f"routes: {len(routes)}, moves: {moves}")
    print(f"violations: {len(broken)}")
    for b in broken[:10]:
        print("  relation", *b)
    sys.exit(1 if broken else 0)


if __name__ == "__main__":
    main()
