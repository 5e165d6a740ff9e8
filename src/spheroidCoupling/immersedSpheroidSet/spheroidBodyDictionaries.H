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

Namespace
    Foam::spheroidBodyDictionaries

Description
    The named bodies of constant/spheroidProperties, each as the dictionary
    of one spheroid. With a list \c bodies the file describes a set; without
    it, the one spheroid as before. A body's dictionary is the file's
    top-level entries (shared by all bodies), then the entries of its
    \c material from the dictionary \c materials, then its own entries, each
    later one replacing an earlier one (sub-dictionaries merge entry by
    entry). \c bodies, \c materials and \c bodyContact are the set's own.

Usage
    \verbatim
    diameter    150e-6;             // shared by every body ...
    shape       { type sphere; numVertices 500; }
    materials
    {
        soft    { shearModulus 3e-6; }
        stiff   { shearModulus 3e-5; bendingRigidity 1e-14; }
    }
    bodies
    (
        front   { centre (-2e-4 0 0); material stiff; seed 1; }
        back    { centre (-6e-4 0 0); material soft;  seed 2; }
    );
    bodyContact { range 2e-6; strength 1e-9; }   // immersedSpheroidSet
    \endverbatim
    A list entry of \c type \c cluster is a cluster of cells, each a body
    named \<name\>0, \<name\>1, ... with the cluster's other entries (its
    material, shape, ...), diameter \c cellDiameter, seed \c seed + k and
    its centre from spheroidCluster::centres:
    \verbatim
        tumour  { type cluster; cells 6; cellDiameter 20e-6; gap 5e-7;
                  centre (0 0 -4e-4); seed 1; material soft; }
    \endverbatim
    \table
        Property  | Description                                  | Required | Default
        bodies    | list of name { entries }: each a spheroid's entries | no | one spheroid
        materials | name { entries } of the bodies' \c material  | no  | none
        material  | (in a body) the name of an entry of materials | no | none
        type      | (in a body) cluster: the entry is a cluster of cells | no | a single body
        cells     | (cluster) number of cells, 1 to 100          | cluster |
        cellDiameter | (cluster) each cell's diameter [m]       | cluster |
        gap       | (cluster) gap between neighbouring cells [m] | no  | 0
    \endtable
    Bad input is a FatalIOError naming the body and the entry: a list entry
    that is not a dictionary, a name twice, a material that
    \c materials does not hold.

SourceFiles
    spheroidBodyDictionaries.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidBodyDictionaries_H
#define spheroidBodyDictionaries_H

#include "dictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidBodyDictionaries
{

//- The set's own top-level entries
const wordList& setEntries();

//- Does the dictionary describe a set of named bodies (an entry bodies)?
bool isSet(const dictionary& top);

//- The bodies' names, in the order of the list (checked: dictionaries,
//  no name twice)
wordList names(const dictionary& top);

//- Each body's dictionary, in the order of names(top), named
//  <file>/bodies/<name> for the messages
PtrList<dictionary> bodies(const dictionary& top);

//- The names of the bodies of the case's constant/spheroidProperties, read
//  before the mesh (none: not a set, or no file)
wordList caseBodies(const Time& runTime);

} // End namespace spheroidBodyDictionaries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
