#!/usr/bin/env python3
"""Writes hilltown.osm, roadgen's embedded demo: a small fictional hill town.

The town is laid out in metres around its square and converted to lon/lat near 45.0 N, 6.0 E.
It has a signalised X junction, a T, a Y fork, a 5-leg junction, a four-arm roundabout, a bridge
over a river (with a footpath passing under it), a one-way street, a oneway=-1 road, a hairpin
climb, dead ends, and a few ways that are not roads. Run it again after editing the layout:
  python3 src/demo/make_hilltown.py > src/demo/hilltown.osm
"""
import math

LAT0, LON0 = 45.0, 6.0
M_PER_DEG_LAT = 111_320.0
M_PER_DEG_LON = M_PER_DEG_LAT * math.cos(math.radians(LAT0))

nodes = {}  # id -> (x, y, tags)


def node(nid, x, y, **tags):
    nodes[nid] = (x, y, tags)
    return nid


ways = []  # (id, [node ids], tags)


def way(wid, refs, **tags):
    ways.append((wid, refs, {k.replace("__", ":"): v for k, v in tags.items()}))


# Main street, west to east, with a T, a signalised X and a Y fork.
for nid, x, y in [(1, -450, 0), (2, -300, 5), (3, -200, 0), (4, -100, -3), (6, 100, 2),
                  (7, 200, 0), (8, 300, -5), (9, 450, 0)]:
    node(nid, x, y)
node(5, 0, 0, highway="traffic_signals")
way(101, [1, 2, 3, 4, 5], highway="primary", name="Carrer Major", lanes="3", lanes__forward="2",
    lanes__backward="1", turn__lanes__forward="left|through;right", maxspeed="50")
way(102, [5, 6, 7, 8, 9], highway="primary", name="Carrer Major", lanes="2", maxspeed="50")

# Roundabout south of the square: 16 nodes, counter-clockwise, radius 25 m.
RC, RR = (0.0, -290.0), 25.0
ring = []
for k in range(16):
    a = math.radians(90 + 22.5 * k)
    ring.append(node(200 + k, RC[0] + RR * math.cos(a), RC[1] + RR * math.sin(a)))
way(110, ring + [ring[0]], highway="tertiary", junction="roundabout", name="Plaça Rodona")
north, west, south, east = ring[0], ring[4], ring[8], ring[12]

# Church street: roundabout - X - 5-leg junction.
node(10, 0, -130); node(11, 5, 120); node(12, 0, 250)
way(103, [north, 10, 5, 11, 12], highway="residential", name="Carrer de l'Església")

# Bakery street (T at node 3) and the one-way upper street to the 5-leg junction.
node(13, -200, 100); node(14, -200, 200); node(15, -100, 235)
way(104, [3, 13, 14], highway="residential", name="Carrer del Forn")
way(105, [14, 15, 12], highway="residential", name="Carrer Alt", oneway="yes")

# The Y fork: a road leaving the main street at 45 degrees, ending in a dead end.
node(16, 260, 60); node(17, 330, 130); node(18, 420, 200)
way(106, [7, 16, 17, 18], highway="tertiary", name="Camí de la Font")

# The other legs of the 5-leg junction at node 12.
node(19, 120, 260); node(20, 200, 250); node(21, 260, 300)
way(107, [12, 19, 20, 21], highway="residential", name="Carrer del Sol")
node(22, -10, 330); node(23, 40, 380); node(24, -20, 430); node(25, 30, 480)
way(108, [12, 22, 23, 24, 25], highway="unclassified", name="Pujada del Castell")
node(26, 90, 330); node(27, 170, 400)
way(109, [12, 26, 27], highway="residential", name="Carrer Nou")

# Roads out of the roundabout: west, east (one-way towards the ring, drawn the other way), south
# over the river bridge.
node(30, -200, -300); node(31, -400, -320)
way(111, [west, 30, 31], highway="secondary", name="Carretera de l'Oest", maxspeed="70")
node(32, 200, -295); node(33, 420, -300)
way(112, [east, 32, 33], highway="secondary", name="Carretera de l'Est", oneway="-1")
node(34, 0, -360); node(35, 0, -400); node(36, 5, -520)
way(113, [south, 34], highway="secondary", name="Carretera del Riu")
way(114, [34, 35], highway="secondary", name="Pont del Riu", bridge="yes", layer="1")
way(115, [35, 36], highway="secondary", name="Carretera del Riu")

# Not part of the vehicle network: a riverside footpath under the bridge, the river, a track.
node(40, -300, -380); node(41, 300, -380)
way(116, [40, 41], highway="footway", name="Passeig del Riu")
node(42, -300, -382); node(43, 300, -382)
way(117, [42, 43], waterway="river", name="Riu")
node(44, 100, 560)
way(118, [25, 44], highway="track")


def esc(s):
    return s.replace("&", "&amp;").replace('"', "&quot;").replace("<", "&lt;").replace("'", "&apos;")


print("<?xml version='1.0' encoding='UTF-8'?>")
print('<osm version="0.6" generator="roadgen make_hilltown.py">')
xs = [x for x, _, _ in nodes.values()]
ys = [y for _, y, _ in nodes.values()]
lat = lambda y: LAT0 + y / M_PER_DEG_LAT
lon = lambda x: LON0 + x / M_PER_DEG_LON
print(f'  <bounds minlat="{lat(min(ys)):.7f}" minlon="{lon(min(xs)):.7f}" maxlat="{lat(max(ys)):.7f}" maxlon="{lon(max(xs)):.7f}"/>')
for nid in sorted(nodes):
    x, y, tags = nodes[nid]
    attrs = f'id="{nid}" version="1" lat="{lat(y):.7f}" lon="{lon(x):.7f}"'
    if tags:
        print(f"  <node {attrs}>")
        for k, v in sorted(tags.items()):
            print(f'    <tag k="{esc(k)}" v="{esc(v)}"/>')
        print("  </node>")
    else:
        print(f"  <node {attrs}/>")
for wid, refs, tags in sorted(ways):
    print(f'  <way id="{wid}" version="1">')
    for r in refs:
        print(f'    <nd ref="{r}"/>')
    for k, v in sorted(tags.items()):
        print(f'    <tag k="{esc(k)}" v="{esc(v)}"/>')
    print("  </way>")
print("</osm>")
