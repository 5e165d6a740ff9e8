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

#include "twoPatchLoad.H"
#include "checkEntries.H"
#include "spheroidEntryChecks.H"

#include "patchLoad.h"

// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

dpd::Vec3 Foam::spheroidLoads::twoPatchLoad::patchCentroid
(
    const dpd::Points& x,
    const std::vector<int>& ids
)
{
    dpd::Vec3 c = dpd::Vec3::Zero();
    for (const int i : ids)
    {
        c += x.col(i);
    }
    return c/static_cast<double>(ids.size());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidLoads::twoPatchLoad::twoPatchLoad
(
    const dictionary& dict,
    const vector& defaultAxis,
    const scalar defaultFraction
)
:
    spheroidLoad(dict),
    force_(spheroidFoam::getInRange(dict, "force", 0, 1, true, false, "N")),
    axis_(spheroidFoam::getDirectionOrDefault(dict, "axis", defaultAxis)),
    contactFraction_
    (
        spheroidFoam::getInRangeOrDefault
        (
            dict, "contactFraction", defaultFraction, 0, 0.5, true, false, ""
        )
    ),
    forceModel_(0),
    plus_(),
    minus_()
{
    spheroidFoam::checkEntries
    (
        dict, {"type", "force", "axis", "contactFraction"}
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidLoads::twoPatchLoad::setUp
(
    const dpd::Points& referenceShell,
    const dpd::UnitScaling& units
)
{
    forceModel_ = units.forceToModel(force_);

    // Without contactFraction: one vertex per end (ceil(0.5) = 1)
    const scalar fraction =
        contactFraction_ > 0
      ? contactFraction_
      : 0.5/static_cast<double>(referenceShell.cols());

    try
    {
        const dpd::Points xc =
            referenceShell.colwise() - referenceShell.rowwise().mean();
        plus_ = dpd::extremeVertices(xc, axis(), fraction);
        minus_ = dpd::extremeVertices(xc, -axis(), fraction);
    }
    catch (const dpd::InputError& err)
    {
        spheroidFoam::coreInputError(dict_, err, "Cannot set up the load");
    }
}


Foam::wordList Foam::spheroidLoads::twoPatchLoad::observableNames() const
{
    return wordList({"poleDistance", "axialLength", "transverseLength"});
}


Foam::wordList Foam::spheroidLoads::twoPatchLoad::observableUnits() const
{
    return wordList({"m", "m", "m"});
}


Foam::scalarList Foam::spheroidLoads::twoPatchLoad::observables
(
    const dpd::Points& xShell,
    const dpd::UnitScaling& units
) const
{
    const dpd::Vec3 a = axis();

    // Two unit vectors normal to the axis
    dpd::Vec3 t1 = a.unitOrthogonal();
    dpd::Vec3 t2 = a.cross(t1);

    const Eigen::RowVectorXd pa = a.transpose()*xShell;
    const Eigen::RowVectorXd p1 = t1.transpose()*xShell;
    const Eigen::RowVectorXd p2 = t2.transpose()*xShell;

    const scalar dPoles =
        (patchCentroid(xShell, plus_) - patchCentroid(xShell, minus_)).norm();
    const scalar axial = pa.maxCoeff() - pa.minCoeff();
    const scalar transverse = max
    (
        p1.maxCoeff() - p1.minCoeff(),
        p2.maxCoeff() - p2.minCoeff()
    );

    return scalarList
    ({
        units.lengthToSI(dPoles),
        units.lengthToSI(axial),
        units.lengthToSI(transverse)
    });
}


Foam::string Foam::spheroidLoads::twoPatchLoad::loadSummary() const
{
    OStringStream os;
    os  << force_ << " N on each end, axis " << axis_ << ", "
        << plus_.size() << " vertices per end";
    return os.str();
}


// ************************************************************************* //
