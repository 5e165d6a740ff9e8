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

#include "membraneFluxMeter.H"

#include "meshCheck.h"
#include "netFlux.h"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneFluxMeter::membraneFluxMeter
(
    const dpd::Points& x,
    const scalar t
)
:
    rowX_(x),
    rowTime_(t),
    rowUSum_(),
    rowU0_(),
    rowSteps_(0)
{}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::List<Foam::string> Foam::membraneFluxMeter::columns()
{
    return
    {
        "throughFlux [m^3/s]  (fluid passing through the membrane since the"
        " last row: the flux of u - v through the half of the shell that"
        " faces the flow, n.e > 0, e along the mean of u; u the fluid velocity"
        " at the vertices averaged over the interval (trapezoidal) and freed"
        " of its net flux through the shell, v their mean velocity)",
        "volumeRate [m^3/s]  (dV/dt of the enclosed volume since the last row:"
        " the net leak into the membrane)"
    };
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneFluxMeter::addStep(const vectorField& u)
{
    if (rowSteps_++ == 0)
    {
        rowU0_ = u;
        rowUSum_ = u;
    }
    else
    {
        rowUSum_ += u;
    }
}


Foam::scalarList Foam::membraneFluxMeter::fluxes
(
    const dpd::SpheroidModel& model,
    const dpd::UnitScaling& units,
    vectorField uX,
    const scalar t
)
{
    const label nv = model.numShell();
    const scalar vUnit = units.velocityToSI(1);
    const dpd::Points x = model.positions().leftCols(nv);
    const scalar interval = t - rowTime_;
    const bool stepped = rowSteps_ > 0 && interval > 0;

    // u over the interval (trapezoidal: the steps' u^n, half the first and
    // the last), freed of its net flux (the flow's is zero, the
    // interpolation's is not: netFlux.h), less v
    if (stepped)
    {
        uX = (rowUSum_ + 0.5*(uX - rowU0_))/rowSteps_;
    }
    dpd::Points w(3, nv);
    for (label i = 0; i < nv; ++i)
    {
        w.col(i) = dpd::Vec3(uX[i].x(), uX[i].y(), uX[i].z())/vUnit;
    }
    dpd::removeNetFlux(model.triangles(), x, w);
    w -=
        stepped
      ? dpd::Points((x - rowX_)/units.timeToModel(interval))
      : dpd::Points(model.velocities().leftCols(nv));

    // Signed over the downstream half: a porous membrane lets the flow
    // through there, while thermal jitter of the vertices averages out
    const vector e = sum(uX)/(mag(sum(uX)) + VSMALL);
    const dpd::Vec3 e3(e.x(), e.y(), e.z());
    scalar through = 0;
    for (const dpd::Triangle& tri : model.triangles())
    {
        const dpd::Vec3 an =
            0.5
           *(x.col(tri[1]) - x.col(tri[0])).cross(x.col(tri[2]) - x.col(tri[0]));
        if (an.dot(e3) > 0)
        {
            through +=
                an.dot(w.col(tri[0]) + w.col(tri[1]) + w.col(tri[2]))/3;
        }
    }
    through *= units.toSI(dpd::Quantity::Area, 1)*vUnit;

    scalar rate = 0;
    if (stepped)
    {
        dpd::TriMesh now = model.shell(), before = now;
        before.x = rowX_;
        rate =
            units.toSI
            (
                dpd::Quantity::Volume,
                dpd::signedVolume(now) - dpd::signedVolume(before)
            )/interval;
    }

    rowX_ = x;
    rowTime_ = t;
    rowSteps_ = 0;
    return {through, rate};
}


// ************************************************************************* //
