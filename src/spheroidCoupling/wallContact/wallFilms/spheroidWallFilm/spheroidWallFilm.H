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
    Foam::spheroidWallFilm

Description
    Abstract base of the sub-grid wall film of spheroidWallContact (the
    sub-dictionary \c lubrication of \c wall), selected at run time by the
    entry \c actsOn: the tangential shear of the film between a shell vertex
    at distance d_i from the wall and the wall, below the distance d_P from
    the nearest wall face to its cell centre, over which the mesh already
    resolves the wall shear (dpd::WallLubrication, dpdCore/wallLubrication.h):

    \f[
        \gamma_i = \mu a_i \left(\frac{1}{\max(d_i, d_{min})}
                 - \frac{1}{d_P}\right), \qquad d_i < d_P
    \f]

    mu = rho nu of constant/transportProperties, a_i the vertex's third of
    its triangles, d_min = \c minGap. With \c maxGap the film is every vertex
    with d_i < maxGap, whatever d_P. The correction of a resolved force by its
    unresolved part follows Nguyen & Ladd (2002), Phys. Rev. E 66, 046708.
    The models say where the friction acts:
    - \c fluid (default): a momentum sink of the fluid
      (spheroidWallFilms::fluidFilm);
    - \c membrane: a force on the shell vertices, with its thermal noise
      (spheroidWallFilms::membraneFilm).
    Each model accepts only its own entries (checkEntries).

Usage
    \verbatim
    lubrication
    {
        actsOn      fluid;          // fluid | membrane; default fluid
        minGap      2e-7;           // [m]
        maxGap      4e-6;           // [m]
        ...                         // the model's own entries
    }
    \endverbatim
    \table
        Property | Description                              | Required | Default
        actsOn   | the model: fluid or membrane             | no  | fluid
        minGap   | gap below which the friction stays that of minGap [m], (0, 1e-3] | no | range/10
        maxGap   | the film's largest thickness [m], (minGap, 1e-3] | no | d_P of each wall face
    \endtable

SourceFiles
    spheroidWallFilm.C
    spheroidWallFilmNew.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidWallFilm_H
#define spheroidWallFilm_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "wordList.H"

#include "spheroidParameters.h"
#include "wallLubrication.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Struct spheroidWallFilmContext Declaration
\*---------------------------------------------------------------------------*/

//- What a wall film needs to know of its set-up
struct spheroidWallFilmContext
{
    //- Model parameters (units, kBT, DPD time step, vertex mass, area)
    const dpd::ModelParameters& params;

    //- The fluid's viscosity mu = rho nu [Pa s] (0: not known)
    scalar viscosity;

    //- The wall contact's range [m] (minGap defaults to range/10)
    scalar range;

    //- Smallest and largest distance [m] from a wall face to its cell
    //  centre (d_P)
    scalar minCellDistance;
    scalar maxCellDistance;
};


/*---------------------------------------------------------------------------*\
                      Class spheroidWallFilm Declaration
\*---------------------------------------------------------------------------*/

class spheroidWallFilm
{
protected:

    // Protected Data

        //- Model <-> SI
        const dpd::UnitScaling units_;

        //- The film's viscosity [Pa s] and smallest gap [m]
        scalar viscosity_, minGap_;

        //- The film's largest thickness [m]; 0: the film ends at each wall
        //  face's d_P
        scalar maxGap_;

        //- The film's friction (model units; kBT 0 until a model sets it)
        dpd::WallLubrication lubrication_;


    // Protected Member Functions

        //- The model's part of the set-up line of the log
        virtual void writeInfo(Ostream& os) const = 0;


public:

    //- Runtime type information
    TypeName("spheroidWallFilm");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            spheroidWallFilm,
            dictionary,
            (
                const dictionary& dict,
                const spheroidWallFilmContext& ctx
            ),
            (dict, ctx)
        );


    // Constructors

        //- Construct from the lubrication dictionary, whose entries must
        //  all be in entries (the model's), and read minGap, maxGap
        spheroidWallFilm
        (
            const dictionary& dict,
            const spheroidWallFilmContext& ctx,
            const wordList& entries
        );

        //- No copy construct
        spheroidWallFilm(const spheroidWallFilm&) = delete;

        //- No copy assignment
        void operator=(const spheroidWallFilm&) = delete;


    // Selectors

        //- Select by the entry actsOn of dict (default fluid); unknown
        //  names list the valid ones. Logs the film's set-up
        static autoPtr<spheroidWallFilm> New
        (
            const dictionary& dict,
            const spheroidWallFilmContext& ctx
        );


    //- Destructor
    virtual ~spheroidWallFilm() = default;


    // Member Functions

        //- Does the friction act on the fluid (else on the shell)?
        virtual bool onFluid() const = 0;

        //- Is the mesh's part of the film measured from the wall cells'
        //  velocity (else assumed mu v/d_P)?
        virtual bool measuredResolved() const
        {
            return false;
        }

        //- The film's friction (model units)
        const dpd::WallLubrication& lubrication() const
        {
            return lubrication_;
        }

        //- Viscosity [Pa s]
        scalar viscosity() const
        {
            return viscosity_;
        }

        //- Smallest gap [m]
        scalar minGap() const
        {
            return minGap_;
        }

        //- Largest thickness [m] (0: each wall face's d_P)
        scalar maxGap() const
        {
            return maxGap_;
        }

        //- Whether a vertex d [m] from a wall face with d_P = dP [m] is in
        //  the film: d < maxGap, or without maxGap d < dP
        bool inFilm(const scalar d, const scalar dP) const
        {
            return d < (maxGap_ > 0 ? maxGap_ : dP);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
