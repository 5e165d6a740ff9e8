# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of spheroidFoam (LICENSE: GNU GPL v3 or later).
"""The OpenFOAM side of spheroidChannelFromCAD: gmshToFoam, patch types,
scaling to metres, checkMesh, the patch areas of constant/polyMesh, and the
files it writes (constant/deviceGeometry, 0/U, 0/p). SI units throughout."""
import os
import re
import subprocess

import numpy as np

from .dictionary import InputError

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  spheroidFoam: written by spheroidChannelFromCAD from system/channelDict
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""


def run(args, log):
    """Runs an OpenFOAM utility in the case, its output in log; True if it
    exited with 0."""
    with open(log, "w") as f:
        return subprocess.run(args, stdout=f, stderr=subprocess.STDOUT).returncode == 0


def toFoam(msh, scale):
    """gmshToFoam, walls of type wall, points scaled to metres, checkMesh.
    Returns the mesh volume [m3] from checkMesh; raises on a failure."""
    if not run(["gmshToFoam", msh], "log.gmshToFoam"):
        raise InputError(msh, None, "gmshToFoam failed (see log.gmshToFoam)")
    # gmshToFoam writes every patch as a plain patch
    if not run(["foamDictionary", "constant/polyMesh/boundary", "-entry",
                "entry0/walls/type", "-set", "wall"], "log.foamDictionary"):
        raise InputError("constant/polyMesh/boundary", "walls", "cannot set the type wall")
    if not run(["transformPoints", "-scale", "(%.17g %.17g %.17g)" % ((scale,)*3)],
               "log.transformPoints"):
        raise InputError("constant/polyMesh", None, "transformPoints failed")
    ok = run(["checkMesh", "-constant"], "log.checkMesh")
    text = open("log.checkMesh").read()
    if not ok or "\nMesh OK." not in text:
        failed = [l.strip() for l in text.splitlines() if "***" in l or "FAILED" in l]
        raise InputError("constant/polyMesh", None, "checkMesh failed (see log.checkMesh):\n"
                         + "\n".join(failed[:10]))
    m = re.search(r"Total volume = ([-0-9.eE+]+)", text)
    if m is None:
        raise InputError("log.checkMesh", None, "no 'Total volume' line: cannot compare the "
                         "mesh volume with the CAD's")
    return float(m.group(1).rstrip(".")), text


def _foamList(path):
    """The body of an ASCII OpenFOAM list file (after the header)."""
    text = open(path).read()
    if re.search(r"format\s+binary", text[:2000]):
        raise InputError(path, "writeFormat", "binary mesh files: set writeFormat ascii "
                         "in system/controlDict")
    body = text[text.index("}", text.index("FoamFile")) + 1:]
    return re.sub(r"//[^\n]*", "", body)


def patchAreas():
    """Areas [m2] of the patches of constant/polyMesh (ASCII), from its
    points, faces and boundary files (triangle fans of each face)."""
    mesh = "constant/polyMesh/"
    body = _foamList(mesh + "points")
    pts = np.array(re.findall(r"\(([-0-9.eE+]+) ([-0-9.eE+]+) ([-0-9.eE+]+)\)", body), float)
    text = open(mesh + "faces").read()
    body = _foamList(mesh + "faces")
    if "faceCompactList" in text[:2000]:
        lists = re.findall(r"\d+\s*\(([^)]*)\)", body)
        offsets = np.array(lists[0].split(), int)
        flat = np.array(lists[1].split(), int)
        faces = [flat[offsets[i]:offsets[i + 1]] for i in range(len(offsets) - 1)]
    else:
        faces = [np.array(f.split(), int) for f in re.findall(r"\d+\(([^)]*)\)", body)]
    areas = {}
    bnd = _foamList(mesh + "boundary")
    for name, block in re.findall(r"(\w+)\s*\{([^}]*)\}", bnd):
        n = int(re.search(r"nFaces\s+(\d+)", block).group(1))
        s = int(re.search(r"startFace\s+(\d+)", block).group(1))
        a = 0.0
        for f in faces[s:s + n]:
            p = pts[f]
            a += 0.5*np.linalg.norm(np.cross(p[1:-1] - p[0], p[2:] - p[0]).sum(axis=0))
        areas[name] = a
    return areas


def patchTypes():
    bnd = _foamList("constant/polyMesh/boundary")
    return {n: re.search(r"\btype\s+(\w+)", b).group(1)
            for n, b in re.findall(r"(\w+)\s*\{([^}]*)\}", bnd)}


def writeDict(path, cls, obj, body):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER % (cls, obj) + body + "\n// " + "*"*73 + " //\n")


def writeFlow(flowRate, pressureDrop, rho):
    """0/U and 0/p: a flow rate Q [m3/s] enters through flowRateInletVelocity
    with the profile extrapolated from the first cells (the developed
    inflow), p = 0 at the outlet; or a pressure drop dp [Pa] as the
    kinematic inlet pressure dp/rho [m2/s2] against 0 at the outlet."""
    if flowRate is not None:
        uIn = ("        type                flowRateInletVelocity;\n"
               "        volumetricFlowRate  %.9g;   // [m3/s]\n"
               "        extrapolateProfile  yes;\n"
               "        value               uniform (0 0 0);" % flowRate)
        pIn = "        type            zeroGradient;"
    else:
        uIn = ("        type            pressureInletOutletVelocity;\n"
               "        value           uniform (0 0 0);")
        pIn = ("        type            fixedValue;   // dp/rho, dp = %.9g Pa, rho = %.9g kg/m3\n"
               "        value           uniform %.9g;" % (pressureDrop, rho, pressureDrop/rho))
    bc = "boundaryField\n{\n    inlet\n    {\n%s\n    }\n    outlet\n    {\n%s\n    }\n" \
         "    walls\n    {\n%s\n    }\n}\n"
    writeDict("0/U", "volVectorField", "U",
              "dimensions      [0 1 -1 0 0 0 0];\n\ninternalField   uniform (0 0 0);\n\n"
              + bc % (uIn, "        type            zeroGradient;",
                      "        type            noSlip;"))
    writeDict("0/p", "volScalarField", "p",
              "dimensions      [0 2 -2 0 0 0 0];   // kinematic pressure p/rho\n\n"
              "internalField   uniform 0;\n\n"
              + bc % (pIn, "        type            fixedValue;\n        value           uniform 0;",
                      "        type            zeroGradient;"))
