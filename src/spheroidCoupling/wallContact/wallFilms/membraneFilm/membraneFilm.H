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
    Foam::spheroidWallFilms::membraneFilm

Description
    The sub-grid wall film (spheroidWallFilm) on the membrane (actsOn
    membrane): on every shell vertex in the film the tangential friction
    and its thermal noise,

    \f[
        \vec{F}_i = -\gamma_i (I - \hat{n}\hat{n}) \vec{v}_i
                  + \sqrt{2 \gamma_i k_B T / \Delta t}\,
                    (I - \hat{n}\hat{n}) \vec{\xi}_i
    \f]

    explicit in the DPD step (spheroidWallContact::addForces), which needs
    m/gamma at minGap of at least 2 DPD steps (checked at set-up). With the
    frictional coupling the fluid at the vertex slips through the membrane
    by gamma_i v_i/zeta, so where gamma_i ~ zeta the film is felt only in
    part.

Usage
    \verbatim
    lubrication
    {
        actsOn          membrane;
        minGap          2e-7;
        thermalNoise    false;
    }
    \endverbatim
    \table
        Property     | Description                          | Required | Default
        actsOn       | membrane                             | yes |
        minGap       | as spheroidWallFilm [m]              | no  | range/10
        maxGap       | as spheroidWallFilm [m]              | no  | d_P
        thermalNoise | the friction's random force          | no  | true
    \endtable

SourceFiles
    membraneFilm.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidWallFilms_membraneFilm_H
#define spheroidWallFilms_membraneFilm_H

#include "spheroidWallFilm.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidWallFilms
{

/*---------------------------------------------------------------------------*\
                        Class membraneFilm Declaration
\*---------------------------------------------------------------------------*/

class membraneFilm
:
    public spheroidWallFilm
{
    // Private Data

        //- The thermal noise is on
        bool noise_;

        //- m/gamma at minGap of the largest vertex area, in DPD steps
        scalar relaxationSteps_;


protected:

    // Protected Member Functions

        //- The noise and the stability margin, for the log
        virtual void writeInfo(Ostream& os) const;


public:

    //- Runtime type information
    TypeName("membrane");


    // Constructors

        //- Construct from the lubrication dictionary; FatalIOError if the
        //  explicit friction would be unstable
        membraneFilm
        (
            const dictionary& dict,
            const spheroidWallFilmContext& ctx
        );


    //- Destructor
    virtual ~membraneFilm() = default;


    // Member Functions

        //- On the shell vertices
        virtual bool onFluid() const
        {
            return false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace spheroidWallFilms
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
