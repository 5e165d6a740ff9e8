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

#include "spheroidMomentumSource.H"
#include "spheroidMixture.H"
#include "fvm.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// A zero field of the spheroid's (filled every step)
volScalarField* newSpheroidField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims,
    const IOobject::writeOption w
)
{
    return new volScalarField
    (
        IOobject(name, mesh.time().timeName(), mesh, IOobject::NO_READ, w),
        mesh,
        dimensionedScalar(dims, Zero)
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidMomentumSource::spheroidMomentumSource
(
    Time& runTime,
    const fvMesh& mesh,
    const dictionary& transportProperties
)
:
    spheroid_(immersedSpheroidSet::New(runTime, mesh))
{
    if (!spheroid_)
    {
        return;     // spheroidMixture then stops: it finds no indicator
    }

    // The terms' fields are made for the first body's coupling: every body
    // must need the same ones
    const immersedSpheroid& first = (*spheroid_)[0];
    for (label i = 1; i < spheroid_->size(); ++i)
    {
        const immersedSpheroid& b = (*spheroid_)[i];
        if
        (
            b.implicitDrag() != first.implicitDrag()
         || b.wallFilmOnFluid() != first.wallFilmOnFluid()
        )
        {
            FatalErrorInFunction
                << "Bodies '" << first.name() << "' and '" << b.name()
                << "' of constant/spheroidProperties differ in the terms they"
                << " add to the momentum equation (coupling/implicitFluidDrag,"
                << " wall/lubrication/actsOn fluid): give every body the same"
                << " coupling and wall entries (at the top level)"
                << exit(FatalError);
        }
    }
    if (spheroid_->size() > 1)
    {
        work_.reset
        (
            newSpheroidField(mesh, "spheroidWork", dimless, IOobject::NO_WRITE)
        );
    }

    if (first.implicitDrag())
    {
        dragCoeff_.reset
        (
            newSpheroidField(mesh, "dragCoeff", inv(dimTime), IOobject::NO_WRITE)
        );
        Info<< "Implicit fluid-side drag: beta (U - U^n) in the momentum"
            << " equation" << nl << endl;
    }

    if (first.wallFilmOnFluid())
    {
        wallFilmCoeff_.reset
        (
            newSpheroidField
            (
                mesh, "wallFilmCoeff", inv(dimTime), IOobject::NO_WRITE
            )
        );
        wallFilmSource_.reset
        (
            new volVectorField
            (
                IOobject
                (
                    "wallFilmSource", runTime.timeName(), mesh,
                    IOobject::NO_READ, IOobject::NO_WRITE
                ),
                mesh,
                dimensionedVector(dimAcceleration, Zero)
            )
        );
        Info<< "Wall film: the momentum sink beta_w U under the shell"
            << " vertices near the walls" << nl << endl;
    }

    // The indicator from which the viscosity model computes the mixture's
    // nu: updated in correct(), before this step's momentum equations
    const word transportModel(transportProperties.get<word>("transportModel"));
    if (transportModel == viscosityModels::spheroidMixture::typeName)
    {
        indicator_.reset
        (
            newSpheroidField
            (
                mesh,
                viscosityModels::spheroidMixture::indicatorName,
                dimless,
                IOobject::AUTO_WRITE
            )
        );
        Info<< "Interior viscosity (transportModel " << transportModel
            << "): through the indicator field " << indicator_().name()
            << nl << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidMomentumSource::correct
(
    const volVectorField& U,
    volVectorField& fB
)
{
    if (!spheroid_)
    {
        return;
    }
    spheroid_->correct(U, fB);
    const immersedSpheroidSet& bodies = spheroid_();
    const bool many = bodies.size() > 1;

    // Each body's share of a field: summed over the bodies (the one
    // spheroid fills the field itself)
    const auto sum = [&](volScalarField& total, const auto& fill)
    {
        fill(bodies[0], total);
        if (!many)
        {
            return;
        }
        volScalarField& w = work_.ref();
        w.dimensions().reset(total.dimensions());
        for (label i = 1; i < bodies.size(); ++i)
        {
            fill(bodies[i], w);
            total.primitiveFieldRef() += w.primitiveField();
        }
        total.correctBoundaryConditions();
    };

    if (dragCoeff_)
    {
        sum
        (
            dragCoeff_.ref(),
            [](const immersedSpheroid& b, volScalarField& f)
            {
                b.dragCoefficient(f);
            }
        );
    }
    if (wallFilmCoeff_)
    {
        volVectorField& S = wallFilmSource_.ref();
        vectorField Ssum(many ? S.size() : 0, Zero);
        sum
        (
            wallFilmCoeff_.ref(),
            [&](const immersedSpheroid& b, volScalarField& f)
            {
                b.wallFilmCoefficient(U, f, S);
                if (many)
                {
                    Ssum += S.primitiveField();
                }
            }
        );
        if (many)
        {
            S.primitiveFieldRef() = Ssum;
            S.correctBoundaryConditions();
        }
    }
    if (indicator_)
    {
        volScalarField& I = indicator_.ref();
        sum
        (
            I,
            [](const immersedSpheroid& b, volScalarField& f)
            {
                b.indicator(f);
            }
        );
        if (many)
        {
            I.primitiveFieldRef() = min(I.primitiveField(), scalar(1));
            I.correctBoundaryConditions();
        }
    }
}


void Foam::spheroidMomentumSource::addSup(fvVectorMatrix& UEqn) const
{
    const volVectorField& U = UEqn.psi();

    // The implicit part of the drag (frictional implicitFluidDrag): fB
    // holds the drag at u^n, so beta (U^n - U) moves it to u^{n+1}
    if (dragCoeff_)
    {
        UEqn += fvm::Sp(dragCoeff_(), U);
        UEqn -= dragCoeff_()*U.oldTime();
    }

    // The unresolved wall film under the shell (spheroidWallContact): its
    // friction pulls the fluid there towards the wall's rest, implicitly
    if (wallFilmCoeff_)
    {
        UEqn += fvm::Sp(wallFilmCoeff_(), U);
        UEqn -= wallFilmSource_();
    }
}


void Foam::spheroidMomentumSource::report(const volVectorField& U) const
{
    if (spheroid_)
    {
        spheroid_->report(U);
    }
}


void Foam::spheroidMomentumSource::write()
{
    if (spheroid_)
    {
        spheroid_->write();
    }
}


void Foam::spheroidMomentumSource::summary(const scalar cpuPU) const
{
    if (spheroid_)
    {
        spheroid_->summary(cpuPU);
    }
}


// ************************************************************************* //
