# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of spheroidFoam (LICENSE: GNU GPL v3 or later).
"""The device in gmsh: import (STEP/IGES through OpenCASCADE, STL through
classifySurfaces + createGeometry), its boundary as a triangle soup, the
inlet/outlet/walls groups, the thickness-based size field and the
tetrahedral mesh. Everything in the CAD unit; gmsh must be initialised.

References: C. Geuzaine, J.-F. Remacle (2009), Gmsh: a 3-D finite element
mesh generator with built-in pre- and post-processing facilities, Int. J.
Numer. Meth. Eng. 79(11), 1309-1331; OpenCASCADE Technology, STEP/IGES
translators (https://dev.opencascade.org).
"""
import math
import struct

import gmsh
import numpy as np

from .dictionary import InputError

OCC_UNITS = {"m": "M", "mm": "MM", "um": "UM"}
METRES = {"m": 1.0, "mm": 1e-3, "um": 1e-6}


def readStl(path):
    """Points (3 per facet) and facets of an ASCII or binary STL file, and
    the name of the solid of each facet (ASCII: solid <name>; else "")."""
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack("<I", data[80:84])[0] if len(data) >= 84 else -1
    if len(data) == 84 + 50*n:
        rec = np.frombuffer(data[84:], dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)),
                                                        ("a", "<u2")]), count=n)
        pts = rec["v"].reshape(-1, 3).astype(float)
        solids = [""]*n
    else:
        words = data.decode("ascii", "replace").split()
        xyz, solids, solid = [], [], ""
        for i, w in enumerate(words):
            if w == "solid":
                solid = words[i + 1] if i + 1 < len(words) and words[i + 1] != "facet" else ""
            elif w == "vertex":
                xyz.append([float(words[i + 1]), float(words[i + 2]), float(words[i + 3])])
            elif w == "endfacet":
                solids.append(solid)
        pts = np.array(xyz).reshape(-1, 3)
    if len(pts) == 0 or len(pts) % 3 or len(solids) != len(pts)//3:
        raise InputError(path, None, "not an STL file (no facets found)")
    return pts, np.arange(len(pts)).reshape(-1, 3), solids


def writeStl(path, pts, tris):
    """One ASCII solid of the facets (the coordinates exact: %.17g)."""
    with open(path, "w") as f:
        f.write("solid device\n")
        for t in tris:
            f.write("facet normal 0 0 0\n outer loop\n")
            for p in pts[t]:
                f.write("  vertex %.17g %.17g %.17g\n" % tuple(p))
            f.write(" endloop\nendfacet\n")
        f.write("endsolid device\n")


def importStep(path, unit):
    """The solid of a STEP/IGES file in the unit `unit` (OCC converts from
    the file's own unit, keeping its tolerances). gmsh 4.8 cannot set the
    target unit of its IGES reader: an IGES file is read in OCC's default
    unit, mm, and scaled to `unit`. Returns the volume tag."""
    iges = path.lower().endswith((".iges", ".igs"))
    gmsh.option.setString("Geometry.OCCTargetUnit", "" if iges else OCC_UNITS[unit])
    try:
        gmsh.model.occ.importShapes(path)
    except Exception as e:
        raise InputError(path, None, "OpenCASCADE cannot read it: %s" % e)
    if iges and unit != "mm":
        k = METRES["mm"]/METRES[unit]
        gmsh.model.occ.dilate(gmsh.model.occ.getEntities(), 0, 0, 0, k, k, k)
    gmsh.model.occ.synchronize()
    vols = gmsh.model.getEntities(3)
    if not vols:
        raise InputError(path, None, "no solid in the file (%d faces): the device must be "
                         "one closed solid, the fluid volume" % len(gmsh.model.getEntities(2)))
    if len(vols) > 1:
        gmsh.model.occ.fuse(vols[:1], vols[1:])
        gmsh.model.occ.synchronize()
        vols = gmsh.model.getEntities(3)
    return vols[0][1]


