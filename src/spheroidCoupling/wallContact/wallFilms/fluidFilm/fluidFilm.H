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

Class
    Foam::spheroidWallFilms::fluidFilm

Description
    The sub-grid wall film (spheroidWallFilm) on the fluid (actsOn fluid,
    the default): a momentum sink implicit in the momentum equation,

    \f[
        \beta_w \vec{U}, \qquad
        \beta_w = \sum_i \gamma_i \, \delta_h(\vec{x} - \vec{X}_i) / \rho
    \f]

    (spheroidFoam's UEqn.H). It is isotropic: it damps the normal motion
    under the vertex too, which the squeeze film resists even more. The
    membrane follows the fluid it is coupled to. The film on the fluid has
    no random force: the fluid carries none.

    With \c resolvedPart measured the mesh's part of the film is not assumed
    (mu a_i/d_P, the wall cell moving with the shell) but taken from the
    wall cell's velocity u_P: the sink takes the whole film's
    mu a_i/max(d_i, minGap), and the source
    sum_i mu a_i u_P,t/d_P delta_h/rho gives back the wall shear the mesh
    already has there (the wall cells' velocities gathered from every
    processor each fluid step, spheroidWallContact::updateWallVelocity).
    A wall cell as thin as the film does not resolve it either (the kernel
    smooths the membrane's velocity over its width, so u_P falls short of
    the membrane's): with \c maxGap the sink and the source then act on
    every vertex with d_i < maxGap, on every mesh alike.

Usage
    \verbatim
    lubrication
    {
        actsOn          fluid;
        resolvedPart    measured;
        minGap          4e-7;
        maxGap          4e-6;
    }
    \endverbatim
    \table
        Property     | Description                          | Required | Default
        actsOn       | fluid                                | no  | fluid
        resolvedPart | assumed (mu v/d_P) or measured (mu u_P/d_P) | no | assumed
        minGap       | as spheroidWallFilm [m]              | no  | range/10
        maxGap       | as spheroidWallFilm [m]              | no  | d_P
    \endtable

SourceFiles
    fluidFilm.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidWallFilms_fluidFilm_H
#define spheroidWallFilms_fluidFilm_H

#include "spheroidWallFilm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidWallFilms
{

/*---------------------------------------------------------------------------*\
                          Class fluidFilm Declaration
\*---------------------------------------------------------------------------*/

class fluidFilm
:
    public spheroidWallFilm
{
    // Private Data

        //- resolvedPart measured
        bool measured_;


protected:

    // Protected Member Functions

        //- The resolved part, for the log
        virtual void writeInfo(Ostream& os) const;


public:

    //- Runtime type information
    TypeName("fluid");


    // Constructors

        //- Construct from the lubrication dictionary
        fluidFilm
        (
            const dictionary& dict,
            const spheroidWallFilmContext& ctx
        );


    //- Destructor
    virtual ~fluidFilm() = default;


    // Member Functions

        //- On the fluid
        virtual bool onFluid() const
        {
            return true;
        }

        //- resolvedPart measured
        virtual bool measuredResolved() const
        {
            return measured_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace spheroidWallFilms
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
