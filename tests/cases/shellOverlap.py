#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""shellOverlap.py <case> <bodyA> <bodyB>: at every time the VTK series of
both bodies share (VTK/<body>/spheroid_<step>.vtp, SI), the number of shell
vertices of each body inside the other's closed shell, by the generalised
winding number (Jacobson et al. 2013: the sum of the triangles' signed
solid angles (Van Oosterom & Strackee 1983) over 4 pi; > 1/2 inside).
Prints one line per time, "time nAinB nBinA", and last "max <n> at <time>".
"""
import os
import re
import sys

import numpy as np


def readVtp(path):
    text = open(path).read()
    arrays = dict(re.findall(r"Name='(\w+)'[^>]*>([^<]*)<", text))
    x = np.array(arrays["Points"].split(), float).reshape(-1, 3)
    tri = np.array(arrays["connectivity"].split(), int).reshape(-1, 3)
    return float(re.search(r"time='([^']*)'", text).group(1)), x, tri


def inside(x, tri, q):
    """Winding number of each point q with respect to the surface (x, tri)."""
    a = x[tri[:, 0]][None] - q[:, None]
    b = x[tri[:, 1]][None] - q[:, None]
    c = x[tri[:, 2]][None] - q[:, None]
    la, lb, lc = (np.linalg.norm(v, axis=2) for v in (a, b, c))
    det = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
    den = (la*lb*lc + np.einsum("ijk,ijk->ij", a, b)*lc + np.einsum("ijk,ijk->ij", b, c)*la
           + np.einsum("ijk,ijk->ij", c, a)*lb)
    return (2*np.arctan2(det, den)).sum(axis=1)/(4*np.pi) > 0.5


def main(case, A, B):
    steps = lambda b: {f for f in os.listdir(os.path.join(case, "VTK", b)) if f.endswith(".vtp")}
    worst, when = -1, None
    for f in sorted(steps(A) & steps(B), key=lambda s: int(re.sub(r"\D", "", s))):
        t, xa, ta = readVtp(os.path.join(case, "VTK", A, f))
        _, xb, tb = readVtp(os.path.join(case, "VTK", B, f))
        n = (int(inside(xb, tb, xa).sum()), int(inside(xa, ta, xb).sum()))
        print("%.6g %d %d" % (t, n[0], n[1]))
        if sum(n) > worst:
            worst, when = sum(n), t
    print("max %d at %.6g" % (worst, when))


if __name__ == "__main__":
    main(*sys.argv[1:4])
