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
    Foam::spheroidWallContact

Description
    Short-range repulsion between the shell vertices of the spheroid and
    the wall patches of the mesh, so that a spheroid pushed against a wall
    (or squeezed through a constriction) never crosses it. On a vertex at
    signed distance d from the nearest wall face (d > 0 inside the fluid):

    \f[
        F = F_0 \left(1 - \frac{d}{r}\right)^2 \hat{n}, \qquad 0 \le d < r
    \f]

    F_0 = \c strength [N], r = \c range [m], \f$ \hat{n} \f$ the direction
    from the nearest wall point to the vertex (into the fluid); F = 0 for
    d >= r, F = F_0 for d < 0. The force is smooth at d = r and bounded, so
    it does not limit the DPD time step more than F_0/(r m) allows; F_0
    must exceed the largest force that pushes one vertex against the wall
    (membrane + load + drag), or the vertex crosses.

    The wall patches' faces are gathered onto every processor once, at
    construction (triangulated, the boundary's outward orientation kept),
    and searched with an indexedOctree (triSurfaceSearch), so every
    processor can compute the forces for the whole shell; with a work share
    (setWorkShare, dpd::WorkShare) each computes those of its block of
    vertices and one all-gather gives every processor all of them, bitwise
    as if one had computed them. The wall takes the reaction. A vertex still beyond the search radius since its last
    search is not searched again (exact; DebugSwitches
    { spheroidWallContact 1; } checks it). At start, check() refuses a
    shell that crosses a wall.

    Optional sub-grid wall film (sub-dictionary \c lubrication): the
    tangential shear of the film between a vertex and the wall that the
    mesh does not resolve, a run-time selectable spheroidWallFilm, selected
    by \c actsOn: \c fluid (default, spheroidWallFilms::fluidFilm) or
    \c membrane (spheroidWallFilms::membraneFilm), each with its own
    entries.

Usage
    \verbatim
    wall
    {
        patches     (walls "side.*");   // optional: default all wall patches
        range       2e-6;               // [m]
        strength    1e-9;               // [N]
        lubrication                     // optional: default none
        {
            actsOn      fluid;          // fluid | membrane; default fluid
            resolvedPart measured;      // fluid only
            minGap      2e-7;           // [m]
            maxGap      4e-6;           // [m]
        }
    }
    \endverbatim
    \table
        Property | Description                              | Required | Default
        patches  | wall patch names or regular expressions  | no  | all wall patches
        range    | distance below which the force acts [m], (0, 1e-3] | yes |
        strength | force at contact, d = 0 [N], (0, 1]       | yes |
        lubrication | the sub-grid film (spheroidWallFilm)  | no  | none
    \endtable

SourceFiles
    spheroidWallContact.C
    spheroidWallContactForces.C
    spheroidWallContactFilm.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidWallContact_H
#define spheroidWallContact_H

#include "fvMesh.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

#include "spheroidWallFilm.H"

#include "spheroidParameters.h"
#include "wallLubrication.h"
#include "types.h"
#include "workShare.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class spheroidWallContact Declaration
\*---------------------------------------------------------------------------*/

class spheroidWallContact
{
    // Private Data

        //- Range [m] and strength [N]
        scalar range_, strength_;

        //- Names of the wall patches used
        wordList patchNames_;

        //- The wall faces of all processors, triangulated
        triSurface surf_;

        //- Its search
        autoPtr<triSurfaceSearch> search_;

        //- Model <-> SI
        dpd::UnitScaling units_;

        //- Per wall triangle: distance [m] from its face to the centre of
        //  the face's cell (the resolved film)
        scalarList cellDistance_;

        //- The sub-grid film, if lubrication is on
        autoPtr<spheroidWallFilm> film_;

        //- Its random seed; the shell's triangles; scratch vertex areas
        std::uint64_t seed_;
        std::vector<dpd::Triangle> shellTriangles_;
        mutable Eigen::VectorXd vertexArea_;

        //- Largest cellDistance_ or maxGap [m]: the search radius with
        //  lubrication
        scalar searchRadius_;

        //- This processor's wall triangles: their patch and patch face
        labelList localTriPatch_, localTriFace_;

        //- Per wall triangle (all processors): its cell's velocity [m/s]
        mutable vectorField wallCellU_;

        //- Per shell vertex, for addForces to skip the vertices that are
        //  still beyond the search radius: where it was at its last search
        //  [m], and its distance then from every wall [m] (a lower bound;
        //  -1: search again)
        mutable pointField searchedAt_;
        mutable scalarField clearance_;

        //- The same for nearestWall: where each vertex was at its last
        //  search [m] and its distance then (searched to 2 maxDist) [m]
        mutable pointField nearestAt_;
        mutable scalarField nearestClearance_;

        //- The processors' blocks of vertices, and their all-gather
        dpd::WorkShare share_;
        mutable dpd::ColumnBlockGather gather_;


    // Private Member Functions

        //- Whether a vertex d [m] from wall triangle t is in the film
        //  (lubrication on): d < maxGap, or without maxGap d < d_P of the
        //  triangle's face
        bool inFilm(const scalar d, const label t) const
        {
            return film_->inFilm(d, cellDistance_[t]);
        }

        //- Select the film of the lubrication sub-dictionary; mu [Pa s]
        void readLubrication
        (
            const dictionary& dict,
            const dpd::ModelParameters& params,
            const scalar mu
        );


public:

    //- Runtime type information (the debug switch: addForces compares
    //  its skipped searches with a search of every vertex)
    ClassName("spheroidWallContact");


    // Constructors

        //- Gather the wall faces of mesh (all processors); dict the
        //  sub-dictionary wall; mu [Pa s] the fluid's viscosity (0: not
        //  known, lubrication refused), the shell's triangles and the seed
        //  of the film's noise
        spheroidWallContact
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const dpd::ModelParameters& params,
            const scalar mu,
            const std::vector<dpd::Triangle>& shellTriangles,
            const std::uint64_t seed
        );


    // Member Functions

        //- Range [m]
        scalar range() const
        {
            return range_;
        }

        //- Number of wall triangles
        label size() const
        {
            return surf_.size();
        }

        //- Signed distance [m] of X to the nearest wall (> 0 inside), and
        //  the unit direction into the fluid; search within maxDist
        //  (returns maxDist if no wall is nearer)
        scalar distance
        (
            const point& X,
            const scalar maxDist,
            vector& dir
        ) const;

        //- As above, and the index of the nearest wall triangle (-1: none)
        scalar distance
        (
            const point& X,
            const scalar maxDist,
            vector& dir,
            label& triangle
        ) const;

        //- Whether the sub-grid film is on
        bool lubricated() const
        {
            return film_.valid();
        }

        //- The film's set-up, SI: viscosity [Pa s], minGap and maxGap [m]
        //  (0: each face's d_P), the smallest and largest d_P [m]
        scalarList filmSetup() const;

        //- Whether it acts on the fluid (actsOn fluid)
        bool filmOnFluid() const
        {
            return lubricated() && film_->onFluid();
        }

        //- The film's friction gamma_i (model units) of the vertices
        //  0..nShell-1 at x and their wall normals; returns the number in
        //  the film (gamma > 0)
        label filmFriction
        (
            const dpd::Points& x,
            const label nShell,
            Eigen::VectorXd& gamma,
            dpd::Points& normal,
            vectorField* resolvedForce = nullptr
        ) const;

        //- Whether the resolved part is measured (resolvedPart measured)
        bool measuredResolved() const
        {
            return filmOnFluid() && film_->measuredResolved();
        }

        //- Gather the wall cells' velocity (resolvedPart measured)
        void updateWallVelocity(const volVectorField& U) const;

        //- Share the vertices among the processors (workShare.h): each
        //  computes its block's forces in addForces, which then gathers
        void setWorkShare(const dpd::WorkShare& share)
        {
            share_ = share;
        }

        //- Add the wall forces on the shell vertices 0..nShell-1 at x with
        //  velocities v (model units) to f (model units), the film's noise
        //  that of DPD step `step`; returns the number in contact (of this
        //  processor's block, with a work share). Collective with a work
        //  share: every processor calls it
        label addForces
        (
            const dpd::Points& x,
            const dpd::Points& v,
            const label nShell,
            const std::uint64_t step,
            dpd::Points& f
        ) const;

        //- The film's friction force [N] at the shell's velocity (without
        //  its noise) at x, v (model units), and the number of vertices in
        //  the film (inFilm); zero without lubrication. With the resolved
        //  part measured: mu a (u_P,t/d_P - v_t/d), u_P of the last
        //  updateWallVelocity
        vector filmForce
        (
            const dpd::Points& x,
            const dpd::Points& v,
            const label nShell,
            label& nFilm
        ) const;

        //- FatalError if a vertex of X [m] crosses a wall; Info of the
        //  smallest wall distance
        void check(const pointField& X) const;

        //- The smallest signed wall distance [m] of the vertices X, up to
        //  maxDist (as distance(X[i], maxDist) would give it), and in
        //  nInRange how many are nearer than the range; searches only the
        //  vertices whose last distance, less their move since, leaves
        //  them possibly in range or nearer than the nearest found
        scalar nearestWall
        (
            const pointField& X,
            const scalar maxDist,
            label& nInRange
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
