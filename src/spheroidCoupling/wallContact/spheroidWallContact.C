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
#include "spheroidEntryChecks.H"
#include "checkEntries.H"
#include "wallPolyPatch.H"
#include "wordRes.H"
#include "Pstream.H"
#include "counterRng.h"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(spheroidWallContact, 0);
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidWallContact::spheroidWallContact
(
    const fvMesh& mesh,
    const dictionary& dict,
    const dpd::ModelParameters& params,
    const scalar mu,
    const std::vector<dpd::Triangle>& shellTriangles,
    const std::uint64_t seed
)
:
    range_(0),
    strength_(0),
    patchNames_(),
    surf_(),
    search_(),
    units_(params.units),
    cellDistance_(),
    lubrication_(),
    seed_(seed),
    shellTriangles_(shellTriangles),
    vertexArea_(),
    searchRadius_(0),
    maxGap_(0),
    filmViscosity_(0),
    filmMinGap_(0),
    filmOnFluid_(false),
    measuredResolved_(false),
    localTriPatch_(),
    localTriFace_(),
    wallCellU_()
{
    using namespace spheroidFoam;
    checkEntries(dict, {"patches", "range", "strength", "lubrication"});
    range_ = getInRange(dict, "range", 0, 1e-3, true, false, "m");
    strength_ = getInRange(dict, "strength", 0, 1, true, false, "N");

    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    labelList patchIDs;
    if (dict.found("patches", keyType::LITERAL))
    {
        const wordRes sel(dict.get<wordRes>("patches"));
        patchIDs = pbm.patchSet(sel, false).sortedToc();
        if (patchIDs.empty())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'patches' " << sel << " in " << dict.name()
                << " matches no patch; the patches are " << pbm.names()
                << exit(FatalIOError);
        }
    }
    else
    {
        DynamicList<label> ids;
        forAll(pbm, patchi)
        {
            if (isA<wallPolyPatch>(pbm[patchi]))
            {
                ids.append(patchi);
            }
        }
        patchIDs.transfer(ids);
    }
    for (const label patchi : patchIDs)
    {
        patchNames_.append(pbm[patchi].name());
    }

    // The triangles of this processor's wall faces: 3 points each, and the
    // wall-normal distance from the face to its cell centre
    DynamicList<point> pts;
    DynamicList<label> region;
    DynamicList<scalar> cellDist;
    DynamicList<label> triPatch, triFace;
    for (const label patchi : patchIDs)
    {
        const polyPatch& pp = pbm[patchi];
        const fvPatch& fp = mesh.boundary()[patchi];
        const vectorField nf(fp.nf());
        const vectorField delta(fp.delta());
        const pointField& mp = mesh.points();
        forAll(pp, facei)
        {
            const face& f = pp[facei];
            const scalar dP = mag(nf[facei] & delta[facei]);
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                pts.append(mp[f[0]]);
                pts.append(mp[f[k]]);
                pts.append(mp[f[k + 1]]);
                region.append(patchi);
                cellDist.append(dP);
                triPatch.append(patchi);
                triFace.append(facei);
            }
        }
    }

    localTriPatch_.transfer(triPatch);
    localTriFace_.transfer(triFace);

    // Every processor gets all of them, in processor order
    List<pointField> allPts(Pstream::nProcs());
    List<labelList> allRegion(Pstream::nProcs());
    List<scalarList> allCellDist(Pstream::nProcs());
    allPts[Pstream::myProcNo()] = pts;
    allRegion[Pstream::myProcNo()] = region;
    allCellDist[Pstream::myProcNo()] = cellDist;
    Pstream::gatherList(allPts);
    Pstream::scatterList(allPts);
    Pstream::gatherList(allRegion);
    Pstream::scatterList(allRegion);
    Pstream::gatherList(allCellDist);
    Pstream::scatterList(allCellDist);
    cellDistance_ =
        ListListOps::combine<scalarList>(allCellDist, accessOp<scalarList>());

    pointField points(ListListOps::combine<pointField>(allPts, accessOp<pointField>()));
    const labelList regions(ListListOps::combine<labelList>(allRegion, accessOp<labelList>()));

    List<labelledTri> tris(regions.size());
    forAll(tris, t)
    {
        tris[t] = labelledTri(3*t, 3*t + 1, 3*t + 2, regions[t]);
    }
    surf_ = triSurface(tris, geometricSurfacePatchList(), points, true);
    search_.reset(new triSurfaceSearch(surf_));

    Info<< "Wall contact: " << surf_.size() << " wall triangles of patches "
        << patchNames_ << ", range " << range_ << " m, strength "
        << strength_ << " N" << nl;

    searchRadius_ = range_;
    if (dict.found("lubrication", keyType::LITERAL))
    {
        readLubrication(dict, params, mu);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::spheroidWallContact::distance
(
    const point& X,
    const scalar maxDist,
    vector& dir
) const
{
    label triangle;
    return distance(X, maxDist, dir, triangle);
}


Foam::scalar Foam::spheroidWallContact::distance
(
    const point& X,
    const scalar maxDist,
    vector& dir,
    label& triangle
) const
{
    dir = Zero;
    triangle = -1;
    if (surf_.empty())
    {
        return maxDist;
    }
    const pointIndexHit hit = search_->tree().findNearest(X, sqr(maxDist));
    if (!hit.hit())
    {
        return maxDist;
    }
    triangle = hit.index();
    const vector& n = surf_.faceNormals()[hit.index()];
    const vector r = X - hit.hitPoint();
    const scalar dist = mag(r);
    const scalar sgn = ((r & n) > 0) ? -1 : 1;     // n points out of the fluid

    dir = (dist > SMALL*range_) ? sgn*r/dist : -n;
    return sgn*dist;
}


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

    const dpd::WallLubrication* lub =
        filmOnFluid_ ? nullptr : lubrication_.get();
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

    for (label i = 0; i < nShell; ++i)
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
        for (label i = 0; i < nShell; ++i)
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
    return nContact;
}


void Foam::spheroidWallContact::check(const pointField& X) const
{
    scalar dMin = GREAT;
    label iMin = -1;
    const scalar big = GREAT;
    forAll(X, i)
    {
        vector dir;
        const scalar d = distance(X[i], big, dir);
        if (d < dMin)
        {
            dMin = d;
            iMin = i;
        }
    }
    if (iMin < 0)
    {
        return;
    }
    if (dMin <= 0)
    {
        FatalErrorInFunction
            << "The spheroid overlaps a wall (patches " << patchNames_
            << "): shell vertex " << iMin << " at " << X[iMin] << " [m] is "
            << -dMin << " m on the outside of the nearest wall face" << nl
            << "Move the spheroid (entry 'centre' of constant/"
            << "spheroidProperties) into the fluid"
            << exit(FatalError);
    }
    Info<< "Wall contact: the nearest shell vertex (" << iMin << ") is "
        << dMin << " m from the wall (" << dMin/range_ << " x range)" << nl;
}


// ************************************************************************* //
