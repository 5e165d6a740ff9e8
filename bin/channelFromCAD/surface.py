# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of spheroidFoam (LICENSE: GNU GPL v3 or later).
"""A closed triangulated surface (the device's boundary) and the geometric
queries of spheroidChannelFromCAD, in numpy: welding, watertightness,
orientation, area and volume, self-intersection, ray casting (local
thickness, point in volume).

Conventions: points (n, 3) float, triangles (m, 3) int; after orient() the
normals point out of the enclosed volume. Lengths in the CAD unit.
"""
import numpy as np


def weld(points, tris, tol):
    """Merge points closer than tol (rounded to a grid of tol): an STL's
    facets repeat their vertices. Returns (points, tris) without degenerate
    triangles."""
    key = np.round(points/tol).astype(np.int64)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    tris = inverse.reshape(-1)[tris]
    keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 0] != tris[:, 2])
    return points[first], tris[keep]


def edgeCounts(tris):
    """Unique undirected edges (k, 2) and how many triangles share each."""
    e = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
    edges, counts = np.unique(e, axis=0, return_counts=True)
    return edges, counts


def orient(tris):
    """Consistent orientation by a breadth-first walk over shared edges (two
    neighbours traverse their common edge in opposite directions). Returns
    (tris, ok); ok is False if some edge cannot be made consistent (a
    non-orientable or non-manifold surface)."""
    tris = tris.copy()
    m = len(tris)
    de = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    owner = np.tile(np.arange(m), 3)
    und = np.sort(de, axis=1)
    order = np.lexsort((und[:, 1], und[:, 0]))
    und, owner = und[order], owner[order]
    same = np.all(und[1:] == und[:-1], axis=1)
    nbr = [[] for _ in range(m)]
    for i in np.nonzero(same)[0]:
        a, b = owner[i], owner[i + 1]
        nbr[a].append(b)
        nbr[b].append(a)
    done = np.zeros(m, bool)
    ok = True
    for seed in range(m):
        if done[seed]:
            continue
        done[seed] = True
        stack = [seed]
        while stack:
            t = stack.pop()
            dt = {(tris[t, k], tris[t, (k + 1) % 3]) for k in range(3)}
            for n in nbr[t]:
                dn = {(tris[n, k], tris[n, (k + 1) % 3]) for k in range(3)}
                clash = bool(dt & dn)
                if not done[n]:
                    if clash:
                        tris[n] = tris[n, ::-1]
                    done[n] = True
                    stack.append(n)
                elif clash:
                    ok = False
    return tris, ok


def areas(points, tris):
    """Triangle areas and unit normals (right-hand rule)."""
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    cr = np.cross(b - a, c - a)
    n2 = np.linalg.norm(cr, axis=1)
    return 0.5*n2, cr/np.maximum(n2, 1e-300)[:, None]


def volume(points, tris):
    """Enclosed volume by the divergence theorem, V = sum (a . (b x c))/6
    (signed: positive for outward normals)."""
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum()/6.0


def orientOutward(points, tris):
    """orient(), then all normals flipped if the volume comes out negative."""
    tris, ok = orient(tris)
    if volume(points, tris) < 0:
        tris = tris[:, ::-1].copy()
    return tris, ok


