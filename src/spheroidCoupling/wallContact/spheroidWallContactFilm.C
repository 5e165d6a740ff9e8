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
#include "getEnum.H"
#include "volFields.H"

// The sub-grid wall film (lubrication sub-dictionary): its set-up and the
// friction per vertex

// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * * //

namespace
{

// lubrication { actsOn }: where the film's friction goes
enum class filmSide { fluid, membrane };
const Foam::Enum<filmSide> filmSideNames
({
    {filmSide::fluid, "fluid"},
    {filmSide::membrane, "membrane"}
});

// lubrication { resolvedPart }: the wall shear the mesh already has
enum class resolvedShear { assumed, measured };
const Foam::Enum<resolvedShear> resolvedShearNames
({
    {resolvedShear::assumed, "assumed"},
    {resolvedShear::measured, "measured"}
});

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::spheroidWallContact::readLubrication
(
    const dictionary& wallDict,
    const dpd::ModelParameters& params,
    const scalar mu
)
{
    using namespace spheroidFoam;
    if (!wallDict.isDict("lubrication"))
    {
        FatalIOErrorInFunction(wallDict)
            << "Entry 'lubrication' in " << wallDict.name() << " must be a"
            << " sub-dictionary { actsOn fluid|membrane; minGap <m>; }"
            << exit(FatalIOError);
    }
    const dictionary& dict = wallDict.subDict("lubrication");
    checkEntries
    (
        dict, {"actsOn", "minGap", "maxGap", "thermalNoise", "resolvedPart"}
    );
    measuredResolved_ =
        getEnum
        (
            dict, "resolvedPart", resolvedShearNames, resolvedShear::assumed,
            "assumed: mu v/d_P, measured: mu u_P/d_P"
        ) == resolvedShear::measured;
    filmOnFluid_ =
        getEnum
        (
            dict, "actsOn", filmSideNames, filmSide::fluid,
            "fluid: the film's friction as a momentum sink of the fluid at"
            " the vertices, membrane: a force on the shell vertices"
        ) == filmSide::fluid;
    if (measuredResolved_ && !filmOnFluid_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'resolvedPart' measured in " << dict.name()
            << " needs actsOn fluid (the wall cells' velocity enters the"
            << " fluid's momentum equation)" << exit(FatalIOError);
    }
    if (mu <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Sub-grid lubrication (" << dict.name() << ") needs the"
            << " fluid's viscosity: entry 'nu' [m^2/s] of constant/"
            << "transportProperties, with 'rho' [kg/m^3]"
            << exit(FatalIOError);
    }
    scalar minGap = 0.1*range_;
    if (dict.found("minGap", keyType::LITERAL))
    {
        minGap = getInRange(dict, "minGap", 0, 1e-3, true, false, "m");
    }
    // The film on the fluid is a momentum sink without a random force (the
    // fluid carries none): a noise switch there would be silently ignored
    if (filmOnFluid_ && dict.found("thermalNoise", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'thermalNoise' in " << dict.name() << " applies to"
            << " actsOn membrane only: the film on the fluid has no random"
            << " force. Remove it, or set actsOn membrane"
            << exit(FatalIOError);
    }
    maxGap_ = 0;
    if (dict.found("maxGap", keyType::LITERAL))
    {
        maxGap_ = getInRange(dict, "maxGap", 0, 1e-3, true, false, "m");
        if (maxGap_ <= minGap)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'maxGap' " << maxGap_ << " m in " << dict.name()
                << ": expected more than minGap " << minGap << " m (the"
                << " film lies between them)" << exit(FatalIOError);
        }
    }
    const bool noise =
        !filmOnFluid_
     && dict.getOrDefault<bool>("thermalNoise", true, keyType::LITERAL);

    filmViscosity_ = mu;
    filmMinGap_ = minGap;
    lubrication_.reset(new dpd::WallLubrication);
    lubrication_->viscosity = units_.viscosityToModel(mu);
    lubrication_->minGap = units_.lengthToModel(minGap);
    lubrication_->kBT = noise ? params.kBT : 0;
    lubrication_->dt = params.timeStep;
    searchRadius_ = max(max(range_, max(cellDistance_)), maxGap_);

    // The explicit friction's stability bound, as the coupling's: m/gamma
    // of the largest vertex area (1.5 x the mean: the shell stretches) at
    // minGap at least 2 DPD steps
    const scalar aMax = 1.5*params.areaTotal/max(params.numVertices, 1);
    const scalar tau = params.vertexMass/lubrication_->maxFriction(aMax);
    if (!filmOnFluid_ && tau < 2*params.timeStep)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minGap' " << minGap << " m in " << dict.name()
            << ": the film friction mu a/minGap gives m/gamma = "
            << units_.timeToSI(tau) << " s, below 2 x the DPD time step "
            << units_.timeToSI(params.timeStep) << " s: the explicit"
            << " friction is unstable. Raise minGap" << exit(FatalIOError);
    }
    Info<< "Wall lubrication: on the "
        << filmSideNames[filmOnFluid_ ? filmSide::fluid : filmSide::membrane]
        << ", mu = " << mu
        << " Pa s, minGap " << minGap
        << " m, wall cell distances " << min(cellDistance_) << " to "
        << max(cellDistance_) << " m, resolved part "
        << resolvedShearNames
           [
               measuredResolved_ ? resolvedShear::measured : resolvedShear::assumed
           ]
        << ", the film where d < ";
    if (maxGap_ > 0)
    {
        Info<< "maxGap " << maxGap_ << " m";
    }
    else
    {
        Info<< "d_P";
    }
    if (!filmOnFluid_)
    {
        Info<< ", thermal noise " << (noise ? "on" : "off")
            << ", m/gamma at minGap " << tau/params.timeStep << " DPD steps";
    }
    Info<< nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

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
    const dpd::WallLubrication* lub = lubrication_.get();
    if (!lub)
    {
        return 0;
    }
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
    Eigen::VectorXd gamma;
    dpd::Points normal;
    vectorField resolved;
    const bool measured = measuredResolved();
    nFilm =
        filmFriction(x, nShell, gamma, normal, measured ? &resolved : nullptr);
    dpd::Vec3 F(dpd::Vec3::Zero());
    for (label i = 0; i < nShell; ++i)
    {
        lubrication_->addForce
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
