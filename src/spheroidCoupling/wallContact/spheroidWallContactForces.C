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

#include "spheroidWallContact.H"
#include "counterRng.h"

// The wall forces on the shell vertices: the contact and the film on the
// membrane

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::spheroidWallContact::addForces
(
    const dpd::Points& x,
    const dpd::Points& v,
    const label nShell,
    const std::uint64_t step,
    dpd::Points& f
) const
{
    const scalar L = units_.length();
    const scalar F0 = units_.forceToModel(strength_);
    label nContact = 0;

    // The film on the membrane acts here (on the fluid: in its momentum
    // equation)
    const dpd::WallLubrication* lub =
        (lubricated() && !film_->onFluid()) ? &film_->lubrication() : nullptr;
    if (lub)
    {
        vertexArea_.resize(nShell);
        dpd::vertexAreas(shellTriangles_, x, vertexArea_);
    }
    const dpd::CounterRng rng(seed_, step, dpd::rngStream::wallLubrication);

    // A vertex beyond the search radius r feels nothing. One that was D
    // from every wall when last searched, and has moved less than D - r
    // since, is still beyond r (triangle inequality): it is skipped. A
    // search to r that finds no wall is followed by a look-out to 4 r,
    // which only sets D; the forces come from the search to r alone
    const scalar r = lub ? searchRadius_ : range_;
    if (clearance_.size() != nShell)
    {
        searchedAt_.setSize(nShell);
        clearance_.setSize(nShell, -1);
    }

    // The contact force and the film on vertex i, d from wall triangle t
    // in direction dir, added to fa; 1 if in the contact range
    const auto addVertex = [&]
    (
        const label i,
        const scalar d,
        const vector& dir,
        const label t,
        dpd::Points& fa
    ) -> label
    {
        label contact = 0;
        if (d < range_)
        {
            const scalar F = d > 0 ? F0*sqr(1 - d/range_) : F0;
            fa(0, i) += F*dir.x();
            fa(1, i) += F*dir.y();
            fa(2, i) += F*dir.z();
            contact = 1;
        }
        if (lub && inFilm(d, t))
        {
            const scalar gamma =
                lub->friction(vertexArea_[i], d/L, cellDistance_[t]/L);
            if (gamma > 0)
            {
                const dpd::Vec3 n(dir.x(), dir.y(), dir.z());
                const dpd::Vec3 xi
                (
                    rng.gaussian(i, 0), rng.gaussian(i, 1), rng.gaussian(i, 2)
                );
                dpd::Vec3 fi(dpd::Vec3::Zero());
                lub->addForce(gamma, n, v.col(i), xi, fi);
                fa.col(i) += fi;
            }
        }
        return contact;
    };

    // (debug: the forces of a search of every vertex, to compare)
    const dpd::Points fBefore(debug ? f : dpd::Points());

    // This processor's block of the vertices (all of them unshared)
    const label iBegin = share_.blockBegin(nShell);
    const label iEnd = share_.blockEnd(nShell);
    for (label i = iBegin; i < iEnd; ++i)
    {
        const point X(L*x(0, i), L*x(1, i), L*x(2, i));
        if
        (
            clearance_[i] > r
         && magSqr(X - searchedAt_[i]) < sqr(clearance_[i] - r)
        )
        {
            continue;
        }
        vector dir;
        label t;
        const scalar d = distance(X, r, dir, t);
        if (t < 0)
        {
            searchedAt_[i] = X;
            clearance_[i] = distance(X, 4*r, dir, t);
            continue;
        }
        clearance_[i] = -1;
        nContact += addVertex(i, d, dir, t, f);
    }

    if (debug)
    {
        dpd::Points fAll(fBefore);
        label nAll = 0;
        for (label i = iBegin; i < iEnd; ++i)
        {
            const point X(L*x(0, i), L*x(1, i), L*x(2, i));
            vector dir;
            label t;
            const scalar d = distance(X, r, dir, t);
            if (t >= 0)
            {
                nAll += addVertex(i, d, dir, t, fAll);
            }
        }
        if (nAll != nContact || fAll != f)
        {
            FatalErrorInFunction
                << "At DPD step " << step << " the wall forces with the"
                << " skipped searches differ from those of a search of"
                << " every vertex (" << nContact << " against " << nAll
                << " vertices in contact, largest force difference "
                << (fAll - f).cwiseAbs().maxCoeff() << " model units)"
                << exit(FatalError);
        }
    }

    // Every processor's block to every processor
    gather_(share_, f, nShell);
    return nContact;
}


// ************************************************************************* //
