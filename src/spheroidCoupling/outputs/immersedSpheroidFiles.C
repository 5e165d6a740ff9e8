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

#include "immersedSpheroidFiles.H"
#include "spheroidDataWriter.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::unique_ptr<Foam::OFstream> Foam::immersedSpheroidFiles::open
(
    const word& name,
    const string& header
) const
{
    std::unique_ptr<OFstream> os(new OFstream(path(runTime_, name, body_)));
    os->precision(17);
    *os << header.c_str();
    return os;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedSpheroidFiles::immersedSpheroidFiles
(
    const Time& runTime,
    const bool withWall,
    const word& body
)
:
    runTime_(runTime),
    body_(body)
{
    if (!Pstream::master())
    {
        return;
    }
    momentum_ = open
    (
        "momentum.dat",
        "# momentum.dat: the particles' momentum balance over each fluid"
        " step [kg m/s], SI\n"
        "# P(t) - P(t - deltaT) = Jfluid + Jext to round-off: Jfluid the"
        " impulse the fluid gave the particles (it received -Jfluid),"
        " Jext that of the walls and the load\n"
        "# P counts the shell only where it carries momentum (not with"
        " ibm's massless markers)\n"
        "# time Px Py Pz JfluidX JfluidY JfluidZ JextX JextY JextZ\n"
    );
    balance_ = open
    (
        "balance.dat",
        "# balance.dat: after each fluid step, SI: the momentum of the"
        " fluid (rho sum U V) and of the particles [kg m/s], and the"
        " coupling's force on the fluid [N]\n"
        "# time fluidPx fluidPy fluidPz particlesPx particlesPy"
        " particlesPz totalPx totalPy totalPz forceX forceY forceZ\n"
    );
    if (withWall)
    {
        wall_ = open
        (
            "wall.dat",
            "# wall.dat: after each fluid step, SI: the shell's"
            " nearest vertex-wall distance [m], the vertices in the"
            " contact range, the wall film's force on the fluid [N]"
            " and the vertices it acts under (0 without a film)\n"
            "# time distance inRange filmForceX filmForceY filmForceZ"
            " filmVertices\n"
        );
    }
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::fileName Foam::immersedSpheroidFiles::path
(
    const Time& runTime,
    const word& name,
    const word& body
)
{
    return spheroidDataWriter::outputDir(runTime, body)/name;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedSpheroidFiles::momentumStart(const vector& P)
{
    if (momentum_)
    {
        *momentum_
            << runTime_.value() << ' ' << P.x() << ' ' << P.y() << ' '
            << P.z() << " 0 0 0 0 0 0" << nl;
    }
}


void Foam::immersedSpheroidFiles::momentumRow
(
    const vector& P,
    const vector& Jfluid,
    const vector& Jext
)
{
    if (momentum_)
    {
        *momentum_
            << runTime_.value() << ' ' << P.x() << ' ' << P.y() << ' '
            << P.z() << ' ' << Jfluid.x() << ' ' << Jfluid.y() << ' '
            << Jfluid.z() << ' ' << Jext.x() << ' ' << Jext.y() << ' '
            << Jext.z() << nl;
    }
}


void Foam::immersedSpheroidFiles::balanceRow
(
    const vector& Pfluid,
    const vector& Pparticles,
    const vector& F
)
{
    if (balance_)
    {
        const vector P = Pfluid + Pparticles;
        *balance_
            << runTime_.value()
            << ' ' << Pfluid.x() << ' ' << Pfluid.y() << ' ' << Pfluid.z()
            << ' ' << Pparticles.x() << ' ' << Pparticles.y() << ' '
            << Pparticles.z()
            << ' ' << P.x() << ' ' << P.y() << ' ' << P.z()
            << ' ' << F.x() << ' ' << F.y() << ' ' << F.z() << endl;
    }
}


void Foam::immersedSpheroidFiles::wallRow
(
    const scalar distance,
    const label inRange,
    const vector& filmForce,
    const label filmVertices
)
{
    if (wall_)
    {
        *wall_
            << runTime_.value() << ' ' << distance << ' ' << inRange
            << ' ' << filmForce.x() << ' ' << filmForce.y() << ' '
            << filmForce.z() << ' ' << filmVertices << endl;
    }
}


void Foam::immersedSpheroidFiles::writeSetup
(
    const scalar Kf,
    const scalar MfByDeltaT,
    const scalarList& filmSetup,
    const bool filmOnFluid
) const
{
    if (!Pstream::master())
    {
        return;
    }
    OFstream os(path(runTime_, "setup.dat", body_));
    os.precision(17);
    os  << "# setup.dat: derived set-up values of the coupled run, SI"
        << nl << "# name value unit" << nl
        << "fluidStiffness " << Kf << " kg/s" << nl
        << "fluidMassByDeltaT " << MfByDeltaT << " kg/s" << nl;
    if (filmSetup.size())
    {
        const scalarList& s = filmSetup;
        os  << "filmActsOnFluid " << label(filmOnFluid) << " -" << nl
            << "filmViscosity " << s[0] << " Pa.s" << nl
            << "filmMinGap " << s[1] << " m" << nl
            << "filmMaxGap " << s[2] << " m" << nl
            << "wallCellDistanceMin " << s[3] << " m" << nl
            << "wallCellDistanceMax " << s[4] << " m" << nl;
    }
}


// ************************************************************************* //
