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
    The set's fluid step (the bodies in lockstep, the contact before each
    DPD sub-step), its failure, report and write.

\*---------------------------------------------------------------------------*/

#include "immersedSpheroidSet.H"
#include "passiveParticleCloud.H"
#include "couplingPhaseTimes.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroidSet::updateContact()
{
    const scalar t0 = couplingPhaseTimes::cpuSeconds();
    forAll(bodies_, i)
    {
        bodies_[i].shellPositionsSI(x_[i]);
        F_[i].setZero();
    }

    // Exact skip: no two shells' bounding boxes within the pairs' range
    const scalar r = pairRange_;
    bool near = false;
    for (label i = 0; i < bodies_.size() && !near; ++i)
    {
        const dpd::Vec3 loI = x_[i].rowwise().minCoeff();
        const dpd::Vec3 hiI = x_[i].rowwise().maxCoeff();
        for (label j = i + 1; j < bodies_.size() && !near; ++j)
        {
            const dpd::Vec3 loJ = x_[j].rowwise().minCoeff();
            const dpd::Vec3 hiJ = x_[j].rowwise().maxCoeff();
            near =
                ((loI.array() - r <= hiJ.array())
              && (loJ.array() - r <= hiI.array())).all();
        }
    }
    if (near)
    {
        const std::vector<dpd::VertexPair>& pairs =
            shellPairs_->update(surfaces_, r, "bodyContact/bodyAdhesion");
        if (contact_)
        {
            const dpd::ContactResult res =
                contact_->addForces(pairs, forcePointers_);
            minGap_ = min(minGap_, res.minDistance);
        }
        if (adhesion_)
        {
            const dpd::ContactResult res =
                adhesion_->addForces(pairs, vertexArea_, forcePointers_);
            minGap_ = min(minGap_, res.minDistance);
        }
    }
    forAll(bodies_, i)
    {
        bodies_[i].setContactForce(F_[i]);
    }
    contactCpu_ += couplingPhaseTimes::cpuSeconds() - t0;
}


void Foam::immersedSpheroidSet::writeCloud() const
{
    passiveParticleCloud cloud(mesh_, "spheroid", IDLList<passiveParticle>());
    DynamicList<vector> U, f;
    DynamicList<label> vertex, body;
    forAll(bodies_, i)
    {
        bodies_[i].addToCloud(cloud, U, f, vertex);
        body.resize(vertex.size(), i);
    }
    cloud.write();
    immersedSpheroid::writeCloudFields(mesh_, U, f, vertex, &body);
}


void Foam::immersedSpheroidSet::failStep
(
    const label bodyi,
    const dpd::InstabilityError& err
)
{
    const word failedAt = runTime_.timeName();
    const scalar deltaT = runTime_.deltaTValue();

    // The start of this fluid step, for every body: U, p, phi are still
    // those of t^n
    forAll(bodies_, i)
    {
        bodies_[i].restoreStep();
    }
    runTime_.setTime(runTime_.value() - deltaT, runTime_.timeIndex() - 1);
    forAll(bodies_, i)
    {
        bodies_[i].writeAll();
    }
    writeCloud();
    runTime_.writeNow();
    spheroidState::markComplete(runTime_);

    FatalErrorInFunction
        << "Body '" << bodies_[bodyi].name() << "' became unstable in the"
        << " fluid step to t = " << failedAt << " s:" << nl << "    "
        << err.what() << nl
        << "The last good state (fluid and every body), t = "
        << runTime_.timeName() << " s, is written to "
        << runTime_.path()/runTime_.timeName() << nl
        << "Reduce deltaT, the bodies' loads or the contact strength; the"
        << " run can continue from there (startFrom latestTime)"
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedSpheroidSet::correct
(
    const volVectorField& U,
    volVectorField& fB
)
{
    if (!named())
    {
        bodies_[0].correct(U, fB);
        return;
    }

    forAll(bodies_, i)
    {
        bodies_[i].beginStep(U);
    }
    minGap_ = GREAT;
    label current = 0;
    try
    {
        const label nSub = bodies_[0].nSubSteps();
        for (label k = 0; k < nSub; ++k)
        {
            if (contact_ || adhesion_)
            {
                updateContact();
            }
            for (current = 0; current < bodies_.size(); ++current)
            {
                bodies_[current].subStep();
            }
        }
        for (current = 0; current < bodies_.size(); ++current)
        {
            bodies_[current].endSubSteps();
        }
    }
    catch (const dpd::InstabilityError& err)
    {
        failStep(current, err);
    }
    forAll(bodies_, i)
    {
        bodies_[i].spreadForce(fB);
    }
    ++nSteps_;
}


void Foam::immersedSpheroidSet::report(const volVectorField& U) const
{
    vector Pp = Zero;
    forAll(bodies_, i)
    {
        bodies_[i].report(U);
        Pp += bodies_[i].momentum();
    }
    if (named())
    {
        const vector Pf =
            bodies_[0].fluidDensity()*gSum(U.primitiveField()*mesh_.V().field());
        Info<< "Spheroids: momentum fluid " << Pf << " particles " << Pp
            << " total " << Pf + Pp << " [kg m/s]";
        if ((contact_ || adhesion_) && minGap_ < GREAT)
        {
            Info<< "; smallest gap between shells " << minGap_ << " m";
        }
        else if (contact_ || adhesion_)
        {
            Info<< "; no shells within the contact range";
        }
        Info<< endl;
    }
}


void Foam::immersedSpheroidSet::write()
{
    forAll(bodies_, i)
    {
        bodies_[i].write();
    }
    if (named() && runTime_.writeTime())
    {
        writeCloud();
        spheroidState::markComplete(runTime_);
    }
}


void Foam::immersedSpheroidSet::summary(const scalar cpuPU) const
{
    forAll(bodies_, i)
    {
        if (named())
        {
            Info<< "Body " << bodies_[i].name().c_str() << ": ";
        }
        bodies_[i].summary(cpuPU);
    }
    if ((contact_ || adhesion_) && nSteps_)
    {
        Info<< "Contact between the shells: " << contactCpu_/nSteps_
            << " s CPU per fluid step (" << bodies_[0].nSubSteps()
            << " evaluations; " << shellPairs_->builds()
            << " searches in all)" << nl;
    }
}


// ************************************************************************* //
