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
    Foam::spheroidProperties

Description
    The dictionary constant/spheroidProperties: the physical inputs of the
    DPD spheroid (paper sec. 2.4-2.7, Table 1) read into
    dpd::SpheroidParameters and dpd::SpheroidModelOptions, the reference
    shape of the shell, and the settings of its outputs.

    Units: SI for every entry, except those whose name ends in \c Model,
    which are model-unit choices of the DPD core (paper sec. 2.6: the
    length unit is L = diameter/d0Model, the energy unit (Y/youngModel) L^2,
    the time unit L eta_m youngModel/(membraneViscosityModel Y); see
    src/dpdCore/unitScaling.h). Every entry is checked: unknown keywords
    (misspellings) and out-of-range values stop the run with a FatalIOError
    naming the file and the entry; the core's own checks (dpd::InputError)
    are converted to FatalIOError on this file.

    The targets of the area and volume constraints (eqs. 13-14) and the rest
    lengths are those of the reference shape itself (stress-free start), so
    there are no targetArea / targetVolume entries. With \c prestress alpha
    > 0 the shell starts inflated: the elastic references (rest lengths,
    reference triangles, area targets) are the shape scaled by
    1/(1 + alpha) about its vertex centroid, the volume target is the
    shape's own (Lac & Barthes-Biesel 2005, Phys. Fluids 17:072105;
    src/dpdCore/prestress.h). shearModulus is the modulus of that
    stress-free shell.

