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
    Foam::immersedSpheroidSet

Description
    The immersed spheroids of spheroidFoam: the one spheroid of
    constant/spheroidProperties as before, or the named bodies of its list
    \c bodies (spheroidBodyDictionaries), each an immersedSpheroid with its
    own outputs (postProcessing/spheroid/\<name\>/, VTK/\<name\>/,
    \<time\>/spheroid/\<name\>/), one lagrangian cloud \c spheroid for all
    with the field \c body (the index in the list), and one marker of a
    complete write. The bodies advance over each fluid step in lockstep:
    the same DPD sub-steps (the most any body needs), and before each
    sub-step the optional contact between their shells (\c bodyContact,
    dpd::ShellContact: F = F_0 (1 - s/r)^2 along the gap s between a vertex
    and the nearest point of another body's shell, the reaction on that
    triangle's vertices; pairwise, so momentum is exact) and the optional
    cell-cell adhesion (\c bodyAdhesion, dpd::ShellAdhesion: a Morse well
    u = (eps/2) a_i [(1 - exp(-(s - s_0)/rho))^2 - 1] per vertex of area a_i
    = A_0/N_v, cut off at s_c) from the positions at the sub-step's start,
    held over it. Both laws act on the pairs of one shared search
    (dpd::ShellPairList, out to the larger of their ranges, with a Verlet
    skin of a quarter of it: the list is rebuilt when a vertex has moved by
    half the skin, and its pairs are those of a full search whenever it was
    built).

Usage
    \verbatim
    bodyContact
    {
        range       2e-6;           // r [m]
        strength    1e-9;           // F_0 [N]
    }
    bodyAdhesion
    {
        energyPerArea   1e-5;       // eps [J/m2]
        gap             5e-7;       // s_0 [m]
        width           2.5e-7;     // rho [m]
        cutoff          2e-6;       // s_c [m]
    }
    \endverbatim
    \table
        Property    | Description                            | Required | Default
        bodyContact | sub-dictionary: the shells' contact    | no  | none (shells may cross)
        bodyContact/range | r [m], (0, 1e-3]                 | yes |
        bodyContact/strength | F_0 [N], (0, 1]               | yes |
        bodyAdhesion | sub-dictionary: the cells' adhesion   | no  | none
        bodyAdhesion/energyPerArea | eps [J/m2], (0, 1]      | yes |
        bodyAdhesion/gap | s_0 [m], [0, 1e-3]                | yes |
        bodyAdhesion/width | rho [m], (0, 1e-3]              | yes |
        bodyAdhesion/cutoff | s_c [m], (s_0, 1e-3]           | yes |
    \endtable
    At the start every body's shell must lie in the mesh and outside every
    other body's shell (FatalIOError naming the bodies).

SourceFiles
    immersedSpheroidSet.C       (construction, checks)
    immersedSpheroidSetStep.C   (the fluid step, contact, write)

\*---------------------------------------------------------------------------*/

#ifndef immersedSpheroidSet_H
#define immersedSpheroidSet_H

#include "immersedSpheroid.H"
#include "PtrList.H"

#include "shellContact.h"
#include "shellAdhesion.h"
#include "shellPairList.h"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class immersedSpheroidSet Declaration
\*---------------------------------------------------------------------------*/

class immersedSpheroidSet
{
    // Private Data

        Time& runTime_;
        const fvMesh& mesh_;

        //- The bodies (one, unnamed, without a list bodies)
        PtrList<immersedSpheroid> bodies_;

        //- The shells' contact (bodyContact) and adhesion (bodyAdhesion;
        //  null: none)
        std::unique_ptr<dpd::ShellContact> contact_;
        std::unique_ptr<dpd::ShellAdhesion> adhesion_;

        //- The pairs both act on, found out to pairRange_ [m]
        std::unique_ptr<dpd::ShellPairList> shellPairs_;
        scalar pairRange_;

        //- Per body: the fixed area of a vertex, A_0/N_v [m2]
        std::vector<double> vertexArea_;

        //- Per body: shell positions and contact forces [SI], and the
        //  contact's views of them
        List<dpd::Points> x_, F_;
        std::vector<dpd::ContactSurface> surfaces_;
        std::vector<dpd::Points*> forcePointers_;

        //- Smallest gap between two bodies' shells in the last step [m]
        scalar minGap_;

        //- CPU time of the contact [s, total] and the fluid steps
        scalar contactCpu_;
        label nSteps_;



    // Private Member Functions

        //- Is it a set of named bodies (a list bodies)?
        bool named() const
        {
            return bodies_.size() && !bodies_[0].name().empty();
        }

        //- Each body's shell in the mesh, outside the others (at the start)
        void checkPlacement(const PtrList<dictionary>& dicts) const;

        //- Read bodyContact and bodyAdhesion
        void readInteractions(const dictionary& top);

        //- The contact and adhesion forces of the current positions, to
        //  the bodies
        void updateContact();

        //- Write the one cloud of the bodies' vertices
        void writeCloud() const;

        //- A failed step: every body back to its start, written, stopped
        void failStep(const label bodyi, const dpd::InstabilityError& err);


public:

    //- Runtime type information
    ClassName("immersedSpheroidSet");


    // Constructors

        //- From constant/spheroidProperties (which must exist)
        immersedSpheroidSet(Time& runTime, const fvMesh& mesh);

        //- No copy construct
        immersedSpheroidSet(const immersedSpheroidSet&) = delete;


    // Selectors

        //- The spheroids of the case, or nullptr without
        //  constant/spheroidProperties
        static autoPtr<immersedSpheroidSet> New(Time& runTime, const fvMesh& mesh);

        //- Before the fluid fields are read: refuse a start time that a
        //  kill cut short (every body's files)
        static void checkStartTime(const Time& runTime);


    // Member Functions

        //- Number of bodies
        label size() const
        {
            return bodies_.size();
        }

        //- A body
        const immersedSpheroid& operator[](const label i) const
        {
            return bodies_[i];
        }

        //- Advance every body over the fluid step, add their forces to fB
        void correct(const volVectorField& U, volVectorField& fB);

        //- After the step: each body's rows; of a set, the momentum of
        //  fluid + all particles and the smallest gap between shells
        void report(const volVectorField& U) const;

        //- At a write time: every body, the cloud, then the marker
        void write();

        //- Each body's CPU time per fluid step
        void summary(const scalar cpuPU) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
