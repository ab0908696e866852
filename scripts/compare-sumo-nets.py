#!/usr/bin/env python3
"""Side by side figures of two SUMO networks (ours and netconvert's, say): edges, junctions, lanes,
total lane length, internal lanes, and the share of edges in the largest strongly connected
component of the passenger-car graph. Needs sumolib (SUMO_HOME/tools on sys.path).

    compare-sumo-nets.py A.net.xml B.net.xml
"""
import os
import sys

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", ""), "tools"))
import sumolib  # noqa: E402


def largest_scc_share(net):
    """Tarjan's algorithm, iterative, over edges that allow passenger cars."""
    edges = [e for e in net.getEdges(withInternal=False) if e.allows("passenger")]
    succ = {e.getID(): [o.getID() for o in e.getOutgoing() if o.allows("passenger")] for e in edges}
    index, low, on_stack, stack, best, counter = {}, {}, set(), [], 0, [0]
    for root in succ:
        if root in index:
            continue
        work = [(root, iter(succ[root]))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in succ:
                    continue
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(succ[w])))
                    advanced = True
                    break
                if w in on_stack:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                size = 0
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    size += 1
                    if w == v:
                        break
                best = max(best, size)
    return best / max(1, len(succ)), len(succ)


def figures(path):
    net = sumolib.net.readNet(path, withInternal=True)
    normal = [e for e in net.getEdges(withInternal=False)]
    internal = [e for e in net.getEdges(withInternal=True) if e.getFunction() == "internal"]
    lanes = [lane for e in normal for lane in e.getLanes()]
    share, car_edges = largest_scc_share(net)
    return {
        "edges": len(normal),
        "edges open to cars": car_edges,
        "junctions": len(net.getNodes()),
        "lanes": len(lanes),
        "lane km": round(sum(lane.getLength() for lane in lanes) / 1000, 1),
        "internal lanes": sum(len(e.getLanes()) for e in internal),
        "largest SCC share (cars)": f"{100 * share:.1f} %",
    }


def main():
    a, b = sys.argv[1], sys.argv[2]
    fa, fb = figures(a), figures(b)
    print(f"{'':28} {os.path.basename(a):>24} {os.path.basename(b):>24}")
    for k in fa:
        print(f"{k:28} {str(fa[k]):>24} {str(fb[k]):>24}")


if __name__ == "__main__":
    main()
