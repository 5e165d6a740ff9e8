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

#include "tether.H"
#include "checkEntries.H"
#include "spheroidEntryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidLoads
{
    defineTypeNameAndDebug(tether, 0);
    addToRunTimeSelectionTable(spheroidLoad, tether, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

dpd::Vec3 Foam::spheroidLoads::tether::centroid
(
    const dpd::Points& x,
    const label nShell
)
{
    return x.leftCols(nShell).rowwise().mean();
}


Foam::scalar Foam::spheroidLoads::tether::readStiffness
(
    const dictionary& dict
)
{
    // Unknown entries first: a misspelt stiffness is named as such
    spheroidFoam::checkEntries(dict, {"type", "stiffness", "position"});

    return spheroidFoam::getInRange(dict, "stiffness", 0, 1e3, true, false, "N/m");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidLoads::tether::tether(const dictionary& dict)
:
    spheroidLoad(dict),
    stiffness_(readStiffness(dict)),
    hasPosition_(dict.found("position", keyType::LITERAL)),
    position_(Zero),
    stiffnessModel_(0),
    positionModel_(dpd::Vec3::Zero())
{
    if (hasPosition_)
    {
        position_ = dict.get<vector>("position", keyType::LITERAL);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidLoads::tether::setUp
(
    const dpd::Points& referenceShell,
    const dpd::UnitScaling& units
)
{
    stiffnessModel_ = units.modulusToModel(stiffness_);

    if (hasPosition_)
    {
        positionModel_ = dpd::Vec3
        (
            units.lengthToModel(position_.x()),
            units.lengthToModel(position_.y()),
            units.lengthToModel(position_.z())
        );
    }
    else
    {
        positionModel_ = centroid(referenceShell, referenceShell.cols());
        position_ = vector
        (
            units.lengthToSI(positionModel_.x()),
            units.lengthToSI(positionModel_.y()),
            units.lengthToSI(positionModel_.z())
        );
    }
}


void Foam::spheroidLoads::tether::addForce
(
    const dpd::Points& x,
    const label nShell,
    dpd::Points& f
)
{
    // F_t = -k (c - x0), shared equally by the shell vertices
    const dpd::Vec3 fi =
        (-stiffnessModel_/static_cast<double>(nShell))
       *(centroid(x, nShell) - positionModel_);

    f.leftCols(nShell).colwise() += fi;
}


Foam::string Foam::spheroidLoads::tether::description() const
{
    OStringStream os;
    os  << "tether: centroid held at " << position_ << " m by a spring of "
        << stiffness_ << " N/m (force shared equally by the shell vertices)";
    return os.str();
}


Foam::wordList Foam::spheroidLoads::tether::observableNames() const
{
    return wordList
    ({
        "tetherForceX", "tetherForceY", "tetherForceZ", "tetherOffset"
    });
}


Foam::wordList Foam::spheroidLoads::tether::observableUnits() const
{
    return wordList({"N", "N", "N", "m"});
}


Foam::scalarList Foam::spheroidLoads::tether::observables
(
    const dpd::Points& xShell,
    const dpd::UnitScaling& units
) const
{
    // In SI: k [N/m] times the offset [m]
    const dpd::Vec3 d = centroid(xShell, xShell.cols()) - positionModel_;
    const scalar L = units.lengthToSI(1);

    return scalarList
    ({
        -stiffness_*L*d.x(),
        -stiffness_*L*d.y(),
        -stiffness_*L*d.z(),
        L*d.norm()
    });
}


// ************************************************************************* //
