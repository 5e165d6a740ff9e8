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
    Foam::immersedBoundaryStencil

Description
    The Lagrangian <-> Eulerian transfer of the immersed boundary method on
    an unstructured mesh, serial or parallel: interpolation of a cell field
    to N marker points and spreading of marker forces to the cells, with a
    regularised delta kernel (deltaKernel) and the same stored weights for
    both, so that spreading is the adjoint of interpolation.

    For marker i at X_i, the kernel width h_i is the local cell size
    cbrt(V) of the cell that contains X_i (found on whichever processor holds
    it and shared with one reduction). The stencil of marker i is the set
    of cells c whose centre x_c lies in the support box
    |x_c - X_i| < support() h_i (each component), and its weights are

    \f[
        w_{ic} = \frac{\tilde{w}_{ic}}{\sum_{c'} \tilde{w}_{ic'}}, \qquad
        \tilde{w}_{ic} = \phi_3\left(\frac{x_c - X_i}{h_i}\right)
                         \frac{V_c}{h_i^3}
    \f]

    with the sum over the cells of all processors (one reduction for all
    markers). On a uniform grid of cubes of side h, \f$ \tilde{w}_{ic} \f$
    is the quadrature of Peskin's discrete delta, \f$ \delta_h V_c \f$, and
    its sum is already 1 away from walls; normalisation makes it 1 on any
    mesh and near walls (where part of the support is outside the domain).

    Interpolation and spreading (F_i in N, f_c a density in N/m^3):

    \f[
        u(X_i) = \sum_c w_{ic} u_c, \qquad
        f_c \mathrel{+}= \frac{1}{V_c} \sum_i w_{ic} F_i
    \f]

    so that \f$ \sum_c f_c V_c = \sum_i F_i \f$ and
    \f$ \sum_c f_c \cdot u_c V_c = \sum_i F_i \cdot u(X_i) \f$ exactly (to
    round-off): the force and the power of the markers are those the fluid
    receives. This is the interpolation and spreading of Peskin (2002) with
    the grid-cell volume h^3 replaced by the cell volume V_c.

    Accuracy: normalisation keeps the zeroth moment (constants exact, the
    force conserved) on any mesh, but not the first: a linear field is
    exact on a uniform grid of cubes off walls (not by cosine4), not near
    walls or on other cells (tests/cases/immersedBoundary.sh measures it;
    doc/notes.md). h follows the cell containing the marker.

    Conventions:
    - Marker positions in metres; every processor holds all N markers (the
      positions, and the forces given to spread(), must be the same on every
      processor). interpolate() returns the complete value on every
      processor (one collective sum per call); spread() only adds to local
      cells and does not communicate.
    - A marker outside the mesh (in no cell of any processor) is a
      FatalError naming the marker and its position.
    - The mesh is static; if it moves or changes, the next update()
      rebuilds the search structures.

    Search: the support cells come from an octree of the cell centres
    (cellCentreBoxSearch); the containing cell is looked for first around
    the cell of the last update, with polyMesh::findCell's test.

    Cost: the stencils are stored in compressed-row form (offsets, cells,
    weights); update() allocates nothing once its lists have grown, and
    interpolate()/spread() into given lists allocate nothing in serial.

    Reference:
    \verbatim
        Peskin, C.S. (2002). The immersed boundary method.
        Acta Numerica 11, 479-517.
    \endverbatim

Usage
    \verbatim
    immersedBoundaryStencil ib(mesh, dict);  // dict holds: kernel peskin4;
    ib.update(markerPositions);              // pointField [m]
    ib.checkSpacing(edgeLength);             // warns if h is far from it [m]

    // every fluid step
    ib.update(markerPositions);
    vectorField Ub(ib.interpolate(U));       // velocity at the markers
    fB = dimensionedVector(fB.dimensions(), Zero);
    ib.spread(markerForces, fB);             // adds density F/V [N/m^3]
    \endverbatim

    Entries read from dict:
    \table
        Property | Description                          | Required | Default
        kernel   | linear, roma3, cosine4 or peskin4    | yes      |
    \endtable
    The stencil reads only \c kernel; the owner of the dictionary checks
    its other entries (spheroidFoam::checkEntries).

SourceFiles
    immersedBoundaryStencilI.H
    immersedBoundaryStencil.C
    immersedBoundaryStencilChecks.C
    immersedBoundaryStencilTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef immersedBoundaryStencil_H
#define immersedBoundaryStencil_H

#include "fvMesh.H"
#include "volFields.H"
#include "deltaKernel.H"
#include "cellCentreBoxSearch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class immersedBoundaryStencil Declaration
\*---------------------------------------------------------------------------*/

class immersedBoundaryStencil
{
    // Private Data

        //- The fluid mesh
        const fvMesh& mesh_;

        //- The regularised delta kernel
        autoPtr<deltaKernel> kernel_;

        //- Search of the cells by their centres
        cellCentreBoxSearch search_;

        //- Bounding box of the local cells (for a quick "not here")
        treeBoundBox localBb_;

        //- Per cell: largest distance from its centre to its points
        scalarField cellRadius_;