def importStl(path, solidNames=None):
    """The STL as discrete surfaces (sharp edges above 40 deg split them),
    reparametrised for remeshing, and a volume inside them. solidNames
    (a faceNames.StlSolidNames) learns which surfaces each solid became."""
    gmsh.merge(path)
    gmsh.model.mesh.classifySurfaces(40*math.pi/180, True, True, math.pi)
    gmsh.model.mesh.createGeometry()
    surfs = [s[1] for s in gmsh.model.getEntities(2)]
    if solidNames is not None:
        solidNames.surfaces(surfs)
    loop = gmsh.model.geo.addSurfaceLoop(surfs)
    vol = gmsh.model.geo.addVolume([loop])
    gmsh.model.geo.synchronize()
    return vol


def boundarySurfaces(vol):
    return [abs(s[1]) for s in gmsh.model.getBoundary([(3, vol)], oriented=False)]


def surfaceSoup(surfs):
    """The current 2-D mesh of the surfaces as (points, tris, surfaceOfTri)."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = np.zeros(int(tags.max()) + 1, np.int64)
    index[tags.astype(np.int64)] = np.arange(len(tags))
    points = coords.reshape(-1, 3)
    tris, owner = [], []
    for s in surfs:
        types, _, nodes = gmsh.model.mesh.getElements(2, s)
        for t, nd in zip(types, nodes):
            if t == 2:                                   # 3-node triangles
                tri = index[nd.astype(np.int64)].reshape(-1, 3)
                tris.append(tri)
                owner.append(np.full(len(tri), s))
    return points, np.concatenate(tris), np.concatenate(owner)


def onPlane(points, point, normal, tol):
    n = np.asarray(normal, float)
    n /= np.linalg.norm(n)
    return np.abs((points - np.asarray(point, float)) @ n) <= tol


def classify(surfs, planes, names, tol, dictPath, stepNames=None, noNames=""):
    """Surfaces of each of `planes` {patch: (point, normal) or None} or
    `names` {patch: name}: gmsh's entity and physical names and, for a
    STEP or STL file, its face names (`stepNames`, a faceNames object);
    the others are walls. `noNames`: why a file may have no names, for the error."""
    groups = {}
    for patch in ("inlet", "outlet"):
        found = []
        if names.get(patch):
            found = surfacesNamed(names[patch], surfs, stepNames, dictPath, patch)
            if not found:
                known = cadNames(surfs, stepNames)
                raise InputError(dictPath, patch + "/name", "no face or physical group named "
                                 "'%s' in the CAD file (its names: %s)"
                                 % (names[patch], " ".join(known) if known
                                    else "none" + noNames))
        else:
            point, normal = planes[patch]
            for s in surfs:
                _, xyz, _ = gmsh.model.mesh.getNodes(2, s, includeBoundary=True)
                if len(xyz) and onPlane(xyz.reshape(-1, 3), point, normal, tol).all():
                    found.append(s)
            if not found:
                raise InputError(dictPath, patch, "no face of the device lies on the %s plane "
                                 "(point %s, normal %s, in the CAD unit; tolerance %.3g)"
                                 % (patch, fmt(point), fmt(normal), tol))
        groups[patch] = found
    both = set(groups["inlet"]) & set(groups["outlet"])
    if both:
        raise InputError(dictPath, "outlet", "faces %s are on both the inlet and the outlet"
                         % sorted(both))
    groups["walls"] = [s for s in surfs if s not in groups["inlet"] + groups["outlet"]]
    return groups


def cadNames(surfs, stepNames=None):
    names = [gmsh.model.getPhysicalName(2, t) for _, t in gmsh.model.getPhysicalGroups(2)]
    for s in surfs:
        try:
            names.append(gmsh.model.getEntityName(2, s))
        except Exception:
            pass
    if stepNames is not None:
        names += stepNames.names()
    return sorted({n.split("/")[-1] for n in names if n})


def surfacesNamed(name, surfs, stepNames, dictPath, patch):
    out = []
    for _, t in gmsh.model.getPhysicalGroups(2):
        if gmsh.model.getPhysicalName(2, t) == name:
            out += [int(s) for s in gmsh.model.getEntitiesForPhysicalGroup(2, t)]
    for s in surfs:
        try:
            if gmsh.model.getEntityName(2, s).split("/")[-1] == name:
                out.append(s)
        except Exception:
            pass
    if stepNames is not None:
        found, unmatched = stepNames.surfacesNamed(name, surfs)
        if unmatched:
            raise InputError(dictPath, patch + "/name", "%d of %s named '%s' match no "
                             "surface that gmsh meshes (%s); give the %s as a plane"
                             % (unmatched, stepNames.what, name, stepNames.unmatched, patch))
        out += found
    return sorted(set(out) & set(surfs))


def fmt(v):
    return "(%s)" % " ".join("%.6g" % x for x in v)


def sizeField(centres, thickness, radius, cellsAcross, growth, lo, hi, path):
    """The cell size h(x) = min(hMax, min_s [h_s + (growth - 1) max(0, |x - x_s| - r_s)]),
    h_s = thickness_s/cellsAcross at the sample points x_s, each standing
    for the ball of radius r_s around it (its triangle): the local
    thickness resolved by cellsAcross cells, graded so that neighbouring
    cells differ by at most the factor `growth`. Written on a regular grid
    for gmsh's Structured field (nodes z fastest). Returns the field tag."""
    ok = np.isfinite(thickness)
    xs, hs, rs = centres[ok], thickness[ok]/cellsAcross, radius[ok]
    hMax = hs.max()
    span = hi - lo
    g = max(hs.min(), span.max()/60.0)
    n = np.maximum(2, np.ceil(span/g).astype(int) + 1)
    axes = [lo[k] + span[k]*np.arange(n[k])/(n[k] - 1) for k in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, 3)
    h = np.full(len(grid), hMax)
    for i in range(0, len(xs), 256):
        d = np.linalg.norm(grid[:, None, :] - xs[None, i:i + 256, :], axis=2)
        d = np.maximum(0.0, d - rs[None, i:i + 256])
        h = np.minimum(h, (hs[None, i:i + 256] + (growth - 1.0)*d).min(axis=1))
    with open(path, "w") as f:
        f.write("%.12g %.12g %.12g\n" % tuple(lo))
        f.write("%.12g %.12g %.12g\n" % tuple(span/(n - 1)))
        f.write("%d %d %d\n" % tuple(n))
        np.savetxt(f, h, fmt="%.8g")
    fld = gmsh.model.mesh.field.add("Structured")
    gmsh.model.mesh.field.setString(fld, "FileName", path)
    gmsh.model.mesh.field.setNumber(fld, "TextFormat", 1)
    gmsh.model.mesh.field.setNumber(fld, "SetOutsideValue", 1)
    gmsh.model.mesh.field.setNumber(fld, "OutsideValue", hMax)
    gmsh.model.mesh.field.setAsBackgroundMesh(fld)
    return hs.min(), hMax


def meshVolume(vol, groups, mshPath, curvatureSegments, clear):
    """Tetrahedra in the background size field, the patches as physical
    groups, written as MSH 2.2 (gmshToFoam's format). clear: remove the
    coarse sampling mesh first (CAD); an STL's discrete surfaces keep
    their facets, which parametrise them for the remeshing."""
    if clear:
        gmsh.model.mesh.clear()
    for name, surfs in groups.items():
        gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, surfs), name)
    gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, [vol]), "fluid")
    for k, v in (("MeshSizeExtendFromBoundary", 0), ("MeshSizeFromPoints", 0),
                 ("MeshSizeMax", 1e22), ("MeshSizeMin", 0),
                 ("MeshSizeFromCurvature", curvatureSegments), ("Algorithm", 6),
                 ("Algorithm3D", 1), ("Optimize", 1), ("MshFileVersion", 2.2),
                 ("SaveAll", 0), ("Binary", 0)):
        gmsh.option.setNumber("Mesh." + k, v)
    gmsh.model.mesh.generate(3)
    gmsh.write(mshPath)
    _, elems, _ = gmsh.model.mesh.getElements(3)
    return sum(len(e) for e in elems)
