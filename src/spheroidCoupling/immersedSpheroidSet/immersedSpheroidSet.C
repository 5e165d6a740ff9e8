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

Description
    The set's construction: the bodies' dictionaries, their common DPD
    sub-steps, the placement checks at the start, the contact.

\*---------------------------------------------------------------------------*/

#include "immersedSpheroidSet.H"
#include "spheroidBodyDictionaries.H"
#include "spheroidEntryChecks.H"
#include "checkEntries.H"
#include "IOdictionary.H"

#include "shellContainment.h"
#include "shapeObservables.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(immersedSpheroidSet, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// The shell of a body's dictionary as it starts [m]: the given shape with
// its vertex centroid at the centre (as immersedSpheroid::createModel)
dpd::TriMesh startShell(const Time& runTime, const dictionary& d, const word& name)
{
    const spheroidProperties props(runTime, d, name, immersedSpheroid::entries());
    const scalar L = props.modelParameters(-1).units.length();
    dpd::TriMesh s = props.shell();
    s.x *= L;
    const vector c(d.get<vector>("centre", keyType::LITERAL));
    const dpd::Vec3 shift = dpd::Vec3(c.x(), c.y(), c.z()) - dpd::centroid(s.x);
    s.x.colwise() += shift;
    return s;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroidSet::checkPlacement
(
    const PtrList<dictionary>& dicts
) const
{
    List<dpd::TriMesh> shells(dicts.size());
    wordList names(dicts.size());
    forAll(dicts, i)
    {
        names[i] = dicts[i].name().name();
        shells[i] = startShell(runTime_, dicts[i], names[i]);

        // In the mesh: each vertex in a cell of some processor
        const dpd::Points& x = shells[i].x;
        labelList found(x.cols(), 0);
        forAll(found, k)
        {
            found[k] = mesh_.findCell(point(x(0, k), x(1, k), x(2, k))) >= 0;
        }
        Pstream::listCombineGather(found, maxEqOp<label>());
        Pstream::listCombineScatter(found);
        const label outside = found.size() - sum(found);
        if (outside)
        {
            FatalIOErrorInFunction(dicts[i])
                << "Body '" << names[i] << "' (entry 'centre' of "
                << dicts[i].name() << "): " << outside << " of its "
                << found.size() << " shell vertices are outside the mesh at"
                << " the start; move its centre into the channel"
                << exit(FatalIOError);
        }
    }

    // Outside each other: no vertex of one inside another's shell
    forAll(shells, i)
    {
        forAll(shells, j)
        {
            if (i == j) continue;
            const label inside =
                label(shells[i].x.cols())
              - dpd::countOutside(shells[j].x, shells[j].tri, shells[i].x);
            if (inside)
            {
                FatalIOErrorInFunction(dicts[i])
                    << "Bodies '" << names[i] << "' and '" << names[j]
                    << "' overlap at the start: " << inside << " shell"
                    << " vertices of " << names[i] << " are inside "
                    << names[j] << " (entries 'centre' of " << dicts[i].name()
                    << " and " << dicts[j].name() << "); place them apart"
                    << exit(FatalIOError);
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedSpheroidSet::immersedSpheroidSet
(
    Time& runTime,
    const fvMesh& mesh
)
:
    runTime_(runTime),
    mesh_(mesh),
    bodies_(),
    contact_(),
    adhesion_(),
    shellPairs_(),
    pairRange_(0),
    minGap_(GREAT),
    contactCpu_(0),
    nSteps_(0)
{
    const IOdictionary top
    (
        IOobject
        (
            "spheroidProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    if (!spheroidBodyDictionaries::isSet(top))
    {
        bodies_.setSize(1);
        bodies_.set(0, new immersedSpheroid(runTime, mesh));
        return;
    }

    const wordList names(spheroidBodyDictionaries::names(top));
    const PtrList<dictionary> dicts(spheroidBodyDictionaries::bodies(top));

    // The common sub-steps: the most any body needs
    label nSub = 1;
    forAll(dicts, i)
    {
        const spheroidProperties props
        (
            runTime, dicts[i], names[i], immersedSpheroid::entries()
        );
        nSub = max(nSub, immersedSpheroid::subSteps(props, runTime.deltaTValue()));
    }
    checkPlacement(dicts);
    Info<< "Spheroids: " << names.size() << " bodies " << flatOutput(names)
        << ", " << nSub << " DPD sub-steps per fluid step (the most any of"
        << " them needs)" << nl << endl;

    const bool fresh =
        !spheroidState::found(runTime, runTime.timeName(), names[0]);
    bodies_.setSize(dicts.size());
    forAll(dicts, i)
    {
        Info<< "Body " << names[i] << ":" << nl;
        bodies_.set
        (
            i, new immersedSpheroid(runTime, mesh, dicts[i], names[i], nSub)
        );
    }
    if (fresh)
    {
        writeCloud();
        spheroidState::markComplete(runTime_);
    }

    readInteractions(top);
    x_.setSize(bodies_.size());
    F_.setSize(bodies_.size());
    forAll(bodies_, i)
    {
        bodies_[i].shellPositionsSI(x_[i]);
        F_[i].setZero(3, x_[i].cols());
        surfaces_.push_back({&x_[i], &bodies_[i].shellTriangles()});
        forcePointers_.push_back(&F_[i]);

        // The vertex area of the shell as it starts
        scalar A = 0;
        for (const dpd::Triangle& t : bodies_[i].shellTriangles())
        {
            A += 0.5*(x_[i].col(t[1]) - x_[i].col(t[0]))
               .cross(x_[i].col(t[2]) - x_[i].col(t[0])).norm();
        }
        vertexArea_.push_back(A/x_[i].cols());
    }
}


void Foam::immersedSpheroidSet::readInteractions(const dictionary& top)
{
    using namespace spheroidFoam;
    if (top.found("bodyContact", keyType::LITERAL))
    {
        const dictionary& cd = top.subDict("bodyContact");
        checkEntries(cd, {"range", "strength"});
        const scalar r = getInRange(cd, "range", 0, 1e-3, true, false, "m");
        const scalar F0 = getInRange(cd, "strength", 0, 1, true, false, "N");
        contact_.reset(new dpd::ShellContact(r, F0));
        Info<< "Contact between the bodies' shells: range " << r
            << " m, strength " << F0 << " N" << nl << endl;
    }
    if (top.found("bodyAdhesion", keyType::LITERAL))
    {
        const dictionary& ad = top.subDict("bodyAdhesion");
        checkEntries(ad, {"energyPerArea", "gap", "width", "cutoff"});
        dpd::AdhesionParameters p;
        p.energyPerArea = getInRange(ad, "energyPerArea", 0, 1, true, false, "J/m^2");
        p.gap = getInRange(ad, "gap", 0, 1e-3, false, false, "m");
        p.width = getInRange(ad, "width", 0, 1e-3, true, false, "m");
        p.cutoff = getInRange(ad, "cutoff", p.gap, 1e-3, true, false, "m");
        try
        {
            adhesion_.reset(new dpd::ShellAdhesion(p));
        }
        catch (const dpd::InputError& err)
        {
            coreInputError(ad, err, "The adhesion's parameters are not valid");
        }
        Info<< "Adhesion between the bodies' shells: " << p.energyPerArea
            << " J/m2 at the gap " << p.gap << " m, width " << p.width
            << " m, cut off at " << p.cutoff << " m" << nl << endl;
    }
    if (contact_ || adhesion_)
    {
        pairRange_ =
            max
            (
                contact_ ? contact_->searchRange() : scalar(0),
                adhesion_ ? adhesion_->parameters().cutoff : scalar(0)
            );
        shellPairs_.reset(new dpd::ShellPairList(0.25*pairRange_));
    }
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::immersedSpheroidSet> Foam::immersedSpheroidSet::New
(
    Time& runTime,
    const fvMesh& mesh
)
{
    if (!immersedSpheroid::found(runTime))
    {
        return nullptr;
    }
    return autoPtr<immersedSpheroidSet>(new immersedSpheroidSet(runTime, mesh));
}


void Foam::immersedSpheroidSet::checkStartTime(const Time& runTime)
{
    const fileName file
    (
        runTime.globalPath()/runTime.constant()/"spheroidProperties"
    );
    if (isFile(file) || isFile(file + ".gz"))
    {
        spheroidState::continues
        (
            runTime, {"coupling"}, spheroidBodyDictionaries::caseBodies(runTime)
        );
    }
}


// ************************************************************************* //