        //- Largest cellRadius_
        scalar maxCellRadius_;

        //- Per cell: convex with planar faces
        boolList convex_;

        //- Work space: cells that may contain a marker
        DynamicList<label> candidates_;

        //- Per marker: the local cell containing it, or -1 (also the start
        //  of the search at the next update)
        labelList cell_;

        //- Per marker: the kernel width h [m]
        scalarField h_;

        //- Per marker: the number of support cells on all processors
        labelList nSupport_;

        //- Per marker: sum of the weights before normalisation (all
        //  processors): 1 on a uniform grid away from walls
        scalarField rawSum_;

        //- Stencil of marker i: entries offsets_[i] to offsets_[i+1]-1
        labelList offsets_;

        //- Support cells of all markers, concatenated
        DynamicList<label> cells_;

        //- Interpolation weights w_ic (sum 1 per marker)
        DynamicList<scalar> weights_;

        //- Spreading weights w_ic/V_c [1/m^3]
        DynamicList<scalar> spreadWeights_;

        //- Work space: offsets of a stencil in units of h, their weights
        DynamicList<vector> sBuf_;
        DynamicList<scalar> wBuf_;

        //- Work space for the reductions
        scalarField reduceBuf_;


    // Private Member Functions

        //- Build the collective parts of the mesh that later searches use
        //  on some processors only (tet decomposition), the cell radii
        void prepareMesh();

        //- Is p in cell celli? The tet decomposition's answer (that of
        //  polyMesh::findCell), by the face planes for a convex cell
        bool inCell(const point& p, const label celli) const;

        //- The local cell containing p, starting from hint; -1 if none
        label findCell(const point& p, const label hint);

        //- Set cell_ and h_ (one reduction); FatalError for markers
        //  outside the mesh
        void locate(const pointField& X);

        //- Set the stencils of all markers and normalise (one reduction)
        void setWeights(const pointField& X);

        //- FatalError listing markers (at most 10) with their positions
        void markerError
        (
            const pointField& X,
            const labelUList& bad,
            const string& what
        ) const;


public:

    //- Runtime type information
    ClassName("immersedBoundaryStencil");


    // Constructors

        //- Construct on mesh with the kernel selected by dict (entry kernel)
        immersedBoundaryStencil(const fvMesh& mesh, const dictionary& dict);

        //- Construct on mesh with a given kernel
        immersedBoundaryStencil
        (
            const fvMesh& mesh,
            autoPtr<deltaKernel>&& kernel
        );

        //- No copy construct
        immersedBoundaryStencil(const immersedBoundaryStencil&) = delete;

        //- No copy assignment
        void operator=(const immersedBoundaryStencil&) = delete;


    // Member Functions

        // Update

            //- Find the support cells of the markers at X [m] and compute
            //  their weights; once per fluid step (two reductions)
            void update(const pointField& X);


        // Access

            //- The kernel
            inline const deltaKernel& kernel() const;

            //- Number of markers of the last update
            inline label size() const;

            //- Per marker: the kernel width h [m]
            inline const scalarField& h() const;

            //- Per marker: number of support cells on all processors
            inline const labelList& nSupport() const;

            //- Per marker: local cell containing it, -1 if on another
            //  processor
            inline const labelList& cell() const;

            //- Per marker: sum of the weights before normalisation (all
            //  processors); 1 on a uniform grid away from walls
            inline const scalarField& unnormalisedSum() const;

            //- Compressed-row stencils: offsets (size N+1), local cells and
            //  weights (sum 1 per marker over all processors)
            inline const labelList& offsets() const;
            inline const UList<label>& stencilCells() const;
            inline const UList<scalar>& weights() const;


        // Transfer

            //- Interpolate the cell values psi to the markers into result
            //  (resized to N); one collective sum in parallel
            template<class Type>
            void interpolate
            (
                const UList<Type>& psi,
                Field<Type>& result
            ) const;

            //- Interpolate a volume field to the markers
            template<class Type>
            tmp<Field<Type>> interpolate
            (
                const GeometricField<Type, fvPatchField, volMesh>& psi
            ) const;

            //- Add the density of the marker values F to the cell values
            //  f: f_c += sum_i w_ic F_i / V_c. Local, no communication.
            template<class Type>
            void spread(const UList<Type>& F, UList<Type>& f) const;

            //- Add the density of F to the volume field f, then correct
            //  its boundary conditions
            template<class Type>
            void spread
            (
                const UList<Type>& F,
                GeometricField<Type, fvPatchField, volMesh>& f
            ) const;


        // Checks

            //- Compare the kernel width with the Lagrangian spacing ds [m]
            //  (edge length of the marker mesh): warns, with both numbers,
            //  if max h > maxRatio ds (the fluid cannot resolve the shell)
            //  or if ds > min h (markers too sparse: the fluid leaks
            //  through the shell; the usual choice is ds about h/2).
            //  Returns true if neither applies. Call after update().
            bool checkSpacing
            (
                const scalar ds,
                const scalar maxRatio = 3
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "immersedBoundaryStencilI.H"

#ifdef NoRepository
    #include "immersedBoundaryStencilTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