def rayHits(points, tris, origins, dirs, chunk=400000):
    """Distances t > 0 along each ray origins[i] + t dirs[i] to every
    triangle it crosses (Moeller-Trumbore). Returns (t, ray, tri) arrays."""
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    e1, e2 = b - a, c - a
    nr, nt = len(origins), len(tris)
    step = max(1, chunk//max(nt, 1))
    out = [], [], []
    for r0 in range(0, nr, step):
        o = origins[r0:r0 + step, None, :]
        d = dirs[r0:r0 + step, None, :]
        p = np.cross(d, e2[None])
        det = np.einsum("rtk,tk->rt", p, e1)
        inv = 1.0/np.where(np.abs(det) < 1e-300, 1e-300, det)
        s = o - a[None]
        u = np.einsum("rtk,rtk->rt", s, p)*inv
        q = np.cross(s, e1[None])
        v = np.einsum("rtk,rtk->rt", d, q)*inv
        t = np.einsum("tk,rtk->rt", e2, q)*inv
        hit = (np.abs(det) > 1e-300) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        r, k = np.nonzero(hit)
        out[0].append(t[r, k])
        out[1].append(r + r0)
        out[2].append(k)
    return tuple(np.concatenate(x) for x in out)


def localThickness(points, tris, samples, eps):
    """The local thickness at the centroids of the triangles `samples`: the
    distance to the opposite wall along the inward normal (rays start eps
    inside; the first hit farther than eps). Returns (centroids, thickness); inf where the ray
    leaves (an open surface)."""
    _, n = areas(points, tris[samples])
    cen = points[tris[samples]].mean(axis=1)
    t, r, k = rayHits(points, tris, cen - eps*n, -n)
    thick = np.full(len(samples), np.inf)
    keep = (t > eps) & (k != samples[r])
    np.minimum.at(thick, r[keep], t[keep] + eps)    # from the wall, not the origin
    return cen, thick


def inside(points, tris, x, nDirs=7, seed=1):
    """Point-in-volume by ray parity: a majority over nDirs random
    directions (a ray through an edge or vertex may count twice)."""
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(nDirs, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    t, r, _ = rayHits(points, tris, np.repeat(np.asarray(x, float)[None], nDirs, 0), d)
    odd = np.bincount(r, minlength=nDirs) % 2
    return odd.sum() > nDirs//2, (t.min() if len(t) else np.inf)


def _segmentsCross(p0, p1, a, b, c):
    """Segments p0-p1 cross triangles abc (row-wise), excluding the ends."""
    d = p1 - p0
    e1, e2 = b - a, c - a
    p = np.cross(d, e2)
    det = np.einsum("ij,ij->i", p, e1)
    ok = np.abs(det) > 1e-14*np.linalg.norm(d, axis=1)**3
    inv = 1.0/np.where(ok, det, 1.0)
    s = p0 - a
    u = np.einsum("ij,ij->i", s, p)*inv
    q = np.cross(s, e1)
    v = np.einsum("ij,ij->i", d, q)*inv
    t = np.einsum("ij,ij->i", e2, q)*inv
    return ok & (u > 0) & (v > 0) & (u + v < 1) & (t > 0) & (t < 1)


def firstSelfIntersection(points, tris):
    """The first pair (i, j) of triangles sharing no vertex whose interiors
    cross (an edge of one passes through the other), or None. Candidate
    pairs come from a uniform grid of buckets of about two mean triangle
    sizes, then bounding-box overlap. Coplanar overlaps are not detected."""
    tp = points[tris]
    lo, hi = tp.min(axis=1), tp.max(axis=1)
    size = 2.0*np.mean(np.linalg.norm(hi - lo, axis=1)) + 1e-300
    glo = lo.min(axis=0)
    i0 = np.floor((lo - glo)/size).astype(np.int64)
    i1 = np.floor((hi - glo)/size).astype(np.int64)
    dims = i1.max(axis=0) + 1
    cells, owners = [], []
    for t in range(len(tris)):
        ix = np.arange(i0[t, 0], i1[t, 0] + 1)
        iy = np.arange(i0[t, 1], i1[t, 1] + 1)
        iz = np.arange(i0[t, 2], i1[t, 2] + 1)
        g = (ix[:, None, None]*dims[1] + iy[None, :, None])*dims[2] + iz[None, None, :]
        cells.append(g.ravel())
        owners.append(np.full(g.size, t))
    cells, owners = np.concatenate(cells), np.concatenate(owners)
    order = np.argsort(cells, kind="stable")
    cells, owners = cells[order], owners[order]
    starts = np.nonzero(np.r_[True, cells[1:] != cells[:-1]])[0]
    ends = np.r_[starts[1:], len(cells)]
    pairs = []
    for s, e in zip(starts, ends):
        if e - s > 1:
            o = owners[s:e]
            a, b = np.triu_indices(len(o), 1)
            pairs.append(np.stack([o[a], o[b]], 1))
    if not pairs:
        return None
    pairs = np.unique(np.sort(np.concatenate(pairs), axis=1), axis=0)
    i, j = pairs[:, 0], pairs[:, 1]
    share = (tris[i][:, :, None] == tris[j][:, None, :]).any(axis=(1, 2))
    over = np.all((lo[i] <= hi[j]) & (lo[j] <= hi[i]), axis=1)
    i, j = i[~share & over], j[~share & over]
    hit = np.zeros(len(i), bool)
    for (x, y) in ((i, j), (j, i)):
        for k in range(3):
            p0, p1 = points[tris[x, k]], points[tris[x, (k + 1) % 3]]
            hit |= _segmentsCross(p0, p1, *(points[tris[y, m]] for m in range(3)))
    if not hit.any():
        return None
    f = np.nonzero(hit)[0][0]
    return int(i[f]), int(j[f])
