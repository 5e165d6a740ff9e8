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
    processor computes the same forces for the whole shell. The wall takes
    the reaction (the force is external to fluid + particles). A vertex
    still beyond the search radius since its last search is not searched
    again (exact; DebugSwitches { spheroidWallContact 1; } checks it).

    At start, check() refuses (FatalError naming the vertex, its position
    and its distance) a shell that crosses a wall.

    Optional sub-grid lubrication (sub-dictionary \c lubrication;
    dpdCore/wallLubrication.h): the tangential shear of the film between a
    vertex and the wall, gamma_i = mu a_i (1/d_i - 1/d_P), for d_i below
    d_P, the distance from the nearest wall face to its cell centre, over
    which the mesh already resolves the wall shear. mu = rho nu of
    constant/transportProperties, a_i the vertex's third of its triangles.
    Without it, a film thinner than the wall cells (the contact keeps about
    0.75 range) is sheared as if it were d_P thick, and a spheroid sliding
    along the walls is carried faster the coarser the mesh
    (tutorials/spheroidConstriction, "Mesh independence"). Where it acts:
    - \c fluid (default): a momentum sink of the fluid,
      beta_w U with beta_w = sum_i gamma_i delta_h(x - X_i)/rho, implicit in
      the momentum equation (spheroidFoam's UEqn.H; isotropic: it damps
      the normal motion under the vertex too, which the squeeze film
      resists even more). The membrane follows the fluid it is coupled to.
      With \c resolvedPart measured (fluid only) the subtracted part is not
      assumed (mu v/d_P: the wall cell moving with the shell) but taken
      from the wall cell's velocity u_P: the sink takes the film's whole
      mu a_i/d_i and the source sum_i mu a_i u_P,t/d_P delta_h/rho gives
      back the wall shear the mesh already has there (the wall cells'
      velocities gathered from every processor each fluid step). Measured
      in tutorials/spheroidConstriction: the transit speed on 13k and
      51.6k cells agrees to 0.35 % (2 % assumed, 4 % without the film).
      Where the film ends: without \c maxGap, at d_P (the corrected friction
      vanishes there). But a wall cell as thin as the film does not resolve
      it either: the kernel smooths the membrane's velocity over its width
      h, so the wall cell's velocity u_P at the membrane's distance is well
      below the membrane's (measured on 177k cells in the constriction: u_P
      = 0.110 mm/s at 3.0 um from the wall under contact vertices moving at
      0.185 mm/s), and the wall shear mu u_P/d_P falls short of the film's
      mu v/d. With \c maxGap (resolvedPart measured) the film is every
      vertex with d < maxGap, whatever d_P: the sink mu a_i/d_i and the
      source that cancels the mesh's own wall shear there act on every
      mesh alike.
    - \c membrane: the force -gamma_i (I - n n) v_i, with its thermal noise,
      on the shell vertices. With the frictional coupling the fluid at the
      vertex then slips through the membrane by gamma_i v_i/zeta, a large
      fraction of the speed where gamma_i ~ zeta (measured: the
      constriction's contact vertices), so the film is felt only in part.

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
            resolvedPart measured;      // assumed | measured; default assumed
            minGap      2e-7;           // [m] optional: default range/10
            maxGap      4e-6;           // [m] optional: default d_P
            // thermalNoise true;       // actsOn membrane only (an error
                                        // with fluid): default true
        }
    }
    \endverbatim
    \table
        Property | Description                              | Required | Default
        patches  | wall patch names or regular expressions  | no  | all wall patches
        range    | distance below which the force acts [m], (0, 1e-3] | yes |
        strength | force at contact, d = 0 [N], (0, 1]       | yes |
        lubrication | sub-grid film shear (above)           | no  | none
        actsOn   | fluid or membrane (above)                | no  | fluid
        resolvedPart | assumed or measured (fluid only, above) | no | assumed
        minGap   | gap below which the film friction stays that of minGap [m], (0, 1e-3] | no | range/10
        maxGap   | the film's largest thickness: vertices nearer the wall are in it (assumed: and nearer than d_P) [m], (0, 1e-3] | no | d_P of each wall face
        thermalNoise | the film friction's random force (membrane only: an error with fluid) | no | true
    \endtable

SourceFiles
    spheroidWallContact.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidWallContact_H
#define spheroidWallContact_H

#include "fvMesh.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

#include "spheroidParameters.h"
#include "wallLubrication.h"
#include "types.h"

#include <memory>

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

        //- The sub-grid film (model units), if lubrication is on
        std::unique_ptr<dpd::WallLubrication> lubrication_;

        //- Its random seed; the shell's triangles; scratch vertex areas
        std::uint64_t seed_;
        std::vector<dpd::Triangle> shellTriangles_;
        mutable Eigen::VectorXd vertexArea_;

        //- Largest cellDistance_ or maxGap_ [m]: the search radius with
        //  lubrication
        scalar searchRadius_;

        //- The film's largest thickness [m] (lubrication maxGap); 0: the
        //  film ends at each wall face's d_P
        scalar maxGap_;

        //- The film's viscosity [Pa s] and smallest gap [m], as given
        scalar filmViscosity_, filmMinGap_;

        //- The film's friction a momentum sink of the fluid (else a force
        //  on the shell vertices)
        bool filmOnFluid_;

        //- resolvedPart measured: the mesh's part is mu u_P/d_P with the
        //  wall cell's velocity u_P (else mu v/d_P, assumed)
        bool measuredResolved_;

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


    // Private Member Functions

        //- Whether a vertex d [m] from wall triangle t is in the film:
        //  d < maxGap, or without maxGap d < d_P of the triangle's face
        bool inFilm(const scalar d, const label t) const
        {
            return d < (maxGap_ > 0 ? maxGap_ : cellDistance_[t]);
        }

        //- Read the lubrication sub-dictionary; mu [Pa s]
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
            return bool(lubrication_);
        }

        //- The film's set-up, SI: viscosity [Pa s], minGap and maxGap [m]
        //  (0: each face's d_P), the smallest and largest d_P [m]
        scalarList filmSetup() const
        {
            return
            {
                filmViscosity_, filmMinGap_, maxGap_,
                min(cellDistance_), max(cellDistance_)
            };
        }

        //- Whether it acts on the fluid (actsOn fluid)
        bool filmOnFluid() const
        {
            return lubricated() && filmOnFluid_;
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
            return filmOnFluid() && measuredResolved_;
        }

        //- Gather the wall cells' velocity (resolvedPart measured)
        void updateWallVelocity(const volVectorField& U) const;

        //- Add the wall forces on the shell vertices 0..nShell-1 at x with
        //  velocities v (model units) to f (model units), the film's noise
        //  that of DPD step `step`; returns the number in contact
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
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
