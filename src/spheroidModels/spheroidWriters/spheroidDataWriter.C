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

#include "spheroidDataWriter.H"

#include "meshCheck.h"
#include "shapeObservables.h"

#include "OSspecific.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// Kinetic energy 1/2 m sum |v|^2 of the columns [first, first + n) of v
scalar kinetic(const dpd::Points& v, const label first, const label n, const scalar m)
{
    return n > 0 ? 0.5*m*v.middleCols(first, n).squaredNorm() : 0;
}


void writePolygon(OFstream& os, const dpd::Polygon2& poly, const scalar L)
{
    for (const auto& p : poly)
    {
        os  << L*p.x() << ' ' << L*p.y() << nl;
    }
    if (!poly.empty())
    {
        os  << L*poly.front().x() << ' ' << L*poly.front().y() << nl;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::spheroidDataWriter::writeHeader
(
    const spheroidLoad& load,
    const string& title
)
{
    const dpd::Vec3 d = camera_.direction(), u = camera_.u, v = camera_.v;
    const label nPts = tracker_.options().numPoints;

    DynamicList<string> cols;
    cols.append("time [s]");
    cols.append("centroidX [m]  (mean of the shell vertices)");
    cols.append("centroidY [m]");
    cols.append("centroidZ [m]");
    cols.append("lengthX [m]  (extent of the shell along X)");
    cols.append("lengthY [m]");
    cols.append("lengthZ [m]");
    cols.append("area [m^2]  (surface area of the shell)");
    cols.append("volume [m^3]  (enclosed volume)");
    cols.append("energyInPlane [J]  (eq. 9 or the FE law; a force-free WLC-POW spring has U > 0)");
    cols.append("energyBending [J]  (eq. 12)");
    cols.append("energyAreaGlobal [J]  (eq. 13, first term)");
    cols.append("energyAreaLocal [J]  (eq. 13, second term)");
    cols.append("energyVolume [J]  (eq. 14)");
    cols.append("energyCorePairs [J]  (eq. 2, conservative)");
    cols.append("energyKineticShell [J]  (1/2 m v^2, m the model vertex mass rho_s A0tot/Nv in kg)");
    cols.append("energyKineticCore [J]");
    cols.append("meanStrain [-]  (mean of the segment strains, paper Fig. 6)");
    cols.append("perimeterStrain [-]  (P/P(t=0) - 1)");
    cols.append("meanChordStrain [-]  (straight segments)");
    cols.append("perimeter [m]  (of the outline)");
    cols.append("projectedArea [m^2]  (inside the outline)");
    for (label k = 0; k < nPts; ++k)
    {
        cols.append
        (
            "strain" + Foam::name(k) + " [-]  (segment from point "
          + Foam::name(k) + " to " + Foam::name((k + 1) % nPts) + ")"
        );
    }
    const wordList names(load.observableNames());
    const wordList units(load.observableUnits());
    forAll(names, i)
    {
        cols.append(names[i] + " [" + units[i] + "]  (load)");
    }
    cols.append("velocityX [m/s]  (mean velocity of the shell vertices)");
    cols.append("velocityY [m/s]");
    cols.append("velocityZ [m/s]");
    forAll(extraColumns_, i)
    {
        cols.append(extraColumns_[i]);
    }

    OFstream& os = *dat_;
    os  << "# spheroid.dat: the DPD spheroid of dpdSpheroidFoam, SI units,"
        << " one row per write time" << nl
        << "# " << title.c_str() << nl
        << "# load: " << load.description().c_str() << nl
        << "# camera: looking along (" << d.x() << ' ' << d.y() << ' ' << d.z()
        << "), image horizontal u = (" << u.x() << ' ' << u.y() << ' ' << u.z()
        << "), vertical v = (" << v.x() << ' ' << v.y() << ' ' << v.z()
        << "); " << nPts << " outline points at fixed angles from +u about"
        << " the outline's area centroid" << nl;
    forAll(cols, i)
    {
        os  << "# column " << (i + 1) << ": " << cols[i].c_str() << nl;
    }
    os  << '#';
    forAll(cols, i)
    {
        os  << ' ' << cols[i].substr(0, cols[i].find(' ')).c_str();
    }
    os  << nl;
}


void Foam::spheroidDataWriter::writeOutline
(
    const word& timeName,
    const dpd::Polygon2& outline,
    const dpd::OutlineStrain& strain,
    const scalar L
) const
{
    mkDir(dir_/"outline");
    OFstream os(dir_/"outline"/timeName + ".dat");
    os.precision(10);
    os  << "# outline of the spheroid seen by the strain camera at t = "
        << timeName << " s; image coordinates u, v [m]" << nl
        << "# index 0: silhouette (closed polygon): u v" << nl;
    writePolygon(os, outline, L);
    os  << nl << nl
        << "# index 1: the " << strain.points.size() << " outline points:"
        << " k u [m] v [m] strain of segment k (k -> k+1) [-]" << nl;
    for (size_t k = 0; k < strain.points.size(); ++k)
    {
        os  << k << ' ' << L*strain.points[k].x() << ' '
            << L*strain.points[k].y() << ' ' << strain.segmentStrains[k] << nl;
    }
}


void Foam::spheroidDataWriter::writeShape
(
    const word& timeName,
    const dpd::TriMesh& shell,
    const dpd::MeshTopology& topology,
    const scalar L
) const
{
    // x z looking along -Y (u = X, v = Z); y z looking along X (u = Y, v = Z)
    const dpd::Camera xz = dpd::Camera::fromDirection(-dpd::Vec3::UnitY(), dpd::Vec3::UnitX());
    const dpd::Camera yz = dpd::Camera::fromDirection(dpd::Vec3::UnitX(), dpd::Vec3::UnitY());

    mkDir(dir_/"shape");
    OFstream os(dir_/"shape"/timeName + ".dat");
    os.precision(10);
    os  << "# silhouettes of the spheroid at t = " << timeName << " s [m]" << nl
        << "# index 0: in the X-Z plane (seen along Y): x z" << nl;
    writePolygon(os, dpd::silhouette(shell, topology, xz), L);
    os  << nl << nl << "# index 1: in the Y-Z plane (seen along X): y z" << nl;
    writePolygon(os, dpd::silhouette(shell, topology, yz), L);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fileName Foam::spheroidDataWriter::outputDir
(
    const Time& runTime,
    const word& body
)
{
    const fileName top(runTime.globalPath()/"postProcessing"/"spheroid");
    return
        (body.empty() ? top : top/body)
       /runTime.timeName(runTime.startTime().value());
}


Foam::spheroidDataWriter::spheroidDataWriter
(
    const Time& runTime,
    const dpd::Camera& camera,
    const label numPoints,
    const spheroidLoad& load,
    const string& title,
    const List<string>& extraColumns,
    const word& body
)
:
    dir_(outputDir(runTime, body)),
    camera_(camera),
    tracker_([numPoints]{ dpd::OutlineStrainOptions o; o.numPoints = numPoints; return o; }()),
    extraColumns_(extraColumns),
    dat_()
{
    mkDir(dir_);
    dat_.reset(new OFstream(dir_/"spheroid.dat"));
    dat_->precision(10);
    writeHeader(load, title);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidDataWriter::setReference
(
    const dpd::TriMesh& shell,
    const dpd::MeshTopology& topology
)
{
    tracker_.setReference(dpd::silhouette(shell, topology, camera_));
}


void Foam::spheroidDataWriter::setReference
(
    const scalarList& segments,
    const scalarList& chords,
    const scalar perimeter
)
{
    tracker_.setReferenceLengths
    (
        std::vector<double>(segments.begin(), segments.end()),
        std::vector<double>(chords.begin(), chords.end()),
        perimeter
    );
}


void Foam::spheroidDataWriter::write
(
    const Time& runTime,
    const dpd::SpheroidModel& model,
    const spheroidLoad& load,
    const scalarList& extra
)
{
    if (extra.size() != extraColumns_.size())
    {
        FatalErrorInFunction
            << extra.size() << " values for the " << extraColumns_.size()
            << " extra columns of " << dir_/"spheroid.dat"
            << abort(FatalError);
    }
    const dpd::UnitScaling& u = model.parameters().units;
    const scalar L = u.length();
    const label nv = model.numShell(), nc = model.numCore();
    const scalar mass = model.parameters().mass;
    const scalar vertexMass = model.parameters().vertexMass;

    const dpd::TriMesh shell = model.shell();
    const dpd::Vec3 c = dpd::centroid(shell.x);
    const dpd::Vec3 ext = dpd::extents(shell.x);
    const dpd::SpheroidEnergies& e = model.energies();

    const dpd::Polygon2 outline =
        dpd::silhouette(shell, model.topology(), camera_);
    const dpd::OutlineStrain s = tracker_.measure(outline);

    OFstream& os = *dat_;
    os  << runTime.value()
        << ' ' << L*c.x() << ' ' << L*c.y() << ' ' << L*c.z()
        << ' ' << L*ext.x() << ' ' << L*ext.y() << ' ' << L*ext.z()
        << ' ' << u.toSI(dpd::Quantity::Area, dpd::surfaceArea(shell))
        << ' ' << u.toSI(dpd::Quantity::Volume, dpd::signedVolume(shell))
        << ' ' << u.energyToSI(e.membrane.inPlane)
        << ' ' << u.energyToSI(e.membrane.bending)
        << ' ' << u.energyToSI(e.membrane.areaGlobal)
        << ' ' << u.energyToSI(e.membrane.areaLocal)
        << ' ' << u.energyToSI(e.membrane.volume)
        << ' ' << u.energyToSI(e.corePairs)
        << ' ' << u.energyToSI(kinetic(model.velocities(), 0, nv, vertexMass))
        << ' ' << u.energyToSI(kinetic(model.velocities(), nv, nc, mass))
        << ' ' << s.meanStrain
        << ' ' << s.perimeterStrain
        << ' ' << s.meanChordStrain
        << ' ' << L*s.perimeter
        << ' ' << L*L*s.projectedArea;
    for (const double ek : s.segmentStrains)
    {
        os  << ' ' << ek;
    }
    for (const scalar obs : load.observables(shell.x, u))
    {
        os  << ' ' << obs;
    }
    const dpd::Vec3 vc = model.velocities().leftCols(nv).rowwise().mean();
    os  << ' ' << u.velocityToSI(vc.x()) << ' ' << u.velocityToSI(vc.y())
        << ' ' << u.velocityToSI(vc.z());
    for (const scalar e : extra)
    {
        os  << ' ' << e;
    }
    os  << endl;

    writeOutline(runTime.timeName(), outline, s, L);
    writeShape(runTime.timeName(), shell, model.topology(), L);
}


// ************************************************************************* //
