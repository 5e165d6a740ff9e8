# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of spheroidFoam (LICENSE: GNU GPL v3 or later).
"""Names of a CAD file's faces that gmsh 4.8 loses on the way to the
surfaces it meshes, and the surfaces they are.

StepFaceNames: the names a STEP file gives its faces, which gmsh 4.8's
OpenCASCADE import drops: ADVANCED_FACE('name', (bounds), surface, sense) of
ISO 10303-21 (AP203/AP214/AP242 exchange structure), each with the corners
of its bounds (VERTEX_POINT -> CARTESIAN_POINT). A named face is matched to
the gmsh surface with the same corners, the STEP's coordinates scaled to
the import's by the ratio of the two bounding boxes of all corners (OCC
converts the file's unit to Geometry.OCCTargetUnit).

StlSolidNames: the solids of an ASCII STL file (solid <name> ... endsolid).
gmsh reads them as separate surfaces whose corners it does not join, so
the solids are meshed as one; each surface classifySurfaces makes takes
the name of the solid its triangles came from (the same coordinates), or
is mixed.

Reference: ISO 10303-21 (clear text encoding) and ISO 10303-42 (topology:
advanced_face, face_bound, edge_loop, oriented_edge, edge_curve,
vertex_point).
"""
import re

import gmsh
import numpy as np

ENTITY = re.compile(r"#(\d+)\s*=\s*([A-Za-z_0-9]+)\s*\((.*)\)\s*$", re.S)
REF = re.compile(r"#(\d+)")
FIRST_STRING = re.compile(r"\s*'((?:[^']|'')*)'")
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def records(text):
    """The records (text up to ';') of the DATA section, strings kept whole."""
    start = text.find("DATA;")
    text = text[start + 5:] if start >= 0 else text
    out, cur, inString = [], [], False
    for ch in text:
        if ch == "'":
            inString = not inString          # '' inside a string toggles twice
        if ch == ";" and not inString:
            out.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    return out


def readEntities(path):
    """{id: (TYPE, parameters)} of the simple entity instances."""
    with open(path, errors="replace") as f:
        text = f.read()
    ents = {}
    for rec in records(text):
        m = ENTITY.match(rec.strip())
        if m:
            ents[int(m.group(1))] = (m.group(2).upper(), m.group(3))
    return ents


def corners(ents, root):
    """Coordinates of the VERTEX_POINTs reachable from entity `root` (the
    bounds of a face: loops, edges, their end vertices)."""
    seen, stack, pts = set(), [root], {}
    while stack:
        i = stack.pop()
        if i in seen or i not in ents:
            continue
        seen.add(i)
        kind, args = ents[i]
        if kind == "VERTEX_POINT":
            ref = REF.findall(args)
            if ref and int(ref[0]) in ents:
                xyz = [float(x) for x in NUMBER.findall(ents[int(ref[0])][1].split(",", 1)[-1])]
                if len(xyz) >= 3:
                    pts[i] = xyz[:3]
        elif kind in ("FACE_OUTER_BOUND", "FACE_BOUND", "EDGE_LOOP", "ORIENTED_EDGE",
                      "VERTEX_LOOP"):
            stack += [int(r) for r in REF.findall(args)]
        elif kind == "EDGE_CURVE":
            stack += [int(r) for r in REF.findall(args)[:2]]     # its two vertices
    return list(pts.values())


