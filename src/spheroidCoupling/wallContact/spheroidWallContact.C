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
    film_(),
    seed_(seed),
    shellTriangles_(shellTriangles),
    vertexArea_(),
    searchRadius_(0),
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


Foam::scalar Foam::spheroidWallContact::nearestWall
(
    const pointField& X,
    const scalar maxDist,
    label& nInRange
) const
{
    // A vertex last found D from every wall that has moved s since is at
    // least D - s away (triangle inequality). The search goes to 2 maxDist,
    // so that a vertex beyond maxDist is searched again only after it has
    // moved maxDist; min(D, maxDist) is what a search to maxDist returns
    if (nearestAt_.size() != X.size())
    {
        nearestAt_ = X;
        nearestClearance_.setSize(X.size());
        nearestClearance_ = -GREAT;
    }
    scalarField bound(X.size());
    forAll(X, i)
    {
        bound[i] = nearestClearance_[i] - mag(X[i] - nearestAt_[i]);
    }

    scalar dMin = maxDist;
    nInRange = 0;
    const auto search = [&](const label i)
    {
        vector dir;
        nearestAt_[i] = X[i];
        nearestClearance_[i] = distance(X[i], 2*maxDist, dir);
        bound[i] = GREAT;
        const scalar d = min(nearestClearance_[i], maxDist);
        dMin = min(dMin, d);
        nInRange += (d < range_);
    };
    // Those that may be in range, then those that may be the nearest
    forAll(X, i)
    {
        if (bound[i] < range_)
        {
            search(i);
        }
    }
    forAll(X, i)
    {
        if (bound[i] < dMin)
        {
            search(i);
        }
    }

    if (debug)
    {
        scalar dAll = GREAT;
        label nAll = 0;
        forAll(X, i)
        {
            vector dir;
            const scalar d = distance(X[i], maxDist, dir);
            dAll = min(dAll, d);
            nAll += (d < range_);
        }
        if (dAll != dMin || nAll != nInRange)
        {
            FatalErrorInFunction
                << "The nearest wall distance with the skipped searches, "
                << dMin << " m (" << nInRange << " vertices in range),"
                << " differs from that of a search of every vertex, " << dAll
                << " m (" << nAll << ")" << exit(FatalError);
        }
    }
    return dMin;
}


// ************************************************************************* //
