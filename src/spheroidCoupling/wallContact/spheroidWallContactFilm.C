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
#include "volFields.H"

// The sub-grid wall film (lubrication sub-dictionary, a spheroidWallFilm):
// its selection and the friction per vertex

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::spheroidWallContact::readLubrication
(
    const dictionary& wallDict,
    const dpd::ModelParameters& params,
    const scalar mu
)
{
    if (!wallDict.isDict("lubrication"))
    {
        FatalIOErrorInFunction(wallDict)
            << "Entry 'lubrication' in " << wallDict.name() << " must be a"
            << " sub-dictionary { actsOn fluid|membrane; minGap <m>; }"
            << exit(FatalIOError);
    }
    film_ =
        spheroidWallFilm::New
        (
            wallDict.subDict("lubrication"),
            spheroidWallFilmContext
            {
                params, mu, range_, min(cellDistance_), max(cellDistance_)
            }
        );
    searchRadius_ = max(max(range_, max(cellDistance_)), film_->maxGap());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalarList Foam::spheroidWallContact::filmSetup() const
{
    if (!lubricated())
    {
        return {0, 0, 0, min(cellDistance_), max(cellDistance_)};
    }
    return
    {
        film_->viscosity(), film_->minGap(), film_->maxGap(),
        min(cellDistance_), max(cellDistance_)
    };
}


Foam::label Foam::spheroidWallContact::filmFriction
(
    const dpd::Points& x,
    const label nShell,
    Eigen::VectorXd& gamma,
    dpd::Points& normal,
    vectorField* resolvedForce
) const
{
    gamma.setZero(nShell);
    normal.setZero(3, nShell);
    if (resolvedForce)
    {
        resolvedForce->setSize(nShell);
        *resolvedForce = Zero;
    }
    const bool measured = resolvedForce && measuredResolved();
    if (!lubricated())
    {
        return 0;
    }
    const dpd::WallLubrication* lub = &film_->lubrication();
    const scalar L = units_.length();
    vertexArea_.resize(nShell);
    dpd::vertexAreas(shellTriangles_, x, vertexArea_);
    label nFilm = 0;
    for (label i = 0; i < nShell; ++i)
    {
        vector dir;
        label t;
        const point X(L*x(0, i), L*x(1, i), L*x(2, i));
        const scalar d = distance(X, searchRadius_, dir, t);
        if (t >= 0 && inFilm(d, t))
        {
            const scalar dP = cellDistance_[t]/L;
            normal.col(i) = dpd::Vec3(dir.x(), dir.y(), dir.z());
            if (measured)
            {
                // the whole film's mu a/d; the mesh's part returned as the
                // force mu a u_P,t/d_P [N] it already puts on the wall
                gamma[i] = lub->film(vertexArea_[i], d/L);
                const scalar resolved = lub->viscosity*vertexArea_[i]/dP;
                const vector& uP = wallCellU_[t];
                (*resolvedForce)[i] =
                    units_.frictionToSI(resolved)*(uP - (uP & dir)*dir);
            }
            else
            {
                gamma[i] = lub->friction(vertexArea_[i], d/L, dP);
            }
            nFilm += (gamma[i] > 0);
        }
    }
    return nFilm;
}


void Foam::spheroidWallContact::updateWallVelocity
(
    const volVectorField& U
) const
{
    vectorField local(localTriPatch_.size());
    label patchi = -1;
    vectorField UP;
    forAll(local, k)
    {
        if (localTriPatch_[k] != patchi)
        {
            patchi = localTriPatch_[k];
            UP = U.boundaryField()[patchi].patchInternalField();
        }
        local[k] = UP[localTriFace_[k]];
    }
    List<vectorField> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    wallCellU_ = ListListOps::combine<vectorField>(all, accessOp<vectorField>());
}


Foam::vector Foam::spheroidWallContact::filmForce
(
    const dpd::Points& x,
    const dpd::Points& v,
    const label nShell,
    label& nFilm
) const
{
    nFilm = 0;
    if (!lubricated())
    {
        return Zero;
    }
    Eigen::VectorXd gamma;
    dpd::Points normal;
    vectorField resolved;
    const bool measured = measuredResolved();
    nFilm =
        filmFriction(x, nShell, gamma, normal, measured ? &resolved : nullptr);
    dpd::Vec3 F(dpd::Vec3::Zero());
    for (label i = 0; i < nShell; ++i)
    {
        film_->lubrication().addForce
        (
            gamma[i], normal.col(i), v.col(i), dpd::Vec3::Zero(), F
        );
    }
    const scalar unit = units_.forceToSI(1);
    // measured: the whole film's friction less the mesh's own wall shear
    // at the wall cells' last velocity (updateWallVelocity)
    return
        vector(unit*F.x(), unit*F.y(), unit*F.z())
      + (measured ? sum(resolved) : vector(Zero));
}


// ************************************************************************* //
