"""A membrane mesh as the snapshots write it, made whole again: front tracking writes the nodes
wrapped into its periodic box (x and z), so a capsule that straddles a face comes apart. Shared
by the report's Fig. 2 sections (report_sections/shapes.py) and validation/ft/membrane_roughness.py."""
import numpy as np


def unwrap(x, box, tri):
    """Node positions x (N × 3) with the periodic wrap in x and z undone along the mesh's edges:
    from node 0, each node goes to the periodic image nearest an already placed neighbour. Edges
    are far shorter than half the box, while the capsule itself may span more than half of it
    (L_z = 5a), where the image nearest one reference node would tear it. box None or empty:
    unbounded (BEM), x is returned as it is (as an array)."""
    x = np.array(x, float)
    if not box:
        return x
    n = len(x)
    nbr = [[] for _ in range(n)]
    for a, b, c in tri:
        nbr[a] += (b, c)
        nbr[b] += (c, a)
        nbr[c] += (a, b)
    placed = np.zeros(n, bool)
    placed[0] = True
    stack = [0]
    while stack:
        i = stack.pop()
        for j in nbr[i]:
            if not placed[j]:
                for k in (0, 2):
                    x[j, k] -= box[k] * np.round((x[j, k] - x[i, k]) / box[k])
                placed[j] = True
                stack.append(j)
    if not placed.all():
        raise ValueError("membrane mesh is not connected: cannot unwrap it")
    return x