Usage
    \verbatim
    diameter            286e-6;         // D0 [m]
    temperature         296.15;         // T [K]
    shearModulus        6.3e-6;         // mu0 [N/m] (or youngModulus)
    bendingRigidity     3.6e-15;        // kc [J]
    ka                  6.17e-5;        // [N/m]
    kd                  1.26e-5;        // [N/m]
    kv                  836.18;         // [Pa]
    membraneViscosity   5.1e-2;         // eta_m [Pa s]

    shape   { type sphere; numVertices 1940; }
    core    { enabled true; }
    load    { type compression; force 2e-9; contactFraction 0.05; }
    output  { cameraDirection (0 1 0); cameraHorizontal (0 0 1); }
    \endverbatim

    Top level:
    \table
        Property          | Description                     | Required | Default
        diameter          | D0 [m], 1e-7 to 1e-2; L = D0/d0Model | yes |
        temperature       | T [K], > 0 and <= 1e4            | yes |
        shearModulus      | linear shear modulus mu0 [N/m], 1e-12 to 10 | one of |
        youngModulus      | 2-D Young modulus Y [N/m], 1e-12 to 10 | one of |
        bendingRigidity   | kc [J], 0 to 1e-9; kb = 2 kc/sqrt3, whose lattice rigidity sqrt3 kb/2 is kc | yes |
        ka                | global area modulus [N/m] (eq. 13), (0, 1e3] | yes |
        kd                | local area modulus [N/m] (eq. 13), (0, 1e3]  | yes |
        kv                | volume modulus [Pa] (eq. 14; 0 = off), 0 to 1e12 | yes |
        membraneViscosity | eta_m [Pa s] (eqs. 3-4), (0, 1e3] | yes |
        x0                | l0/lmax of the WLC springs, (0,1) | no | 1/2.2
        m                 | POW exponent, (0, 10]            | no  | 2
        gammaCOverGammaT  | gammaC/gammaT (>= 1/3)           | no  | 1/3
        outerViscosity    | eta_o [Pa s] (for a fluid coupling), 0 to 1e3 | no | 1.2e-3
        innerViscosity    | eta_i [Pa s] (for a fluid coupling), 0 to 1e3 | no | 6e-3
        d0Model           | D0 in model units                | no  | 286.07
        youngModel        | Y in model units                 | no  | 400
        membraneViscosityModel | eta_m in model units        | no  | 20.4
        particleMassModel | core particle mass in model units | no | 1
        shellSurfaceDensityModel | shell mass per area in model units (each vertex: rho_s A0tot/Nv, so the shell's inertia does not depend on Nv) | no | 1940/(pi 286.07^2) = 0.0075458 (1 per vertex of the paper's shell)
        timeStepSafety    | stable dt = safety x explicit limit, (0,1] | no | 0.2
        seed              | random seed (integer >= 0)       | no  | 1
        membraneLaw       | wlcPow, neoHookean or skalak     | no  | wlcPow
        skalakC           | Skalak's C (membraneLaw skalak)  | no  | 1
        restLength        | perEdge or mean (WLC rest lengths) | no | perEdge
        areaReference     | perTriangle or mean (kd targets) | no  | perTriangle
        spontaneousAngle  | bending theta0: fedosov (theta0(Nv) of a sphere) or referenceShape (each hinge's angle on the reference shape: bending-stress-free) | no | fedosov
        prestress         | alpha [-], in [0,1): the shell starts inflated by 1+alpha over its stress-free shape (the shape scaled by 1/(1+alpha)), its volume held by kv | no | 0
        verletLambda      | velocity-Verlet lambda, [0,1]    | no  | 0.5
        shape             | sub-dictionary, see below        | yes |
        core              | sub-dictionary, see below        | no  | (defaults)
        load              | sub-dictionary: spheroidLoad     | yes |
        output            | sub-dictionary, see below        | no  | (defaults)
    \endtable

    shape:
    \table
        Property    | Description                            | Required | Default
        type        | sphere or file                         | yes |
        numVertices | vertices of the sphere mesh (>= 12)    | sphere |
        file        | OFF or STL surface (\<constant\>/...; relative to the case) | file |
        scale       | metres per file length unit            | file |
    \endtable
    The file shape is used as read (no re-centring); its vertex count is
    the shell's.

    core (the DPD particles inside the shell, paper sec. 2.3):
    \table
        Property        | Description                      | Required | Default
        enabled         | fill the shell with core particles | no | true
        numberDensity   | n [1/m^3]                        | no | 2/(16e-6)^3
        cutoff          | rc [m]                           | no | 16e-6
        repulsionModel  | a_ij (eq. 2), model force units  | no | 20
        gammaModel      | DPD friction, model units        | no | 20
        penaltyStrength | core-membrane penalty [N/m] (eq. 6) | no | 4 mu0/sqrt3
        penaltyRange    | penalty range delta [m]          | no | cutoff/4
    \endtable

    output (the camera of the paper's ten-point strain, sec. 3):
    \table
        Property         | Description                     | Required | Default
        cameraDirection  | viewing direction               | no | (0 1 0)
        cameraHorizontal | image horizontal axis u (its part normal to the direction) | no | (0 0 1)
        numPoints        | outline points (>= 3)           | no | 10
        interval         | physical time [s] between rows of spheroid.dat (and outline files), rounded to whole DPD steps | no | write times only
    \endtable
    spheroid.dat always has a row at every write time; interval adds rows in
    between (the state and the VTK files are written at write times only).
    The image vertical axis is v = direction x u; the default looks along
    +Y with u = Z (the channel axis) and v = X.

SourceFiles
    spheroidProperties.C
    spheroidPropertiesShape.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidProperties_H
#define spheroidProperties_H

#include "spheroidModel.h"
#include "silhouette.h"

#include "IOdictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class spheroidProperties Declaration
\*---------------------------------------------------------------------------*/

class spheroidProperties
{
    // Private Data

        //- The case's time (paths)
        const Time& runTime_;

        //- The body's name: empty for the one spheroid of
        //  constant/spheroidProperties, else the name in its list of bodies
        word body_;

        //- The dictionary: constant/spheroidProperties, or a body's
        //  entries (spheroidBodyDictionaries)
        dictionary dict_;

        //- Physical inputs (SI) and model-unit choices; no time step
        dpd::SpheroidParameters params_;

        //- Membrane law, rest lengths, seed, ...
        dpd::SpheroidModelOptions options_;

        //- kv = 0 was asked for (the volume constraint off)
        bool volumeConstraintOff_;

        //- Core-membrane penalty stiffness [N/m]; < 0: the core's default
        scalar penaltyStrengthSI_;

        //- Strain camera
        dpd::Camera camera_;

        //- Number of outline points
        label numPoints_;

        //- Time between rows of spheroid.dat [s]; < 0: write times only
        scalar outputInterval_;

        //- The given shell in model units
        dpd::TriMesh shell_;


    // Private Member Functions

        //- Read the top-level physical entries
        void readPhysical();

        //- Read the model options
        void readOptions();

        //- Read the sub-dictionary core
        void readCore();

        //- Read the sub-dictionary output
        void readOutput();

        //- Read or build the reference shell (sub-dictionary shape)
        void readShape();

        //- Check the entries and read them all
        void read(const wordList& extraEntries);


public:

    // Constructors

        //- Read constant/spheroidProperties of runTime; extraEntries are
        //  the top-level entries an application reads itself besides the
        //  ones above (spheroidFoam: centre, coupling, kernel, ...)
        explicit spheroidProperties
        (
            const Time& runTime,
            const wordList& extraEntries = wordList()
        );

        //- A named body of a set: its dictionary dict (named for the
        //  messages), as the one spheroid's
        spheroidProperties
        (
            const Time& runTime,
            const dictionary& dict,
            const word& body,
            const wordList& extraEntries
        );

        //- No copy construct
        spheroidProperties(const spheroidProperties&) = delete;

        //- No copy assignment
        void operator=(const spheroidProperties&) = delete;


    // Member Functions

        //- The dictionary
        const dictionary& dict() const
        {
            return dict_;
        }

        //- The body's name (empty: the one spheroid of the case)
        const word& body() const
        {
            return body_;
        }

        //- The sub-dictionary load
        const dictionary& loadDict() const
        {
            return dict_.subDict("load");
        }

        //- The inputs (SI) as read, without a time step
        const dpd::SpheroidParameters& parameters() const
        {
            return params_;
        }

        //- The options of the model
        const dpd::SpheroidModelOptions& options() const
        {
            return options_;
        }

        //- The given shell, model units: the initial shape, stress-free
        //  unless prestress > 0
        const dpd::TriMesh& shell() const
        {
            return shell_;
        }

        //- The strain camera
        const dpd::Camera& camera() const
        {
            return camera_;
        }

        //- Number of outline points
        label numPoints() const
        {
            return numPoints_;
        }

        //- Time between rows of spheroid.dat [s]; < 0: write times only
        scalar outputInterval() const
        {
            return outputInterval_;
        }

        //- Model parameters for the reference shell; timeStepModel > 0 is
        //  the time step (model units, checked against the stable step by
        //  the core), <= 0 the automatic one. FatalIOError on bad input.
        dpd::ModelParameters modelParameters(const scalar timeStepModel) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