class StepFaceNames:
    """The named faces of a STEP file, read once."""
    what = "the STEP file's faces"
    unmatched = "their corners differ: the import healed or split them"

    def __init__(self, path):
        ents = readEntities(path)
        self.faces = {}
        for kind, args in ents.values():
            if kind not in ("ADVANCED_FACE", "FACE_SURFACE"):
                continue
            m = FIRST_STRING.match(args)
            name = m.group(1).replace("''", "'").strip() if m else ""
            if name:
                refs = [int(r) for r in REF.findall(args)][:-1]     # the last is the surface
                pts = [p for r in refs for p in corners(ents, r)]
                self.faces.setdefault(name, []).append(np.array(pts).reshape(-1, 3))
        self.corners = np.array([p for i, (kind, _) in ents.items() if kind == "VERTEX_POINT"
                                 for p in corners(ents, i)]).reshape(-1, 3)

    def names(self):
        return sorted(self.faces)

    def surfacesNamed(self, name, surfs):
        """The gmsh surfaces among `surfs` that are the faces named `name`,
        and how many of those faces match none."""
        faces = self.faces.get(name, [])
        if not faces:
            return [], 0
        mine = {s: surfaceCorners(s) for s in surfs}
        allMine = np.concatenate([c for c in mine.values() if len(c)])
        diagMine = np.linalg.norm(allMine.max(0) - allMine.min(0))
        diagStep = np.linalg.norm(self.corners.max(0) - self.corners.min(0))
        scale = diagMine/diagStep if diagStep > 0 else 1.0
        tol = 1e-6*diagMine
        out, unmatched = [], 0
        for pts in faces:
            hit = [s for s, c in mine.items()
                   if len(pts) and len(c) == len(pts) and sameSet(c, scale*pts, tol)]
            out += hit
            unmatched += not hit
        return sorted(set(out)), unmatched


def surfaceCorners(s):
    pts = gmsh.model.getBoundary([(2, s)], combined=False, oriented=False, recursive=True)
    return np.array([gmsh.model.getValue(0, p, []) for d, p in pts if d == 0]).reshape(-1, 3)


def sameSet(a, b, tol):
    d = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    return (d.min(axis=1) <= tol).all() and (d.min(axis=0) <= tol).all()


def nodeCoordinates():
    """{node tag: its coordinates} of the whole model (exact: as gmsh holds them)."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    return {int(t): tuple(coords[3*i:3*i + 3]) for i, t in enumerate(tags)}


def triangleKeys(s, where):
    """Each 3-node triangle of surface s as the frozenset of its nodes'
    coordinates (`where`, nodeCoordinates())."""
    types, _, nodes = gmsh.model.mesh.getElements(2, s)
    keys = []
    for t, nd in zip(types, nodes):
        if t == 2:
            keys += [frozenset(where[int(n)] for n in nd[k:k + 3]) for k in range(0, len(nd), 3)]
    return keys


class StlSolidNames:
    """The solids of the facets (pts: 3 points per facet, names), then
    surfaces() after classifySurfaces + createGeometry of their union (one
    solid, so that gmsh joins the solids' corners)."""
    what = "the STL file's solid"
    unmatched = "classifySurfaces joined its facets with another solid's into one surface"

    def __init__(self, pts, names):
        self.nameOf = {frozenset(map(tuple, pts[3*i:3*i + 3])): n for i, n in enumerate(names)}

    def surfaces(self, surfs):
        """Each new surface's solid name; a mixed surface is in every
        name's list of mixed surfaces."""
        self.named, self.mixed, self.surfaceOf = {}, {}, {}
        where = nodeCoordinates()
        for s in surfs:
            keys = triangleKeys(s, where)
            self.surfaceOf.update((k, s) for k in keys)
            found = {self.nameOf.get(k, "") for k in keys}
            if len(found) == 1:
                self.named.setdefault(found.pop(), []).append(s)
            else:
                for n in found:
                    self.mixed.setdefault(n, []).append(s)

    def owner(self, pts, tris):
        """The surface of each facet tris of pts (-1: none has its corners)."""
        return np.array([self.surfaceOf.get(frozenset(map(tuple, pts[t])), -1) for t in tris])

    def names(self):
        return sorted(n for n in set(self.named) | set(self.mixed) if n)

    def surfacesNamed(self, name, surfs):
        return (sorted(set(self.named.get(name, [])) & set(surfs)),
                len(self.mixed.get(name, [])))
