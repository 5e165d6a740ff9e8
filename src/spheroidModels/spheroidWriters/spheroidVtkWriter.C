/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | spheroidFoam: cancer spheroids in microchannels
   \\    /   O peration     | built on OpenFOAM: The Open Source CFD Toolbox
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 spheroidFoam developers
-------------------------------------------------------------------------------
License
    This file is part of spheroidFoam.

    spheroidFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    spheroidFoam is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; without even the implied warranty of
    MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the GNU
    General Public License for more details.

    You should have received a copy of the GNU General Public License
    along with spheroidFoam (LICENSE).  If not, see
    <http://www.gnu.org/licenses/>.
\*---------------------------------------------------------------------------*/

#include "spheroidVtkWriter.H"

#include "foamVtkSurfaceWriter.H"
#include "OSspecific.H"

#include <cstdio>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// Gives a file written under the temporary name tmp its name: a write that
// failed (an unwritable VTK/, a directory in the way) is an error, and a
// kill leaves the old file or the new one, never half of one (rename(2) is
// atomic and, unlike Foam::mv, never moves into a directory)
void commitFile(const fileName& tmp, const fileName& file)
{
    if (!isFile(tmp) || std::rename(tmp.c_str(), file.c_str()) != 0)
    {
        FatalErrorInFunction
            << "Cannot write " << file << ", the spheroid's VTK output: "
            << file.path() << " must be a writable directory, with no"
            << " directory of that file's name in it"
            << exit(FatalError);
    }
}


// Columns of p (model units) times scale, as a vectorField
vectorField toField(const dpd::Points& p, const scalar scale)
{
    vectorField v(p.cols());
    forAll(v, i)
    {
        v[i] = scale*vector(p(0, i), p(1, i), p(2, i));
    }
    return v;
}


scalarField triangleAreas
(
    const dpd::Points& x,
    const std::vector<dpd::Triangle>& tri
)
{
    scalarField a(tri.size());
    forAll(a, k)
    {
        const dpd::Triangle& t = tri[k];
        a[k] =
            0.5*(x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0])).norm();
    }
    return a;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidVtkWriter::spheroidVtkWriter
(
    const Time& runTime,
    const dpd::TriMesh& reference,
    const bool restart,
    const word& body
)
:
    dir_(body.empty() ? runTime.globalPath()/"VTK" : runTime.globalPath()/"VTK"/body),
    faces_(reference.tri.size()),
    reference_(reference.x),
    referenceArea_(triangleAreas(reference.x, reference.tri)),
    series_()
{
    forAll(faces_, k)
    {
        const dpd::Triangle& t = reference.tri[k];
        faces_[k] = face(labelList({t[0], t[1], t[2]}));
    }

    if (!mkDir(dir_) || !isDir(dir_))
    {
        FatalErrorInFunction
            << "Cannot create the directory " << dir_ << " for the spheroid's"
            << " VTK output (is there a file of that name?)"
            << exit(FatalError);
    }
    if (restart)
    {
        // Keep the entries up to and including the start time
        series_.load
        (
            dir_/"spheroid.vtp",
            true,
            runTime.value() + 0.5*runTime.deltaTValue()
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidVtkWriter::write
(
    const Time& runTime,
    const dpd::SpheroidModel& model,
    spheroidLoad& load
)
{
    const dpd::UnitScaling& u = model.parameters().units;
    const label nv = model.numShell();

    const dpd::Points x = model.positions().leftCols(nv);
    const pointField points(toField(x, u.length()));

    // The load's part of the force: evaluated alone at the same positions
    dpd::Points fLoad = dpd::Points::Zero(3, model.positions().cols());
    load.addForce(model.positions(), nv, fLoad);

    const scalarField areas(triangleAreas(x, model.triangles()));

    const word fileStem("spheroid_" + Foam::name(label(model.stepCount())));

    // Written under a temporary name, then renamed (commitFile)
    const fileName tmpStem(dir_/fileStem + ".tmp");
    Foam::rm(tmpStem + ".vtp");
    vtk::surfaceWriter writer
    (
        points,
        faces_,
        vtk::outputOptions(vtk::formatType::INLINE_ASCII),
        tmpStem,
        false       // serial
    );
    writer.setTime(instant(runTime.value(), runTime.timeName()));
    writer.writeTimeValue();
    writer.writeGeometry();

    writer.beginCellData(1);
    writer.write("arealStrain", scalarField(areas/referenceArea_ - 1));

    writer.beginPointData(4);
    writer.write("displacement", toField(x - reference_, u.length()));
    writer.write
    (
        "velocity",
        toField(model.velocities().leftCols(nv), u.velocityToSI(1))
    );
    writer.write("force", toField(model.forces().leftCols(nv), u.force()));
    writer.write("loadForce", toField(fLoad.leftCols(nv), u.force()));
    writer.close();
    commitFile(tmpStem + ".vtp", dir_/fileStem + ".vtp");

    series_.append(runTime.value(), fileName(fileStem + ".vtp"));
    Foam::rm(dir_/"spheroid.vtp.tmp.series");
    series_.write(dir_/"spheroid.vtp.tmp");
    commitFile(dir_/"spheroid.vtp.tmp.series", dir_/"spheroid.vtp.series");
}


// ************************************************************************* //
